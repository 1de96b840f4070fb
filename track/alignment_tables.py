"""The alignment's scalar evaluations as plain functions of its tables.

:class:`track.Alignment` computes at construction the tables that describe its centreline:
per segment the start station, curvature and cant with their rates along the track and the
start heading, per segment a uniform grid of centreline nodes with their unit tangents, and a
uniform lookup table from station to segment. :func:`tables` gathers them in one tuple, laid
out by the index constants below. The functions here evaluate the alignment at one station
from that tuple:

- :func:`segment` and :func:`centre_point`: the segment holding a station and the cubic
  Hermite centreline point in it,
- :func:`state`: position, heading, curvature, cant and cant rate in one segment lookup,
- :func:`frame_values` and :func:`rate_values`: the track frame and its derivatives along the
  track from a state (see :meth:`track.Alignment.frame` and :meth:`track.Alignment.
  frame_rates` for the formulas),
- :func:`project`: the station of the centreline point nearest to a horizontal point,
- :func:`predicted_frames`: for several points with their velocities, the track frame at the
  station of each point predicted one time step ahead (the feed of a simulation's contact and
  tangential forces, ``vehicle_models.machine_code.compiled_contact``),
- :func:`path_stations` and :func:`frames_at`: the stations of the samples of a body's path,
  each projected from the last, and the frames there (a simulation's post-processing,
  ``vehicle_models.run.recording``).

They use only float arithmetic, :mod:`math`, indexing and loops, so the same source runs in
two ways with the same floats: in Python on the lists of :func:`tables` (what
:class:`~track.Alignment`'s scalar methods do) and compiled to machine code on numpy copies of
them (``vehicle_models.machine_code.native_code.native_kernel``, what a simulation's PreStep calls for all
wheelsets in every time step).
"""

from __future__ import annotations

import math

#: Index of each table in the tuple of :func:`tables`: segment lookup table (segment index per
#: ``LUT_STEP``), its inverse step [1/m], per segment start and end station [m], curvature at
#: the start [1/m] and its rate [1/m^2], cant at the start [m] and its rate [m/m], heading at
#: the start [rad], first node index, number of grid cells, cell length [m] and its inverse
#: [1/m]; per node x, y [m] and the tangent's cos, sin; the last segment's index, the end
#: station [m], end point x, y [m], end tangent cos, sin and ``1 / (2 S)`` [1/m].
(LUT, INV_LUT, S0, S1, K0, DK, C0, DC, H0, NODE_OFF, CELLS, STEP, INV_STEP, NX, NY, NC, NS,
 LAST, END_S, END_X, END_Y, END_COS, END_SIN, INV_2S) = range(24)

#: Columns of a :func:`predicted_frames` row: origin, tangent, lateral, normal (3 each), the
#: derivatives along the track of tangent, lateral, normal (3 each), then the predicted
#: station [m], the current station [m] and the point's lateral offset from the centreline
#: at the current station along the lateral axis [m].
FRAME_SIZE = 21
PREDICTED_STATION, CURRENT_STATION, LATERAL_OFFSET = 21, 22, 23
ROW_SIZE = 24
#: Columns of a :func:`frames_at` row after the frame and its rates: curvature [1/m], cant [m].
CURVATURE, CANT = 21, 22
FRAMES_AT_SIZE = 23


def tables(lut, inv_lut, s0, s1, k0, dk, c0, dc, h0, node_off, cells, step, inv_step,
           nx, ny, nc, ns, end_s, end_x, end_y, end_cos, end_sin, inv_2s) -> tuple:
    """The tuple of tables laid out as the index constants of this module (the sequences as
    given: lists for Python, numpy arrays for compiled code)."""
    return (lut, inv_lut, s0, s1, k0, dk, c0, dc, h0, node_off, cells, step, inv_step,
            nx, ny, nc, ns, len(s0) - 1, end_s, end_x, end_y, end_cos, end_sin, inv_2s)


def segment(t, s):
    """Index of the segment holding the station ``0 <= s <= end`` [m] (O(1) lookup)."""
    i = t[LUT][int(s * t[INV_LUT])]
    s1 = t[S1]
    last = t[LAST]
    while i < last and s >= s1[i]:
        i += 1
    return i


def centre_point(t, i, u):
    """Centreline point ``(x, y)`` [m] at ``u`` [m] from the start of segment ``i``: cubic
    Hermite interpolation between the grid nodes with their exact unit tangents."""
    step = t[STEP][i]
    r = u * t[INV_STEP][i]
    m = int(r)
    if m >= t[CELLS][i]:
        m = t[CELLS][i] - 1
    r -= m
    k = t[NODE_OFF][i] + m
    r2 = r * r
    r3 = r2 * r
    h01 = 3.0 * r2 - 2.0 * r3
    h00 = 1.0 - h01
    h10 = step * (r3 - 2.0 * r2 + r)
    h11 = step * (r3 - r2)
    nx = t[NX]
    ny = t[NY]
    nc = t[NC]
    ns = t[NS]
    return (h00 * nx[k] + h01 * nx[k + 1] + h10 * nc[k] + h11 * nc[k + 1],
            h00 * ny[k] + h01 * ny[k + 1] + h10 * ns[k] + h11 * ns[k + 1])


def state(t, s):
    """``(x, y, cos H, sin H, curvature, cant, cant rate)`` at the station ``s`` [m] in one
    segment lookup (before the start and beyond the end: the tangent straight, level)."""
    if s < 0.0:
        return (s, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0)
    if s > t[END_S]:
        d = s - t[END_S]
        c = t[END_COS]
        sn = t[END_SIN]
        return (t[END_X] + d * c, t[END_Y] + d * sn, c, sn, 0.0, 0.0, 0.0)
    i = segment(t, s)
    u = s - t[S0][i]
    dk = t[DK][i]
    k0 = t[K0][i]
    heading = t[H0][i] + u * (k0 + 0.5 * dk * u)
    x, y = centre_point(t, i, u)
    return (x, y, math.cos(heading), math.sin(heading), k0 + dk * u,
            t[C0][i] + t[DC][i] * u, t[DC][i])


def frame_values(t, st):
    """Track frame from a :func:`state` ``st``: origin, tangent, lateral, normal (12 floats,
    the vectors of :meth:`track.Alignment.frame`)."""
    x, y, c, sn = st[0], st[1], st[2], st[3]
    sp = -st[5] * t[INV_2S]  # sin(phi), phi = track_roll
    cp = math.sqrt(1.0 - sp * sp)
    return (x, y, 0.0, c, sn, 0.0, -cp * sn, cp * c, sp, sp * sn, -sp * c, cp)


def rate_values(t, st):
    """Derivatives along the track [1/m] of the tangent, lateral and normal unit vectors from
    a :func:`state` ``st`` (9 floats, as :meth:`track.Alignment.frame_rates`)."""
    c, sn, kappa = st[2], st[3], st[4]
    sp = -st[5] * t[INV_2S]
    dsp = -st[6] * t[INV_2S]
    cp = math.sqrt(1.0 - sp * sp)
    dcp = -sp * dsp / cp
    return (-kappa * sn, kappa * c, 0.0,
            -dcp * sn - cp * kappa * c, dcp * c - cp * kappa * sn, dsp,
            dsp * sn + sp * kappa * c, -dsp * c + sp * kappa * sn, dcp)


def project(t, x, y, s_guess):
    """Station [m] of the centreline point nearest to the horizontal point ``(x, y)`` [m],
    by Newton's iteration from ``s_guess`` (see :meth:`track.Alignment.project`); NaN when it
    does not converge in 50 steps."""
    s = s_guess
    for _ in range(50):
        st = state(t, s)
        dx = x - st[0]
        dy = y - st[1]
        along = dx * st[2] + dy * st[3]
        den = 1.0 - st[4] * (dy * st[2] - dx * st[3])
        if den < 0.2:
            den = 0.2
        ds = along / den
        s += ds
        if -1e-9 < ds < 1e-9:
            return s
    return math.nan


def predicted_frames(t, points, step, stations, out):
    """The track ahead of moving points, one time step ahead.

    For each point ``j`` (``points[j]``: position x, y, z [m] and velocity x, y, z [m/s] at
    the start of a time step of ``step`` [s]; ``stations[j]``: its current station [m], the
    last step's) writes ``out[j]`` (:data:`ROW_SIZE` floats, see the column constants): the
    station ``s*`` of the position predicted at the end of the step, ``p + h v``, projected
    from the guess ``s + 2 h |v_horizontal|`` (the last station is a step behind the
    position), the track frame and its rates at ``s*``, the current station ``s* - h v .
    tangent`` (second order in the step) and the point's lateral offset ``(p - origin) .
    lateral`` at that station. A projection that does not converge gives NaN in its row.
    Returns the number of points.
    """
    n = len(points)
    for j in range(n):
        p = points[j]
        vx = p[3]
        vy = p[4]
        guess = stations[j] + 2.0 * step * math.hypot(vx, vy)
        s = project(t, p[0] + step * vx, p[1] + step * vy, guess)
        row = out[j]
        if s != s:  # NaN: no convergence
            for k in range(ROW_SIZE):
                row[k] = math.nan
            continue
        st = state(t, s)
        frame = frame_values(t, st)
        rates = rate_values(t, st)
        for k in range(12):
            row[k] = frame[k]
        for k in range(9):
            row[12 + k] = rates[k]
        current = s - step * (vx * frame[3] + vy * frame[4])
        here = frame_values(t, state(t, current))
        row[PREDICTED_STATION] = s
        row[CURRENT_STATION] = current
        row[LATERAL_OFFSET] = ((p[0] - here[0]) * here[6] + (p[1] - here[1]) * here[7]
                               + (p[2] - here[2]) * here[8])
    return n


def path_stations(t, xs, ys, first_guess, out):
    """Stations of the horizontal points ``(xs[k], ys[k])`` [m] of a path into ``out[k]``:
    point ``k`` projected (:func:`project`) from the station of point ``k - 1``, point 0 from
    ``first_guess`` [m] (a body's samples, each near the last). Returns the number of points
    done: less than ``len(xs)`` when a projection does not converge (its ``out`` is NaN)."""
    s = first_guess
    for k in range(len(xs)):
        s = project(t, xs[k], ys[k], s)
        out[k] = s
        if s != s:
            return k
    return len(xs)


def frames_at(t, stations, out):
    """Track frame, its rates, curvature and cant at each station [m]: row ``k`` of ``out``
    gets :data:`FRAME_SIZE` floats as in :func:`predicted_frames`, then the curvature [1/m]
    and the cant [m] (:data:`CURVATURE`, :data:`CANT`). Returns the number of stations."""
    for k in range(len(stations)):
        st = state(t, stations[k])
        frame = frame_values(t, st)
        rates = rate_values(t, st)
        row = out[k]
        for j in range(12):
            row[j] = frame[j]
        for j in range(9):
            row[12 + j] = rates[j]
        row[CURVATURE] = st[4]
        row[CANT] = st[5]
    return len(stations)


__all__ = ["FRAME_SIZE", "ROW_SIZE", "PREDICTED_STATION", "CURRENT_STATION", "LATERAL_OFFSET",
           "CURVATURE", "CANT", "FRAMES_AT_SIZE", "tables", "segment", "centre_point", "state",
           "frame_values", "rate_values", "project", "predicted_frames", "path_stations",
           "frames_at"]
