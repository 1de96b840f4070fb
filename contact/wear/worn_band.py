"""Geometry of the worn band: a worn volume spread over the circumferential band of the
contact patch's width (:func:`contact_patch_width`) into a depth, and that depth normal to the
flange face as a loss of flange thickness (:func:`flange_thickness_loss`)."""

from __future__ import annotations

import math

import numpy as np

from contact.wear.checks import _check_non_negative, _check_positive, _out


def _spread_over_band(volume_per_distance, *, wheel_radius, band_width):
    """Mean depth per metre of a volume per metre spread over a band ``2 pi r w`` [m/m]; 0 where
    nothing is worn (a sample without contact may have ``w = 0``)."""
    _check_positive("wheel_radius", wheel_radius)
    volume, width = np.broadcast_arrays(np.asarray(volume_per_distance, dtype=float),
                                        np.asarray(band_width, dtype=float))
    worn = volume > 0.0
    if np.any(~(width[worn] > 0.0)):
        raise ValueError(f"band_width must be positive where material is worn, got {band_width!r}")
    depth = np.zeros(width.shape)
    depth[worn] = volume[worn] / (2.0 * math.pi * wheel_radius * width[worn])
    return _out(depth)


def contact_patch_width(contact_area, ellipse_ratio):
    """Width ``2 b`` of an elliptical contact patch across the rolling direction [m].

    From the area ``A = pi a b`` and the ratio ``a / b`` of the semi-axes (a along the rolling
    direction): ``b = sqrt(A / (pi a/b))``. A Hertz ellipse scaled with the load keeps its
    shape (both semi-axes grow as ``N^(1/3)``), so the ratio at one load holds at all.

    Parameters
    ----------
    contact_area : float or array_like
        Patch area [m^2], >= 0 (0 gives width 0).
    ellipse_ratio : float or array_like
        Semi-axis ratio a/b [-], > 0.

    Returns
    -------
    float or numpy.ndarray
        Patch width across the rolling direction [m].

    References
    ----------
    .. [1] K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985, section 4.2
       (area of the Hertz ellipse, semi-axes proportional to ``N^(1/3)``).
    """
    _check_positive("ellipse_ratio", ellipse_ratio)
    area = np.asarray(contact_area, dtype=float)
    _check_non_negative("contact_area", area)
    return _out(2.0 * np.sqrt(area / (math.pi * np.asarray(ellipse_ratio, dtype=float))))


def flange_thickness_loss(normal_depth, flange_angle_rad):
    """Loss of flange thickness (measured horizontally) from a wear depth normal to the flange.

    The worn flange face is inclined at the flange angle gamma to the horizontal; removing a
    layer h normal to it moves the face horizontally by ``h / sin(gamma)``.

    Parameters
    ----------
    normal_depth : float or array_like
        Wear depth normal to the flange face [m].
    flange_angle_rad : float
        Flange angle gamma [rad], in (0, pi/2].

    Returns
    -------
    float or numpy.ndarray
        Horizontal loss of flange thickness [m].
    """
    if not 0.0 < flange_angle_rad <= 0.5 * math.pi:
        raise ValueError(f"flange_angle_rad must be in (0, pi/2], got {flange_angle_rad!r}")
    return _out(np.asarray(normal_depth, dtype=float) / math.sin(flange_angle_rad))
