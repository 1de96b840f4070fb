"""Centreline of a track alignment on a fine grid (:class:`track.alignment.Alignment`).

The centreline position is integrated once, at construction, per segment on a uniform grid
(nodes at most ``grid_step`` apart, with nodes on every segment joint) by 5-point
Gauss-Legendre quadrature of ``cos``/``sin`` of the exact heading with compensated summation
(:func:`position_grid`); the scalar and vectorised paths interpolate between the nodes by
cubic Hermite interpolation with the exact tangents. :func:`segment_lookup` is the uniform
table that finds the segment of a station in O(1). Pure numpy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

__all__ = ["GL_X", "GL_W", "kahan_cumsum", "position_grid", "segment_lookup"]

# 5-point Gauss-Legendre rule on [0, 1]
GL_X, GL_W = np.polynomial.legendre.leggauss(5)
GL_X = 0.5 * (GL_X + 1.0)
GL_W = 0.5 * GL_W


def kahan_cumsum(start: float, increments: np.ndarray) -> list[float]:
    """``[start, start + d0, start + d0 + d1, ...]`` with compensated summation."""
    out = [start]
    total = start
    comp = 0.0
    for d in increments.tolist():
        yv = d - comp
        tv = total + yv
        comp = (tv - total) - yv
        total = tv
        out.append(total)
    return out


def position_grid(lengths: Sequence[float], h0: Sequence[float], k0: Sequence[float],
                  dk: Sequence[float], grid_step: float) -> tuple:
    """Grid nodes of the centreline, per segment uniform with nodes on every joint.

    Returns
    -------
    node_off, cells : list of int
        Per segment the index of its first node and its number of cells.
    steps, inv_steps : list of float
        Per segment the cell length [m] and its inverse.
    xs, ys, cs, ss : list of float
        Per node ``x``, ``y`` [m] and ``cos``, ``sin`` of the heading.
    x_end, y_end : float
        The last node (the end of the last segment) [m].
    """
    node_off, cells, steps, inv_steps = [], [], [], []
    xs, ys, cs, ss = [], [], [], []
    x_start, y_start = 0.0, 0.0
    for m in range(len(lengths)):
        L = lengths[m]
        nc = max(1, int(math.ceil(L / grid_step - 1e-9)))
        h = L / nc
        u = np.arange(nc + 1) * h
        u[-1] = L
        hd = h0[m] + k0[m] * u + 0.5 * dk[m] * u * u
        # Gauss-Legendre increments per cell
        up = u[:-1, None] + GL_X[None, :] * (u[1:] - u[:-1])[:, None]
        hp = h0[m] + k0[m] * up + 0.5 * dk[m] * up * up
        width = (u[1:] - u[:-1])
        dx = width * (np.cos(hp) @ GL_W)
        dy = width * (np.sin(hp) @ GL_W)
        px = kahan_cumsum(x_start, dx)
        py = kahan_cumsum(y_start, dy)
        node_off.append(len(xs))
        cells.append(nc)
        steps.append(h)
        inv_steps.append(1.0 / h)
        xs.extend(px)
        ys.extend(py)
        cs.extend(np.cos(hd).tolist())
        ss.extend(np.sin(hd).tolist())
        x_start, y_start = px[-1], py[-1]
    return node_off, cells, steps, inv_steps, xs, ys, cs, ss, x_start, y_start


def segment_lookup(s1: Sequence[float], lut_step: float) -> tuple[list[int], float, int]:
    """Uniform lookup table: the segment containing ``s = j * lut_step`` for ``j = 0 ...``
    past the end ``s1[-1]``, its inverse step [1/m] and its last index."""
    nseg = len(s1)
    total_int = s1[-1]
    nlut = int(total_int / lut_step) + 2
    lut_s = np.arange(nlut) * lut_step
    lut = np.searchsorted(np.asarray(s1), lut_s, side="right")
    return np.minimum(lut, nseg - 1).tolist(), 1.0 / lut_step, nlut - 1
