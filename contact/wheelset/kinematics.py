"""Kinematics of the conical wheelset law: the local track frame (:class:`TrackFrame`,
:func:`frame_ahead`), the wheelset's own axes (:func:`wheelset_basis`) and the state projected
on them (:class:`WheelsetKinematics`, :func:`wheelset_kinematics`), the rail of each wheel
(:func:`wheel_sides`), and the small vector helpers of the law."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

from contact.ops import FLOAT
from contact.wheelset.parameters import WheelsetContactParameters


Vec = tuple[float, float, float]

#: Lowest rolling speed used to normalise creepages [m/s] (keeps a standing wheelset finite).
MIN_CREEP_SPEED = 0.1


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


def wheel_sides(kin: WheelsetKinematics) -> tuple:
    """Per wheel (left, then right): ``(side, lateral irregularity, vertical irregularity,
    their rates, rail direction, name)`` of its rail, ``side`` +1 left, -1 right."""
    return ((1.0, kin.left_lateral_irregularity, kin.left_vertical_irregularity,
             kin.left_lateral_rate, kin.left_vertical_rate, kin.left_rail_direction, "left"),
            (-1.0, kin.right_lateral_irregularity, kin.right_vertical_irregularity,
             kin.right_lateral_rate, kin.right_vertical_rate, kin.right_rail_direction,
             "right"))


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
