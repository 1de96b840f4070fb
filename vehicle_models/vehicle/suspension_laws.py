"""Nonlinear force characteristics of suspension elements (pure functions of floats).

Seed 000 eq. (11) writes the lateral body-bogie and axlebox connections as a sum of terms
switched by the deflection: a pretension ``P sign(y)`` (sliders 13 against stops 14), a linear
spring, and stiffer stages ``K (y - l sign y)`` beyond clearances ``l``, plus dry friction of the
sliders. The printed equation is damaged; the characteristic below is derived from the design
description (Figs. 1-2), not transcribed. Sign functions are smoothed with ``tanh`` over a small
regularisation length or speed so that the implicit Newton iteration sees a continuous law.

All functions return the *spring force* in the sense of ``k*u`` (it acts as ``-F`` on the lower
body when the deflection ``u`` is positive).
"""

from __future__ import annotations

from collections.abc import Sequence

from contact.friction import dry_friction_force
from contact.ops import FLOAT

__all__ = ["bump_stop_force", "dry_friction_force", "linear_stop_force", "piecewise_linear",
           "preload_force"]

#: Deflection over which a pretension sign(y) is smoothed [m].
PRELOAD_SMOOTHING = 1.0e-4


def piecewise_linear(x: float, table: Sequence[Sequence[float]], ops=FLOAT) -> float:
    """Linear interpolation in a table of ``[x, y]`` pairs, extrapolating the end slopes.

    Parameters
    ----------
    x : float
        Abscissa.
    table : sequence of [float, float]
        Points with increasing x (at least two).
    ops : namespace
        Operations backend (:mod:`contact.ops`): the segment is chosen by ``ops.select``, so a
        recording backend records the whole table.

    Returns
    -------
    float
    """
    last = len(table) - 2  # the last segment, extrapolated beyond the table

    def segment(i: int):
        (x0, y0), (x1, y1) = table[i], table[i + 1]
        return lambda: y0 + (y1 - y0) * (x - x0) / (x1 - x0)

    def from_segment(i: int):
        if i == last:
            return segment(i)()
        return ops.select(x <= table[i + 1][0], segment(i), lambda: from_segment(i + 1))

    return from_segment(0)


def bump_stop_force(deflection: float, *, clearance: float,
                    characteristic: Sequence[Sequence[float]], ops=FLOAT) -> float:
    """Force of a symmetric bump stop [N] at a relative deflection [m].

    Zero within ``+-clearance``; beyond it the tabulated force of the total deflection, starting
    from zero at the clearance (Manchester benchmark style table).

    Parameters
    ----------
    deflection : float
        Relative lateral displacement [m].
    clearance : float
        Free play [m].
    characteristic : sequence of [float, float]
        Force [N] against total deflection [m], deflections greater than the clearance.
    ops : namespace
        Operations backend (:mod:`contact.ops`).

    Returns
    -------
    float
        Spring force [N], same sign as ``deflection``.
    """
    magnitude = ops.abs(deflection)
    table = [(clearance, 0.0)] + [tuple(p) for p in characteristic]

    def engaged():
        force = ops.max(piecewise_linear(magnitude, table, ops), 0.0)
        return ops.select(deflection < 0.0, lambda: -force, lambda: force)

    return ops.select(magnitude <= clearance, lambda: 0.0, engaged)


def linear_stop_force(deflection: float, *, clearance: float, stiffness: float,
                      ops=FLOAT) -> float:
    """Force of a linear stop after a clearance: ``k (|u| - l) sign(u)`` beyond ``l`` [N]
    (``ops``: operations backend, :mod:`contact.ops`)."""
    excess = ops.abs(deflection) - clearance

    def engaged():
        return ops.select(deflection < 0.0, lambda: -stiffness * excess,
                          lambda: stiffness * excess)

    return ops.select(excess > 0.0, engaged, lambda: 0.0)


def preload_force(deflection: float, *, preload: float, ops=FLOAT) -> float:
    """Pretension of a centring spring, ``P sign(u)`` smoothed over 0.1 mm [N] (seed 000 eq. 11;
    ``ops``: operations backend, :mod:`contact.ops`)."""
    if preload == 0.0:
        return 0.0
    return preload * ops.tanh(deflection / PRELOAD_SMOOTHING)
