"""Total rail force and moment on a conical wheelset: tread creep, normal load and flange push-out.

This is the function the Exudyn contact connector calls at every evaluation, and the one the
post-processing calls again on the recorded states, so that the forces written to a result are
exactly those the integrator saw. It knows nothing about Exudyn: inputs are the wheelset's state
and the local track frame in global coordinates, as tuples of floats.

The law is written once, in the wheelset's own axes (``forward``, ``axle``, ``up``; see
:func:`wheelset_basis`): :func:`wheelset_kinematics` projects the state on them and
:func:`rail_forces_in_basis` is the contact law proper. Its elementary operations come from an
``ops`` namespace (:mod:`contact.ops`, default plain floats), so that the vehicle model can also
record the same formulation as a compiled expression (``vehicle_models.symbolic_contact``).

Kinematics are those of an inertial frame, so that the curving terms of the classical
track-frame equations (the spin ``V/R`` about the vertical, the longitudinal creepage
``e/R - lambda*y/r0`` of a wheelset in a curve) are not written in but follow from the velocities.

For each wheel ``k`` (left ``side = +1``, right ``side = -1``):

1. Lateral displacement relative to that rail, ``y_k = y - y_irr_k`` (``y`` in the track plane).
2. Contact point on the cone at ``xi_k = side*e - y_k`` along the axle ``a``, on the circle of
   the rolling radius ``r_k = r0 + side*lambda*y_k`` (:func:`contact.conical_rolling_radii`),
   at the angle about the axle where the cone touches its rail's local direction
   (:func:`contact_point_angle`): ``rho_k = r_k sin(phi) forward + xi_k a - r_k cos(phi) up``,
   ``up`` the unit vector normal to the axle in the plane of the axle and the track normal.
   A yawed wheelset's flange touches ``r tan(gamma) psi`` ahead of the axle.
3. Normal load from the vertical elastic-viscous support (compliance of contact and track in
   series) ``N_k = max(0, k_v*d_k + c_v*d_k')``, ``d_k`` the penetration of the wheel into the
   (irregular) rail top; a lifted wheel carries no load and no creep force. It is the same
   unilateral elastic-viscous law as the flange's (:func:`contact.flange_force`), with the same
   smooth onset.
4. Creepages of the wheel material at the contact ``w = v + omega x rho`` in the contact plane
   (the cone's tangent plane at that point), Kalker's linear coefficients
   scaled with the load (``f11, f22 ~ N^(2/3)``, ``f23 ~ N`` for a Hertz ellipse of fixed shape),
   saturated by Shen-Hedrick-Elkins: creep theory on the ascending part, dry friction ``mu*N`` on
   the descending part (seed 000, section 4).
5. Flange contact against a laterally elastic rail: push-out ``y_bar = side*y_k - delta_f``
   (seed 000 eq. 9-10), lateral rail reaction ``P = k_r*y_bar + c_r*y_bar'`` (the rate relative
   to the moving rail), carrying the flange patch's normal force and the lateral share of its
   creep force (:func:`flange_normal_force`); the flange patch has its own Hertz ellipse and
   Kalker coefficients (:attr:`WheelsetContactParameters.flange_coefficients`).

Optional terms of seed 001, all off by default (the parameters' defaults):

- Falling friction (``falling_friction_A`` not None): the saturation limit of each patch is
  ``mu(w) N`` with ``mu(w) = mu0 ((1 - A) exp(-B |w_t|) + A)``
  (:func:`contact.creep.falling_friction`, Polach 2005), ``w_t`` the tangential sliding
  velocity of the wheel material at the contact (seed 001 eq. 14-16), ``mu0`` the
  ``friction_coefficient``.
- Imbalance (``imbalance_mass > 0`` and a ``spin_angle`` given): the rotating force
  ``m Omega^2 r`` of :func:`contact.wheelset_dynamics.imbalance_force` (seed 001 eq. 18) at
  each unbalanced wheel (``+-e`` along the axle), ``Omega`` the actual spin rate
  ``omega . axle``. It is added to the returned force and moment but is NOT a rail force: the
  per-wheel ``Y`` and ``Q`` of ``details`` exclude it.
- Explicit gyroscopic formulation (``explicit_spin_inertia`` not None): for a wheelset body
  without a spin degree of freedom. The spin about the axle is replaced by the nominal
  ``V/r0`` in the contact kinematics, the moment component about the axle is dropped (the spin
  is prescribed), and the gyroscopic moments of
  :func:`contact.wheelset_dynamics.gyroscopic_moments` (seed 001 eq. 17) are added as a load
  ``-(M_yaw e_z + M_roll e_x)`` (they stand on the inertia side there). The roll and yaw rates
  are the wheelset's absolute ones (about its forward and up directions), as in the
  free-spinning rigid body, so that both formulations agree in curves too (on straight track
  they are the rates relative to the track).

References
----------
.. [1] Seed 000: "Determination of the effectiveness of the application of radial wheel pair
   installation and body tilt on high-speed vehicles ...", eq. (9)-(11) and section 4.
.. [2] J. J. Kalker, Three-dimensional elastic bodies in rolling contact, Kluwer, 1990.
.. [3] Z. Y. Shen, J. K. Hedrick, J. A. Elkins, "A comparison of alternative creep force models
   for rail vehicle dynamic analysis", Proc. 8th IAVSD Symposium, 1983.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

from contact.compiled import compile_law
from contact.creep import falling_friction, linear_creep_forces, saturation_scale
from contact.geometry import conical_rolling_radii, flange_force, flange_push_out
from contact.ops import FLOAT
from contact.wheelset_dynamics import gyroscopic_moments

Vec = tuple[float, float, float]

#: Lowest rolling speed used to normalise creepages [m/s] (keeps a standing wheelset finite).
MIN_CREEP_SPEED = 0.1

#: Lower bound of ``(N/N0)^(1/3)`` in the creep law [-]: keeps an unloaded patch finite in a
#: backend that evaluates it (its force is then below 1e-20 N).
MIN_LOAD_ROOT = 1.0e-9


@dataclass(frozen=True)
class WheelsetContactParameters:
    """Parameters of one wheelset's contact with the two rails (SI units).

    Parameters
    ----------
    rolling_radius : float
        Nominal rolling radius r0 [m].
    conicity : float
        Effective conicity lambda [-].
    flange_clearance : float
        Lateral play before a flange touches its rail [m].
    flange_angle : float
        Flange contact angle gamma [rad].
    flange_height : float
        Flange height [m]; the flange contact is taken at radius ``r + flange_height/2``.
    contact_half_distance : float
        Half the distance between the tread contact points, e = S [m].
    head_half_width : float
        Lateral distance from the tread contact to the gauge face [m].
    rail_lateral_stiffness, rail_lateral_damping : float
        Lateral stiffness [N/m] and damping [N s/m] of a rail against flange push-out.
    vertical_stiffness, vertical_damping : float
        Vertical stiffness [N/m] and damping [N s/m] under one wheel.
    friction_coefficient : float
        Wheel-rail friction coefficient mu [-].
    contact_onset_length : float
        Numerical length [m] over which a normal or flange contact closes smoothly (C1) from
        zero force; see :func:`contact.flange_force`.
    reference_normal_force : float
        Normal force N0 [N] at which the creep coefficients below hold (the static wheel load).
    f11, f22, f23 : float
        Kalker creep coefficients of the tread patch at ``reference_normal_force``
        [N, N, N m].
    tread_area : float
        Area ``pi a b`` of the tread's Hertz ellipse at ``reference_normal_force`` [m^2]
        (for the wear law; 0: unknown, the recorded areas are then 0).
    flange_f11, flange_f22, flange_f23 : float or None
        Kalker creep coefficients of the flange patch at ``reference_normal_force``
        [N, N, N m]: its own Hertz ellipse (the flange's curvature against the rail's gauge
        corner, ``vehicle_models.wheel_rail.contact_parameters``). None (default): the
        tread's.
    flange_area : float
        Area of the flange's Hertz ellipse at ``reference_normal_force`` [m^2] (default 0).
    falling_friction_A : float or None
        Ratio A [-] of Polach's falling friction law; None (default): constant friction.
    falling_friction_B : float
        Coefficient B [s/m] of the falling friction law (used only with ``falling_friction_A``).
    imbalance_mass, imbalance_radius : float
        Unbalanced mass [kg] per unbalanced wheel and its radius [m]; 0 (default): none.
    imbalance_sides : tuple of float
        Unbalanced wheels: ``(1.0,)`` left, ``(-1.0,)`` right, ``(1.0, -1.0)`` both.
    imbalance_phase : float
        Spin angle of the unbalanced mass at zero body spin angle [rad].
    explicit_spin_inertia : float or None
        ``J_y`` [kg m^2] of the explicit gyroscopic formulation; None (default): the wheelset
        body spins freely and carries its own gyroscopic terms.
    """

    rolling_radius: float
    conicity: float
    flange_clearance: float
    flange_angle: float
    flange_height: float
    contact_half_distance: float
    head_half_width: float
    rail_lateral_stiffness: float
    rail_lateral_damping: float
    vertical_stiffness: float
    vertical_damping: float
    friction_coefficient: float
    contact_onset_length: float
    reference_normal_force: float
    f11: float
    f22: float
    f23: float
    tread_area: float = 0.0
    flange_f11: float | None = None
    flange_f22: float | None = None
    flange_f23: float | None = None
    flange_area: float = 0.0
    falling_friction_A: float | None = None
    falling_friction_B: float = 0.0
    imbalance_mass: float = 0.0
    imbalance_radius: float = 0.0
    imbalance_sides: tuple = ()
    imbalance_phase: float = 0.0
    explicit_spin_inertia: float | None = None

    def __getstate__(self) -> dict:
        """Pickled without the compiled laws cached on the instance."""
        return {k: v for k, v in self.__dict__.items() if k != "_traced_laws"}

    @cached_property
    def tread_coefficients(self) -> "PatchCoefficients":
        """The tread patch's creep coefficients and area at the reference load."""
        return PatchCoefficients(self.f11, self.f22, self.f23, self.reference_normal_force,
                                 self.tread_area)

    @cached_property
    def flange_coefficients(self) -> "PatchCoefficients":
        """The flange patch's creep coefficients and area at the reference load."""
        own = self.flange_f11 is not None
        return PatchCoefficients(self.flange_f11 if own else self.f11,
                                 self.flange_f22 if own else self.f22,
                                 self.flange_f23 if own else self.f23,
                                 self.reference_normal_force, self.flange_area)


@dataclass(frozen=True)
class TrackFrame:
    """Local track frame at the point of the centreline nearest to the wheelset (global axes).

    ``origin`` is on the centreline in the plane of the rail tops, ``tangent`` points in the
    running direction, ``lateral`` to the left in the track plane, ``normal`` up out of it.
    The ``*_irregularity`` values shift each rail laterally [m, positive left] and vertically
    [m, positive up].

    The rates along the track make the rail's own motion under a moving wheel visible to the
    contact dampers and to the flange contact's lead: ``d_lateral``, ``d_normal`` are the
    derivatives of the unit vectors per metre of station [1/m] (``track.Alignment.frame_rates``:
    curvature and the cant ramp of transitions), the ``*_slope`` values those of the
    irregularities [m/m] (``track.RailIrregularities.slopes``). Multiplied by the wheel's speed
    along the track they are rates in time. Zero (the defaults) for straight level track without
    irregularities.
    """

    origin: Vec
    tangent: Vec
    lateral: Vec
    normal: Vec
    left_lateral_irregularity: float = 0.0
    left_vertical_irregularity: float = 0.0
    right_lateral_irregularity: float = 0.0
    right_vertical_irregularity: float = 0.0
    d_lateral: Vec = (0.0, 0.0, 0.0)
    d_normal: Vec = (0.0, 0.0, 0.0)
    left_lateral_slope: float = 0.0
    left_vertical_slope: float = 0.0
    right_lateral_slope: float = 0.0
    right_vertical_slope: float = 0.0


class WheelsetKinematics(NamedTuple):
    """State of a wheelset projected on the track frame and on its own axes (SI units).

    ``forward``, ``axle`` and ``up`` are the axes of :func:`wheelset_basis`. Velocities are
    those of the wheelset centre; ``w_*`` are the components of the angular velocity used in
    the contact kinematics (with the explicit gyroscopic formulation ``w_axle`` is the nominal
    spin ``V/r0``), ``body_w_*`` those of the body's own angular velocity.
    """

    lateral: float            #: y, lateral displacement from the centreline [m]
    vertical: float           #: z, height above the rail-top plane [m]
    speed: float              #: V, rolling speed along the tangent, >= MIN_CREEP_SPEED [m/s]
    lateral_speed: float      #: d(lateral)/dt, rate of ``lateral`` in the moving frame [m/s]
    axle_normal: float        #: axle . track normal [-]
    up_normal: float          #: up . track normal [-]
    v_forward: float
    v_axle: float
    v_up: float
    v_normal: float           #: velocity . track normal [m/s]
    w_forward: float
    w_axle: float
    w_up: float
    body_w_forward: float
    body_w_up: float
    spin_rate: float          #: body angular velocity . axle [rad/s]
    left_lateral_irregularity: float = 0.0
    left_vertical_irregularity: float = 0.0
    right_lateral_irregularity: float = 0.0
    right_vertical_irregularity: float = 0.0
    #: direction of each rail (track tangent turned by the irregularity's slopes) in the
    #: wheelset axes ``(forward, axle, up)``, not normalised [-]
    left_rail_direction: tuple = (1.0, 0.0, 0.0)
    right_rail_direction: tuple = (1.0, 0.0, 0.0)
    #: rates of the irregularities under the moving wheelset, ``s' * slope`` [m/s]
    left_lateral_rate: float = 0.0
    left_vertical_rate: float = 0.0
    right_lateral_rate: float = 0.0
    right_vertical_rate: float = 0.0
    #: ``axle . d(normal)/dt`` of the track under the moving wheelset (cant ramp) [1/s]
    normal_turn: float = 0.0
    #: ``(p - origin) . d(normal)/dt``: the rail-top plane's own vertical rate at the centre
    #: [m/s]
    frame_vertical_rate: float = 0.0


def _cross(p: Vec, q: Vec) -> Vec:
    return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])


def _dot(p: Vec, q: Vec) -> float:
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def wheelset_basis(axle: Vec, normal: Vec, ops=FLOAT) -> tuple[Vec, Vec, float, float]:
    """The wheelset's own axes: ``up``, ``forward`` and the projections ``axle . normal``,
    ``up . normal``.

    ``up`` is the unit vector normal to the axle in the plane of the axle and the track normal,
    ``forward = axle x up``; ``(forward, axle, up)`` is right-handed and the track normal is
    ``a_n axle + up_n up``.
    """
    a_n = _dot(axle, normal)
    up = (normal[0] - a_n * axle[0], normal[1] - a_n * axle[1], normal[2] - a_n * axle[2])
    up_n = ops.sqrt(_dot(up, up))
    inv = 1.0 / up_n
    up = (up[0] * inv, up[1] * inv, up[2] * inv)
    return up, _cross(axle, up), a_n, up_n


def contact_spin(speed, spin_rate, params: WheelsetContactParameters):
    """Spin rate about the axle used in the contact kinematics [rad/s]: the body's own, or the
    nominal ``V/r0`` of the explicit gyroscopic formulation (the body does not spin)."""
    if params.explicit_spin_inertia is not None:
        return speed / params.rolling_radius
    return spin_rate


def wheelset_kinematics(position: Vec, velocity: Vec, axle: Vec, angular_velocity: Vec,
                        frame: TrackFrame, params: WheelsetContactParameters, ops=FLOAT, *,
                        basis: tuple | None = None) -> WheelsetKinematics:
    """Project a wheelset state (global vectors) on the track frame and the wheelset axes.

    ``basis`` may give ``(up, forward, a_n, up_n)`` computed beforehand (by
    :func:`wheelset_basis`); by default it is computed here.
    """
    o = frame.origin
    nrm, lat, tan = frame.normal, frame.lateral, frame.tangent
    d = (position[0] - o[0], position[1] - o[1], position[2] - o[2])
    along = _dot(velocity, tan)  # s', the station rate
    speed = ops.max(ops.abs(along), MIN_CREEP_SPEED)
    up, forward, a_n, up_n = basis if basis is not None else wheelset_basis(axle, nrm, ops)
    w_axle = _dot(angular_velocity, axle)
    w_forward = _dot(angular_velocity, forward)
    w_up = _dot(angular_velocity, up)
    t_axes = (_dot(tan, forward), _dot(tan, axle), _dot(tan, up))
    l_axes = (_dot(lat, forward), _dot(lat, axle), _dot(lat, up))
    n_axes = (0.0, a_n, up_n)

    def rail_direction(lateral_slope, vertical_slope):
        return tuple(t_axes[k] + lateral_slope * l_axes[k] + vertical_slope * n_axes[k]
                     for k in range(3))

    return WheelsetKinematics(
        _dot(d, lat), _dot(d, nrm), speed,
        _dot(velocity, lat) + along * _dot(d, frame.d_lateral), a_n, up_n,
        _dot(velocity, forward), _dot(velocity, axle), _dot(velocity, up), _dot(velocity, nrm),
        w_forward, contact_spin(speed, w_axle, params), w_up, w_forward, w_up, w_axle,
        frame.left_lateral_irregularity, frame.left_vertical_irregularity,
        frame.right_lateral_irregularity, frame.right_vertical_irregularity,
        rail_direction(frame.left_lateral_slope, frame.left_vertical_slope),
        rail_direction(frame.right_lateral_slope, frame.right_vertical_slope),
        along * frame.left_lateral_slope, along * frame.left_vertical_slope,
        along * frame.right_lateral_slope, along * frame.right_vertical_slope,
        along * _dot(axle, frame.d_normal), along * _dot(d, frame.d_normal))


class PatchCoefficients(NamedTuple):
    """Creep coefficients of one contact patch at its reference load (SI units).

    ``f11, f22`` [N] and ``f23`` [N m] are Kalker's coefficients times ``G a b`` (and
    ``G (ab)^(3/2)``) of the patch's Hertz ellipse at ``reference_normal_force`` [N];
    ``area`` [m^2] is that ellipse's area ``pi a b``.
    """

    f11: float
    f22: float
    f23: float
    reference_normal_force: float
    area: float


def _patch_saturation(w_x, w_y, w_n, load, speed, c: PatchCoefficients,
                      p: WheelsetContactParameters, ops):
    """Shen-Hedrick-Elkins saturation of one patch: ``(u, scale, e_x, e_y)`` with
    ``u = (N/N0)^(1/3)`` and ``e`` the linear forces at the reference load with the creepages
    ``xi_x/u, xi_y/u, phi``, so that the saturated force is ``u^3 scale e``.

    Kalker's coefficients scale with the load as ``f11, f22 ~ N^(2/3)``, ``f23 ~ N`` (a Hertz
    ellipse of fixed shape); the Shen-Hedrick-Elkins ratio is ``|e| / (mu N0)`` (the load
    cancels).
    """
    u = ops.max((load * (1.0 / c.reference_normal_force)) ** (1.0 / 3.0), MIN_LOAD_ROOT)
    inv_v = 1.0 / speed
    tx, ty = linear_creep_forces(w_x * inv_v, w_y * inv_v, 0.0, c.f11, c.f22, c.f23)
    _, spin = linear_creep_forces(0.0, 0.0, w_n * inv_v, c.f11, c.f22, c.f23)
    e_x, e_y = tx / u, ty / u + spin
    mu = p.friction_coefficient
    if p.falling_friction_A is not None:  # tangential sliding speed, seed 001 eq. 16
        mu = falling_friction(ops.hypot(w_x, w_y), static_friction=mu,
                              ratio_A=p.falling_friction_A, coefficient_B=p.falling_friction_B,
                              ops=ops)
    scale = saturation_scale(ops.hypot(e_x, e_y) / (mu * c.reference_normal_force), ops)
    return u, scale, e_x, e_y


def _patch_force(w_x, w_y, w_n, load, speed, c: PatchCoefficients,
                 p: WheelsetContactParameters, ops):
    """Saturated creep and normal force of one contact patch: ``ops.vector(fx, fy, N)`` in the
    patch axes (rolling direction, contact lateral, contact normal).

    ``w_x, w_y`` are the material velocity components in the contact plane and ``w_n`` the
    angular velocity about the contact normal, so the creepages are ``w/V``; saturation by
    :func:`_patch_saturation`.
    """
    u, scale, e_x, e_y = _patch_saturation(w_x, w_y, w_n, load, speed, c, p, ops)
    u3 = u * u * u
    return ops.vector(u3 * scale * e_x, u3 * scale * e_y, u3 * c.reference_normal_force)


def contact_point_angle(rail_direction: Vec, tan_contact: float, side: float, ops=FLOAT):
    """Where a wheel's cone touches a rail running along ``rail_direction``: ``(cos, sin)`` of
    the angle ``phi`` of the contact point about the axle, from below the axle, positive
    forwards (ahead of the axle).

    A surface of revolution with the slope ``dr/dxi = -side tan(gamma)`` (``gamma`` the contact
    angle, the radius growing towards the flange) has at the angle ``phi`` the normal
    ``n ~ (sin phi, side tan gamma, -cos phi)`` in the wheelset axes ``(forward, axle, up)``. A
    rail whose head is a cylinder (or a line: the gauge corner) along the direction
    ``t = (A, T, B)`` touches it where the two normals are parallel, i.e. where ``n . t = 0``:
    ``A sin phi - B cos phi = C`` with ``C = -side tan(gamma) T``. The root near ``phi = 0``:

    ``sin phi = (A C + B sqrt(A^2 + B^2 - C^2)) / (A^2 + B^2)``,
    ``cos phi = (A sqrt(A^2 + B^2 - C^2) - B C) / (A^2 + B^2)``.

    For a wheelset yawed by ``psi`` against a straight rail (``t = (cos psi, -sin psi, 0)``)
    this is ``sin phi = side tan(gamma) tan(psi)``: a flange that attacks its rail touches it
    ``r tan(gamma) tan(psi)`` ahead of the axle, and the spin gives the material there a
    velocity normal to the tread whose share in the contact plane makes the flange's lateral
    creepage ``-psi / cos(gamma)`` instead of ``-psi cos(gamma)`` (HOT: arithmetic and
    ``ops.sqrt``).

    Parameters
    ----------
    rail_direction : tuple of 3 float
        Rail direction ``(A, T, B)`` in the wheelset axes, any length > 0 [-].
    tan_contact : float
        Tangent of the contact angle: the conicity for a conical tread, ``tan(gamma)`` for a
        flange [-].
    side : float
        +1 left wheel, -1 right wheel.
    ops : contact.ops namespace

    Returns
    -------
    cos_phi, sin_phi : float

    References
    ----------
    .. [1] Seed 000 of this project, section 4 (flange contact of a wheelset with an angle of
       attack against an elastic rail); the lead of the flange contact point is the classical
       construction of A. H. Wickens, Fundamentals of Rail Vehicle Dynamics, Swets &
       Zeitlinger, 2003, chapter 2 (contact geometry of a yawed wheelset).
    """
    a, t, b = rail_direction
    c = -side * tan_contact * t
    r2 = a * a + b * b
    root = ops.sqrt(ops.max(r2 - c * c, 1.0e-12 * r2))
    inv = 1.0 / r2
    return (a * root - b * c) * inv, (a * c + b * root) * inv


def _patch_geometry(xi, radius, cos_c, sin_c, side, cos_phi, sin_phi):
    """Contact point and axes of a patch in the wheelset axes ``(forward, axle, up)``:
    ``rho`` (from the centre), the rolling direction ``l``, the contact lateral ``m = l x n``
    and the normal ``n`` out of the wheel (towards the rail), at the angle ``phi`` of
    :func:`contact_point_angle` on the circle of radius ``radius`` at ``xi`` along the axle,
    the contact plane tilted by the contact angle (``cos_c, sin_c``)."""
    sc = side * sin_c
    rho = (radius * sin_phi, xi, -radius * cos_phi)
    along = (cos_phi, 0.0, sin_phi)
    normal = (sin_phi * cos_c, sc, -cos_phi * cos_c)
    lateral = (-sc * sin_phi, cos_c, sc * cos_phi)
    return rho, along, lateral, normal


def _creep_velocities(kin: WheelsetKinematics, geometry):
    """Material velocity ``v + omega x rho`` along the patch's rolling direction and contact
    lateral, and the angular velocity about its normal pointing into the wheel (the spin)."""
    rho, along, lateral, normal = geometry
    w = (kin.w_forward, kin.w_axle, kin.w_up)
    turn = _cross(w, rho)
    vel = (kin.v_forward + turn[0], kin.v_axle + turn[1], kin.v_up + turn[2])
    return _dot(vel, along), _dot(vel, lateral), -_dot(w, normal)


def _patch_to_basis(geometry):
    """Rows mapping a patch's ``(fx, fy, N)`` to the force ``fx l + fy m - N n`` on the wheel
    and its moment about the centre, in the wheelset axes ``(forward, axle, up)``."""
    rho, along, lateral, normal = geometry
    m_l, m_m, m_n = _cross(rho, along), _cross(rho, lateral), _cross(rho, normal)
    return tuple((along[k], lateral[k], -normal[k]) for k in range(3)) + tuple(
        (m_l[k], m_m[k], -m_n[k]) for k in range(3))


_ZERO3 = (0.0, 0.0, 0.0)
_ZERO6 = (0.0,) * 6


#: Keeps a 6-vector but for the moment about the axle (the spin of the explicit gyroscopic
#: formulation is prescribed).
_NO_AXLE_MOMENT = tuple(tuple(1.0 if (i == j and i != 4) else 0.0 for j in range(6))
                        for i in range(6))


def flange_normal_force(reaction, lateral_friction_per_load, sin_gamma, cos_gamma, side,
                        ops=FLOAT):
    """Normal force of a flange patch whose rail carries the lateral reaction ``P`` [N].

    The rail's lateral spring-damper carries the whole lateral force of the flange patch, its
    normal force and the lateral share of its creep force: ``P = N sin(gamma) - side
    cos(gamma) f_y`` (``f_y`` along the contact lateral ``m``; the normal ``n`` has the axle
    component ``side sin(gamma)`` and ``m`` the component ``cos(gamma)``, whatever the contact
    point's lead). With ``f_y = g N`` (``g`` = ``lateral_friction_per_load``, the creep force
    per unit load of a first evaluation at ``N = P / sin(gamma)``),
    ``N = P / (sin(gamma) - side cos(gamma) g)``; the denominator is kept above
    ``sin(gamma) / 2`` (``|g| <= mu`` makes it at least ``sin(gamma) - mu cos(gamma)``).

    References
    ----------
    .. [1] Seed 000 of this project, eqs. (9)-(10): the rail pushed out by the flange force.
    """
    denominator = ops.max(sin_gamma - side * cos_gamma * lateral_friction_per_load,
                          0.5 * sin_gamma)
    return reaction / denominator


def wheel_sides(kin: WheelsetKinematics) -> tuple:
    """Per wheel (left, then right): ``(side, lateral irregularity, vertical irregularity,
    their rates, rail direction, name)`` of its rail, ``side`` +1 left, -1 right."""
    return ((1.0, kin.left_lateral_irregularity, kin.left_vertical_irregularity,
             kin.left_lateral_rate, kin.left_vertical_rate, kin.left_rail_direction, "left"),
            (-1.0, kin.right_lateral_irregularity, kin.right_vertical_irregularity,
             kin.right_lateral_rate, kin.right_vertical_rate, kin.right_rail_direction,
             "right"))


def rail_forces_in_basis(kin: WheelsetKinematics, params: WheelsetContactParameters, ops=FLOAT,
                         *, spin_angle=None, details: bool = False):
    """The contact law: rail force and moment on the wheelset in its own axes.

    Parameters
    ----------
    kin : WheelsetKinematics
        The projected state (:func:`wheelset_kinematics`).
    params : WheelsetContactParameters
    ops : contact.ops namespace
        Elementary operations (default: floats).
    spin_angle : float, optional
        Body spin angle for the imbalance force (see :func:`wheelset_rail_forces`).
    details : bool
        Also return the per-wheel quantities (floats only).

    Returns
    -------
    vector of 6
        ``ops.vector`` of the force ``(F_forward, F_axle, F_up)`` [N] and the moment about the
        centre ``(M_forward, M_axle, M_up)`` [N m].
    wheels : dict, only with ``details=True``
        Per wheel ``left`` / ``right``: a tuple of the wheel's force in the wheelset axes (3)
        and the values of :data:`DETAIL_KEYS`.
    """
    p = params
    e = p.contact_half_distance
    a_n, up_n = kin.axle_normal, kin.up_normal
    speed = kin.speed
    tan_t = p.conicity
    tread_angle = math.atan(tan_t)
    cos_t, sin_t = math.cos(tread_angle), math.sin(tread_angle)
    cos_g, sin_g = math.cos(p.flange_angle), math.sin(p.flange_angle)
    tan_g = sin_g / cos_g
    tread_c, flange_c = p.tread_coefficients, p.flange_coefficients

    parts = []  # 6-vectors in the wheelset axes; an unloaded patch adds nothing
    wheels = {} if details else None
    for side, lat_irr, vert_irr, lat_rate, vert_rate, rail_dir, name in wheel_sides(kin):
        y_rel = kin.lateral - lat_irr
        r_left, r_right = conical_rolling_radii(y_rel, nominal_radius=p.rolling_radius,
                                                conicity=p.conicity)
        radius = r_left if side > 0.0 else r_right
        xi = side * e - y_rel
        penetration = vert_irr - (kin.vertical + xi * a_n - radius * up_n)
        # its rate: the rail top's own rate under the moving wheel (irregularity, cant ramp)
        # less the material's normal velocity v . n + omega . (rho x n), rho x n ~ forward
        approach = vert_rate - (kin.v_normal + kin.frame_vertical_rate
                                + (xi * up_n + radius * a_n) * kin.w_forward
                                + (xi + radius * a_n / up_n) * kin.normal_turn)
        load = flange_force(penetration, approach, rail_stiffness=p.vertical_stiffness,
                            rail_damping=p.vertical_damping, onset_length=p.contact_onset_length,
                            ops=ops)
        tread_g = _patch_geometry(xi, radius, cos_t, sin_t, side,
                                  *contact_point_angle(rail_dir, tan_t, side, ops))
        tread_w = _creep_velocities(kin, tread_g)
        tread = ops.if_loaded(load, lambda: _patch_force(*tread_w, load, speed, tread_c, p,
                                                         ops), None)
        if tread is not None:
            parts.append(ops.matvec(_patch_to_basis(tread_g), tread))

        push = flange_push_out(y_rel, flange_clearance=p.flange_clearance, side=side, ops=ops)
        reaction = flange_force(push, side * (kin.lateral_speed - lat_rate),
                                rail_stiffness=p.rail_lateral_stiffness,
                                rail_damping=p.rail_lateral_damping,
                                onset_length=p.contact_onset_length, ops=ops)
        xi_f = xi - side * p.head_half_width
        r_f = radius + 0.5 * p.flange_height
        flange_g = _patch_geometry(xi_f, r_f, cos_g, sin_g, side,
                                   *contact_point_angle(rail_dir, tan_g, side, ops))
        flange_w = _creep_velocities(kin, flange_g)

        def flange_load_of():
            _, scale, _, e_y = _patch_saturation(*flange_w, reaction / sin_g, speed, flange_c,
                                                 p, ops)
            return flange_normal_force(reaction, scale * e_y / flange_c.reference_normal_force,
                                       sin_g, cos_g, side, ops)

        flange_load = ops.if_loaded(reaction, flange_load_of, 0.0)
        flange = ops.if_loaded(flange_load, lambda: _patch_force(
            *flange_w, flange_load, speed, flange_c, p, ops), None)
        if flange is not None:
            parts.append(ops.matvec(_patch_to_basis(flange_g), flange))
        if details:
            wheels[name] = _wheel_details(tread, flange, tread_g, flange_g, tread_w, flange_w,
                                          load, flange_load, reaction, push, speed, p, ops)
    total = wheelset_terms(ops.sum(parts) if parts else _ZERO6, kin, p, spin_angle, ops)
    if details:
        return total, wheels
    return total


def wheelset_terms(total, kin: WheelsetKinematics, p: WheelsetContactParameters, spin_angle,
                   ops=FLOAT):
    """The rail load on the wheelset with its own terms added: the explicit gyroscopic moment
    (``p.explicit_spin_inertia``, seed 001 eq. 17; the spin is then prescribed, so the axle
    moment is dropped) and the imbalance force (``p.imbalance_mass > 0`` and ``spin_angle``
    [rad] given, seed 001 eq. 18), both as in the module docstring; the same for every contact
    law (conical here, :mod:`contact.profile_wheelset`).

    Parameters
    ----------
    total : vector of 6
        Rail force [N] and moment [N m] in the wheelset axes (forward, axle, up).
    kin : WheelsetKinematics
    p : WheelsetContactParameters
    spin_angle : float or None
        Body spin angle [rad]; None: no imbalance force.
    ops : contact.ops namespace

    Returns
    -------
    vector of 6
    """
    speed, e = kin.speed, p.contact_half_distance
    extra = _ZERO6
    if p.explicit_spin_inertia is not None:
        m_yaw, m_roll = gyroscopic_moments(p.explicit_spin_inertia, speed, p.rolling_radius,
                                           kin.body_w_forward, kin.body_w_up)
        # the spin is prescribed: no moment about the axle; eq. 17 moments on the inertia side
        total = ops.matvec(_NO_AXLE_MOMENT, total)
        extra = (0.0, 0.0, 0.0, -m_roll, 0.0, -m_yaw)
    if p.imbalance_mass > 0.0 and spin_angle is not None:
        spin_rate = contact_spin(speed, kin.spin_rate, p)  # nominal V/r0 if not spinning
        amplitude = p.imbalance_mass * spin_rate * spin_rate * p.imbalance_radius
        theta = spin_angle + p.imbalance_phase
        # seed 001 eq. 18 as contact.wheelset_dynamics.imbalance_force: (cos, -sin) in (x, z)
        f_long, f_vert = amplitude * ops.cos(theta), -amplitude * ops.sin(theta)
        arm = sum(side * e for side in p.imbalance_sides)  # moment of f_im at side*e*axle
        n = float(len(p.imbalance_sides))
        extra = (extra[0] + n * f_long, extra[1], extra[2] + n * f_vert,
                 extra[3] + arm * f_vert, extra[4], extra[5] - arm * f_long)
    if extra is not _ZERO6:
        total = ops.add(total, extra)
    return total


#: Per-wheel quantities of ``details``, in the order :func:`_wheel_details` returns them.
DETAIL_KEYS = ("normal_force", "flange_force", "rail_deflection", "longitudinal_creepage",
               "lateral_creepage", "spin_creepage", "creep_force_longitudinal",
               "creep_force_lateral", "wear_index", "flange_wear_index", "flange_normal_force",
               "flange_creepage_longitudinal", "flange_creepage_lateral", "flange_spin",
               "contact_area", "flange_contact_area")


def _wheel_details(tread, flange, tread_g, flange_g, tread_w, flange_w, load, flange_load,
                   reaction, push, speed, p: WheelsetContactParameters, ops) -> tuple:
    """The wheel's force in the wheelset axes (3) and the values of :data:`DETAIL_KEYS`.

    The patch areas are those of the Hertz ellipses at the actual loads, ``A0 (N/N0)^(2/3)``
    (semi-axes ``~ N^(1/3)``), zero for an unloaded patch.
    """
    def creep(w, force, patch_load):
        if force is None:
            return (0.0,) * 5
        return ops.select(patch_load > 0.0, lambda: (w[0] / speed, w[1] / speed, w[2] / speed,
                                                     force[0], force[1]), lambda: (0.0,) * 5)

    def area(patch_load, c: PatchCoefficients):
        return ops.select(patch_load > 0.0, lambda: c.area * (
            patch_load / c.reference_normal_force) ** (2.0 / 3.0), lambda: 0.0)

    tc, fc = creep(tread_w, tread, load), creep(flange_w, flange, flange_load)
    tread, flange = tread or _ZERO3, flange or _ZERO3
    basis_force = ops.add(ops.matvec(_patch_to_basis(tread_g)[:3], tread),
                          ops.matvec(_patch_to_basis(flange_g)[:3], flange))
    flange_wear = ops.abs(fc[3] * fc[0]) + ops.abs(fc[4] * fc[1])
    return tuple(basis_force) + (load, reaction, push, tc[0], tc[1], tc[2], tc[3], tc[4],
                                 ops.abs(tc[3] * tc[0]) + ops.abs(tc[4] * tc[1]) + flange_wear,
                                 flange_wear, flange_load, fc[0], fc[1], fc[2],
                                 area(load, p.tread_coefficients),
                                 area(flange_load, p.flange_coefficients))


_VECTOR_INPUTS = ("position", "velocity", "axle", "angular_velocity", "origin", "tangent",
                  "lateral", "normal", "d_lateral", "d_normal")
_SCALAR_FRAME_FIELDS = tuple(f"{side}_{kind}_{what}" for what in ("irregularity", "slope")
                             for side in ("left", "right") for kind in ("lateral", "vertical"))
_INPUT_NAMES = tuple(f"{v}_{k}" for v in _VECTOR_INPUTS for k in "xyz") + _SCALAR_FRAME_FIELDS


def _frame_inputs(frame: TrackFrame) -> tuple:
    """The track frame's fields in the order of :data:`_INPUT_NAMES` (after the state)."""
    return (*frame.origin, *frame.tangent, *frame.lateral, *frame.normal, *frame.d_lateral,
            *frame.d_normal) + tuple(getattr(frame, name) for name in _SCALAR_FRAME_FIELDS)


def forces_in_global_axes(position: Vec, velocity: Vec, axle: Vec, angular_velocity: Vec,
                          frame: TrackFrame, params: WheelsetContactParameters, ops=FLOAT, *,
                          spin_angle=None, details: bool = False) -> tuple:
    """:func:`wheelset_kinematics` then :func:`rail_forces_in_basis`, turned back into global
    axes, as one flat tuple (the body of :func:`wheelset_rail_forces`, written on ``ops`` so
    that callers can trace it, :mod:`contact.compiled`).

    Returns
    -------
    tuple of float
        Force [N] and moment [N m] on the wheelset (6 values); with ``details`` then the
        lateral displacement [m] and for the left and right wheel ``Y``, ``Q`` [N] and the
        values of :data:`DETAIL_KEYS`.
    """
    basis = wheelset_basis(axle, frame.normal, ops)
    up, forward = basis[0], basis[1]
    kin = wheelset_kinematics(position, velocity, axle, angular_velocity, frame, params, ops,
                              basis=basis)
    result = rail_forces_in_basis(kin, params, ops, details=details, spin_angle=spin_angle)
    local, wheels = result if details else (result, None)

    def to_global(b):
        return tuple(b[0] * forward[k] + b[1] * axle[k] + b[2] * up[k] for k in range(3))

    out = to_global(local[:3]) + to_global(local[3:])
    if details:
        out += (kin.lateral,)
        for name in ("left", "right"):
            wheel = wheels[name]
            force = to_global(wheel[:3])
            out += (_dot(force, frame.lateral), _dot(force, frame.normal)) + tuple(wheel[3:])
    return out


def frame_ahead(frame: TrackFrame, rates: TrackFrame, distance) -> TrackFrame:
    """The track frame ``distance`` [m] further along the track, to first order.

    ``rates`` holds the derivatives along the track of every field of ``frame`` (its
    ``origin`` field the tangent, per metre: ``track.Alignment.frame_rates``,
    ``track.RailIrregularities.slopes``). The neglected terms are of the order of
    ``kappa distance^2 / 2`` for the origin and ``(kappa distance)^2 / 2`` for the unit
    vectors (kappa the curvature [1/m]): below 1e-12 m and 1e-11 for ``distance`` within
    0.05 mm of the expansion point on a 350 m curve. The irregularities' slopes are carried
    with their second derivatives (``rates``' slope fields: a rail-joint dip's slope changes
    by 4e-6 over 0.1 mm); the frame's rotation rates (``d_lateral``, ``d_normal``) are kept,
    their change over ``distance`` being of the order ``kappa^2 distance``. Arithmetic only,
    so it can be traced.
    """
    def ahead(a, b):
        return (a[0] + distance * b[0], a[1] + distance * b[1], a[2] + distance * b[2])

    return TrackFrame(
        ahead(frame.origin, rates.origin), ahead(frame.tangent, rates.tangent),
        ahead(frame.lateral, rates.lateral), ahead(frame.normal, rates.normal),
        frame.left_lateral_irregularity + distance * rates.left_lateral_irregularity,
        frame.left_vertical_irregularity + distance * rates.left_vertical_irregularity,
        frame.right_lateral_irregularity + distance * rates.right_lateral_irregularity,
        frame.right_vertical_irregularity + distance * rates.right_vertical_irregularity,
        frame.d_lateral, frame.d_normal,
        frame.left_lateral_slope + distance * rates.left_lateral_slope,
        frame.left_vertical_slope + distance * rates.left_vertical_slope,
        frame.right_lateral_slope + distance * rates.right_lateral_slope,
        frame.right_vertical_slope + distance * rates.right_vertical_slope)


def _global_forces(params: WheelsetContactParameters, spin: bool, details: bool,
                   optimise=True):
    """:func:`wheelset_rail_forces` for ``params`` as a flat float function of the flattened
    inputs (:mod:`contact.compiled`: traced once, cached on the parameter set; ``optimise``
    as :func:`contact.compiled.compile_law`'s, the same floats whichever)."""
    cache = params.__dict__.setdefault("_traced_laws", {})
    fn = cache.get((spin, details))
    if fn is not None:
        return fn

    def law(*args):
        *values, ops = args
        n_vec = 3 * len(_VECTOR_INPUTS)
        vec = [tuple(values[3 * i:3 * i + 3]) for i in range(len(_VECTOR_INPUTS))]
        position, velocity, axle, omega, origin, tangent, lateral, normal, d_lat, d_nrm = vec
        scalars = values[n_vec:n_vec + len(_SCALAR_FRAME_FIELDS)]
        frame = TrackFrame(origin, tangent, lateral, normal, *scalars[:4], d_lat, d_nrm,
                           *scalars[4:])
        return forces_in_global_axes(position, velocity, axle, omega, frame, params, ops,
                                     spin_angle=values[-1] if spin else None, details=details)

    law.__name__ = "wheelset_rail_forces"
    fn = cache[(spin, details)] = compile_law(law, _INPUT_NAMES + (("spin_angle",) if spin
                                                                   else ()),
                                              optimise=optimise)
    return fn


def details_function(params: WheelsetContactParameters, *, spin: bool = False,
                     optimise=True):
    """The flat float function behind ``wheelset_rail_forces(..., details=True)`` (traced once
    per parameter set, :mod:`contact.compiled`), for callers that evaluate many states.

    Parameters
    ----------
    params : WheelsetContactParameters
        Frozen into the function.
    spin : bool
        Whether the function takes a last argument ``spin_angle`` [rad] (the imbalance force).
    optimise : bool or callable
        As :func:`contact.compiled.compile_law`'s (the same floats whichever).

    Returns
    -------
    callable
        ``f(position (3), velocity (3), axle (3), angular_velocity (3), origin, tangent,
        lateral, normal, d_lateral, d_normal (3 each), the frame's irregularities and slopes
        (left lateral, left vertical, right lateral, right vertical, 4 each)[, spin_angle])``
        returning a tuple: force [N] (3), moment [N m] (3), lateral displacement [m], then for
        the left and the right wheel ``Y``, ``Q`` [N] and the values of :data:`DETAIL_KEYS`
        (its ``source`` attribute holds the function's source).

    References
    ----------
    Seed 000 eq. (9)-(11), as :func:`wheelset_rail_forces`.
    """
    return _global_forces(params, spin, True, optimise)


def wheelset_rail_forces(position: Vec, velocity: Vec, axle: Vec, angular_velocity: Vec,
                         frame: TrackFrame, params: WheelsetContactParameters, *,
                         spin_angle: float | None = None, details: bool = False):
    """Resultant rail force and moment on a wheelset [N, N m], in global coordinates.

    :func:`wheelset_kinematics` then :func:`rail_forces_in_basis` on floats (traced once per
    parameter set into a flat function, :mod:`contact.compiled`), the result turned back into
    global axes.

    Parameters
    ----------
    position, velocity : tuple of 3 float
        Wheelset centre [m] and its velocity [m/s], global.
    axle : tuple of 3 float
        Unit vector along the axle, pointing to the left wheel, global.
    angular_velocity : tuple of 3 float
        Angular velocity of the wheelset [rad/s], global (spin included).
    frame : TrackFrame
        Track frame at the wheelset's station and the rail irregularities there.
    params : WheelsetContactParameters
        Wheel, rail and contact parameters.
    spin_angle : float, optional
        Spin angle theta [rad] of the wheelset body about the axle (from the forward direction,
        positive in the sense of forward rolling), needed for the imbalance force; without it
        the imbalance is left out.
    details : bool
        Also return a dict of per-wheel quantities (see below).

    Returns
    -------
    force, moment : tuple of 3 float
        Force on the wheelset [N] and moment about its centre [N m].
    info : dict, only with ``details=True``
        ``lateral_displacement`` [m] and ``yaw_angle`` [rad] of the wheelset relative to the
        track, and for ``left`` / ``right``: ``Y`` lateral force in the track plane [N, positive
        left], ``Q`` force normal to the track plane [N], ``normal_force`` tread [N],
        ``flange_force`` lateral flange reaction [N], ``rail_deflection`` push-out [m],
        ``longitudinal_creepage``, ``lateral_creepage`` [-], ``spin_creepage`` [1/m],
        ``creep_force_longitudinal``, ``creep_force_lateral`` [N], ``wear_index`` T-gamma of
        tread and flange [N], ``flange_wear_index`` T-gamma of the flange contact alone [N].

    References
    ----------
    Seed 000 eq. (9)-(11); see the module docstring.
    """
    spin = spin_angle is not None and params.imbalance_mass > 0.0
    law = _global_forces(params, spin, details)
    args = (*position, *velocity, *axle, *angular_velocity, *_frame_inputs(frame))
    out = law(*args, spin_angle) if spin else law(*args)
    force, moment = out[0:3], out[3:6]
    if not details:
        return force, moment
    info = {"lateral_displacement": out[6],
            "yaw_angle": math.atan2(-_dot(axle, frame.tangent), _dot(axle, frame.lateral))}
    n = 2 + len(DETAIL_KEYS)
    for i, name in enumerate(("left", "right")):
        wheel = out[7 + i * n:7 + (i + 1) * n]
        info[name] = {"Y": wheel[0], "Q": wheel[1], **dict(zip(DETAIL_KEYS, wheel[2:]))}
    return force, moment, info
