"""``studies.simulate``'s initial state: the equilibrium start and its option."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import studies

ROOT = Path(__file__).resolve().parents[2]


def _leading_flange(table: dict) -> np.ndarray:
    return np.maximum(table["ws1.left.flange"], table["ws1.right.flange"])


def _read_csv(path: Path) -> dict:
    data = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    return {name: data[name] for name in data.dtype.names}


def test_start_in_the_curve_stays_within_15_percent_of_steady(tmp_path):
    """Requirement (issue 11 part 5, done-when): started at 250 m in the circular curve at
    80 km/h for 4 s from the command line, the largest leading-wheelset flange force stays
    within 15 % of its mean over the last second, status ok; the summary says the state was
    settled. (The centred start hit 484 kN against a steady 47 kN.)"""
    out = tmp_path / "run"
    proc = subprocess.run(
        [sys.executable, "-m", "studies", "simulate", "--vehicle", "uz_highspeed_2axle",
         "--track", "curve_R350_h150", "--speed-kmh", "80", "--duration-s", "4",
         "--initial-station-m", "250", "--out", str(out), "--quiet"],
        cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "ok"
    assert summary["initial_state"]["method"] == "settled"
    table = _read_csv(out / "timeseries.csv")
    flange = _leading_flange(table)
    steady = flange[table["t"] >= table["t"][-1] - 1.0].mean()
    assert steady > 0.0
    assert flange.max() <= 1.15 * steady


def test_centred_option_keeps_the_flange_impact():
    """Requirement: ``initial_state="centred"`` is the old start: in the curve the leading
    wheelset hits its flange within 0.04 s with several times the steady force (this is what
    the equilibrium start removes; the test fails if the option were ignored)."""
    r = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=80.0,
                         duration_s=0.3, initial_station_m=250.0, initial_state="centred")
    assert r.summary["initial_state"] == {"method": "centred"}
    flange = _leading_flange(r.timeseries)
    assert r["t"][flange.argmax()] <= 0.04
    assert flange.max() > 3.0 * 47.0e3


def test_straight_track_start_is_unchanged():
    """Requirement: on straight track (the studies' run-in) the equilibrium start is the
    centred start: identical time series, and the summary says ``centred``."""
    kwargs = dict(speed_kmh=100.0, duration_s=0.4, initial_station_m=0.0)
    a = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", **kwargs)
    b = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", initial_state="centred",
                         **kwargs)
    assert a.summary["initial_state"] == {"method": "centred"}
    assert a.timeseries.keys() == b.timeseries.keys()
    for name in a.timeseries:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


def test_bad_initial_state_option_is_a_clear_error(tmp_path):
    """Requirement: an unknown ``initial_state`` is a ValueError naming the option and the
    choices; on the command line one ``error:`` line and exit code 2."""
    with pytest.raises(ValueError, match="initial_state.*equilibrium, centred.*'settled'"):
        studies.simulate("single_wheelset", "straight", speed_kmh=30.0, duration_s=0.1,
                         initial_state="settled")
    proc = subprocess.run(
        [sys.executable, "-m", "studies", "simulate", "--vehicle", "single_wheelset",
         "--track", "straight", "--speed-kmh", "30", "--duration-s", "0.1",
         "--out", str(tmp_path / "run"), "--initial-state", "settled"],
        cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and "--initial-state" in lines[0]


def test_shipped_cases_have_no_geometry_warnings():
    """The shipped profile pair is within service limits (EN 15313 back spacing 1357-1363 mm
    on 1435 mm gauge): ``summary["warnings"]`` stays empty; a conical wheel has none."""
    from studies.contact_geometry import geometry_warnings
    from studies.parameters import load_track, load_vehicle

    assert geometry_warnings(load_vehicle("uz_highspeed_2axle"), load_track("straight")) == []
    assert geometry_warnings(load_vehicle("manchester_vehicle1"),
                             load_track("straight_1435_uic60")) == []
