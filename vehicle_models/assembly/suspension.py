"""The suspension of a :class:`~vehicle_models.assembly.model.VehicleModel`: the primary
(frame-wheelset) and secondary (body-frame) spring-dampers, their nonlinear elements (axlebox
stops, the secondary lateral bump stop, pretension and dry friction) and the connector user
functions of such elements (:func:`element_function`).

The steering links of radial wheelsets hang on the primary stage
(:func:`vehicle_models.assembly.steering_and_tilt.build_steering_link`); the outer body
supports the tilt lifts are kept in ``model.body_supports``.
"""

from __future__ import annotations

from contact.ops import FLOAT
from vehicle_models.assembly.bodies import connector, marker
from vehicle_models.assembly.steering_and_tilt import build_steering_link
from vehicle_models.errors import IncompatibleParameters
from vehicle_models.machine_code.element_functions import (axlebox_stop_law,
                                                           secondary_lateral_law)
from vehicle_models.machine_code.joint_frames import AXLE_TO_JOINT_Z
from vehicle_models.machine_code.symbolic_functions import ESYM_OPS, record_connector


def element_function(model, law):
    """The connector user function ``law(ops)``: recorded for C++ evaluation with
    ``solver.element_functions == "symbolic"`` (where ``exudyn.symbolic`` exists), else
    the Python function (:mod:`vehicle_models.machine_code.element_functions`)."""
    if model.solver.element_functions == "symbolic" and ESYM_OPS is not None:
        function, recorded = record_connector(model.mbs, law(ESYM_OPS))
        model.element_recordings.append(recorded)
        return function
    return law(FLOAT)


def stage(model, section: str) -> tuple[dict, tuple, tuple]:
    """A suspension section with its stiffness and damping triples; it must carry load."""
    stage = model.vehicle[section]
    if stage["stiffness"][2] <= 0.0:
        raise IncompatibleParameters(f"vehicle {model.vehicle['name']!r}: {section}.stiffness"
                                     " needs a positive vertical component [N/m]")
    return stage, tuple(stage["stiffness"]), tuple(stage["damping"])


def build_primary(model) -> None:
    """Per wheelset two axlebox spring-dampers to its frame, the axlebox stop where given, and
    the steering link of radial wheelsets."""
    veh = model.vehicle
    prim, (kx, ky, kz), (cx, cy, cz) = stage(model, "primary_suspension")
    if model.steering_mode != "standard":  # radial wheelsets need a soft longitudinal guide
        kx = veh["steering"]["longitudinal_stiffness"]
    d = prim["lateral_semi_spacing"]
    r0 = veh["wheelset"]["rolling_radius"]
    h_frame = veh["bogie_frame"]["cg_height"]
    # joint axes: x forward, y down, z lateral (axle) -- see AXLE_TO_JOINT_Z
    preload = model.layout.primary_load / kz
    stop = prim.get("lateral_stop")
    for name, x, ib in zip(model.wheelset_names, model.layout.wheelset_x,
                           model.layout.wheelset_bogie):
        frame = model.bodies[model.frame_names[ib]]
        dx = x - model.layout.bogie_x[ib]
        for side in (1.0, -1.0):
            m0 = marker(model, frame, (dx, side * d, r0 - h_frame), AXLE_TO_JOINT_Z)
            m1 = marker(model, model.bodies[name], (0.0, side * d, 0.0), AXLE_TO_JOINT_Z)
            connector(model, m0, m1, stiffness=(kx, kz, ky, 0, 0, 0),
                      damping=(cx, cz, cy, 0, 0, 0), offset=(0, preload, 0, 0, 0, 0))
        if stop is not None:
            m0 = marker(model, frame, (dx, 0.0, r0 - h_frame), AXLE_TO_JOINT_Z)
            m1 = marker(model, model.bodies[name], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
            connector(model, m0, m1, user_function=element_function(
                model, lambda ops: axlebox_stop_law(stop, ops)))
        if model.steering_mode != "standard":
            build_steering_link(model, name, frame, dx, r0 - h_frame)


def build_secondary(model) -> None:
    """Per bogie two body supports (kept in ``model.body_supports``), the traction rod,
    anti-roll bar and yaw damper, and the nonlinear lateral element where given."""
    veh = model.vehicle
    sec, (kx, ky, kz), (cx, cy, cz) = stage(model, "secondary_suspension")
    e = sec["lateral_semi_spacing"]
    h = sec["height"]
    h_body = veh["car_body"]["cg_height"]
    h_frame = veh["bogie_frame"]["cg_height"]
    preload = -model.layout.secondary_load / kz
    body = model.bodies["car_body"]
    nonlinear = (sec.get("lateral_bump_stop") is not None or sec["lateral_preload"] > 0.0
                 or sec["lateral_friction_force"] > 0.0)
    for name, xb in zip(model.frame_names, model.layout.bogie_x):
        frame = model.bodies[name]
        for side in (1.0, -1.0):
            m0 = marker(model, body, (xb, side * e, h - h_body))
            m1 = marker(model, frame, (0.0, side * e, h - h_frame))
            obj = connector(model, m0, m1, stiffness=(kx, ky, kz, 0, 0, 0),
                            damping=(cx, cy, cz, 0, 0, 0), offset=(0, 0, preload, 0, 0, 0))
            model.body_supports.append({"object": obj, "side": side, "offset": preload})
        m0 = marker(model, body, (xb, 0.0, h - h_body))
        m1 = marker(model, frame, (0.0, 0.0, h - h_frame))
        connector(model, m0, m1,
                  stiffness=(sec["traction_rod_stiffness"], 0, 0,
                             sec["anti_roll_stiffness"], 0, sec["yaw_stiffness"]),
                  damping=(0, 0, 0, 0, 0, sec["yaw_damping"]))
        if nonlinear:
            m0 = marker(model, body, (xb, 0.0, h - h_body))
            m1 = marker(model, frame, (0.0, 0.0, h - h_frame))
            connector(model, m0, m1, user_function=element_function(
                model, lambda ops: secondary_lateral_law(sec, ops)))
