"""The step schedule of a run (vehicle_models.settings.step_schedule): the alignment's kinks,
the stretches of two steps and the run's end in whole steps.

References: the schedule against its definition, checked by brute force over a fine time
grid (the fine step wherever a wheelset, at the body's station ``s0 + V t``, is within the
margins of a kink), and its cover of the run by construction (property checks). The runs
themselves: tests/vehicle_models/assembly/test_solve.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import studies
import vehicle_models.assembly.model as assembly
from studies.simulation import resolve_case
from track import Alignment
from vehicle_models.settings.solver import SolverSettings
from vehicle_models.settings.step_schedule import (SCHEDULE_AFTER_M, SCHEDULE_BEFORE_M,
                                                   SCHEDULE_MIN_COARSE_S, alignment_kinks,
                                                   run_to_end, step_schedule)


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
