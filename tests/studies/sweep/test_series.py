"""Tests of studies/sweep/series.py: the compact time series of a case and its ``.npz``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from studies.sweep import case_path, load_series, series_path
from tests.studies.sweep.runners import STEP


def test_compact_series_and_bytes_per_case(serial_tiny):
    """Requirement: the compact series is decimated to the case's output step, t and s in
    float64, the other columns float32 equal to the full series at those samples; the bytes
    per case are reported in sweep_info.json and on the result."""
    from studies.simulation import simulate

    out, summaries = serial_tiny
    series = load_series(out, "tiny_1")
    full = simulate("single_wheelset", "straight", speed_kmh=70.0, duration_s=0.3,
                    initial_lateral_m=0.002).timeseries
    assert list(series) == list(full)
    assert series["t"].dtype == series["s"].dtype == np.float64
    assert {series[c].dtype for c in series if c not in ("t", "s")} == {np.dtype(np.float32)}
    assert np.allclose(np.diff(series["t"]), STEP, rtol=1e-9)
    stride = int(round(STEP / (full["t"][1] - full["t"][0])))
    np.testing.assert_array_equal(series["t"], full["t"][::stride])
    np.testing.assert_array_equal(series["ws1.y"], full["ws1.y"][::stride].astype(np.float32))
    info = json.loads((out / "sweep_info.json").read_text(encoding="utf-8"))
    assert info == summaries.info
    npz = [series_path(out, f"tiny_{k}").stat().st_size for k in range(3)]
    js = [case_path(out, f"tiny_{k}").stat().st_size for k in range(3)]
    assert info["cases"] == info["cases_with_series"] == 3
    assert info["status_counts"] == {"ok": 3}
    assert info["bytes"]["series_npz_per_case_mean"] == pytest.approx(sum(npz) / 3)
    assert info["bytes"]["per_case_mean"] == pytest.approx((sum(npz) + sum(js)) / 3)
    assert 0 < info["bytes"]["series_npz_per_case_max"] == max(npz)


def test_compact_series_keeps_the_runs_end():
    """Issue 24: a run whose end is off the sampling grid records it as its last sample; the
    compact series keeps it whatever the stride (here 2 over 0.00-0.30 s and the end at
    0.305 s), so that a case's series ends where its run did."""
    from studies.sweep import compact_series

    t = np.r_[np.arange(31) * 0.01, 0.305]
    series = compact_series({"t": t, "x": t ** 2}, 0.02)
    np.testing.assert_array_equal(series["t"], np.r_[t[:31:2], 0.305])
    assert series["x"][-1] == np.float32(0.305 ** 2)
