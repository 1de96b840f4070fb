"""Rigid wheel-rail contact geometry of a wheelset on two rails from real profiles.

For a profile pair, gauge, rail inclination, flange back spacing and nominal rolling radius,
:func:`contact_table` shifts a rigid wheelset laterally over the track (default +-15 mm in
0.05 mm steps), solves its roll angle and height so that both wheels touch their rails, and
finds every contact point on either side: the local minima of the vertical gap between wheel
and rail that are closed within ``contact_tolerance_m`` (tread and flange: two-point contact).
Each contact point has its rolling radius, contact angle, lateral positions on wheel and rail,
principal curvatures, Hertz ellipse shape and Kalker coefficients.

Axes (cross-section of the track, looking in the running direction)
------------------------------------------------------------------
``Y`` lateral, positive to the **left**; ``Z`` up; the track centre at ``Y = 0``, the rail
tops at ``Z = 0``. The lateral shift ``y`` of the wheelset is positive to the left, its roll
``phi`` positive when the left wheel rises (rotation about the running direction). Profile
coordinates (:mod:`contact.profiles`) are mirrored onto the right side: for both wheels and
rails ``u`` is measured towards the field side. The left rail's gauge point (the innermost
point of its head within ``gauge_height`` below its top) is at ``Y = +gauge/2``, the right
one's at ``-gauge/2``; the flange backs at ``+-flange_back_spacing/2`` of the wheelset centre.

* ``contact_angle`` [rad]: angle of the common tangent at the contact to the track plane,
  positive when the rail surface rises towards the field side (the normal force pushes the
  wheel towards the track centre): ``+atan(1/40)`` on a new 1:40 tread, about 1.2 rad on a
  70 deg flange. ``wheel_contact_angle`` is the same angle measured against the wheelset
  axle (``contact_angle = wheel_contact_angle + side * roll`` to first order).
* curvatures [1/m], positive when the surface is convex towards the other body: wheel
  transverse ``-z_w''/(1 + z_w'^2)^1.5``, rail transverse ``z_r''/(1 + z_r'^2)^1.5`` (profile
  ``z`` down), wheel longitudinal ``cos(wheel_contact_angle) / r`` (Meusnier), rail
  longitudinal 0.

The interpolated table (:class:`ContactTable`) is C1 in ``y`` (monotone piecewise cubic
Hermite, PCHIP: no overshoot at the jumps of rigid contact, which become a ramp over one grid
step) and is evaluated from plain floats with flat coefficient lists.

References
----------
.. [1] J. J. Kalker, *Three-dimensional elastic bodies in rolling contact*, Kluwer, 1990
   (creep coefficients, Table E.3 via :func:`contact.creep.kalker_coefficients`).
.. [2] K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985, chapter 4
   (Hertz ellipse, :func:`contact.hertz.hertz_contact_ellipse`).
.. [3] S. Iwnicki (ed.), *Handbook of Railway Vehicle Dynamics*, CRC Press, 2006, chapter 3
   (wheel-rail contact geometry: rigid contact search with the roll solved, two-point
   contact, rolling radius difference).
.. [4] F. N. Fritsch, R. E. Carlson, "Monotone piecewise cubic interpolation", SIAM J. Numer.
   Anal. 17 (1980) 238-246 (the PCHIP interpolant).

Its modules:

* :mod:`contact.contact_geometry.pair`: the profile pair on the track
  (:class:`ContactPair`, :func:`contact_pair`, :class:`PairError`);
* :mod:`contact.contact_geometry.contact_point`: one contact point's geometry, Hertz ellipse
  and Kalker coefficients (:class:`ContactPoint`);
* :mod:`contact.contact_geometry.search`: the contact search at one shift
  (:func:`solve_position`, :func:`wheelset_position`);
* :mod:`contact.contact_geometry.table`: the contact table and its interpolation
  (:class:`ContactTable`, :func:`contact_table`, :func:`conical_table`);
* :mod:`contact.contact_geometry.service_checks`: flange thickness and clearance, flange back
  spacing limits (EN 15313), a wheel off its rail.

Every name is importable from :mod:`contact.contact_geometry` as before the split.
"""

from __future__ import annotations

from contact.contact_geometry.pair import _MAX_RAIL_SLOPE, ContactPair, PairError, contact_pair
from contact.contact_geometry.contact_point import FLANGE_ANGLE_RAD, ContactPoint, _point
from contact.contact_geometry.search import (_CANDIDATE_WINDOW, _SAME_POINT, _SIDE_NAMES, _SIDES,
                                             PATCH_SLOTS, WheelsetPosition, _gaps, _minima,
                                             _refine, _zone_minima, solve_position,
                                             wheelset_position)
from contact.contact_geometry.service_checks import (_GAUGE_FAMILY_M, BACK_SPACING_LIMITS_M,
                                                     MIN_FLANGE_CLEARANCE_M,
                                                     back_spacing_limits, flange_clearance,
                                                     flange_thickness, off_rail_side)
from contact.contact_geometry.table import (MAIN_FIELDS, SLOT_FIELDS, ContactTable,
                                            _pchip_coefficients, conical_table, contact_table)
# the laws and profile helpers the module imported before the split, still reachable from here
from contact.creep import MAX_SEMI_AXIS_RATIO, MIN_SEMI_AXIS_RATIO, kalker_coefficients  # noqa: F401
from contact.geometry import conical_rolling_radii, tread_contact_angle  # noqa: F401
from contact.hertz import hertz_contact_ellipse  # noqa: F401
from contact.profiles import Profile, incline_profile  # noqa: F401

__all__ = [
    "BACK_SPACING_LIMITS_M",
    "MIN_FLANGE_CLEARANCE_M",
    "ContactPair",
    "PairError",
    "back_spacing_limits",
    "flange_clearance",
    "flange_thickness",
    "off_rail_side",
    "ContactPoint",
    "ContactTable",
    "WheelsetPosition",
    "contact_pair",
    "conical_table",
    "contact_table",
    "solve_position",
    "wheelset_position",
    "FLANGE_ANGLE_RAD",
    "PATCH_SLOTS",
]
