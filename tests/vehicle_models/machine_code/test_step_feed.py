"""The PreStep feed in one machine-code call (vehicle_models.machine_code.step_feed,
vehicle_models.machine_code.pre_step_kernels).

Reference: the PreStep's Python path (``vehicle_models.assembly.pre_step.pre_step`` with ``step_feed`` giving
None), a second implementation of the same arithmetic through the Python track-ahead rows,
the contact kinds' ``update`` and ``TangentialFeed.feed``: the two runs must give the same
time series bit for bit, and the same status, stop time and cause when a run stops.
"""

from __future__ import annotations

import numpy as np
import pytest

import studies
import vehicle_models.assembly.model as assembly
from studies.simulation import resolve_case
from vehicle_models.machine_code import pre_step_kernels

pytest.importorskip("numba")

#: Rail irregularities of every kind on both rails from the start station on (added to the
#: profile track): a random lateral one on both rails, a lateral kink on the right rail, dips
#: on the left rail.
IRREGULARITIES = [
    {"type": "random", "rail": "both", "direction": "lateral",
     "spectrum": "ERRI-B176-low-alignment", "seed": 11, "start": 80.0, "length": 200.0,
     "step": 0.25},
    {"type": "lateral_cosine_kink", "rail": "right", "start": 95.0, "length": 4.0,
     "amplitude": 0.003},
    {"type": "periodic_dip", "rail": "left", "period": 2.0, "start": 90.5, "length": 0.8,
     "depth": 0.001}]

#: Cases the machine-code feed covers: the conical compiled contact with the speed driver's
#: tangential feed and the profile contact, on smooth and on irregular rails (the shipped
#: ERRI low-level track; the profile track with :data:`IRREGULARITIES`); all started centred
#: in the transition curve, so that the first steps throw the leading wheelset onto its
#: flange (feeds far from steady).
CASES = {
    "conical": ("uz_highspeed_2axle", "curve_R350_h150", 100.0, 90.0),
    "profile": ("manchester_vehicle1", "curve_R600_h150_1435", 120.0, 90.0),
    "conical_irregular": ("uz_highspeed_2axle", "curve_R350_h150_erri_low", 100.0, 90.0),
    "profile_irregular": ("manchester_vehicle1", "curve_R600_h150_1435", 120.0, 90.0),
}


def _run(monkeypatch, case: str, *, python: bool, duration_s: float = 0.3, **options):
    vehicle, track, speed, station = CASES[case]
    if case == "profile_irregular":
        vehicle, track = resolve_case(vehicle, track)
        track = {**track, "irregularities": IRREGULARITIES}
    with monkeypatch.context() as patch:
        if python:
            patch.setattr(assembly, "step_feed", lambda model: None)
        return studies.simulate(vehicle, track, speed_kmh=speed, duration_s=duration_s,
                                initial_station_m=station, initial_state="centred",
                                progress=False, **options)


@pytest.mark.parametrize("case, options", [
    ("conical", {}), ("profile", {}), ("conical_irregular", {}), ("profile_irregular", {}),
    ("conical", {"element_functions": "python"})],
    ids=["conical", "profile", "conical_irregular", "profile_irregular", "no_elements"])
def test_machine_code_feed_runs_as_the_python_feed_bit_for_bit(monkeypatch, case, options):
    """``no_elements``: the speed driver in Python projects its own point at every call, so
    the feed has no tangential element to feed."""
    fast = _run(monkeypatch, case, python=False, **options)
    slow = _run(monkeypatch, case, python=True, **options)
    assert fast.summary["pre_step_code"] == "numba"
    assert slow.summary["pre_step_code"] == "python"
    assert fast.status == slow.status == "ok"
    assert max(fast[f"ws1.{side}.flange"].max() for side in ("left", "right")) > 1.0e3
    assert list(fast.timeseries) == list(slow.timeseries)
    for column in fast.timeseries:
        np.testing.assert_array_equal(fast[column], slow[column], err_msg=column)


def test_a_derailment_stops_both_paths_alike(monkeypatch):
    """The standard vehicle at 170 km/h into the R = 350 m curve (a case of the
    ``steering_wear`` study, its 5 ms): the leading wheelset climbs its flange and the run
    stops on the derailment check after about 3.8 s. Both paths stop at the same step with the
    same cause, and every column is the same, the last sample at the stop too (Exudyn
    evaluates it with that step's feed of the speed driver)."""
    runs = []
    for python in (False, True):
        with monkeypatch.context() as patch:
            if python:
                patch.setattr(assembly, "step_feed", lambda model: None)
            runs.append(studies.simulate("uz_highspeed_2axle", "curve_R350_h150",
                                         speed_kmh=170.0, duration_s=4.5, step_s=5.0e-3,
                                         newton_relative_tolerance=1.0e-3, progress=False))
    fast, slow = runs
    assert fast.status == slow.status == "derailed"
    assert fast.summary["stop_time_s"] == slow.summary["stop_time_s"] < 4.5
    assert fast.summary["cause"] == slow.summary["cause"]
    assert "exceeds flange clearance" in fast.summary["cause"]
    for column in fast.timeseries:
        np.testing.assert_array_equal(fast[column], slow[column], err_msg=column)


def _kernel_arguments(q):
    """One wheelset on a straight alignment along x (from the machine code's own tables),
    no tangential element: the arguments of ``conical_step``."""
    from track import Alignment, RailIrregularities

    alignment = Alignment([{"type": "straight", "length": 100.0}], 1.5)
    n = 1
    return (alignment.tables(arrays=True), q, np.zeros_like(q), np.array([0]),
            np.array([[10.0, 0.0, 0.5]]), np.zeros(0, dtype=np.int64), np.zeros((0, 3)),
            np.zeros(0, dtype=np.int64), 0.002, np.array([10.0]), np.zeros((n, 6)),
            np.zeros(n), np.zeros((n, 24)), np.zeros((n, 33)), np.zeros((0, 7)),
            RailIrregularities([]).tables(arrays=True), 1.0e-3)


@pytest.mark.parametrize("y, limit, expected", [(0.004, 0.01, pre_step_kernels.OK),
                                                (0.012, 0.01, pre_step_kernels.DERAILED),
                                                (-0.012, 0.01, pre_step_kernels.DERAILED)])
def test_kernel_status_of_a_wheelset_on_straight_track(y, limit, expected):
    """On a straight along x the lateral offset of a centre at ``y`` is ``y`` exactly; the
    kernel (in Python here) reports a derailment past ``limit`` with that offset, and a
    non-finite centre."""
    q = np.array([0.0, y, 0.0, 0.0, 0.0, 0.0])
    code, index, value, fed = pre_step_kernels.conical_step(*_kernel_arguments(q), limit)
    assert code == expected and fed == 0
    if expected == pre_step_kernels.DERAILED:
        assert (index, value) == (0, pytest.approx(y, abs=1e-15))
    q[1] = np.nan
    code, index, _, fed = pre_step_kernels.conical_step(*_kernel_arguments(q), limit)
    assert (code, index, fed) == (pre_step_kernels.NOT_FINITE, 0, 0)
