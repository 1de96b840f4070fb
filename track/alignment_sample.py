"""Vectorised evaluation of a track alignment at many stations
(:meth:`track.alignment.Alignment.sample`), the numpy counterpart of the scalar methods.

:func:`arrays` gathers the alignment's segment laws and grid nodes as numpy arrays once;
:func:`sample` evaluates them (segment by ``searchsorted``, the segment laws, cubic Hermite
interpolation between the grid nodes, the straight extensions before ``s = 0`` and beyond the
end). Pure numpy.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["SampleArrays", "arrays", "sample"]


class SampleArrays(NamedTuple):
    """Segment laws and grid nodes of an alignment as arrays, and its end values."""

    s0: np.ndarray
    s1: np.ndarray
    k0: np.ndarray
    dk: np.ndarray
    c0: np.ndarray
    dc: np.ndarray
    h0: np.ndarray
    off: np.ndarray
    cells: np.ndarray
    step: np.ndarray
    nx: np.ndarray
    ny: np.ndarray
    nc: np.ndarray
    ns: np.ndarray
    nseg: int
    end_s: float
    end_heading: float
    end_x: float
    end_y: float
    end_cos: float
    end_sin: float
    inv_2s: float


def arrays(s0, s1, k0, dk, c0, dc, h0, node_off, cells, steps, xs, ys, cs, ss, *, end_s,
           end_heading, end_x, end_y, end_cos, end_sin, inv_2s) -> SampleArrays:
    """The lists of the scalar path as a :class:`SampleArrays`."""
    return SampleArrays(np.asarray(s0), np.asarray(s1), np.asarray(k0), np.asarray(dk),
                        np.asarray(c0), np.asarray(dc), np.asarray(h0), np.asarray(node_off),
                        np.asarray(cells), np.asarray(steps), np.asarray(xs), np.asarray(ys),
                        np.asarray(cs), np.asarray(ss), len(s0), end_s, end_heading, end_x,
                        end_y, end_cos, end_sin, inv_2s)


def sample(a: SampleArrays, s: float | np.ndarray) -> dict[str, np.ndarray]:
    """The alignment ``a`` at the stations ``s`` [m] (any shape, any values): arrays of the
    shape of ``s`` under the keys ``s``, ``x``, ``y``, ``heading``, ``curvature``, ``cant``
    and ``track_roll`` (:meth:`track.alignment.Alignment.sample`)."""
    s = np.asarray(s, dtype=float)
    flat = s.ravel()
    before = flat < 0.0
    after = flat > a.end_s
    inside = ~(before | after)
    i = np.searchsorted(a.s1, flat, side="right")
    i = np.minimum(i, a.nseg - 1)
    u = flat - a.s0[i]
    k0 = a.k0[i]
    dk = a.dk[i]
    heading = a.h0[i] + u * (k0 + 0.5 * dk * u)
    curvature = k0 + dk * u
    cant = a.c0[i] + a.dc[i] * u
    # Hermite interpolation
    h = a.step[i]
    t = u / h
    m = np.clip(np.floor(t), 0, a.cells[i] - 1)
    t = np.where(inside, t - m, 0.0)
    k = np.where(inside, a.off[i] + m.astype(int), 0)
    t2 = t * t
    t3 = t2 * t
    h01 = 3.0 * t2 - 2.0 * t3
    h00 = 1.0 - h01
    h10 = h * (t3 - 2.0 * t2 + t)
    h11 = h * (t3 - t2)
    nx, ny, nc, ns = a.nx, a.ny, a.nc, a.ns
    x = h00 * nx[k] + h01 * nx[k + 1] + h10 * nc[k] + h11 * nc[k + 1]
    y = h00 * ny[k] + h01 * ny[k + 1] + h10 * ns[k] + h11 * ns[k + 1]
    # straight extensions
    d = flat - a.end_s
    heading = np.where(before, 0.0, np.where(after, a.end_heading, heading))
    curvature = np.where(inside, curvature, 0.0)
    cant = np.where(inside, cant, 0.0)
    x = np.where(before, flat, np.where(after, a.end_x + d * a.end_cos, x))
    y = np.where(before, 0.0, np.where(after, a.end_y + d * a.end_sin, y))
    roll = -np.arcsin(cant * a.inv_2s)
    shape = s.shape
    return {
        "s": flat.reshape(shape).copy(),
        "x": x.reshape(shape),
        "y": y.reshape(shape),
        "heading": heading.reshape(shape),
        "curvature": curvature.reshape(shape),
        "cant": cant.reshape(shape),
        "track_roll": roll.reshape(shape),
    }
