"""The conical contact law in the wheelset's own axes: per wheel the tread's normal load
from the vertical support and the flange's reaction from the laterally elastic rail, their
patches' forces summed into the rail force and moment (:func:`rail_forces_in_basis`), the
wheelset's own terms (explicit gyroscopic moment, imbalance: :func:`wheelset_terms`) and the
per-wheel quantities of ``details`` (:data:`DETAIL_KEYS`)."""

from __future__ import annotations

import math

from contact.geometry import conical_rolling_radii, flange_force, flange_push_out
from contact.ops import FLOAT
from contact.wheelset.contact_patch import (_creep_velocities, _patch_force, _patch_geometry,
                                            _patch_saturation, _patch_to_basis,
                                            contact_point_angle, flange_normal_force)
from contact.wheelset.kinematics import WheelsetKinematics, contact_spin, wheel_sides
from contact.wheelset.parameters import PatchCoefficients, WheelsetContactParameters
from contact.wheelset_dynamics import gyroscopic_moments


_ZERO3 = (0.0, 0.0, 0.0)
_ZERO6 = (0.0,) * 6


#: Keeps a 6-vector but for the moment about the axle (the spin of the explicit gyroscopic
#: formulation is prescribed).
_NO_AXLE_MOMENT = tuple(tuple(1.0 if (i == j and i != 4) else 0.0 for j in range(6))
                        for i in range(6))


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
