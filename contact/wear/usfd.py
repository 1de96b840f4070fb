"""The USFD (Sheffield) T-gamma/A wear function [3]_ [4]_: its coefficients
(:class:`USFDWearFunction`, :data:`USFD_R8T_WEAR_FUNCTION`), the wear rate and regime of each
sample, the mass worn per metre rolled and its depth over the worn band; references as in
:mod:`contact.wear`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from contact.wear.checks import _check_non_negative, _check_positive, _out
from contact.wear.materials import WHEEL_STEEL_DENSITY
from contact.wear.worn_band import _spread_over_band


@dataclass(frozen=True)
class USFDWearFunction:
    """Coefficients of a USFD T-gamma/A wear function (three regimes).

    With ``x = T gamma / A`` [N/mm^2] the wear rate [ug/(m mm^2)] is ``mild_slope * x`` for
    ``x < mild_limit``, ``severe_rate`` for ``mild_limit <= x <= severe_limit`` and
    ``catastrophic_slope * x - catastrophic_offset`` above ``severe_limit``.

    Attributes
    ----------
    mild_slope : float
        Slope of the mild regime [ug/(m mm^2) per N/mm^2].
    mild_limit : float
        Upper end of the mild regime [N/mm^2].
    severe_rate : float
        Rate of the severe regime (a plateau) [ug/(m mm^2)].
    severe_limit : float
        Upper end of the severe regime [N/mm^2].
    catastrophic_slope : float
        Slope of the catastrophic regime [ug/(m mm^2) per N/mm^2].
    catastrophic_offset : float
        Offset of the catastrophic regime [ug/(m mm^2)].
    """

    mild_slope: float
    mild_limit: float
    severe_rate: float
    severe_limit: float
    catastrophic_slope: float
    catastrophic_offset: float


USFD_R8T_WEAR_FUNCTION = USFDWearFunction(mild_slope=5.3, mild_limit=10.4, severe_rate=55.0,
                                          severe_limit=77.2, catastrophic_slope=61.9,
                                          catastrophic_offset=4778.7)
"""USFD wear function of R8T wheel steel against UIC60 900A rail (Braghin et al. 2006 [3]_,
section on the wear model, from the twin-disc tests of Lewis and Dwyer-Joyce [4]_):
``5.3 x`` (x < 10.4 N/mm^2, mild), ``55.0`` (10.4 <= x <= 77.2, severe),
``61.9 x - 4778.7`` (x > 77.2, catastrophic) ug/(m mm^2).

Checked: the paper's bibliographic data (title, authors, Wear 261, 2006, pp. 1253-1264) and
that its wear model uses T-gamma wear coefficients of twin-disc tests of R8T / UIC60 900A
(abstracts of [3]_ and of [7]_). Not checked against the printed table: the full text could not
be read here; the six numbers are the ones every implementation that cites [3]_ or [4]_ uses.
Two properties of these numbers, kept as published, not corrected: the mild line reaches 55.12
at 10.4 (0.2 % above the plateau), and the catastrophic line starts at about 0 at x = 77.2
(``61.9 * 77.2 = 4778.68``) and exceeds the plateau only above x = 78.1 - a dip that
:func:`usfd_wear_rate` reproduces (clipped at 0)."""


USFD_REGIMES = ("no contact", "mild", "severe", "catastrophic")
"""Names of the codes returned by :func:`usfd_wear_regime` (0, 1, 2, 3)."""


def _power_density(t_gamma_index, contact_area):
    """``T gamma / A`` in N/mm^2 and the mask of samples in contact (``A > 0``)."""
    tg, area = np.broadcast_arrays(np.asarray(t_gamma_index, dtype=float),
                                   np.asarray(contact_area, dtype=float))
    _check_non_negative("t_gamma_index", tg)
    _check_non_negative("contact_area", area)
    touching = area > 0.0
    x = np.zeros(tg.shape)
    x[touching] = tg[touching] / (area[touching] * 1.0e6)
    return x, touching


def usfd_wear_rate(t_gamma_index, contact_area, *, wear_function=USFD_R8T_WEAR_FUNCTION):
    """USFD T-gamma/A wear function: wear rate per metre rolled and mm^2 of patch [ug/(m mm^2)].

    With ``x = T gamma / A`` in N/mm^2 the rate is ``5.3 x`` for ``x < 10.4`` (mild), ``55.0``
    for ``10.4 <= x <= 77.2`` (severe) and ``61.9 x - 4778.7`` for ``x > 77.2``
    (catastrophic), clipped at 0 (coefficients of :data:`USFD_R8T_WEAR_FUNCTION`, R8T wheel
    steel on UIC60 900A rail). A sample without contact (``A = 0``) has rate 0.

    Parameters
    ----------
    t_gamma_index : float or array_like
        T-gamma of the contact [N], >= 0.
    contact_area : float or array_like
        Contact-patch area A [m^2] (``pi a b`` of the Hertz ellipse), >= 0.
    wear_function : USFDWearFunction, optional
        Coefficients (default :data:`USFD_R8T_WEAR_FUNCTION`).

    Returns
    -------
    float or numpy.ndarray
        Wear rate [ug/(m mm^2)].

    References
    ----------
    .. [3] F. Braghin et al., Wear 261, 2006, pp. 1253-1264.
    .. [4] R. Lewis, R. S. Dwyer-Joyce, Proc. IMechE Part J 218, 2004, pp. 467-478.
    """
    f = wear_function
    x, touching = _power_density(t_gamma_index, contact_area)
    rate = np.where(x < f.mild_limit, f.mild_slope * x,
                    np.where(x <= f.severe_limit, f.severe_rate,
                             f.catastrophic_slope * x - f.catastrophic_offset))
    return _out(np.where(touching, np.maximum(rate, 0.0), 0.0))


def usfd_wear_regime(t_gamma_index, contact_area, *, wear_function=USFD_R8T_WEAR_FUNCTION):
    """Regime of the USFD wear function each sample is in: 0 no contact, 1 mild, 2 severe,
    3 catastrophic (names in :data:`USFD_REGIMES`).

    Parameters
    ----------
    t_gamma_index : float or array_like
        T-gamma of the contact [N], >= 0.
    contact_area : float or array_like
        Contact-patch area [m^2], >= 0 (0: no contact).
    wear_function : USFDWearFunction, optional
        Regime boundaries (default :data:`USFD_R8T_WEAR_FUNCTION`).

    Returns
    -------
    int or numpy.ndarray
        Regime codes.

    References
    ----------
    .. [4] R. Lewis, R. S. Dwyer-Joyce, Proc. IMechE Part J 218, 2004 (the regimes).
    """
    f = wear_function
    x, touching = _power_density(t_gamma_index, contact_area)
    code = np.where(x < f.mild_limit, 1, np.where(x <= f.severe_limit, 2, 3))
    code = np.where(touching, code, 0)
    return int(code) if code.ndim == 0 else code


def usfd_mass_loss_per_distance(t_gamma_index, contact_area, *,
                                wear_function=USFD_R8T_WEAR_FUNCTION):
    """Wheel mass worn per metre rolled by the USFD wear function [kg/m].

    ``rate [ug/(m mm^2)] * A [mm^2] * 1e-9 kg/ug``. In the mild regime this is
    ``5.3e-9 * T gamma [N] / 1 N`` kg/m whatever the area; in the severe regime it is
    proportional to the area.

    Parameters
    ----------
    t_gamma_index : float or array_like
        T-gamma [N], >= 0.
    contact_area : float or array_like
        Contact area [m^2], >= 0.
    wear_function : USFDWearFunction, optional
        Coefficients (default :data:`USFD_R8T_WEAR_FUNCTION`).

    Returns
    -------
    float or numpy.ndarray
        Mass loss per metre of running distance [kg/m].

    References
    ----------
    .. [3] F. Braghin et al., Wear 261, 2006.
    """
    rate = np.asarray(usfd_wear_rate(t_gamma_index, contact_area, wear_function=wear_function))
    return _out(rate * np.asarray(contact_area, dtype=float) * 1.0e6 * 1.0e-9)


def usfd_wear_depth_per_distance(t_gamma_index, contact_area, *, wheel_radius, band_width,
                                 density=WHEEL_STEEL_DENSITY,
                                 wear_function=USFD_R8T_WEAR_FUNCTION):
    """Mean wear depth per metre run by the USFD wear function [m/m].

    ``dh/dx = (dm/dx) / (rho 2 pi r w)`` with ``dm/dx`` from :func:`usfd_mass_loss_per_distance`.

    Parameters
    ----------
    t_gamma_index : float or array_like
        T-gamma [N], >= 0.
    contact_area : float or array_like
        Contact area [m^2], >= 0.
    wheel_radius : float
        Wheel radius at the worn band [m].
    band_width : float or array_like
        Width of the worn band [m], > 0 where material is worn (:func:`contact_patch_width`).
    density : float, optional
        Density of wheel steel [kg/m^3].
    wear_function : USFDWearFunction, optional
        Coefficients (default :data:`USFD_R8T_WEAR_FUNCTION`).

    Returns
    -------
    float or numpy.ndarray
        Wear depth per metre of running distance [m/m].

    References
    ----------
    .. [3] F. Braghin et al., Wear 261, 2006.
    """
    _check_positive("density", density)
    mass = np.asarray(usfd_mass_loss_per_distance(t_gamma_index, contact_area,
                                                  wear_function=wear_function))
    return _spread_over_band(mass / density, wheel_radius=wheel_radius, band_width=band_width)
