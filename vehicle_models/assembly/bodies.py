"""The rigid bodies of a :class:`~vehicle_models.assembly.model.VehicleModel`: the ground, the
wheelsets, the car body and the bogie frames as Exudyn rigid bodies with their graphics, their
rotation coordinates and initial poses, and the markers and spring-damper connectors every
other part of the model hangs on them.

Functions take the model as first argument and fill its ``bodies``, ``nodes`` and
``body_frames``.
"""

from __future__ import annotations

import math

import numpy as np

import exudyn as exu
import exudyn.graphics as graphics
from exudyn.itemInterface import MarkerBodyRigid, ObjectConnectorRigidBodySpringDamper
from exudyn.rigidBodyUtilities import RigidBodyInertia

from vehicle_models.assembly.body_graphics import (car_body_graphics, frame_graphics,
                                                   wheelset_graphics)
from vehicle_models.machine_code.joint_frames import AXLE_TO_JOINT_Z
from vehicle_models.vehicle.layout import GRAVITY

#: Exudyn node types for the rotation coordinates a solver setting may choose.
NODE_TYPES = {"euler_parameters": exu.NodeType.RotationEulerParameters,
              "rotation_vector": exu.NodeType.RotationRotationVector,
              "tait_bryan": exu.NodeType.RotationRotationVector}  # wheelsets: see add_body

#: Largest track heading [rad] (from the x axis) for wheelsets on Tait-Bryan angles: their
#: middle angle is minus the heading, singular at 90 deg (beyond, rotation vectors are used).
MAX_TAIT_BRYAN_HEADING = math.radians(80.0)


def rotation_coordinates(solver, vehicle: dict, h_min: float, h_max: float) -> str:
    """Rotation coordinates of the bodies on a track of headings ``h_min`` .. ``h_max``
    [rad]: the solver setting, except for a single wheelset on a track that turns, which gets
    Euler parameters. Measured: with rotation-vector (Lie group) nodes the free or sprung
    single wheelset on ``curve_R350_h150`` stops as diverged after 0.33 s (Newton stalls;
    Exudyn's numerical Jacobian of a connector user function misses its rotation dependence,
    and such a wheelset's yaw is held by the contact alone), while with Euler parameters it
    curves (14 s at 100 km/h: -8.16 mm, 28.8 kN flange force). Vehicles, whose wheelsets the
    suspension holds, are not affected.

    Tait-Bryan wheelsets only in a vehicle, whose suspension holds them: measured, a free
    single wheelset on Tait-Bryan angles stops as diverged after 0.29 s on straight track at
    30 km/h (as on rotation vectors in a curve, above)."""
    chosen = solver.rotation_coordinates
    if solver.rotation_coordinates == "tait_bryan" and (
            max(abs(h_min), abs(h_max)) > MAX_TAIT_BRYAN_HEADING
            or vehicle.get("layout", "vehicle") == "single_wheelset"):
        chosen = "rotation_vector"
    if (vehicle.get("layout", "vehicle") == "single_wheelset" and h_max > h_min
            and chosen == "rotation_vector"):
        chosen = "euler_parameters"
    return chosen


def _rz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _diag6(values) -> list:
    m = np.zeros((6, 6))
    for i, v in enumerate(values):
        m[i, i] = v
    return m.tolist()


def pose(model, x: float, height: float, lateral: float = 0.0, *, on_rails: bool = False):
    """Position, rotation matrix and track frame of a body at vehicle station x.

    A wheelset (``on_rails``) follows the rail irregularities at its station: centred
    between the shifted rails, lifted by their mean height and rolled by their difference,
    so that no wheel starts with a penetration error.
    """
    s = model.initial_station + x
    origin, t, l, u = model.alignment.frame(s)
    axes_l, axes_u = l, u
    if on_rails:
        lat_l, vert_l, lat_r, vert_r = model.irregularities.at(s)
        lateral += 0.5 * (lat_l + lat_r)
        height += 0.5 * (vert_l + vert_r)
        phi = (vert_l - vert_r) / (2.0 * model.contact.contact_half_distance)
        c, sn = math.cos(phi), math.sin(phi)
        # rolled about its own centre: centred between the rails (equal rolling radii)
        axes_l, axes_u = (tuple(c * l[k] + sn * u[k] for k in range(3)),
                          tuple(-sn * l[k] + c * u[k] for k in range(3)))
    pos = [origin[k] + height * u[k] + lateral * l[k] for k in range(3)]
    rot = np.array([t, axes_l, axes_u]).T
    l, u = axes_l, axes_u
    return s, pos, rot, t, l, u


def add_body(model, name: str, mass: float, inertia, x: float, height: float, *,
             lateral: float = 0.0, spin_radius: float | None = None,
             spin: bool = True, shapes: list | None = None) -> int:
    """Add a rigid body (axes: x forward, y left, z up; for a wheelset y is the axle).

    With ``rotation_coordinates == "tait_bryan"`` a wheelset (``spin_radius`` given) is an
    Exudyn body whose own frame is the joint frame ``(forward, down, axle)``
    (``AXLE_TO_JOINT_Z``) on Tait-Bryan xyz angles: the axle is the last axis, so the spin
    is the last angle and the equations do not depend on it (the roll, yaw and spin angles'
    Jacobian relation involves the first two angles only). A Jacobian computed a few
    steps earlier thus stays valid as the wheels turn; with rotation vectors or Euler
    parameters every rotated torque changes with the spin angle (measured on the reference
    case at 5 ms: 3.2 Newton iterations per step and 472 Jacobians in 20 s, against 2.1 and
    4 for a non-spinning wheelset). :func:`marker` and the rotation read-outs convert, so the
    rest of the model keeps the axes above.
    """
    given = model.initial_state.bodies.get(name) if model.initial_state else None
    if given is None:
        s, pos, rot, t, l, u = pose(model, x, height, lateral, on_rails=spin_radius is not None)
        v = model.speed
        yaw_rate = v * model.alignment.curvature(s)
        omega = [yaw_rate * u[k] for k in range(3)]
        if spin_radius is not None and spin:
            omega = [omega[k] + v / spin_radius * l[k] for k in range(3)]
        velocity = [v * t[k] for k in range(3)]
    else:
        pos, rot = list(given.position), np.asarray(given.rotation, dtype=float)
        velocity, omega = list(given.velocity), list(given.angular_velocity)
    node_type = NODE_TYPES[model.rotation_coordinates]
    frame = None
    inertia_tensor = np.diag(inertia)
    if spin_radius is not None and model.rotation_coordinates == "tait_bryan":
        node_type, frame = exu.NodeType.RotationRxyz, AXLE_TO_JOINT_Z
        rot = rot @ frame
        inertia_tensor = frame.T @ inertia_tensor @ frame
        shapes = [graphics.Move(shape, [0.0, 0.0, 0.0], frame.T) for shape in shapes or []]
    body = model.mbs.CreateRigidBody(
        inertia=RigidBodyInertia(mass=mass, inertiaTensor=inertia_tensor),
        referencePosition=pos, referenceRotationMatrix=rot,
        initialVelocity=velocity, initialAngularVelocity=omega,
        gravity=[0.0, 0.0, -GRAVITY], nodeType=node_type,
        graphicsDataList=shapes or [])
    model.bodies[name] = body
    model.nodes[name] = model.mbs.GetObject(body)["nodeNumber"]
    if frame is not None:
        model.body_frames[body] = frame
    return body


def marker(model, body: int, position, rotation=None) -> int:
    """Rigid marker at ``position`` [m] with joint axes ``rotation`` in the body's axes."""
    rot = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    frame = model.body_frames.get(body)
    if frame is not None:  # to the Exudyn body's own frame
        position, rot = frame.T @ np.asarray(position, dtype=float), frame.T @ rot
    return model.mbs.AddMarker(MarkerBodyRigid(
        bodyNumber=body, localHT=exu.HT(rotation=rot, translation=list(position))))


def connector(model, m0: int, m1: int, *, stiffness=(0,) * 6, damping=(0,) * 6,
              offset=(0,) * 6, user_function=None) -> int:
    """A rigid-body spring-damper between markers ``m0`` and ``m1`` (diagonal stiffness and
    damping in joint axes), with ``user_function`` as its force (kept alive with the model)."""
    kwargs = {}
    if user_function is not None:
        model._keep_alive.append(user_function)
        kwargs["springForceTorqueUserFunction"] = user_function
    return model.mbs.AddObject(ObjectConnectorRigidBodySpringDamper(
        markerNumbers=[m0, m1], stiffness=_diag6(stiffness), damping=_diag6(damping),
        offset=list(offset), useIntrinsicFormulation=False,
        **kwargs))


def node_rotation(model, name: str) -> np.ndarray:
    """Current rotation matrix (body axes to global, 3x3) of body ``name``."""
    rot = model.mbs.GetNodeOutput(model.nodes[name], exu.OutputVariableType.RotationMatrix)
    rot = np.asarray(rot, dtype=float).reshape(3, 3)
    frame = model.body_frames.get(model.bodies[name])
    return rot if frame is None else rot @ frame.T


def static_sinks(model) -> tuple[float, list[float], float]:
    """The wheels' static penetration [m] (the smooth contact onset adds half its length), the
    static deflection of the supports under each wheelset [m] (zeros on rigid ground), and
    how far the sprung bodies sink below their design heights [m]."""
    r0 = model.vehicle["wheelset"]["rolling_radius"]
    vertical = (model.track["rail"]["vertical_stiffness"] if model.windows is None
                else model.windows.supports.contact_stiffness)
    contact_sink = model.layout.static_wheel_load / vertical + 0.5 * model.solver.contact_onset_m
    rest = model.contact_kind.rest_height  # r0 for a cone
    under = [0.0] * len(model.layout.wheelset_x)
    if model.windows is not None:  # the supports under the wheels are compressed too
        under = [model.windows.static_deflection(i) for i in range(len(under))]
    sink = contact_sink + sum(under) / len(under) - (rest - r0)
    return contact_sink, under, sink


def add_ground(model) -> None:
    """The ground and its contact marker (``ground_contact_marker``), turned to the track's
    mid heading (module :mod:`~vehicle_models.assembly.model`); sets ``_g``, its rotation
    row-major for the user functions."""
    model.ground = model.mbs.CreateGround()
    ground_rot = _rz(model.mid_heading) @ AXLE_TO_JOINT_Z
    model.ground_contact_marker = marker(model, model.ground, (0.0, 0.0, 0.0), ground_rot)
    model._ground_rotation = ground_rot
    model._g = tuple(float(v) for v in ground_rot.flatten())  # row-major, for user functions


def add_wheelsets(model, contact_sink: float, under: list[float]) -> None:
    """The wheelsets at their stations, sunk by ``contact_sink`` plus the support deflection
    ``under`` each [m]."""
    veh = model.vehicle
    ws = veh["wheelset"]
    r0 = ws["rolling_radius"]
    rest = model.contact_kind.rest_height
    explicit = model.contact.explicit_spin_inertia is not None
    for name, x, extra in zip(model.wheelset_names, model.layout.wheelset_x, under):
        add_body(model, name, ws["mass"], ws["inertia"], x, rest - contact_sink - extra,
                 lateral=model.initial_lateral, spin_radius=r0, spin=not explicit,
                 shapes=wheelset_graphics(veh, model.contact.contact_half_distance))


def add_car_body_and_frames(model, sink: float) -> None:
    """The car body and the bogie frames at their design heights less ``sink`` [m]."""
    veh = model.vehicle
    body = veh["car_body"]
    add_body(model, "car_body", body["mass"], body["inertia"], 0.0,
             body["cg_height"] - sink, shapes=car_body_graphics(veh))
    frame = veh["bogie_frame"]
    for name, x in zip(model.frame_names, model.layout.bogie_x):
        add_body(model, name, frame["mass"], frame["inertia"], x,
                 frame["cg_height"] - sink, shapes=frame_graphics(veh))
