"""Wheel and rail profiles as data: checked point lists and the analytic S1002 wheel.

A :class:`Profile` holds one cross-section curve in the profile's own axes, in metres:

* ``y`` lateral, **positive towards the field side** (away from the track centre), the same
  for the left and the right wheel or rail;
* ``z`` vertical, **positive downwards** (SIMPACK and EN 13715 convention). For a wheel ``z`` is
  the increase of the radius over the nominal rolling radius ``r0`` at the profile origin (the
  tape circle, ``y = z = 0``): the flange has ``z > 0``; for a rail ``z`` is the depth below the
  profile origin.

A wheel also carries ``flange_back_y`` [m], the lateral coordinate of the flange back (inner
face), negative: S1002 has it 70 mm from the tape circle. A rail carries the inclination already
contained in its points (``inclination`` [-], 0 for an upright rail). Points run with ``y``
non-decreasing (vertical stretches allowed for rails) and the curve must not cross itself.

This module is pure: reading files is done by the callers (``studies.profile_files``).

References
----------
.. [1] EN 13715:2006+A1:2010, Railway applications - Wheelsets and bogies - Wheels - Tread
   profile; the S1002 profile and its analytic sections A-H (coefficients as in UIC 510-2).
.. [2] S. Shackleton, S. Iwnicki, "Comparison of wheel-rail contact codes for railway vehicle
   simulation: an introduction to the Manchester Contact Benchmark and initial results",
   Vehicle System Dynamics 46 (1-2), 2008, 129-149 (the S1002 and UIC60 point files).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "Profile",
    "ProfileError",
    "check_profile_points",
    "check_profile_shape",
    "incline_profile",
    "profile_from_points",
    "s1002_analytic_z",
    "s1002_analytic_profile",
    "S1002_FLANGE_BACK_Y",
]

#: Lateral position of the S1002 flange back from the tape circle [m] (EN 13715).
S1002_FLANGE_BACK_Y = -0.070

_MIN_POINTS = 4

#: Lateral extent of the points a real profile can have [m] (``check_profile_shape``): a wheel
#: tread with its flange is 90-150 mm wide (EN 13715: 135 mm rims, S1002 points over 130 mm);
#: a rail file holds the head, 45-80 mm wide, perhaps with the web below it.
PROFILE_WIDTH_M = {"wheel": (0.05, 0.30), "rail": (0.02, 0.30)}
#: Largest vertical extent of the points [m]: a flange is at most about 40 mm high over the
#: tread (S1002: 28 mm), a rail at most about 200 mm high.
PROFILE_HEIGHT_M = {"wheel": 0.10, "rail": 0.25}
#: A point that sticks out from its neighbours by more than this [m] and by more than their
#: lateral distance is a spike (no arc can bulge more than half its chord; measurement noise
#: is micrometres).
SPIKE_FLOOR_M = 0.5e-3
_SPIKE_WINDOW = 3


class ProfileError(ValueError):
    """Profile points that cannot describe a wheel or rail section (one-line message)."""


@dataclass(frozen=True)
class Profile:
    """A checked wheel or rail cross-section (see the module docstring for the axes).

    Parameters
    ----------
    name : str
        Label used in messages and plots.
    kind : str
        ``"wheel"`` or ``"rail"``.
    y, z : tuple of float
        Lateral (field side positive) and vertical (down positive) coordinates [m], ``y``
        non-decreasing.
    flange_back_y : float
        Wheels: lateral coordinate of the flange back [m] (negative); rails: ``nan``.
    inclination : float
        Rails: inclination already in the points [-] (tan of the angle, towards the track
        centre); wheels: 0.
    """

    name: str
    kind: str
    y: tuple
    z: tuple
    flange_back_y: float = math.nan
    inclination: float = 0.0

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """``(y, z)`` as float arrays [m]."""
        return np.asarray(self.y, dtype=float), np.asarray(self.z, dtype=float)

    def digest(self) -> str:
        """SHA-256 of the points and attributes (cache key of contact tables)."""
        h = hashlib.sha256()
        h.update(f"{self.kind}|{self.flange_back_y!r}|{self.inclination!r}|".encode())
        y, z = self.arrays()
        h.update(y.tobytes())
        h.update(z.tobytes())
        return h.hexdigest()


def check_profile_points(y: ArrayLike, z: ArrayLike, *, label: str = "profile",
                         kind: str = "rail") -> None:
    """Check that points can be a profile: finite, >= 4 points, monotonic, not self-crossing.

    Parameters
    ----------
    y, z : array_like
        Coordinates [m] in profile axes (``y`` towards the field side).
    label : str
        Name used in the message.
    kind : str
        ``"wheel"``: ``y`` must increase strictly (a wheel profile is a function of ``y``);
        ``"rail"``: ``y`` must not decrease (vertical head sides allowed).

    Raises
    ------
    ProfileError
        With a one-line message naming the first offending point (1-based, in the order given).
    """
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    if y.ndim != 1 or y.shape != z.shape:
        raise ProfileError(f"{label}: expected two columns y z of equal length")
    if y.size < _MIN_POINTS:
        raise ProfileError(f"{label}: expected at least {_MIN_POINTS} points, got {y.size}")
    bad = ~(np.isfinite(y) & np.isfinite(z))
    if bad.any():
        raise ProfileError(f"{label}: point {int(np.argmax(bad)) + 1} is not a finite number")
    dy = np.diff(y)
    step = np.hypot(dy, np.diff(z))
    if (step == 0.0).any():
        i = int(np.argmax(step == 0.0))
        raise ProfileError(f"{label}: points {i + 1} and {i + 2} coincide")
    back = dy <= 0.0 if kind == "wheel" else dy < 0.0
    if back.any():
        i = int(np.argmax(back))
        need = "increase strictly" if kind == "wheel" else "not decrease"
        raise ProfileError(
            f"{label}: not monotonic: y must {need} along the profile, but point {i + 2} "
            f"(y = {y[i + 1] * 1e3:.4g} mm) follows y = {y[i] * 1e3:.4g} mm; a {kind} profile "
            "is one curve from the gauge side to the field side (check mirror/side)")
    # with y non-decreasing the curve can only meet itself on a vertical stretch that turns
    # back (a collinear overlap)
    dz = np.diff(z)
    vertical = dy == 0.0
    turn = vertical[:-1] & vertical[1:] & (dz[:-1] * dz[1:] < 0.0)
    if turn.any():
        i = int(np.argmax(turn))
        raise ProfileError(f"{label}: self-intersecting: the vertical stretch at y = "
                           f"{y[i + 1] * 1e3:.4g} mm turns back on itself at point {i + 2}")


def _length(x: float) -> str:
    """A length for a message: metres from 1 m up, millimetres below."""
    return f"{x:.4g} m" if abs(x) >= 1.0 else f"{x * 1e3:.4g} mm"


def _spike(y: np.ndarray, z: np.ndarray) -> int | None:
    """Index of the point that sticks out most from neighbours up to ``_SPIKE_WINDOW`` points
    either side, by more than ``SPIKE_FLOOR_M`` and by more than their lateral distance;
    ``None`` if no point does."""
    n = len(y)
    worst, found = 0.0, None
    for k1 in range(1, _SPIKE_WINDOW + 1):
        for k2 in range(1, _SPIKE_WINDOW + 1):
            if n <= k1 + k2:
                continue
            i = np.arange(k1, n - k2)
            za, zb, zi = z[i - k1], z[i + k2], z[i]
            excursion = np.maximum(zi - np.maximum(za, zb), np.minimum(za, zb) - zi)
            bad = (excursion > SPIKE_FLOOR_M) & (excursion > y[i + k2] - y[i - k1])
            if bad.any():
                j = int(np.argmax(np.where(bad, excursion, -np.inf)))
                if excursion[j] > worst:
                    worst, found = float(excursion[j]), int(i[j])
    return found


def check_profile_shape(y: ArrayLike, z: ArrayLike, *, kind: str, label: str = "profile",
                        units: str | None = None,
                        flange_back_y: float | None = None) -> None:
    """Check that checked points (:func:`check_profile_points`) can be a real wheel or rail.

    Refused, each with a one-line message: a width outside :data:`PROFILE_WIDTH_M` (with a
    hint when the points are 1000 times off for ``units``), a height above
    :data:`PROFILE_HEIGHT_M`, a spike (a point sticking out from its neighbours by more than
    :data:`SPIKE_FLOOR_M` and more than their lateral distance), and for a wheel: its tape
    circle (``y = 0``) outside the points, its flange (the highest point) on the field side
    (a mirrored profile) or a flange back on the field side of the flange's crest.

    Parameters
    ----------
    y, z : array_like
        Profile points [m] in the module's axes.
    kind : str
        ``"wheel"`` or ``"rail"``.
    label : str
        Name used in the message.
    units : str, optional
        Unit the points were read in (``"mm"`` or ``"m"``), for the hint.
    flange_back_y : float, optional
        Wheels: lateral coordinate of the flange back [m].

    Raises
    ------
    ProfileError
    """
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    low, high = PROFILE_WIDTH_M[kind]
    width = float(y[-1] - y[0])
    if not low <= width <= high:
        hint = ""
        if units is not None and low <= width * 1e-3 <= high:
            hint = (f"; read in {units}, the points look 1000 times too large (are they in "
                    f"{'mm' if units == 'm' else 'um'}? check units.len.f or "
                    "profile_format.units)")
        elif units is not None and low <= width * 1e3 <= high:
            hint = (f"; read in {units}, the points look 1000 times too small (are they in "
                    f"{'m' if units == 'mm' else 'km'}? check units.len.f or "
                    "profile_format.units)")
        raise ProfileError(f"{label}: {kind} profile width {_length(width)} (y from "
                           f"{_length(float(y[0]))} to {_length(float(y[-1]))}): expected "
                           f"{low:g}-{high:g} m{hint}")
    height = float(np.max(z) - np.min(z))
    if height > PROFILE_HEIGHT_M[kind]:
        raise ProfileError(f"{label}: {kind} profile height {_length(height)} (z from "
                           f"{_length(float(np.min(z)))} to {_length(float(np.max(z)))}): "
                           f"expected at most {PROFILE_HEIGHT_M[kind]:g} m")
    i = _spike(y, z)
    if i is not None:
        lo, hi = max(i - 1, 0), min(i + 1, len(y) - 1)
        raise ProfileError(
            f"{label}: a spike at y = {y[i] * 1e3:.4g} mm: z = {z[i] * 1e3:.4g} mm against "
            f"{z[lo] * 1e3:.4g} and {z[hi] * 1e3:.4g} mm at its neighbours: "
            f"expected a smooth {kind} profile (no point more than "
            f"{SPIKE_FLOOR_M * 1e3:g} mm off its neighbours over a shorter lateral distance)")
    if kind != "wheel":
        return
    if not y[0] < 0.0 < y[-1]:
        raise ProfileError(f"{label}: the tape circle (y = 0, radius r0) is outside the points "
                           f"(y from {y[0] * 1e3:.4g} to {y[-1] * 1e3:.4g} mm): expected the "
                           "origin on the tread (check profile_format.origin_y)")
    crest = int(np.argmax(z))
    if y[crest] > 0.0:
        raise ProfileError(
            f"{label}: the flange (highest point, z = {z[crest] * 1e3:.4g} mm) is at y = "
            f"{y[crest] * 1e3:.4g} mm on the field side: expected it on the gauge side "
            "(y < 0); is the profile mirrored or for the other wheel? (SIMPACK mirror.y, "
            "profile_format.mirror / side)")
    if flange_back_y is not None and crest > 0 and not flange_back_y < y[crest]:
        raise ProfileError(
            f"{label}: flange_back_y {flange_back_y * 1e3:.4g} mm is not on the gauge side of "
            f"the flange crest (y = {y[crest] * 1e3:.4g} mm): expected the flange back "
            "further towards y < 0 (profile_format.flange_back_y)")


def incline_profile(y: ArrayLike, z: ArrayLike,
                    inclination: float) -> tuple[np.ndarray, np.ndarray]:
    """Rotate rail points by an inclination towards the track centre.

    The rail's vertical axis leans towards the gauge side (``-y``): in axes (y to the field
    side, height ``-z`` up) the points turn counter-clockwise by ``atan(inclination)``, so the
    running surface rises towards the field side like the 1:40 cone of a new wheel.

    Parameters
    ----------
    y, z : array_like
        Profile points [m] (module axes).
    inclination : float
        tan of the rotation angle [-], e.g. 1/40 (negative turns the other way).

    Returns
    -------
    y, z : ndarray
        Rotated points [m], about the profile origin.
    """
    th = math.atan(inclination)
    c, s = math.cos(th), math.sin(th)
    y = np.asarray(y, dtype=float)
    w = -np.asarray(z, dtype=float)
    return c * y - s * w, -(s * y + c * w)


def profile_from_points(y: ArrayLike, z: ArrayLike, *, kind: str, name: str = "profile",
                        units: str = "mm",
                        mirror: bool = False, side: str = "left", z_axis: str = "down",
                        origin_y: float = 0.0, origin_z: float = 0.0,
                        flange_back_y: float | None = None,
                        inclination: float = 0.0) -> Profile:
    """Build a checked :class:`Profile` from raw columns and their stated conventions.

    The steps, in order: subtract the origin (file units), mirror ``y`` if asked, turn the
    profile of a ``right`` wheel or rail into field-side-positive axes (``y`` of a left one in
    track axes, y to the left, already points to the field side), flip ``z`` if it points up,
    scale to metres, order the points by ``y`` and check them.

    Parameters
    ----------
    y, z : array_like
        Raw coordinates in ``units``.
    kind : str
        ``"wheel"`` or ``"rail"``.
    name : str
        Label.
    units : str
        ``"mm"`` or ``"m"``.
    mirror : bool
        Mirror the lateral coordinate (``y -> -y``) first (SIMPACK's ``mirror.y``).
    side : str
        ``"left"``: after mirroring, ``y`` points to the field side (a left wheel or rail in
        track axes with y to the left); ``"right"``: it points to the gauge side.
    z_axis : str
        ``"down"`` (radius increase / depth) or ``"up"``.
    origin_y, origin_z : float
        The file's point that becomes the origin (the tape circle of a wheel), in ``units``.
    flange_back_y : float, optional
        Wheels: lateral coordinate of the flange back in the final axes [m] (default: the
        S1002 value, -0.070 m).
    inclination : float
        Rails: inclination already contained in the points [-].

    Returns
    -------
    Profile

    Raises
    ------
    ProfileError
        Bad conventions or points (see :func:`check_profile_points`).
    """
    if kind not in ("wheel", "rail"):
        raise ProfileError(f"{name}: kind must be 'wheel' or 'rail', got {kind!r}")
    scale = {"mm": 1.0e-3, "m": 1.0}.get(units)
    if scale is None:
        raise ProfileError(f"{name}: units must be 'mm' or 'm', got {units!r}")
    if side not in ("left", "right"):
        raise ProfileError(f"{name}: side must be 'left' or 'right', got {side!r}")
    if z_axis not in ("down", "up"):
        raise ProfileError(f"{name}: z_axis must be 'down' or 'up', got {z_axis!r}")
    yy = np.asarray(y, dtype=float) - origin_y
    zz = np.asarray(z, dtype=float) - origin_z
    if mirror:
        yy = -yy
    if side == "right":
        yy = -yy
    if z_axis == "up":
        zz = -zz
    yy, zz = yy * scale, zz * scale
    if yy.size >= 2 and yy[-1] < yy[0]:
        yy, zz = yy[::-1], zz[::-1]
    check_profile_points(yy, zz, label=name, kind=kind)
    if kind == "wheel":
        fb = S1002_FLANGE_BACK_Y if flange_back_y is None else float(flange_back_y)
        if not fb < 0.0:
            raise ProfileError(f"{name}: flange_back_y must be negative (gauge side of the "
                               f"tape circle), got {fb!r} m")
        return Profile(name, "wheel", tuple(yy.tolist()), tuple(zz.tolist()), fb, 0.0)
    return Profile(name, "rail", tuple(yy.tolist()), tuple(zz.tolist()), math.nan,
                   float(inclination))


# --------------------------------------------------------------------------------------------
# S1002, analytic sections (EN 13715 / UIC 510-2); S in mm, positive towards the field side,
# F in mm, positive downwards (radius increase over the tape circle).

_S1002_BOUNDS = (-70.0, -62.764705882, -49.662510381, -39.764473993, -38.426669071, -35.0,
                 -26.0, 32.15796, 60.0)
_S1002_B = (0.0, -3.358537058e-02, 1.565681624e-03, -2.810427944e-05, 5.844240864e-08,
            -1.562379023e-08, 5.309217349e-15, -5.957839843e-12, 2.646656573e-13)
_S1002_C = (-4.320221063e+03, -1.038384026e+03, -1.065501873e+02, -6.051367875,
            -2.054332446e-01, -4.169739389e-03, -4.687195829e-05, -2.252755540e-07)


def _circle(s, a, radius, centre, sign):
    return a + sign * np.sqrt(np.maximum(radius * radius - (s + centre) ** 2, 0.0))


def s1002_analytic_z(y: ArrayLike) -> np.ndarray:
    """The S1002 wheel profile from its analytic sections A-H.

    Parameters
    ----------
    y : array_like
        Lateral coordinate [m] from the tape circle, positive towards the field side, in
        [-0.070, 0.060].

    Returns
    -------
    ndarray
        Radius increase over the tape circle [m] (positive on the flange).

    Raises
    ------
    ValueError
        For ``y`` outside [-70, 60] mm.

    References
    ----------
    .. [1] EN 13715:2006+A1:2010, profile S1002: section A straight (1:15), B polynomial of
       degree 8, C of degree 7, D circle R 13, E straight, F circle R 20, G circle R 12,
       H circle R 20.5 (coefficients as published with UIC 510-2).
    """
    s = np.atleast_1d(np.asarray(y, dtype=float)) * 1.0e3
    if (s < _S1002_BOUNDS[0] - 1e-9).any() or (s > _S1002_BOUNDS[-1] + 1e-9).any():
        raise ValueError("S1002 is defined for y in [-70, 60] mm")
    b = _S1002_BOUNDS
    out = np.empty_like(s)
    sections = [
        (s < b[1], lambda v: _circle(v, 9.519259302, 20.5, 49.5, 1.0)),            # H
        ((s >= b[1]) & (s < b[2]), lambda v: _circle(v, 16.0, 12.0, 55.0, 1.0)),    # G
        ((s >= b[2]) & (s < b[3]), lambda v: _circle(v, 8.834924130, 20.0, 58.558326413,
                                                      1.0)),                         # F
        ((s >= b[3]) & (s < b[4]), lambda v: -93.576667419 - 2.747477419 * v),        # E
        ((s >= b[4]) & (s < b[5]), lambda v: _circle(v, 16.446, 13.0, 26.210665, -1.0)),  # D
        ((s >= b[5]) & (s < b[6]), lambda v: np.polyval(_S1002_C[::-1], v)),          # C
        ((s >= b[6]) & (s < b[7]), lambda v: np.polyval(_S1002_B[::-1], v)),          # B
        (s >= b[7], lambda v: 1.364323640 - 0.066666667 * v),                         # A
    ]
    for mask, fn in sections:
        if mask.any():
            out[mask] = fn(s[mask])
    return out * 1.0e-3


def s1002_analytic_profile(*, step_m: float = 2.0e-4, name: str = "S1002_analytic") -> Profile:
    """The analytic S1002 sampled every ``step_m`` over [-70, 60] mm, as a :class:`Profile`.

    The flange back itself (y = -70 mm, a vertical tangent) is left out: the first point is
    half a step inside, where the profile is still a function of ``y``.
    """
    n = int(round(0.130 / step_m))
    y = np.linspace(-0.070 + 0.5 * step_m, 0.060, n)
    return profile_from_points(y, s1002_analytic_z(y), kind="wheel", name=name, units="m",
                               flange_back_y=S1002_FLANGE_BACK_Y)
