"""Connectors of the track windows (:mod:`vehicle_models.assembly.track_windows`): the
Exudyn user functions of a window's supports, of the wheelset's contact on it, of the
wheelset's inertial terms against the ground and of the beam coupling between two windows,
each made for one window of a :class:`~vehicle_models.assembly.track_windows.TrackWindows`
(whose parameters and design frames they read), and the window's local track frame.

The support and coupling laws are seed 001's (:func:`track.supports.support_reaction`,
:func:`track.supports.neighbour_springs`), the contact law is
:func:`contact.wheelset.wheelset_rail_forces`; see :mod:`vehicle_models.assembly.track_windows`
for the model.
"""

from __future__ import annotations

import math

from contact.friction import dry_friction_force
from contact.wheelset import TrackFrame, wheelset_rail_forces
from track.supports import support_reaction
from vehicle_models.machine_code.joint_frames import (AXLE_TO_JOINT_Z_ROWS, joint_load,
                                                      joint_state, joint_x_axis)

__all__ = ["contact_function", "coupling_function", "inertial_function", "local_frame",
           "support_function"]


def support_function(windows, index: int):
    """Supports of window ``index`` (ground -> window): per rail a one-sided vertical
    support with dry friction (stiffness along the track by seed 001 eq. 13 when set), the
    lateral support, and the stiff longitudinal, yaw and pitch guides to the design frame."""
    g = windows.model._g
    sup = windows.supports
    e = windows.half_distance
    v_design = windows.model.speed
    onset = windows.support_onset
    v_reg = sup.friction_regularisation_speed
    k_guide, c_guide = windows.guide
    k_rot, c_rot = windows.guide_rot
    share_v = float(windows.vertical_share[index])
    share_y = float(windows.lateral_share[index])
    k_y, c_y = 2.0 * sup.lateral_stiffness * share_y, 2.0 * sup.lateral_damping
    t_y = 2.0 * sup.lateral_friction_force
    c_v, t_v = sup.vertical_damping, sup.vertical_friction_force
    design = windows._design
    stiffness = windows.vertical_stiffness

    def support(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                stiffness_, damping_, rotJ0, rotJ1, offset):
        p, v, a, w = joint_state(g, displacement, rotation, velocity, angularVelocity)
        f = joint_x_axis(g, rotation)
        s, o, tan, lat, nrm, roll_rate, yaw_rate = design(index, t)
        d = (p[0] - o[0], p[1] - o[1], p[2] - o[2])
        x = d[0] * tan[0] + d[1] * tan[1] + d[2] * tan[2]
        y = d[0] * lat[0] + d[1] * lat[1] + d[2] * lat[2]
        z = d[0] * nrm[0] + d[1] * nrm[1] + d[2] * nrm[2]
        vx = v[0] * tan[0] + v[1] * tan[1] + v[2] * tan[2]
        vy = v[0] * lat[0] + v[1] * lat[1] + v[2] * lat[2]
        vz = v[0] * nrm[0] + v[1] * nrm[1] + v[2] * nrm[2]
        roll = a[0] * nrm[0] + a[1] * nrm[1] + a[2] * nrm[2]
        roll_dot = w[0] * tan[0] + w[1] * tan[1] + w[2] * tan[2] - roll_rate
        reactions = []
        for side in (1.0, -1.0):
            comp = -(z + side * e * roll)
            rate = -(vz + side * e * roll_dot)
            reactions.append(support_reaction(
                comp, rate, stiffness=stiffness(s, side) * share_v, damping=c_v,
                friction_force=t_v, regularisation_speed=v_reg, onset_length=onset))
        r_left, r_right = reactions
        f_x = -k_guide * x - c_guide * (vx - v_design)
        f_y = -k_y * y - c_y * vy - dry_friction_force(vy, friction_force=t_y,
                                                       regularisation_speed=v_reg)
        f_z = r_left + r_right
        yaw = math.atan2(-(a[0] * tan[0] + a[1] * tan[1] + a[2] * tan[2]),
                         a[0] * lat[0] + a[1] * lat[1] + a[2] * lat[2])
        pitch = -(f[0] * nrm[0] + f[1] * nrm[1] + f[2] * nrm[2])
        m_x = e * (r_left - r_right)
        m_y = -k_rot * pitch - c_rot * (w[0] * lat[0] + w[1] * lat[1] + w[2] * lat[2])
        m_z = -k_rot * yaw - c_rot * (w[0] * nrm[0] + w[1] * nrm[1] + w[2] * nrm[2]
                                      - yaw_rate)
        force = tuple(f_x * tan[k] + f_y * lat[k] + f_z * nrm[k] for k in range(3))
        moment = tuple(m_x * tan[k] + m_y * lat[k] + m_z * nrm[k] for k in range(3))
        return joint_load(g, force, moment)

    return support

def contact_function(windows, index: int):
    """Wheel-rail contact of wheelset ``index`` on its window (window -> wheelset), in the
    window's frame, with the window's travel speed and design yaw rate added back."""
    g = AXLE_TO_JOINT_Z_ROWS
    params = windows.contact
    speed = windows.model.speed
    design = windows._design
    stations = windows.model.state.stations
    irregularities = windows.model.irregularities
    depth = windows.marker_height
    unbalanced = params.imbalance_mass > 0.0
    contact_spin = windows.model.contact_spin_angle

    def contact(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                stiffness, damping, rotJ0, rotJ1, offset):
        p, v, axle, w = joint_state(g, displacement, rotation, velocity, angularVelocity)
        s, _, _, _, _, _, yaw_rate = design(index, t)
        v = (v[0] + speed, v[1], v[2])
        w = (w[0], w[1], w[2] + yaw_rate)
        stations[index] = s + p[0]
        station = stations[index]
        frame = local_frame(irregularities.at(station), depth,
                            irregularities.slopes(station))
        force, moment = wheelset_rail_forces(
            p, v, axle, w, frame, params,
            spin_angle=contact_spin(t, rotation[2]) if unbalanced else None)
        return joint_load(g, force, moment)

    return contact

def inertial_function(windows, index: int):
    """Imbalance force and explicit gyroscopic moments of a wheelset, against the ground."""
    params = windows.inertial
    locator = windows.model.locator
    stations = windows.model.state.stations
    state_from_joint = windows.model._state_from_joint
    to_joint = windows.model._to_joint
    contact_spin = windows.model.contact_spin_angle

    def inertial(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                 stiffness, damping, rotJ0, rotJ1, offset):
        p, v, axle, w = state_from_joint(displacement, rotation, velocity, angularVelocity)
        force, moment = wheelset_rail_forces(p, v, axle, w, locator.frame(stations[index]),
                                             params, spin_angle=contact_spin(t, rotation[2]))
        return to_joint(force, moment)

    return inertial

def coupling_function(windows, a: int, b: int, k_vertical: float, k_lateral: float):
    """Beam interaction of windows a and b: springs on the differences of their vertical
    deflections per rail and of their lateral deflections (seed 001 neighbouring wheels)."""
    g = AXLE_TO_JOINT_Z_ROWS
    e = windows.half_distance
    design = windows._design

    def coupling(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                 stiffness, damping, rotJ0, rotJ1, offset):
        p, _, axle, _ = joint_state(g, displacement, rotation, velocity, angularVelocity)
        _, o_a, tan, lat, nrm, _, _ = design(a, t)
        _, o_b, _, lat_b, _, _, _ = design(b, t)
        d = tuple(o_b[k] - o_a[k] for k in range(3))
        # window b's deflection relative to window a's, in a's axes, from the design
        dy = p[1] - sum(d[k] * lat[k] for k in range(3))
        dz = p[2] - sum(d[k] * nrm[k] for k in range(3))
        droll = axle[2] - sum(lat_b[k] * nrm[k] for k in range(3))
        f_left = -k_vertical * (dz + e * droll)
        f_right = -k_vertical * (dz - e * droll)
        return joint_load(g, (0.0, -k_lateral * dy, f_left + f_right),
                          (e * (f_left - f_right), 0.0, 0.0))

    return coupling


def local_frame(irregularities: tuple, depth: float, slopes: tuple) -> TrackFrame:
    """Track frame in a window's own axes: origin ``depth`` below its contact marker, with the
    irregularities and their slopes along the track (the window travels with the wheelset, so
    the rail under the wheel moves at ``V slope`` relative to it)."""
    zero = (0.0, 0.0, 0.0)
    return TrackFrame((0.0, 0.0, -depth), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0),
                      *irregularities, zero, zero, *slopes)
