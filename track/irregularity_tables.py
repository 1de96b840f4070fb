"""Rail irregularities at a station as plain functions of their tables.

:class:`track.RailIrregularities` lays its items out in a tuple of tables (the index
constants below) and evaluates them with these functions: in Python on lists (its ``at``,
``slopes`` and ``curvatures``) and compiled to machine code on numpy copies
(``vehicle_models.machine_code.native_code.native_module``: the PreStep feed of a simulation,
:mod:`vehicle_models.machine_code.pre_step_kernels`), with the same floats. The shapes are those of the
:mod:`track.irregularities` docstring: the one-cosine lateral kink, the periodic one-cosine
dip and the sampled random irregularity, linearly interpolated.

The functions use only float arithmetic, :mod:`math`, indexing and loops.
"""

from __future__ import annotations

import math

#: Kinds of an item (:data:`KINDS` entries).
KINK, DIP, SAMPLED = 0, 1, 2
#: Index of each table in the tuple of ``RailIrregularities.tables()``: per item its kind, its
#: direction (1 lateral, 0 vertical), whether it is on the left and on the right rail (1 or
#: 0), its parameters (4 per item: a kink's start, length and amplitude; a dip's period,
#: start, length and depth; a sampled item's start and step [m]), and for a sampled item the
#: index of its first sample in ``SAMPLES`` and their number (``FIRST``, ``COUNT``).
KINDS, LATERAL, LEFT, RIGHT, PARAMETERS, FIRST, COUNT, SAMPLES = range(8)

_TWO_PI = 2.0 * math.pi


def kink_value(s, start, length, amplitude):
    """The one-cosine lateral kink at ``s`` [m]: ``amplitude (1 - cos(2 pi (s - start) /
    length)) / 2`` on ``start <= s <= start + length``, else 0 [m]."""
    u = s - start
    if u < 0.0 or u > length:
        return 0.0
    return 0.5 * amplitude * (1.0 - math.cos(_TWO_PI * u / length))


def dip_value(s, period, start, length, depth):
    """The periodic one-cosine dip at ``s`` [m]: ``-depth (1 + cos(2 pi u / length)) / 2`` for
    ``|u| <= length / 2``, ``u`` the distance to the nearest joint ``start + k period``, else
    0 [m]."""
    d = s - start
    u = d - period * math.floor(d / period + 0.5)
    if u < 0.0:
        u = -u
    if u > 0.5 * length:
        return 0.0
    return -0.5 * depth * (1.0 + math.cos(_TWO_PI * u / length))


def sampled_value(s, start, step, samples, first, count):
    """A sampled irregularity at ``s`` [m]: its ``count`` samples from ``samples[first]`` on,
    ``step`` [m] apart from ``start`` [m], interpolated linearly; 0 outside them."""
    u = (s - start) / step
    if u < 0.0:
        return 0.0
    i = int(u)
    if i >= count - 1:
        return 0.0
    f = u - i
    return samples[first + i] * (1.0 - f) + samples[first + i + 1] * f


def rail_values(t, s):
    """``(lateral_left, vertical_left, lateral_right, vertical_right)`` [m] at ``s`` [m]: the
    sum of the items on each rail, in their order."""
    lat_l = 0.0
    vert_l = 0.0
    lat_r = 0.0
    vert_r = 0.0
    for j in range(len(t[KINDS])):
        p = t[PARAMETERS][j]
        kind = t[KINDS][j]
        if kind == SAMPLED:
            v = sampled_value(s, p[0], p[1], t[SAMPLES], t[FIRST][j], t[COUNT][j])
        elif kind == KINK:
            v = kink_value(s, p[0], p[1], p[2])
        else:
            v = dip_value(s, p[0], p[1], p[2], p[3])
        if t[LATERAL][j] == 1:
            if t[LEFT][j] == 1:
                lat_l += v
            if t[RIGHT][j] == 1:
                lat_r += v
        else:
            if t[LEFT][j] == 1:
                vert_l += v
            if t[RIGHT][j] == 1:
                vert_r += v
    return (lat_l, vert_l, lat_r, vert_r)


def slope_values(t, s, step):
    """Derivatives along the track [m/m] of :func:`rail_values` at ``s`` [m]: central
    differences over ``s +- step`` [m]."""
    a = rail_values(t, s + step)
    b = rail_values(t, s - step)
    scale = 0.5 / step
    return ((a[0] - b[0]) * scale, (a[1] - b[1]) * scale, (a[2] - b[2]) * scale,
            (a[3] - b[3]) * scale)


def curvature_values(t, s, step):
    """Second derivatives along the track [1/m] of :func:`rail_values` at ``s`` [m]: central
    differences over ``s +- step`` [m]."""
    a = rail_values(t, s + step)
    h = rail_values(t, s)
    b = rail_values(t, s - step)
    scale = 1.0 / (step * step)
    return ((a[0] - 2.0 * h[0] + b[0]) * scale, (a[1] - 2.0 * h[1] + b[1]) * scale,
            (a[2] - 2.0 * h[2] + b[2]) * scale, (a[3] - 2.0 * h[3] + b[3]) * scale)


def feed_values(t, s, step, out, k):
    """Write ``out[k:k + 12]``: :func:`rail_values`, :func:`slope_values` and
    :func:`curvature_values` at ``s`` [m] (the rail-irregularity part of a contact's track
    feed)."""
    values = rail_values(t, s)
    slopes = slope_values(t, s, step)
    curvatures = curvature_values(t, s, step)
    for j in range(4):
        out[k + j] = values[j]
        out[k + 4 + j] = slopes[j]
        out[k + 8 + j] = curvatures[j]


__all__ = ["COUNT", "DIP", "FIRST", "KINDS", "KINK", "LATERAL", "LEFT", "PARAMETERS", "RIGHT",
           "SAMPLED", "SAMPLES", "curvature_values", "dip_value", "feed_values", "kink_value",
           "rail_values", "sampled_value", "slope_values"]
