"""A run in stretches of two steps (vehicle_models.solver_settings.step_schedule,
VehicleModel.solve with ``coarse_step_s``).

References: the schedule against its definition, checked by brute force over a fine time
grid (the fine step wherever a wheelset, at the body's station ``s0 + V t``, is within the
margins of a kink); a run in stretches against the same run in one stretch (the machine-code
PreStep against its Python path bit for bit, so that every feed predicts with the stretch's
own step) and against one fine stretch (the stretches restart Exudyn's integrator; the run
must stay close). Accuracy against 1 ms / Newton 1e-6 runs: benchmarks/step_accuracy.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import studies
import vehicle_models.assembly as assembly
from studies.simulation import resolve_case
from track import Alignment
from vehicle_models.solver_settings import (SCHEDULE_AFTER_M, SCHEDULE_BEFORE_M,
                                            SCHEDULE_MIN_COARSE_S, SolverSettings,
                                            alignment_kinks, step_schedule)


def test_kinks_of_the_shipped_curve():
    """curve_R350_h150: straight 50 m, transition 80 m, curve 350 m, transition 80 m,
    straight 100 m: the curvature's law changes at 50, 130, 480 and 560 m."""
    _, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    alignment = Alignment(trk["alignment"], trk["rail_centre_distance"])
    assert alignment_kinks(alignment.segments_table()) == [50.0, 130.0, 480.0, 560.0]


def test_kinks_at_the_ends_of_a_track_that_starts_in_a_curve():
    """Beyond both ends the track continues straight: a curve at either end is a kink; two
    straights in a row are not."""
    segments = [{"type": "curve", "start": 0.0, "end": 100.0},
                {"type": "straight", "start": 100.0, "end": 150.0},
                {"type": "straight", "start": 150.0, "end": 200.0},
                {"type": "transition", "start": 200.0, "end": 260.0}]
    assert alignment_kinks(segments) == [0.0, 100.0, 200.0, 260.0]


@settings(max_examples=150, deadline=None)
@given(kinks=st.lists(st.floats(-50.0, 900.0), max_size=6),
       speed=st.floats(5.0, 90.0), start=st.floats(-20.0, 300.0),
       duration=st.floats(0.05, 30.0))
def test_schedule_is_fine_wherever_a_wheelset_is_near_a_kink(kinks, speed, start, duration):
    front, rear, period = 10.75, -10.75, 0.01
    fine, coarse = 1.25e-3, 2.5e-3
    schedule = step_schedule(kinks, start_station_m=start, speed_mps=speed,
                             duration_s=duration, front_m=front, rear_m=rear, step_s=fine,
                             coarse_step_s=coarse, period_s=period)
    # contiguous cover of the run, steps alternate, inner boundaries on the sampling grid
    assert schedule[0][0] == 0.0 and schedule[-1][1] == duration
    for (a0, b0, h0), (a1, b1, h1) in zip(schedule, schedule[1:]):
        assert b0 == a1 and h0 != h1
        assert abs(b0 / period - round(b0 / period)) < 1e-6
    for a, b, h in schedule:
        assert b > a and h in (fine, coarse)
        if h == coarse and len(schedule) > 1:
            assert b - a >= SCHEDULE_MIN_COARSE_S - 1e-9
    # brute force: every instant at which a wheelset is within the margins is fine
    t = np.linspace(0.0, duration, 2001)
    body = start + speed * t
    near = np.zeros_like(t, dtype=bool)
    for k in kinks:
        near |= (body + front >= k - SCHEDULE_BEFORE_M) & (body + rear <= k + SCHEDULE_AFTER_M)
    inside = np.array([any(a < x < b and h == fine for a, b, h in schedule) or
                       any(abs(x - e) < 1e-12 for a, b, _ in schedule for e in (a, b))
                       for x in t])
    assert np.all(inside[near]), "an instant near a kink runs with the coarse step"


def test_no_coarse_step_is_one_stretch():
    assert step_schedule([], start_station_m=0.0, speed_mps=30.0, duration_s=5.0, front_m=1.0,
                         rear_m=-1.0, step_s=1e-3, coarse_step_s=1e-3,
                         period_s=0.01) == ((0.0, 5.0, 1e-3),)


@pytest.mark.parametrize("options, message", [
    ({"step_s": 2e-3, "coarse_step_s": 1e-3}, "not below step_s"),
    ({"step_s": 1e-3, "coarse_step_s": 3e-3, "output_step_s": 0.01}, "must divide")])
def test_bad_coarse_step(options, message):
    with pytest.raises(ValueError, match=message):
        SolverSettings(**options)


#: The profile case from the start for 2.5 s at 120 km/h: coarse steps on the straight until
#: the leading wheelset nears the entry transition at 50 m (1.0 s), then fine.
STRETCHES = dict(speed_kmh=120.0, duration_s=2.5, step_s=1.25e-3, coarse_step_s=2.5e-3,
                 newton_relative_tolerance=1e-3, output_step_s=0.005)


def _profile_run(monkeypatch, *, python: bool = False, **options):
    with monkeypatch.context() as patch:
        if python:
            patch.setattr(assembly, "step_feed", lambda model: None)
        return studies.simulate("manchester_vehicle1", "curve_R600_h150_1435",
                                **{**STRETCHES, **options})


@pytest.fixture(scope="module")
def stretched():
    with pytest.MonkeyPatch.context() as patch:
        return _profile_run(patch)


def test_a_run_in_stretches_samples_on_one_grid(stretched):
    schedule = stretched.summary["step_policy"]["schedule"]
    assert [h for *_, h in schedule] == [2.5e-3, 1.25e-3]
    t = stretched["t"]
    assert len(t) == round(STRETCHES["duration_s"] / STRETCHES["output_step_s"]) + 1
    np.testing.assert_allclose(np.diff(t), STRETCHES["output_step_s"], rtol=1e-6)


def test_a_run_in_stretches_feeds_as_the_python_path(monkeypatch, stretched):
    """Both PreStep paths predict with each stretch's step: bit for bit."""
    pytest.importorskip("numba")
    slow = _profile_run(monkeypatch, python=True)
    assert stretched.summary["pre_step_code"] == "numba"
    assert slow.summary["pre_step_code"] == "python"
    for column in stretched.timeseries:
        np.testing.assert_array_equal(stretched[column], slow[column], err_msg=column)


def test_a_run_in_stretches_stays_close_to_one_fine_stretch(monkeypatch, stretched):
    """The coarse first stretch and the restart change the leading wheelset's lateral
    forces and wheel loads little: within 1 % of their largest value (the issue's tolerance
    on peaks), its lateral displacement within 2 %."""
    fine = _profile_run(monkeypatch, coarse_step_s=None)
    assert "schedule" not in fine.summary["step_policy"]
    for column, tolerance in (("ws1.right.Y", 0.01), ("ws1.left.Y", 0.01),
                              ("ws1.right.Q", 0.01), ("ws1.y", 0.02)):
        scale = np.abs(fine[column]).max()
        assert scale > 0.0
        assert np.abs(stretched[column] - fine[column]).max() <= tolerance * scale, column


def test_a_track_without_kinks_runs_at_the_coarse_step(monkeypatch):
    """Straight track: nothing asks for the fine step, the whole run takes the coarse one (200
    steps of 2.5 ms in 0.5 s) and summary.json says so."""
    counted = []
    solve = assembly.VehicleModel.solve

    def counting_solve(model, duration):
        solve(model, duration)
        counted.append(dict(model.newton_statistics))

    monkeypatch.setattr(assembly.VehicleModel, "solve", counting_solve)
    result = studies.simulate("manchester_vehicle1", "straight_1435_uic60", speed_kmh=120.0,
                              duration_s=0.5, step_s=1.25e-3, coarse_step_s=2.5e-3,
                              output_step_s=0.005)
    assert counted[-1]["time_steps"] == 200
    assert result.summary["step_policy"]["schedule"] == [[0.0, 0.5, 2.5e-3]]
    assert result.summary["step_policy"]["coarse_step_s"] == 2.5e-3
    assert result.summary["parameters"]["solver"]["step_s"] == 1.25e-3
    np.testing.assert_allclose(np.diff(result["t"]), 0.005, rtol=1e-6)
