"""Wear indicators of a run: the T-gamma energy index [5]_ (:func:`t_gamma`), the
running-distance average of a per-metre quantity over a time series
(:func:`distance_average`), the depth per 10 000 km and seed 000's relative wear of the wheel
rim [6]_ (:func:`relative_flange_wear`); references as in :mod:`contact.wear`."""

from __future__ import annotations

import numpy as np

from contact.wear.checks import _out


REFERENCE_RIM_WEAR_PER_10000KM_M = 1.0e-3
"""Statistical average rim wear of traction rolling stock: 1 mm per 10 000 km [m] (seed 000,
section 5.2; the seed's own estimate, source not given there)."""

METRES_PER_10000KM = 1.0e7
"""10 000 km in metres."""


def t_gamma(longitudinal_force, longitudinal_creepage, lateral_force, lateral_creepage, *,
            spin_moment=0.0, spin_creepage=0.0):
    """T-gamma energy index: frictional work per metre rolled, ``sum |creep force x creepage|``.

    ``T gamma = |T_x xi_x| + |T_y xi_y| + |M_z phi|`` [N] (= J/m); the spin term is usually left
    out (this project's ``wear_index`` column has the two translational terms of the tread and
    of the flange contact).

    Parameters
    ----------
    longitudinal_force, lateral_force : float or array_like
        Creep forces T_x, T_y [N].
    longitudinal_creepage, lateral_creepage : float or array_like
        Creepages xi_x, xi_y [-].
    spin_moment : float or array_like, optional
        Spin creep moment M_z [N m] (default 0).
    spin_creepage : float or array_like, optional
        Spin creepage phi [1/m] (default 0).

    Returns
    -------
    float or numpy.ndarray
        T-gamma [N].

    References
    ----------
    .. [5] T. G. Pearce, N. D. Sherratt, Wear 144, 1991, pp. 343-351.
    """
    value = (np.abs(np.asarray(longitudinal_force, dtype=float)
                    * np.asarray(longitudinal_creepage, dtype=float))
             + np.abs(np.asarray(lateral_force, dtype=float)
                      * np.asarray(lateral_creepage, dtype=float))
             + np.abs(np.asarray(spin_moment, dtype=float)
                      * np.asarray(spin_creepage, dtype=float)))
    return _out(value)


def distance_average(values_per_distance, speed, *, time=None) -> float:
    """Running-distance-weighted mean of a per-metre quantity over a time series.

    ``sum(q_k V_k dt_k) / sum(V_k dt_k)``: with ``q`` a wear depth per metre this is the total
    depth over the total distance run. ``dt_k`` comes from ``numpy.gradient(time)``, or is
    uniform when ``time`` is None.

    Parameters
    ----------
    values_per_distance : array_like
        Quantity per metre run at each sample [x/m].
    speed : float or array_like
        Running speed at each sample [m/s], >= 0, not all 0.
    time : array_like, optional
        Sample times [s] (increasing); None for uniformly spaced samples.

    Returns
    -------
    float
        Distance-weighted mean [x/m].
    """
    q = np.atleast_1d(np.asarray(values_per_distance, dtype=float))
    v = np.broadcast_to(np.asarray(speed, dtype=float), q.shape)
    if q.size == 0:
        raise ValueError("values_per_distance is empty")
    if np.any(v < 0.0):
        raise ValueError("speed must be >= 0")
    dt = np.ones_like(q) if time is None or q.size < 2 else np.gradient(
        np.asarray(time, dtype=float))
    weights = v * dt
    total = float(np.sum(weights))
    if not total > 0.0:
        raise ValueError("no distance was run (speed x time sums to 0)")
    return float(np.sum(q * weights) / total)


def depth_per_10000km(depth_per_distance):
    """Wear depth per 10 000 km from a depth per metre run [m].

    Parameters
    ----------
    depth_per_distance : float or array_like
        Wear depth per metre of running distance [m/m].

    Returns
    -------
    float or numpy.ndarray
        Depth after 10 000 km = 1e7 m of running at that rate [m].
    """
    return _out(np.asarray(depth_per_distance, dtype=float) * METRES_PER_10000KM)


def relative_flange_wear(wear_depth_per_10000km_m):
    """Seed 000's relative wear of the wheel rim: depth per 10 000 km over 1 mm [-].

    Parameters
    ----------
    wear_depth_per_10000km_m : float or array_like
        Computed rim (flange) wear per 10 000 km of running [m].

    Returns
    -------
    float or numpy.ndarray
        ``wear / (1 mm per 10 000 km)`` [-]; 1 is the statistical average wear of traction
        rolling stock.

    References
    ----------
    .. [6] Seed 000, section 5.2 (text to Fig. 5): "the ratio of the calculated thickness of the
       rim to its average statistical value, which for traction rolling stock is estimated at
       approximately 1 mm/10 thousand km of mileage".
    """
    return _out(np.asarray(wear_depth_per_10000km_m, dtype=float)
                / REFERENCE_RIM_WEAR_PER_10000KM_M)
