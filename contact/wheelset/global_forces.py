"""The conical wheelset law in global axes: :func:`forces_in_global_axes` (kinematics, law,
back to global axes, on any ``ops``), the same traced once per parameter set into a flat
float function (:mod:`contact.compiled`: :func:`details_function`) and the entry point the
contact connector and the post-processing call, :func:`wheelset_rail_forces`."""

from __future__ import annotations

import math

from contact.compiled import compile_law
from contact.ops import FLOAT
from contact.wheelset.kinematics import (TrackFrame, Vec, _dot, wheelset_basis,
                                         wheelset_kinematics)
from contact.wheelset.parameters import WheelsetContactParameters
from contact.wheelset.rail_forces import DETAIL_KEYS, rail_forces_in_basis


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
