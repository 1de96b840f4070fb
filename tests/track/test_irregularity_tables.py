"""Rail irregularities as functions of their tables (track.irregularity_tables).

References: ``RailIrregularities.sample``, the irregularities evaluated on numpy arrays (a
second implementation of the same shapes, used by the post-processing), and the shape
functions' closed forms; the machine code against the same functions in Python.
"""

from __future__ import annotations

import numpy as np
import pytest

from track import RailIrregularities
from track import irregularity_tables as it
from vehicle_models.machine_code.native_code import NATIVE_ENV, native_module

ITEMS = [
    {"type": "random", "rail": "both", "direction": "lateral",
     "spectrum": "ERRI-B176-low-alignment", "seed": 4, "start": 20.0, "length": 150.0},
    {"type": "random", "rail": "left", "direction": "vertical",
     "spectrum": "ERRI-B176-low-vertical", "seed": 5, "start": 0.0, "length": 120.0,
     "step": 0.5},
    {"type": "lateral_cosine_kink", "rail": "right", "start": 40.0, "length": 12.0,
     "amplitude": -0.004},
    {"type": "periodic_dip", "rail": "both", "period": 25.0, "length": 1.0, "depth": 0.001},
]
KEYS = ("lateral_left", "vertical_left", "lateral_right", "vertical_right")


def _stations() -> np.ndarray:
    rng = np.random.default_rng(2)
    return np.concatenate([rng.uniform(-30.0, 220.0, 2000),
                           [0.0, 20.0, 40.0, 46.0, 52.0, 25.0, 24.5, 25.5, 170.0]])


def test_rail_values_are_the_sampled_arrays():
    """At 2009 stations (joints, kink ends and sample ends included) the four rail values
    equal the numpy evaluation to 1e-15 m (numpy's and math's cosine may round the last bit
    differently)."""
    irr = RailIrregularities(ITEMS)
    s = _stations()
    sampled = irr.sample(s)
    values = np.array([it.rail_values(irr.tables(), float(x)) for x in s])
    for k, key in enumerate(KEYS):
        assert np.abs(values[:, k] - sampled[key]).max() <= 1e-15, key
    assert np.abs(values).max() > 1e-3  # the items act


def test_kink_and_dip_values_are_their_closed_forms():
    """The one-cosine kink's peak is its amplitude at its middle, 0 at and beyond its ends;
    a dip is -depth at every joint and 0 half a dip length away."""
    assert it.kink_value(46.0, 40.0, 12.0, -0.004) == pytest.approx(-0.004, abs=1e-18)
    assert it.kink_value(40.0, 40.0, 12.0, -0.004) == 0.0
    assert it.kink_value(52.5, 40.0, 12.0, -0.004) == 0.0
    for joint in (-50.0, 0.0, 25.0, 100.0):
        assert it.dip_value(joint, 25.0, 0.0, 1.0, 0.001) == pytest.approx(-0.001, abs=1e-18)
        assert it.dip_value(joint + 0.5, 25.0, 0.0, 1.0, 0.001) == pytest.approx(0.0, abs=1e-18)


def test_machine_code_gives_the_same_floats(monkeypatch, tmp_path):
    """``feed_values`` compiled (numpy tables) and in Python (list tables): the same 12 floats
    at every station, and the methods of ``RailIrregularities`` give them too."""
    pytest.importorskip("numba")
    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1")
    kernels = native_module(it, ("kink_value", "dip_value", "sampled_value", "rail_values",
                                 "slope_values", "curvature_values", "feed_values"))
    assert kernels.machine_code
    irr = RailIrregularities(ITEMS)
    compiled, python = np.zeros(12), [0.0] * 12
    for x in _stations()[:300]:
        kernels.feed_values(irr.tables(arrays=True), float(x), 1e-3, compiled, 0)
        it.feed_values(irr.tables(), float(x), 1e-3, python, 0)
        methods = [*irr.at(float(x)), *irr.slopes(float(x)), *irr.curvatures(float(x))]
        assert compiled.tolist() == python == methods
