"""The connectors from the ground of a :class:`~vehicle_models.assembly.model.VehicleModel`:
the wheel-rail contacts (:mod:`vehicle_models.contact_kinds`, or the track windows'), the
speed driver, the couplers' train force, the single wheelset's axle load and guide, and the
user functions of these forces along the track.

Every such connector has ``model.ground_contact_marker`` as its marker 0, so its user
function reads the body's global state with ``model._state_from_joint`` and returns its load
with ``model._to_joint``. Tangential elements (speed driver, couplers) keep their station in
``model.state.stations``, after the wheelsets' slots.
"""

from __future__ import annotations

import math

import numpy as np

import exudyn as exu
from exudyn.itemInterface import LoadForceVector, ObjectGenericODE2

from vehicle_models.assembly.bodies import connector, marker
from vehicle_models.assembly.suspension import element_function
from vehicle_models.machine_code.element_functions import FEED_SIZE, tangential_law
from vehicle_models.machine_code.joint_frames import AXLE_TO_JOINT_Z
from vehicle_models.machine_code.symbolic_functions import ESYM_OPS, PackedValues
from vehicle_models.vehicle.layout import GRAVITY


def build_contacts(model) -> None:
    """The wheel-rail contacts: one ``ObjectGenericODE2`` on all wheelset nodes when the
    contact kind offers it (``generalised``, :attr:`SolverSettings.contact_coupling`),
    else one connector per wheelset; sets ``model.contact_coupling`` to the one built."""
    model.contact_coupling = "connectors"
    if model.windows is not None:  # seed 001 track masses: each wheelset on its window
        model.windows.build()
        return
    generalised = getattr(model.contact_kind, "generalised", None)
    if generalised is not None and model.rotation_coordinates == "tait_bryan":
        nodes = [model.nodes[name] for name in model.wheelset_names]
        function = generalised(nodes)
        if function is not None:  # all wheelsets' contacts in one object
            model.contact_coupling = "generic"
            model._keep_alive.append(function)
            empty = np.zeros((0, 0))
            jacobian = getattr(function, "jacobian", None)
            extra = {} if jacobian is None else {"jacobianUserFunction": jacobian}
            model.mbs.AddObject(ObjectGenericODE2(
                nodeNumbers=nodes, massMatrix=empty, stiffnessMatrix=empty,
                dampingMatrix=empty, forceVector=np.zeros(0), forceUserFunction=function,
                **extra))
            return
    for index, name in enumerate(model.wheelset_names):
        m1 = marker(model, model.bodies[name], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
        connector(model, model.ground_contact_marker, m1,
                  user_function=model._contact_function(index))


def build_speed_control(model, driven: str) -> None:
    """The speed driver on body ``driven``: a spring-damper along the track tangent towards
    the station ``s0 + V t`` (natural frequency ``solver.speed_control_frequency_hz`` for
    the whole vehicle mass, or the wheelset's)."""
    mass = model.layout.total_mass if driven == "car_body" else model.vehicle["wheelset"]["mass"]
    omega = 2.0 * math.pi * model.solver.speed_control_frequency_hz
    stiffness = mass * omega * omega
    damping = 2.0 * model.solver.speed_control_damping_ratio * mass * omega
    m1 = marker(model, model.bodies[driven], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
    model.state.stations.append(model.initial_station)
    connector(model, model.ground_contact_marker, m1,
              user_function=speed_function(model, len(model.state.stations) - 1,
                                           stiffness, damping, m1, node=model.nodes[driven]))


def build_couplers(model) -> None:
    """Train force at the two couplers, along the track tangent at each coupler."""
    coupler = model.vehicle.get("coupler")
    if not coupler or coupler["force"] == 0.0:
        return
    body = model.bodies["car_body"]
    dz = coupler["height"] - model.vehicle["car_body"]["cg_height"]
    for sign in (1.0, -1.0):
        m1 = marker(model, body, (sign * coupler["end_distance"], 0.0, dz))
        model.state.stations.append(model.initial_station + sign * coupler["end_distance"])
        connector(model, model.ground_contact_marker, m1, user_function=coupler_function(
            model, len(model.state.stations) - 1, sign * coupler["force"], m1))


def build_single_wheelset_guide(model) -> None:
    """Vertical axle load and the springs to a frame moving at the running speed."""
    sw = model.vehicle["single_wheelset"]
    load = (sw["axle_load"] - model.vehicle["wheelset"]["mass"]) * GRAVITY
    if load > 0.0:
        point = model.mbs.AddMarker(exu.itemInterface.MarkerBodyPosition(
            bodyNumber=model.bodies["ws1"], localPosition=[0.0, 0.0, 0.0]))
        model.mbs.AddLoad(LoadForceVector(markerNumber=point, loadVector=[0.0, 0.0, -load]))
    k_y, k_yaw = sw["lateral_stiffness"], sw["yaw_stiffness"]
    if k_y > 0.0 or k_yaw > 0.0:
        m1 = marker(model, model.bodies["ws1"], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
        connector(model, model.ground_contact_marker, m1,
                  user_function=guide_function(model, k_y, k_yaw))


def coupler_function(model, index: int, force: float, marker_number: int):
    """Constant ``force`` along the local track tangent (forward for the front coupler
    under traction), so its lateral component in the body follows the coupler angle."""
    return tangential_force_function(model, index, lambda t, s, speed_along: force,
                                     marker_number)


def speed_function(model, index: int, stiffness: float, damping: float, marker_number: int, *,
                   node: int | None = None):
    """The speed driver's connector user function (``node``: as
    :func:`tangential_force_function`)."""
    s0 = model.initial_station
    speed = model.speed

    def driver(t: float, s: float, speed_along: float) -> float:
        return -stiffness * (s - s0 - speed * t) - damping * (speed_along - speed)

    return tangential_force_function(model, index, driver, marker_number, node=node)


def tangential_force_function(model, index: int, magnitude, marker_number: int, *,
                              node: int | None = None):
    """Connector user function of a force along the track tangent at the marker's station.

    ``magnitude(t, s, speed_along)`` [N] gets the time, the station of the point and its
    velocity along the tangent (arithmetic only, so that it can be recorded); the station
    is remembered in ``state.stations[index]``. Symbolic element functions get the track
    from :class:`~vehicle_models.machine_code.element_functions.TangentialFeed`; the Python
    function below projects the point exactly at every call. ``node``: the node of the
    marker's body when the marker is at the body's reference point (the feed then reads the
    point from the PreStep's ODE2 coordinates,
    :meth:`~vehicle_models.machine_code.element_functions.TangentialFeed.locate`).
    """
    if model.solver.element_functions == "symbolic" and ESYM_OPS is not None:
        fed = PackedValues(f"tangential{index}_", FEED_SIZE)
        model.tangential_feed.add(marker_number, index, fed, model.state.stations[index],
                                  node=node)
        return element_function(model, lambda ops: tangential_law(model._g, magnitude, fed, ops))
    alignment = model.alignment
    stations = model.state.stations
    state_from_joint = model._state_from_joint
    to_joint = model._to_joint

    def tangential(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                   k, c, rotJ0, rotJ1, offset):
        p, v, _, _ = state_from_joint(displacement, rotation, velocity, angularVelocity)
        s = alignment.project(p[0], p[1], stations[index])
        stations[index] = s
        h = alignment.heading(s)
        tx, ty = math.cos(h), math.sin(h)
        f = magnitude(t, s, v[0] * tx + v[1] * ty)
        return to_joint((f * tx, f * ty, 0.0), (0.0, 0.0, 0.0))

    return tangential


def guide_function(model, lateral_stiffness: float, yaw_stiffness: float):
    """The single wheelset's guide: lateral and yaw springs to the track frame at the
    wheelset's station."""
    locator = model.locator
    state_from_joint = model._state_from_joint
    to_joint = model._to_joint
    guess = [model.initial_station]

    def guide(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
              stiffness, damping, rotJ0, rotJ1, offset):
        p, _, axle, _ = state_from_joint(displacement, rotation, velocity, angularVelocity)
        s = locator.station(p[0], p[1], guess[0])
        guess[0] = s
        origin, tangent, lateral, normal = locator.alignment.frame(s)
        y = sum((p[k] - origin[k]) * lateral[k] for k in range(3))
        yaw = math.atan2(-sum(axle[k] * tangent[k] for k in range(3)),
                         sum(axle[k] * lateral[k] for k in range(3)))
        f = -lateral_stiffness * y
        m = -yaw_stiffness * yaw
        return to_joint((f * lateral[0], f * lateral[1], f * lateral[2]),
                        (m * normal[0], m * normal[1], m * normal[2]))

    return guide
