"""Horizontal alignment and cant of a railway track.

The track is described by its centreline, a curve in the horizontal plane parametrised by
the distance ``s`` [m] along it, and by its cant (superelevation), which rotates the track
plane about the centreline.

Conventions
-----------
* Global axes: ``x``, ``y`` horizontal, ``z`` up. The track starts at ``s = 0`` at the origin
  ``(0, 0, 0)`` heading along ``+x``. The centreline lies in the plane ``z = 0``.
* ``s`` [m] is the arc length along the centreline in the running direction. Before ``s = 0``
  and beyond the last segment the track continues as a level straight tangent to its end
  (curvature 0, cant 0), so every ``s`` is valid.
* ``heading(s)`` [rad] is the angle of the tangent measured from ``+x`` towards ``+y``.
* ``curvature(s)`` [1/m] is ``d heading / d s``: positive for a curve to the LEFT in the
  running direction, negative for a curve to the right.
* ``cant(s)`` [m] is signed: the height of the RIGHT rail minus the height of the LEFT rail
  (measured between the rail centres). A normally canted left curve (outer = right rail
  raised) has curvature > 0 and cant > 0; a canted right curve has both negative.
* ``track_roll(s)`` [rad] ``= -asin(cant / (2 S))`` with ``2 S`` the rail centre distance: the
  rotation of the track plane about the tangent (right-handed about ``+tangent``), positive
  when the LEFT rail is higher. The track plane is rotated about the centreline, so the
  centreline stays at ``z = 0`` and the rails are at ``z = +-S sin(track_roll)``.
* The track frame at ``s`` (see :meth:`Alignment.frame`): ``tangent = (cos H, sin H, 0)``;
  with ``phi = track_roll`` and the horizontal left normal ``n_h = (-sin H, cos H, 0)``,
  ``lateral = cos(phi) n_h + sin(phi) e_z`` (in the track plane, pointing left) and
  ``normal = -sin(phi) n_h + cos(phi) e_z`` (perpendicular to the track plane, pointing up).
  ``(tangent, lateral, normal)`` is a right-handed orthonormal triad.

Segments
--------
``straight``
    Curvature 0, cant 0.
``curve``
    Circular arc of radius ``R``, curvature ``+1/R`` (``direction: left``) or ``-1/R``
    (``right``), constant cant ``h >= 0`` raising the outer rail. A radius of 10 000 m or more
    counts as straight (curvature 0; its cant is kept), as in the seed paper.
``transition``
    Curvature and cant vary linearly in ``s`` from the end value of the previous segment to
    the start value of the next one (0 where there is no neighbour). The heading is then the
    exact piecewise quadratic integral and the centreline a clothoid. A run of consecutive
    transitions is treated as one linear ramp over their combined length.

Accuracy and speed
------------------
The heading is evaluated exactly. The centreline position is integrated once, at
construction, on a fine grid (nodes at most ``grid_step`` apart, default 0.5 m, with nodes on
every segment joint) by 5-point Gauss-Legendre quadrature of ``cos``/``sin`` of the exact
heading with compensated summation, and evaluated between nodes by cubic Hermite
interpolation using the exact tangents. The position error is far below 1e-6 m (about 1e-12 m
for the usual radii). The scalar methods use :mod:`math` and plain lists only and find the
segment in O(1) through a uniform lookup table, since they are called from simulation user
functions; :meth:`Alignment.sample` is the vectorised counterpart.

Parts
-----
:class:`Alignment` is the face; its parts are pure functions in their own modules:
:mod:`track.alignment_segments` (checking the segment list, the transition ramps, the
segment laws of curvature, cant and heading, the summaries), :mod:`track.alignment_grid` (the
centreline grid and the segment lookup table), :mod:`track.alignment_tables` (the scalar
path's tables: segment lookup, centreline point, track frame and its rates, projection of a
point, also for machine code) and :mod:`track.alignment_sample` (the vectorised path).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from track import alignment_grid, alignment_sample, alignment_segments, alignment_tables
from track.alignment_segments import STRAIGHT_RADIUS

__all__ = ["Alignment", "STRAIGHT_RADIUS"]

# the names this module held before its parts moved out (kept importable from here)
_GL_X, _GL_W = alignment_grid.GL_X, alignment_grid.GL_W
_SEGMENT_KEYS = alignment_segments.SEGMENT_KEYS
_number = alignment_segments.number
_kahan_cumsum = alignment_grid.kahan_cumsum


class Alignment:
    """Centreline geometry and cant of a track made of straights, transitions and curves.

    A ``curve`` with a radius of 10 000 m or more counts as straight (curvature 0), as in the
    seed paper (seed 000, high-speed vehicle on a curve of R = 350 m with cant 0.15 m, which
    treats radii of 10 km or more as straight track). See the module docstring for the sign
    conventions.

    Parameters
    ----------
    segments : sequence of mapping
        Segments in running order, as loaded from YAML:
        ``{"type": "straight", "length": L}``, ``{"type": "transition", "length": L}`` or
        ``{"type": "curve", "length": L, "radius": R, "direction": "left" | "right",
        "cant": h}`` with ``L`` [m] > 0, ``R`` [m] > 0 and ``h`` [m] >= 0 (default 0).
        An empty sequence gives an endless straight along ``+x``.
    rail_centre_distance : float
        Distance ``2 S`` [m] between the rail centres (e.g. 1.5 for standard gauge).
    grid_step : float, optional
        Largest spacing [m] of the position interpolation grid (default 0.5).

    Raises
    ------
    ValueError
        For an unknown segment type, a missing or unexpected key, a non-positive length or
        radius, a negative cant, a direction other than left/right, or a cant not smaller
        than the rail centre distance.

    Attributes
    ----------
    length : float
        Sum of the segment lengths [m].
    rail_centre_distance : float
        ``2 S`` [m].
    """

    def __init__(
        self,
        segments: Sequence[Mapping[str, Any]],
        rail_centre_distance: float,
        *,
        grid_step: float = 0.5,
    ) -> None:
        two_s = float(rail_centre_distance)
        if not (math.isfinite(two_s) and two_s > 0.0):
            raise ValueError(f"rail_centre_distance must be positive, got {rail_centre_distance!r}")
        grid_step = float(grid_step)
        if not (math.isfinite(grid_step) and grid_step > 0.0):
            raise ValueError(f"grid_step must be positive, got {grid_step!r}")
        self.rail_centre_distance = two_s
        self._inv_2s = 1.0 / two_s

        types, lengths, k_ends, c_ends = self._parse(segments, two_s)
        self._types = types
        n = len(types)
        self.length = float(sum(lengths))

        # curvature and cant at the start/end of every segment; transitions are resolved as
        # linear ramps between the neighbouring non-transition values
        k0, k1, c0, c1 = alignment_segments.resolve_ramps(types, lengths, k_ends, c_ends)
        self._k_start = k0
        self._k_end = k1
        self._c_start = c0
        self._c_end = c1

        if n == 0:
            # internal dummy straight so that s = 0 has a segment; length stays 0
            lengths_int = [1.0]
            k0, k1, c0, c1 = [0.0], [0.0], [0.0], [0.0]
        else:
            lengths_int = lengths
        nseg = len(lengths_int)
        s0, s1, dk, dc, h0 = alignment_segments.laws(lengths_int, k0, k1, c0, c1)

        # position grid: per segment uniform, nodes on every joint
        (node_off, cells, steps, inv_steps, xs, ys, cs, ss, x_start,
         y_start) = alignment_grid.position_grid(lengths_int, h0, k0, dk, grid_step)

        self._nseg = nseg
        self._last = nseg - 1
        self._s0 = s0
        self._s1 = s1
        self._k0 = k0
        self._dk = dk
        self._c0 = c0
        self._dc = dc
        self._h0 = h0
        self._node_off = node_off
        self._cells = cells
        self._step = steps
        self._inv_step = inv_steps
        self._nx = xs
        self._ny = ys
        self._nc = cs
        self._ns = ss
        self._end_s = self.length
        last_l = lengths_int[-1]
        self._end_heading = h0[-1] + k0[-1] * last_l + 0.5 * dk[-1] * last_l * last_l
        if n == 0:
            self._end_heading = 0.0
            x_start, y_start = 0.0, 0.0
        self._end_x = x_start
        self._end_y = y_start
        self._end_cos = math.cos(self._end_heading)
        self._end_sin = math.sin(self._end_heading)

        # uniform lookup table: segment containing s = j * lut_step
        self._lut, self._inv_lut, self._lut_max = alignment_grid.segment_lookup(s1, grid_step)
        # the scalar methods' tables (track.alignment_tables; lists: fast to index in Python)
        self._tables = alignment_tables.tables(
            self._lut, self._inv_lut, s0, s1, k0, dk, c0, dc, h0, node_off, cells, steps,
            inv_steps, xs, ys, cs, ss, self._end_s, self._end_x, self._end_y, self._end_cos,
            self._end_sin, self._inv_2s)
        self._array_tables = None

        # arrays for the vectorised path (track.alignment_sample)
        self._arrays = alignment_sample.arrays(
            s0, s1, k0, dk, c0, dc, h0, node_off, cells, steps, xs, ys, cs, ss,
            end_s=self._end_s, end_heading=self._end_heading, end_x=self._end_x,
            end_y=self._end_y, end_cos=self._end_cos, end_sin=self._end_sin,
            inv_2s=self._inv_2s)

    # ------------------------------------------------------------------ construction helpers
    @staticmethod
    def _parse(segments, two_s):
        """Checked segment list (:func:`track.alignment_segments.parse`)."""
        return alignment_segments.parse(segments, two_s)

    # ------------------------------------------------------------------ scalar fast path
    def _seg(self, s: float) -> int:
        """Index of the segment holding ``0 <= s <= length`` (O(1) lookup)."""
        return alignment_tables.segment(self._tables, s)

    def curvature(self, s: float) -> float:
        """Curvature [1/m] at ``s`` [m], positive for a left curve."""
        if s < 0.0 or s > self._end_s:
            return 0.0
        i = self._seg(s)
        return self._k0[i] + self._dk[i] * (s - self._s0[i])

    def cant(self, s: float) -> float:
        """Signed cant [m] at ``s`` [m]: right rail height minus left rail height."""
        if s < 0.0 or s > self._end_s:
            return 0.0
        i = self._seg(s)
        return self._c0[i] + self._dc[i] * (s - self._s0[i])

    def heading(self, s: float) -> float:
        """Heading [rad] of the tangent at ``s`` [m], measured from ``+x`` towards ``+y``."""
        if s < 0.0:
            return 0.0
        if s > self._end_s:
            return self._end_heading
        i = self._seg(s)
        u = s - self._s0[i]
        return self._h0[i] + u * (self._k0[i] + 0.5 * self._dk[i] * u)

    def track_roll(self, s: float) -> float:
        """Roll angle [rad] of the track plane about the tangent, positive when the left rail
        is higher: ``-asin(cant(s) / (2 S))``."""
        return -math.asin(self.cant(s) * self._inv_2s)

    def _pos(self, i: int, u: float) -> tuple[float, float]:
        """Interpolated centreline point at local coordinate ``u`` of segment ``i``."""
        return alignment_tables.centre_point(self._tables, i, u)

    def position(self, s: float) -> tuple[float, float]:
        """Horizontal centreline point ``(x, y)`` [m] at ``s`` [m]."""
        if s < 0.0:
            return (s, 0.0)
        if s > self._end_s:
            d = s - self._end_s
            return (self._end_x + d * self._end_cos, self._end_y + d * self._end_sin)
        i = self._seg(s)
        return self._pos(i, s - self._s0[i])

    def _state(self, s: float) -> tuple[float, float, float, float, float, float, float]:
        """``(x, y, cos H, sin H, curvature, cant, cant rate)`` at ``s`` in one segment
        lookup (:func:`track.alignment_tables.state`)."""
        return alignment_tables.state(self._tables, s)

    def tables(self, *, arrays: bool = False) -> tuple:
        """The alignment's tables (:mod:`track.alignment_tables`): lists, or with ``arrays``
        numpy copies (integer tables as ``int64``) for compiled code."""
        if not arrays:
            return self._tables
        if self._array_tables is None:
            integer = {alignment_tables.LUT, alignment_tables.NODE_OFF, alignment_tables.CELLS}
            self._array_tables = tuple(
                np.asarray(v, dtype=np.int64 if k in integer else float)
                if isinstance(v, list) else v for k, v in enumerate(self._tables))
        return self._array_tables

    def frame(
        self, s: float
    ) -> tuple[
        tuple[float, float, float],
        tuple[float, float, float],
        tuple[float, float, float],
        tuple[float, float, float],
    ]:
        """Track frame at ``s`` [m].

        Returns
        -------
        origin : tuple of 3 float
            Centreline point ``(x, y, 0)`` [m].
        tangent : tuple of 3 float
            Unit tangent ``(cos H, sin H, 0)`` in the running direction.
        lateral : tuple of 3 float
            Unit vector in the track plane, perpendicular to the tangent, pointing left:
            ``cos(phi) n_h + sin(phi) e_z`` with ``phi = track_roll(s)`` and
            ``n_h = (-sin H, cos H, 0)``.
        normal : tuple of 3 float
            Unit normal of the track plane pointing up: ``-sin(phi) n_h + cos(phi) e_z``.
        """
        f = alignment_tables.frame_values(self._tables, alignment_tables.state(self._tables, s))
        return (f[0:3], f[3:6], f[6:9], f[9:12])

    def frame_rates(
        self, s: float
    ) -> tuple[
        tuple[float, float, float],
        tuple[float, float, float],
        tuple[float, float, float],
    ]:
        """Derivatives along the track of the unit vectors of :meth:`frame` at ``s`` [m].

        Differentiating ``tangent = (cos H, sin H, 0)``, ``lateral = cos(phi) n_h + sin(phi)
        e_z`` and ``normal = -sin(phi) n_h + cos(phi) e_z`` with ``dH/ds = kappa`` (the
        curvature) and ``d sin(phi)/ds = -(d cant/ds) / (2 S)`` (the cant ramp of a
        transition); the origin's derivative is the tangent.

        Returns
        -------
        d_tangent, d_lateral, d_normal : tuple of 3 float
            Per metre of track [1/m]; zero on straight level track (and off its ends).
        """
        r = alignment_tables.rate_values(self._tables, alignment_tables.state(self._tables, s))
        return (r[0:3], r[3:6], r[6:9])

    def project(self, x: float, y: float, s_guess: float) -> float:
        """Arc length ``s`` [m] of the centreline point nearest to the horizontal point
        ``(x, y)`` [m].

        Newton iteration on the tangent condition ``(p - P(s)) . T(s) = 0`` starting from
        ``s_guess`` [m]: ``s <- s + (d . T) / (1 - kappa (d . n_h))`` with
        ``d = p - P(s)``, iterated until the step is below 1e-9 m (typically 2-4 iterations).
        It converges for guesses within a few metres of the answer (more precisely, as long as
        the point is well inside the radius of curvature and the guess is on the same local
        branch); it returns the nearest point *locally*, which is the one wanted when
        tracking a vehicle from the previous time step.

        Raises
        ------
        RuntimeError
            If the iteration does not converge in 50 steps.
        """
        s = alignment_tables.project(self._tables, x, y, float(s_guess))
        if s != s:
            raise RuntimeError(
                f"Alignment.project did not converge for point ({x}, {y}) from "
                f"s_guess={s_guess}")
        return s

    def lateral_offset(self, x: float, y: float, s: float) -> float:
        """Horizontal signed distance [m] of ``(x, y)`` [m] from the centreline point at ``s``
        [m], measured along the horizontal left normal ``n_h`` (positive left)."""
        px, py, c, sn = self._state(s)[0:4]
        return (y - py) * c - (x - px) * sn

    # ------------------------------------------------------------------ summaries
    def heading_range(self) -> tuple[float, float]:
        """Smallest and largest heading [rad] over the defined track ``0 <= s <= length``."""
        if not self._types:
            return (0.0, 0.0)
        return alignment_segments.heading_range(self._s0, self._s1, self._k0, self._dk,
                                                self._h0, self._end_heading)

    def segments_table(self) -> list[dict[str, Any]]:
        """One dict per segment with keys ``type``, ``start``, ``end`` [m],
        ``curvature_start``, ``curvature_end`` [1/m], ``cant_start``, ``cant_end`` [m]
        (signed as :meth:`cant`) and ``heading_start``, ``heading_end`` [rad]."""
        return alignment_segments.segments_table(
            self._types, self._s0, self._s1, self._k_start, self._k_end, self._c_start,
            self._c_end, self._k0, self._dk, self._h0)

    # ------------------------------------------------------------------ vectorised path
    def sample(self, s: float | np.ndarray) -> dict[str, np.ndarray]:
        """Evaluate the alignment at many stations.

        Parameters
        ----------
        s : float or array_like
            Stations [m] (any shape, any values).

        Returns
        -------
        dict of str to numpy.ndarray
            Arrays of the shape of ``s`` under the keys ``s`` [m], ``x``, ``y`` [m],
            ``heading`` [rad], ``curvature`` [1/m], ``cant`` [m] and ``track_roll`` [rad],
            equal to the scalar methods.
        """
        return alignment_sample.sample(self._arrays, s)

    def __repr__(self) -> str:
        return (
            f"Alignment({len(self._types)} segments, length={self.length:g} m, "
            f"rail_centre_distance={self.rail_centre_distance:g} m)"
        )

