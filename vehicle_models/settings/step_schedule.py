"""The step schedule of a run: the fine step near the alignment's kinks, a coarse one
elsewhere (:func:`step_schedule`), a run's stretches ending on the sampling grid
(:func:`run_to_end`, :func:`on_grid`) and steps that divide the sampling period
(:func:`dividing_step`)."""

from __future__ import annotations

import math

#: Track [m] before the leading wheelset reaches a kink of the alignment and after the
#: trailing one has left it over which :func:`step_schedule` keeps the fine step.
SCHEDULE_BEFORE_M = 5.0
SCHEDULE_AFTER_M = 60.0
#: Shortest stretch [s] run with the coarse step (a shorter one joins the fine windows: each
#: change of step restarts Exudyn's integrator).
SCHEDULE_MIN_COARSE_S = 0.5


def alignment_kinks(segments: list[dict]) -> list[float]:
    """Stations [m] at which the alignment's curvature or cant changes its law: the boundaries
    of the segments (``track.Alignment.segments_table()``) except between two straights; the
    first segment's start and the last one's end when they are not straight (the track
    continues as a level straight beyond both ends)."""
    kinks = []
    for before, after in zip(segments, segments[1:]):
        if not (before["type"] == "straight" and after["type"] == "straight"):
            kinks.append(float(after["start"]))
    if segments and segments[0]["type"] != "straight":
        kinks.insert(0, float(segments[0]["start"]))
    if segments and segments[-1]["type"] != "straight":
        kinks.append(float(segments[-1]["end"]))
    return kinks


def step_schedule(kinks_m, *, start_station_m: float, speed_mps: float, duration_s: float,
                  front_m: float, rear_m: float, step_s: float, coarse_step_s: float,
                  period_s: float, before_m: float = SCHEDULE_BEFORE_M,
                  after_m: float = SCHEDULE_AFTER_M,
                  min_coarse_s: float = SCHEDULE_MIN_COARSE_S) -> tuple:
    """Stretches of a run and their steps: ``step_s`` while a wheelset is near a kink of the
    alignment (the transients at curve entry and exit), ``coarse_step_s`` elsewhere.

    The car body's station is taken as ``start_station_m + speed_mps * t`` (the speed driver
    holds the speed within 0.5 %). A kink at station ``k`` asks for the fine step from
    ``before_m`` before the leading wheelset (``front_m`` ahead of the body centre) reaches it
    until the trailing one (``rear_m``, negative behind) is ``after_m`` past it. The window
    ends are rounded outwards to multiples of the sampling period ``period_s`` (so that every
    stretch samples on the same grid), windows that overlap are joined, and coarse stretches
    shorter than ``min_coarse_s`` join their neighbours.

    Parameters
    ----------
    kinks_m : sequence of float
        Stations of the kinks [m] (:func:`alignment_kinks`).
    start_station_m : float
        Station of the car body at t = 0 [m].
    speed_mps : float
        Running speed [m/s], positive.
    duration_s : float
        Simulated time [s].
    front_m, rear_m : float
        Positions of the leading and trailing wheelsets relative to the body centre [m].
    step_s, coarse_step_s : float
        The fine and the coarse step [s].
    period_s : float
        Sampling period [s], a multiple of both steps.

    Returns
    -------
    tuple of (float, float, float)
        ``(start, end, step)`` [s] of each stretch in order, covering ``[0, duration_s]``;
        one stretch with the fine step when nothing is coarse.
    """
    def on_grid(t: float, rounding) -> float:  # a sampling instant within the run
        return min(max(rounding(t / period_s) * period_s, 0.0), duration_s)

    windows = []
    for k in kinks_m:
        a = on_grid((k - front_m - before_m - start_station_m) / speed_mps, math.floor)
        b = on_grid((k - rear_m + after_m - start_station_m) / speed_mps, math.ceil)
        if b > a:
            windows.append([a, b])
    windows.sort()
    fine = []
    for a, b in windows:  # join overlapping windows and those closer than min_coarse_s
        if fine and a - fine[-1][1] < min_coarse_s:
            fine[-1][1] = max(fine[-1][1], b)
        else:
            fine.append([a, b])
    if fine and fine[0][0] < min_coarse_s:
        fine[0][0] = 0.0
    if fine and duration_s - fine[-1][1] < min_coarse_s:
        fine[-1][1] = duration_s
    stretches, t = [], 0.0
    for a, b in fine:
        if a > t:
            stretches.append((t, a, coarse_step_s))
        stretches.append((a, b, step_s))
        t = b
    if t < duration_s:
        stretches.append((t, duration_s, coarse_step_s))
    if all(step == step_s for *_, step in stretches) or not stretches:
        return ((0.0, duration_s, step_s),)
    return tuple(stretches)


#: Tolerance [-] on a time's ratio to the sampling period below which it counts as on the
#: sampling grid (:func:`on_grid`; 1e-8 s at a 10 ms period).
GRID_TOLERANCE = 1.0e-6


def on_grid(time_s: float, period_s: float) -> bool:
    """Whether ``time_s`` [s] is a multiple of the sampling period ``period_s`` [s] (to
    :data:`GRID_TOLERANCE` of a period)."""
    ticks = time_s / period_s
    return abs(ticks - round(ticks)) < GRID_TOLERANCE


def run_to_end(stretches, *, duration_s: float, period_s: float) -> tuple:
    """The stretches ``(start, end, step)`` [s] of a run, its last one made to end exactly at
    ``duration_s`` [s] in whole steps.

    Exudyn takes ``numberOfSteps`` equal steps over a solve and samples its sensors every
    sampling period from the solve's start, and always at its end. A last stretch whose
    length is no whole number of its steps would take steps of another size, which put its
    samples off the sampling grid; such a stretch is cut at the last sampling instant before
    the end, and a short tail runs from there to ``duration_s`` in equal steps not above the
    stretch's (the tail's end, the run's, is recorded). Every stretch but that tail starts
    and ends on the grid (:func:`step_schedule`'s boundaries are).

    Parameters
    ----------
    stretches : sequence of (float, float, float)
        ``(start, end, step)`` [s] covering ``[0, duration_s]`` in order.
    duration_s : float
        Simulated time [s], positive.
    period_s : float
        Sampling period [s], a multiple of every stretch's step.

    Returns
    -------
    tuple of (float, float, float)
        The stretches, covering ``[0, duration_s]`` without gap or overlap.
    """
    stretches = tuple(stretches)
    start, _, step = stretches[-1]
    if on_grid(duration_s - start, step):
        return stretches
    grid_end = math.floor(duration_s / period_s) * period_s
    head = stretches[:-1] + (((start, grid_end, step),) if grid_end > start else ())
    begin = max(start, grid_end)
    length = duration_s - begin
    tail_step = length / max(1, math.ceil(length / step - GRID_TOLERANCE))
    return head + ((begin, float(duration_s), tail_step),)


def dividing_step(period: float, largest_step: float) -> float:
    """The largest step [s] not above ``largest_step`` [s] that divides the sampling period
    ``period`` [s] a whole number of times (a period that is no multiple of the step samples
    at uneven times)."""
    return period / max(1, math.ceil(period / largest_step - 1e-9))


def _is_multiple(period: float, step: float) -> bool:
    ratio = period / step
    return ratio >= 1.0 - 1e-9 and abs(ratio - round(ratio)) < 1e-9
