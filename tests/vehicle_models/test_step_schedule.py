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
                                            alignment_kinks, run_to_end, step_schedule)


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


# ------------------------------------------------------------------ complete records (issue 24)
#: Sampling periods [s] and the divisions of a period into fine and coarse steps drawn by the
#: property checks below: (period / fine step, period / coarse step), the coarse a multiple
#: of the fine step.
PERIODS = (0.004, 0.005, 0.008, 0.01, 0.02)
DIVISIONS = ((1, 1), (2, 1), (2, 2), (4, 2), (4, 1), (5, 5), (5, 1), (8, 4), (10, 5), (10, 2))


def _whole_steps(length: float, step: float) -> bool:
    return abs(length / step - round(length / step)) < 1e-6 and round(length / step) >= 1


@settings(max_examples=300, deadline=None)
@given(kinks=st.lists(st.floats(-50.0, 900.0), max_size=6), speed=st.floats(5.0, 90.0),
       start=st.floats(-20.0, 300.0), duration=st.floats(0.001, 30.0),
       period=st.sampled_from(PERIODS), division=st.sampled_from(DIVISIONS),
       coarse=st.booleans())
def test_the_schedule_covers_the_run_in_whole_steps(kinks, speed, start, duration, period,
                                                    division, coarse):
    """Whatever the duration (on the sampling grid or not), steps, sampling period and kinks:
    the stretches cover [0, duration] without gap or overlap, each in a whole number of equal
    steps not above its nominal step (Exudyn takes ``numberOfSteps`` equal steps), every
    stretch but a last short tail on the sampling grid at both ends."""
    fine, wide = period / division[0], period / division[1]
    stretches = (step_schedule(kinks, start_station_m=start, speed_mps=speed,
                               duration_s=duration, front_m=10.75, rear_m=-10.75, step_s=fine,
                               coarse_step_s=wide, period_s=period)
                 if coarse else ((0.0, duration, fine),))
    schedule = run_to_end(stretches, duration_s=duration, period_s=period)
    assert schedule[0][0] == 0.0 and schedule[-1][1] == duration
    for (_, b0, _), (a1, _, _) in zip(schedule, schedule[1:]):
        assert b0 == a1
    on_grid = [abs(x / period - round(x / period)) < 1e-6 for a, b, _ in schedule
               for x in (a, b)]
    assert all(on_grid[:-1]), "a stretch boundary inside the run is off the sampling grid"
    for (a, b, h), (_, _, nominal) in zip(schedule, stretches + (stretches[-1],) * 2):
        assert b > a and _whole_steps(b - a, h) and h <= max(fine, wide) * (1 + 1e-12)
    if len(schedule) > len(stretches):  # a tail was cut off: shorter than one period
        assert schedule[-1][1] - schedule[-1][0] < period
        assert schedule[-1][2] <= stretches[-1][2] * (1 + 1e-12)


@settings(max_examples=25, deadline=None)
@given(duration=st.floats(0.05, 2.5), station=st.floats(-10.0, 60.0),
       speed=st.floats(40.0, 160.0), period=st.sampled_from(PERIODS),
       division=st.sampled_from(DIVISIONS), coarse=st.booleans())
def test_a_run_records_every_sample_up_to_its_end(duration, station, speed, period, division,
                                                  coarse):
    """Real runs (``uz_highspeed_2axle`` starting centred on the straight before the curve's
    entry transition at 50 m, so that a kink falls into many of them): status ok, the time
    column strictly increasing, every sample but the last on the sampling grid, and the last
    at the requested duration; ``summary.json``'s span says the same."""
    fine, wide = period / division[0], period / division[1]
    options = {"coarse_step_s": wide} if coarse else {}
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=speed,
                              duration_s=duration, initial_station_m=station,
                              initial_state="centred", step_s=fine, output_step_s=period,
                              newton_relative_tolerance=1e-3, **options)
    assert result.status == "ok", result.summary["cause"]
    t = result["t"]
    assert np.all(np.diff(t) > 0.0)
    ticks = t[:-1] / period
    np.testing.assert_allclose(ticks, np.arange(len(ticks)), atol=1e-6)
    assert abs(t[-1] - duration) <= 1e-9 * max(1.0, duration)
    expected = int(np.floor(duration / period + 1e-6)) + 1
    if abs(duration / period - round(duration / period)) >= 1e-6:
        expected += 1  # the end itself, off the grid
    assert len(t) == expected == result.summary["samples"]
    assert result.summary["recorded_until_s"] == t[-1]
    assert result.summary["duration_s"] == duration


@pytest.mark.slow
def test_the_steering_wear_case_that_lost_its_last_stretch():
    """Issue 24's case: ``steering_wear`` at 70 km/h to 75 % of the curve (20.1857 s, off the
    10 ms grid, the last stretch at 10 ms) recorded 1 034 samples ending at 10.33 s and said
    ok; it must record 2 020 (2 019 grid instants from 0 to 20.18 s and the end)."""
    duration = 20.185714285714283
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=70,
                              duration_s=duration, step_s=0.005, coarse_step_s=0.01,
                              newton_relative_tolerance=1e-3)
    assert result.status == "ok"
    assert [h for *_, h in result.summary["step_policy"]["schedule"]][:3] == [0.01, 0.005, 0.01]
    assert len(result["t"]) == 2020 and result["t"][-1] == duration
    assert result["t"][-2] == pytest.approx(20.18)


def test_a_record_that_ends_early_is_an_error(monkeypatch):
    """A run whose record stops short of its duration for any reason but derailment or
    divergence says ``error``, not ``ok``: here the last stretch is skipped."""
    solve_stretch = assembly.VehicleModel._solve_stretch

    def skip_last(model, ss, *, keep_state):
        return True if not keep_state else solve_stretch(model, ss, keep_state=keep_state)

    monkeypatch.setattr(assembly.VehicleModel, "_solve_stretch", skip_last)
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100,
                              duration_s=1.5, initial_station_m=20.0, initial_state="centred",
                              step_s=2e-3, coarse_step_s=4e-3, output_step_s=8e-3)
    assert len(result.summary["step_policy"]["schedule"]) > 1
    assert result.status == "error"
    assert result.summary["cause"].startswith("record incomplete")
    assert result.summary["recorded_until_s"] < 1.5


def test_a_step_that_does_not_divide_the_sampling_period_is_refused():
    """``--step-s 0.003`` with the 10 ms default sampling sampled every 0.012012 s without a
    word; now refused, naming a step that would do."""
    with pytest.raises(ValueError, match=r"step_s \(0.003 s\) must divide output_step_s "
                                         r"\(0.01 s\).*0.0025 s would"):
        SolverSettings(step_s=0.003)
