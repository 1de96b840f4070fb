"""Quasi-static initial state of a vehicle started anywhere on the track: a settling run.

A steady curving state is not a static equilibrium in the inertial frame (the vehicle moves,
and its creep forces depend on rolling), so the state is reached the way a vehicle reaches it
on a line: by running. :func:`settled_state` runs the same model (same vehicle, track data
and solver settings, ideal geometry) over an *approach track* (:func:`track.approach.
approach_segments`): started centred on straight track, which is the quasi-static state there,
it runs through a clothoid ramp of ``RAMP_TIME_S`` up to the curvature and cant of the real
track at ``s_a``, and then over an exact copy of the real track from ``s_a`` to the initial
station. ``s_a`` lies ``SETTLE_TIME_S`` (for the rear wheelset) before the station or, when
the vehicle would then be in a transition, that long before the transition's start, so that
the vehicle runs through the transition from a settled state as on the line (a copy starting
on straight track needs no ramp: it is the real run-in); only a station more than
``MAX_RUN_THROUGH_S`` into a transition gets a copy that starts inside it. Because the copy
is congruent to the real track, the state on arrival (pose, velocity and angular velocity of
every body, wheelsets' spin rates, suspension deflections and preloads, the tilt
controller's and the steering linkages' states) maps onto the real track at the initial
station by one rigid transformation, in a curve and in a transition alike.

The ramp excites the lightly damped sway of the car body (measured: 4 mm left after 2.5 s,
5 % of the body's lateral displacement in the curve). While the vehicle is on the copy's
constant part (a circular curve), a settling damper acts on the car body's motion relative
to the moving track frame, until ``RELEASE_TIME_S`` before arrival or until the leading
wheelset reaches a transition: it carries no force in steady curving, so the state it
settles to is the model's own; the rest runs without it (in a transition the quasi-static
motion relative to the track frame is not zero).

Only the spin angle of the wheelsets is not carried over (the equations do not depend on it):
the wheelsets start at spin angle 0, as in the centred start. Rail irregularities are left out
of the settling run; the wheelsets are then put on the irregular rails as in the centred start
(shifted and rolled by the rail irregularities at their stations).

Measured (``uz_highspeed_2axle`` on ``curve_R350_h150`` at 80 km/h, started at 250 m, 4 s):
largest leading flange force 47.27 kN, its mean over the last second 47.27 kN (centred start:
484.4 kN at 0.03 s against 47.10 kN); the lateral rail forces at t = 0 balance the
uncompensated acceleration within 0.01 %; every body within 0.1 mm of stationary over the last
0.5 s of the settling run (``residual_lateral_m``).
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import replace

import exudyn as exu
import numpy as np

from track import Alignment, RailIrregularities
from track.approach import approach_segments
from vehicle_models.assembly.model import VehicleModel, exudyn_console_off
from vehicle_models.assembly.state import BodyState, InitialState
from vehicle_models.settings.solver import SolverSettings
from vehicle_models.vehicle.layout import vehicle_layout

#: Time [s] the vehicle takes over the clothoid ramp of the approach track (its length is
#: ``speed * RAMP_TIME_S``).
RAMP_TIME_S = 1.5

#: Time [s] every wheelset runs over the copy of the real track before the vehicle reaches the
#: initial station (after the rear wheelset has left the ramp).
SETTLE_TIME_S = 2.5

#: Final part of the settling run [s] over which the residual motion is measured.
RESIDUAL_WINDOW_S = 0.5

#: Settling dampers on the car body (see :func:`_add_settling_damper`): damping ratio [-] at
#: the reference frequency [Hz] of every rigid-body coordinate relative to the track frame,
#: and the final part of the settling run [s] that runs without them.
SETTLING_DAMPING_RATIO = 0.25
SETTLING_DAMPING_FREQUENCY_HZ = 1.0
RELEASE_TIME_S = 1.0

#: Longest time [s] the settling run spends running through the real transition (from its
#: start) before the initial station; a station deeper into a transition gets a copy that
#: starts inside it, without the settling damper.
MAX_RUN_THROUGH_S = 8.0

#: Initial-state methods of :func:`studies.simulate` and the CLI.
INITIAL_STATES = ("equilibrium", "centred")


def starts_off_straight(track: dict, vehicle: dict, *, initial_station: float) -> bool:
    """Whether any wheelset or the car-body centre stands on curved or canted track [-].

    Parameters
    ----------
    track, vehicle : dict
        Resolved parameter sets.
    initial_station : float
        Station of the car-body centre [m].
    """
    alignment = Alignment(track["alignment"], track["rail_centre_distance"])
    stations = [initial_station] + [initial_station + x
                                    for x in vehicle_layout(vehicle).wheelset_x]
    return any(alignment.curvature(s) != 0.0 or alignment.cant(s) != 0.0 for s in stations)


def _frame_matrix(alignment: Alignment, s: float) -> tuple[np.ndarray, np.ndarray]:
    origin, t, l, u = alignment.frame(s)
    return np.asarray(origin, dtype=float), np.array([t, l, u], dtype=float).T


def _lateral_range(model, alignment: Alignment, names, t_from: float) -> float:
    """Largest peak-to-peak lateral displacement [m] of the bodies from the design track
    over the recorded samples from ``t_from`` on."""
    worst = 0.0
    for name in names:
        data = model.sensor_data(name, "position")
        data = data[data[:, 0] >= t_from]
        if not len(data):
            continue
        s = alignment.project(float(data[0, 1]), float(data[0, 2]),
                              model.initial_station + model.speed * float(data[0, 0]))
        lateral = []
        for row in data:
            s = alignment.project(float(row[1]), float(row[2]), s)
            origin, _, lat, _ = alignment.frame(s)
            lateral.append(sum((row[1 + k] - origin[k]) * lat[k] for k in range(3)))
        worst = max(worst, max(lateral) - min(lateral))
    return worst


def _spin_free(rotation: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    """The wheelset rotation with its axle and without spin: x axis in the plane of the
    axle and ``tangent``, perpendicular to the axle."""
    axle = rotation[:, 1]
    x = tangent - float(tangent @ axle) * axle
    x /= np.linalg.norm(x)
    return np.column_stack([x, axle, np.cross(x, axle)])


def _about(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix by ``angle`` [rad] about the unit vector ``axis`` (Rodrigues)."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]],
                  [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def _add_settling_damper(model, body: str, mass: float, inertia, release_time: float) -> None:
    """A damper from the ground on ``body``'s motion relative to the design track frame,
    until ``release_time`` [s].

    Force ``-c (v_r . l) l - c (v_r . u) u`` on the lateral and normal velocity and moment
    ``-d_k (w_r . a_k) a_k`` on the angular velocity (about tangent, lateral and normal
    axes), both relative to the track frame at the body's station moving at the running speed
    (``w_r = w - W``, ``v_r = v - W x (p - o)``, ``W = V/2 sum e_i x de_i/ds`` its angular
    velocity), with ``c = 2 zeta omega m`` and ``d_k = 2 zeta omega I_k``. In steady motion
    on a circular curve every body moves along the tangent and turns with the frame, so the
    damper carries no force in the state it settles to; it only shortens the decay of the
    lightly damped body sway the ramp excites (measured: 4 mm of sway left after 2.5 s
    without it). Not physics: only on the approach track, and only while the vehicle is on
    the copy's circular curve (in a transition the quasi-static lateral velocity relative to
    the track is not zero).
    """
    alignment = model.alignment
    speed = model.speed
    rate = 2.0 * SETTLING_DAMPING_RATIO * 2.0 * math.pi * SETTLING_DAMPING_FREQUENCY_HZ
    c = rate * mass
    d = [rate * float(i) for i in inertia]
    state_from_joint, to_joint = model._state_from_joint, model._to_joint
    guess = [model.initial_station]

    def damper(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
               stiffness, damping, rotJ0, rotJ1, offset):
        if t > release_time:
            return [0.0] * 6
        p, v, _, w = state_from_joint(displacement, rotation, velocity, angularVelocity)
        s = alignment.project(p[0], p[1], guess[0])
        guess[0] = s
        origin, tangent, lateral, normal = alignment.frame(s)
        rates = alignment.frame_rates(s)
        # the track frame's angular velocity 1/2 sum e_i x de_i/ds V, and the velocity of its
        # point at the body, relative to which the body is damped
        spin = [0.5 * speed * sum(
            e[(k + 1) % 3] * de[(k + 2) % 3] - e[(k + 2) % 3] * de[(k + 1) % 3]
            for e, de in zip((tangent, lateral, normal), rates)) for k in range(3)]
        r = [p[k] - origin[k] for k in range(3)]
        v = [v[k] - (spin[(k + 1) % 3] * r[(k + 2) % 3] - spin[(k + 2) % 3] * r[(k + 1) % 3])
             for k in range(3)]
        w = [w[k] - spin[k] for k in range(3)]
        f = [0.0, 0.0, 0.0]
        m = [0.0, 0.0, 0.0]
        for axis in (lateral, normal):
            v_a = -c * sum(v[k] * axis[k] for k in range(3))
            for k in range(3):
                f[k] += v_a * axis[k]
        for axis, d_a in zip((tangent, lateral, normal), d):
            w_a = -d_a * sum(w[k] * axis[k] for k in range(3))
            for k in range(3):
                m[k] += w_a * axis[k]
        return to_joint(f, m)

    marker = model._marker(model.bodies[body], (0.0, 0.0, 0.0))
    model._connector(model.ground_contact_marker, marker, user_function=damper)
    with exudyn_console_off():
        model.mbs.Assemble()


def _first_change(alignment: Alignment, start: float, end: float) -> float | None:
    """Station [m] from which curvature or cant stop being constant between ``start`` and
    ``end``: the beginning of the first transition run reaching into that stretch (which may
    lie before ``start``) or a jump between segments; None where they are constant."""
    table = alignment.segments_table()
    values = (0.0, 0.0) if start < 0.0 or start >= alignment.length else None
    for i, row in enumerate(table):
        if row["end"] <= start:
            continue
        if row["start"] >= end:
            break
        if row["type"] == "transition":
            while i > 0 and table[i - 1]["type"] == "transition":
                i -= 1
            return table[i]["start"]
        here = (row["curvature_start"], row["cant_start"])
        if values is not None and here != values:
            return row["start"]
        values = here
    if end > alignment.length and values not in (None, (0.0, 0.0)):
        return alignment.length
    return None


def settled_state(vehicle: dict, track: dict, *, speed: float, solver: SolverSettings,
                  initial_station: float, initial_lateral: float = 0.0,
                  contact_table=None) -> InitialState:
    """Quasi-static state at ``initial_station`` from a settling run over an approach track.

    Parameters
    ----------
    vehicle, track, speed
        As for :class:`~vehicle_models.VehicleModel` (resolved sets, speed [m/s]).
    solver : SolverSettings
        Numerical settings (the settling run uses them, without progress output).
    initial_station : float
        Station of the car-body centre (single wheelset: the wheelset) at t = 0 [m].
    initial_lateral : float
        Lateral displacement [m] added to every wheelset after settling (a disturbance).
    contact_table : contact.contact_geometry.ContactTable, optional
        As for :class:`~vehicle_models.VehicleModel` (real profiles).

    Returns
    -------
    InitialState
        ``info``: ``method`` (``settled``), ``settle_time_s`` (simulated time of the settling
        run), ``ramp_length_m``, ``copied_length_m`` (real track run over before the initial
        station), ``residual_lateral_m`` (largest peak-to-peak lateral displacement of a body
        from the design track over the last ``RESIDUAL_WINDOW_S`` of the run: in a circular
        curve the distance from stationary), ``settling_damper_s`` (until when the settling
        damper acted, 0 without it).

    Raises
    ------
    RuntimeError
        If the settling run derails or diverges.

    References
    ----------
    The approach track: :mod:`track.approach`. Quasi-static curving as the state reached by
    running through a transition: docs/concepts.md, "Model in brief" and the ``curving`` study.
    """

    start = time.perf_counter()
    layout = vehicle_layout(vehicle)
    x_front, x_rear = max(layout.wheelset_x), min(layout.wheelset_x)
    two_s = track["rail_centre_distance"]
    real = Alignment(track["alignment"], two_s)
    ramp = speed * RAMP_TIME_S
    # the copy starts SETTLE_TIME_S (for the rear wheelset) before the station or, when the
    # vehicle then runs through a transition, that long before the transition if it can be
    # run through in MAX_RUN_THROUGH_S (then, as on the line, in a settled state)
    settle = speed * SETTLE_TIME_S - x_rear
    front = initial_station + x_front
    copy_length = settle
    change = _first_change(real, initial_station - copy_length, front)
    if change is not None and (initial_station - change) <= speed * MAX_RUN_THROUGH_S:
        copy_length = max(settle, initial_station - change + settle)
        change = _first_change(real, initial_station - copy_length, front)
    way = approach_segments(track["alignment"], rail_centre_distance=two_s,
                            station=initial_station, copy_length=copy_length,
                            ramp_length=ramp)
    offset = way.offset
    approach = dict(track, name=f"{track.get('name', 'track')} (approach)",
                    alignment=way.segments, irregularities=[])
    arrival = initial_station + offset
    steps = max(1, math.ceil((arrival + x_front) / speed / solver.step_s))
    duration = steps * solver.step_s
    aux = VehicleModel(vehicle, approach, speed=speed,
                       solver=replace(solver, progress=False),
                       initial_station=arrival - speed * duration, contact_table=contact_table)
    # the settling damper while the vehicle is in the copy's constant part (none needed on
    # straight track, where the centred start is exact)
    release = duration - RELEASE_TIME_S
    if change is not None:  # until the leading wheelset reaches the change
        release = min(release, (change + offset - aux.initial_station - x_front) / speed)
    damped = (vehicle.get("layout", "vehicle") != "single_wheelset" and way.ramp_length > 0.0
              and (change is None or change >= way.copy_start) and release > 0.0)
    if damped:
        body = vehicle["car_body"]
        _add_settling_damper(aux, "car_body", body["mass"], body["inertia"], release)
    aux.solve(duration)
    if aux.state.status != "ok":
        raise RuntimeError(f"settling run for the initial state at {initial_station} m "
                           f"{aux.state.status} at {aux.state.stop_time} s: {aux.state.cause}")
    t_end = aux.mbs.systemData.GetTime()
    sigma = aux.initial_station + speed * t_end   # the driver's station on the approach track
    o_aux, f_aux = _frame_matrix(aux.alignment, sigma)
    o_real, f_real = _frame_matrix(real, sigma - offset)
    turn = f_real @ f_aux.T                      # the rigid transformation approach -> real

    irregularities = RailIrregularities(track.get("irregularities") or [])
    half = aux.contact.contact_half_distance
    state = InitialState()
    wheelsets = dict(zip(aux.wheelset_names, layout.wheelset_x))
    for name, node in aux.nodes.items():
        out = aux.mbs.GetNodeOutput
        p = o_real + turn @ (np.asarray(out(node, exu.OutputVariableType.Position)) - o_aux)
        rot = turn @ aux.node_rotation(name)
        v = turn @ np.asarray(out(node, exu.OutputVariableType.Velocity))
        w = turn @ np.asarray(out(node, exu.OutputVariableType.AngularVelocity))
        if name in wheelsets:
            s = sigma - offset + wheelsets[name]
            _, tangent, lateral, normal = (np.asarray(c, dtype=float) for c in real.frame(s))
            rot = _spin_free(rot, tangent)
            lat_l, vert_l, lat_r, vert_r = irregularities.at(s)
            p = p + (initial_lateral + 0.5 * (lat_l + lat_r)) * lateral \
                + 0.5 * (vert_l + vert_r) * normal
            phi = (vert_l - vert_r) / (2.0 * half)
            if phi != 0.0:  # rolled about its centre onto the irregular rails (as centred)
                rot = _about(tangent, phi) @ rot
        state.bodies[name] = BodyState(tuple(float(c) for c in p), rot,
                                       tuple(float(c) for c in v), tuple(float(c) for c in w))
    state.steering_commands = {ws: link["command"] for ws, link in aux.steering_links.items()}
    if aux.tilt_controller is not None:
        state.tilt_controller = copy.deepcopy(aux.tilt_controller)
        state.tilt_controller.restart()
    windows = aux.windows.names if aux.windows is not None else []
    bodies = [name for name in aux.nodes if name not in windows]
    residual = _lateral_range(aux, aux.alignment, bodies, t_end - RESIDUAL_WINDOW_S)
    state.info = {
        "method": "settled",
        "settle_time_s": float(t_end),
        "ramp_length_m": float(way.ramp_length),
        "copied_length_m": float(initial_station - way.copy_start),
        "residual_lateral_m": float(residual),
        "settling_damper_s": float(release) if damped else 0.0,
    }
    state.wall_time_s = time.perf_counter() - start
    return state
