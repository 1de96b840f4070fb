"""Equivalent conicity of a rolling-radius-difference function.

A free wheelset rolling along the track follows Klingel's kinematic motion
``y'' = -Delta r(y) / (2 e0 r0)`` (derivatives along the track). For a cone of conicity
``lambda`` (``Delta r = 2 lambda y``) its wavelength is ``L = 2 pi sqrt(e0 r0 / lambda)``; the
equivalent conicity of a real profile pair at an amplitude is the conicity of the cone with
the same wavelength.

* ``"en15302"``: the nonlinear kinematic oscillation on the given ``Delta r`` (EN 15302,
  integration of the nonlinear differential equation): energy ``psi^2 = (F(y_max) - F(y)) /
  (e0 r0)`` with ``F(y) = int Delta r dy``, turning points ``y_min``, ``y_max`` with
  ``F(y_min) = F(y_max)`` and ``y_max - y_min = 2 A`` (the amplitude is half the peak-to-peak
  lateral motion), wavelength ``L = 2 sqrt(e0 r0) I`` with ``I = int dy / sqrt(F(y_max) -
  F(y))`` over ``[y_min, y_max]``, hence ``lambda_e = (2 pi / L)^2 e0 r0 = (pi / I)^2``:
  independent of ``e0`` and ``r0``. ``Delta r`` is interpolated linearly between the given
  points, ``F`` exactly.
* ``"harmonic"``: harmonic linearisation (describing function) about the centre ``y_c`` of the
  motion, ``lambda_h = (1 / (2 pi A)) int_0^{2 pi} Delta r(y_c + A sin t) sin t dt``.
* ``"regression"``: least-squares slope of ``Delta r`` over ``[y_c - A, y_c + A]`` (uniform
  weight), halved.

``y_c`` is the zero of ``Delta r`` nearest to 0 (the centred position of the wheelset).

References
----------
.. [1] EN 15302:2008+A1:2010, Railway applications - Method for determining the equivalent
   conicity, Annex B (integration of the nonlinear differential equation) and Annex C
   (linear regression of the Delta r function); Annex E reference Delta r functions and
   results, Annex F tolerances.
.. [2] J. Klingel, "Über den Lauf der Eisenbahnwagen auf gerader Bahn", Organ für die
   Fortschritte des Eisenbahnwesens, Neue Folge 20, 1883, pp. 113-123.
.. [3] A. Gelb, W. E. Vander Velde, *Multiple-Input Describing Functions and Nonlinear System
   Design*, McGraw-Hill, 1968, chapter 2 (sinusoidal-input describing function).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["equivalent_conicity", "METHODS"]

METHODS = ("en15302", "harmonic", "regression")
_NODES = 400


@lru_cache(maxsize=1)
def _gauss_nodes() -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on (-pi/2, pi/2) (computed once: 70 ms)."""
    t, w = np.polynomial.legendre.leggauss(_NODES)
    return 0.5 * math.pi * t, 0.5 * math.pi * w


def _prepared(lateral_shift_m, rolling_radius_difference_m):
    y = np.asarray(lateral_shift_m, dtype=float)
    dr = np.asarray(rolling_radius_difference_m, dtype=float)
    if y.ndim != 1 or y.shape != dr.shape or y.size < 3:
        raise ValueError("lateral_shift_m and rolling_radius_difference_m must be 1-D arrays "
                         "of equal length >= 3")
    if not (np.all(np.isfinite(y)) and np.all(np.isfinite(dr))):
        raise ValueError("lateral_shift_m and rolling_radius_difference_m must be finite")
    if not np.all(np.diff(y) > 0.0):
        raise ValueError("lateral_shift_m must increase strictly")
    # F(y) = int_{y_0}^{y} dr, exact for linear interpolation (trapezoids)
    f = np.concatenate([[0.0], np.cumsum(0.5 * (dr[1:] + dr[:-1]) * np.diff(y))])
    return y, dr, f


def _interp_dr(y, dr, x):
    return np.interp(x, y, dr)


def _integral_f(y, dr, f, x):
    """F at points x: trapezoid cumulative plus the exact part of the last interval."""
    x = np.asarray(x, dtype=float)
    k = np.clip(np.searchsorted(y, x, side="right") - 1, 0, len(y) - 2)
    t = x - y[k]
    slope = (dr[k + 1] - dr[k]) / (y[k + 1] - y[k])
    return f[k] + dr[k] * t + 0.5 * slope * t * t


def _centre(y, dr) -> float:
    """The zero of Delta r nearest to y = 0 (linear interpolation)."""
    sign = np.sign(dr)
    best = math.nan
    for k in range(len(y) - 1):
        if dr[k] == 0.0:
            cand = y[k]
        elif sign[k] * sign[k + 1] < 0.0:
            cand = y[k] - dr[k] * (y[k + 1] - y[k]) / (dr[k + 1] - dr[k])
        else:
            continue
        if math.isnan(best) or abs(cand) < abs(best):
            best = float(cand)
    if math.isnan(best):
        raise ValueError("the rolling radius difference has no zero: no centred position")
    return best


def _en15302(y, dr, f, amplitude: float) -> float:
    yc = _centre(y, dr)

    def balance(y_max):
        return float(_integral_f(y, dr, f, y_max) - _integral_f(y, dr, f, y_max - 2 * amplitude))

    lo = max(yc, y[0] + 2.0 * amplitude)
    hi = min(yc + 2.0 * amplitude, y[-1])
    if not lo <= hi:
        return math.nan
    b_lo, b_hi = balance(lo), balance(hi)
    if b_lo > 0.0 or b_hi < 0.0:
        return math.nan  # the motion leaves the tabulated range
    from scipy.optimize import brentq  # here: importing scipy.optimize takes 0.5 s

    y_max = hi if b_hi == 0.0 else (lo if b_lo == 0.0 else brentq(balance, lo, hi,
                                                                   xtol=1e-15, rtol=1e-14))
    y_min = y_max - 2.0 * amplitude
    if not (_interp_dr(y, dr, y_max) > 0.0 and _interp_dr(y, dr, y_min) < 0.0):
        return 0.0  # no restoring rolling radius difference at a turning point
    energy = float(_integral_f(y, dr, f, y_max))
    # y = c + A sin(t): dy / sqrt(E - F) is regular at the turning points
    c = 0.5 * (y_max + y_min)
    t, w = _gauss_nodes()
    x = c + amplitude * np.sin(t)
    depth = energy - _integral_f(y, dr, f, x)
    if np.any(depth <= 0.0):
        return 0.0
    integral = float(np.sum(w * amplitude * np.cos(t) / np.sqrt(depth)))
    return (math.pi / integral) ** 2


def _harmonic(y, dr, amplitude: float) -> float:
    yc = _centre(y, dr)
    if yc - amplitude < y[0] or yc + amplitude > y[-1]:
        return math.nan
    n = 4096
    t = (np.arange(n) + 0.5) * (2.0 * math.pi / n)
    values = _interp_dr(y, dr, yc + amplitude * np.sin(t))
    return float(np.sum(values * np.sin(t)) * (2.0 * math.pi / n) / (2.0 * math.pi * amplitude))


def _regression(y, dr, amplitude: float) -> float:
    yc = _centre(y, dr)
    if yc - amplitude < y[0] or yc + amplitude > y[-1]:
        return math.nan
    x = np.linspace(yc - amplitude, yc + amplitude, 2001)
    v = _interp_dr(y, dr, x)
    slope = np.polyfit(x, v, 1)[0]
    return float(0.5 * slope)


def equivalent_conicity(lateral_shift_m: ArrayLike, rolling_radius_difference_m: ArrayLike, *,
                        amplitude_m: float | ArrayLike,
                        method: str = "en15302") -> float | np.ndarray:
    """Equivalent conicity of a rolling radius difference function at given amplitudes.

    Parameters
    ----------
    lateral_shift_m : array_like
        Lateral shifts y of the wheelset [m], strictly increasing (positive to the left).
    rolling_radius_difference_m : array_like
        ``Delta r = r_left - r_right`` at those shifts [m].
    amplitude_m : float or array_like
        Amplitude(s) A of the lateral motion [m] (EN 15302: half the peak-to-peak motion).
    method : str
        ``"en15302"`` (nonlinear kinematic oscillation), ``"harmonic"`` or ``"regression"``
        (see the module docstring).

    Returns
    -------
    float or ndarray
        Equivalent conicity [-] per amplitude; NaN where the motion leaves the tabulated
        shifts, 0 where ``Delta r`` does not restore (flat at zero).

    Raises
    ------
    ValueError
        Unknown method, bad arrays, a non-positive amplitude or a ``Delta r`` without zero.

    References
    ----------
    .. [1] EN 15302:2008+A1:2010, Annex B (integration method) and Annex C (linear
       regression).
    .. [2] J. Klingel, Organ für die Fortschritte des Eisenbahnwesens, 1883.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    y, dr, f = _prepared(lateral_shift_m, rolling_radius_difference_m)
    amps = np.atleast_1d(np.asarray(amplitude_m, dtype=float))
    if not np.all(amps > 0.0) or not np.all(np.isfinite(amps)):
        raise ValueError("amplitude_m must be positive and finite")
    out = []
    for a in amps:
        if method == "en15302":
            out.append(_en15302(y, dr, f, float(a)))
        elif method == "harmonic":
            out.append(_harmonic(y, dr, float(a)))
        else:
            out.append(_regression(y, dr, float(a)))
    if np.ndim(amplitude_m) == 0:
        return out[0]
    return np.array(out)
