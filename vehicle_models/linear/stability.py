"""Linear and nonlinear stability: critical speeds (pure functions of callables and tables)."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np


def bisect_switch(holds: Callable[[float], bool], low: float, high: float, *,
                  tolerance: float) -> tuple[float, float]:
    """Narrow a bracket ``[low, high]`` with ``holds(low)`` true and ``holds(high)`` false to
    width ``tolerance`` by bisection; returns the final ``(low, high)``. Assumes one switch."""
    low, high = float(low), float(high)
    while high - low > tolerance:
        mid = 0.5 * (low + high)
        if holds(mid):
            low = mid
        else:
            high = mid
    return low, high


def first_instability(min_damping: Callable[[float], float], speeds: Sequence[float], *,
                      tolerance: float = 0.1) -> float | None:
    """Lowest speed at which ``min_damping(speed)`` crosses zero [same unit as ``speeds``].

    The damping ratio of the least damped mode is evaluated on the increasing grid ``speeds``;
    between the last stable and the first unstable grid point the crossing is found by
    bisection to within ``tolerance``.

    Parameters
    ----------
    min_damping : callable
        Damping ratio [-] of the least damped mode at a speed.
    speeds : sequence of float
        Increasing grid of speeds.
    tolerance : float
        Width of the final bracket.

    Returns
    -------
    float or None
        The linear critical speed, or None if every grid speed is stable. If the first speed is
        already unstable, it is returned.
    """
    previous = None
    for v in speeds:
        if min_damping(v) < 0.0:
            if previous is None:
                return float(v)
            low, high = bisect_switch(lambda u: min_damping(u) >= 0.0, previous, float(v),
                                      tolerance=tolerance)
            return 0.5 * (low + high)
        previous = float(v)
    return None


def keeps_hunting(t: np.ndarray, lateral_displacement: np.ndarray, *,
                  threshold_m: float = 1.0e-3) -> bool:
    """Whether a disturbed wheelset keeps oscillating (a limit cycle) instead of settling.

    The peak lateral displacement in the last quarter of the run must exceed ``threshold_m``
    and be at least 90 % of the peak in the quarter before (not decaying).

    Parameters
    ----------
    t : numpy.ndarray
        Time [s].
    lateral_displacement : numpy.ndarray
        Lateral displacement of a wheelset [m].
    threshold_m : float
        Smallest amplitude counted as hunting [m].
    """
    t = np.asarray(t)
    y = np.asarray(lateral_displacement)
    y = y - np.median(y)
    end = t[-1]
    last = np.abs(y[t >= t[0] + 0.75 * (end - t[0])]).max()
    before = np.abs(y[(t >= t[0] + 0.5 * (end - t[0])) & (t < t[0] + 0.75 * (end - t[0]))]).max()
    return bool(last > threshold_m and last >= 0.9 * before)


def lowest_hunting_speed(hunts: Callable[[float], bool], *, low: float, high: float,
                         tolerance: float = 2.0) -> float | None:
    """Nonlinear critical speed: the lowest speed at which ``hunts(speed)`` holds, by bisection.

    ``hunts(high)`` must hold (else None is returned); if ``hunts(low)`` holds too, ``low`` is
    returned. Assumes one switch between ``low`` and ``high``.
    """
    if not hunts(high):
        return None
    if hunts(low):
        return float(low)
    return bisect_switch(lambda v: not hunts(v), low, high, tolerance=tolerance)[1]
