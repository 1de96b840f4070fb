"""The control laws of a :class:`~vehicle_models.assembly.model.VehicleModel`: the steering
links of radial wheelsets (seed 000 section 5.2) and the forced body tilt (seed 000 eq.
12-14), built into the model and updated by its PreStep function
(:mod:`vehicle_models.assembly.pre_step`) through :func:`update_steering` and
:func:`update_tilt`."""

from __future__ import annotations

import copy
import math

import exudyn as exu

from vehicle_models.assembly.bodies import connector, marker
from vehicle_models.control.steering_linkage import SteeringUpdate
from vehicle_models.control.tilt_control import TiltController
from vehicle_models.machine_code.joint_frames import AXLE_TO_JOINT_Z
from vehicle_models.vehicle.layout import GRAVITY


def build_steering_link(model, wheelset: str, frame: int, dx: float, dz: float) -> None:
    """Yaw spring between a frame and a wheelset whose set point PreStep updates.

    Joint axes are those of the primary springs (x forward, y down, z axle), so the
    wheelset's yaw relative to the frame is minus the middle Tait-Bryan angle; the spring
    acts only on that angle (no rotational damping on a spinning body). ``self_steering``:
    the set point is minus the other wheelset's relative yaw, so the spring resists the
    sum of the two yaws (same-direction yaw) and leaves the radial, opposite yaw free.
    ``forced``: the set point is the lagged radial command (seed 000 SFIWS).
    """
    st = model.vehicle["steering"]
    k = st["coupling_stiffness"] if model.steering_mode == "self_steering" \
        else st["linkage_stiffness"]
    m0 = marker(model, frame, (dx, 0.0, dz), AXLE_TO_JOINT_Z)
    m1 = marker(model, model.bodies[wheelset], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
    command = (model.initial_state.steering_commands.get(wheelset, 0.0)
               if model.initial_state else 0.0)
    obj = connector(model, m0, m1, stiffness=(0, 0, 0, 0, k, 0),
                    offset=(0, 0, 0, 0, -command, 0))
    model.steering_links[wheelset] = {"object": obj, "dx": dx, "command": command}


def build_tilt(model) -> None:
    """Forced tilt (seed 000 eq. 12-14): PreStep raises the outer body supports.

    The controller (:class:`vehicle_models.control.tilt_control.TiltController`) reads the
    lateral specific force in the track plane measured on the front bogie frame, times
    ``1 + roll_coefficient`` (the untilted body's floor acceleration, its suspension roll
    included), and returns the body tilt angle theta. Feed-forward on purpose: feeding back
    the body's own floor acceleration destabilised the body's lower-sway mode (measured:
    roll swinging by +-0.15 rad at 110 km/h on R = 350 m); PreStep lifts the outer supports by
    ``2 e sin(theta)`` (the body turns about the inner supports, seed eq. 14) by shifting the
    offsets of their vertical springs, so the tilt acts through the suspension.
    """
    if model.tilt_mode == "none":
        return
    tilt = model.vehicle["tilt"]
    if model.initial_state is not None and model.initial_state.tilt_controller is not None:
        model.tilt_controller = copy.deepcopy(model.initial_state.tilt_controller)
        apply_tilt(model, model.tilt_controller.angle_rad)
        return
    model.tilt_controller = TiltController(
        tilt["mode"], limit_mps2=tilt["limit_mps2"], max_angle_rad=tilt["max_angle_rad"],
        time_constant_s=tilt["time_constant_s"], rate_limit_rad_s=tilt["rate_limit_rad_s"],
        rail_centre_distance=model.track["rail_centre_distance"])


def update_steering(model, t: float) -> None:
    """The steering links' set points (:class:`vehicle_models.control.steering_linkage.
    SteeringUpdate`, planned at the first step)."""
    update = model._steering_update
    if update is None:
        update = model._steering_update = SteeringUpdate(model)
    update(t)


def update_tilt(model, t: float) -> None:
    """The tilt controller's step at ``t`` [s] from the front frame's acceleration; the angle
    is recorded in ``state.tilt_history`` and applied (:func:`apply_tilt`)."""
    frame = model.nodes[model.frame_names[0]]
    acc = model.mbs.GetNodeOutput(frame, exu.OutputVariableType.Acceleration)
    rot = model.mbs.GetNodeOutput(frame, exu.OutputVariableType.RotationMatrix)
    lateral_axis = (rot[1], rot[4], rot[7])
    track_plane = (acc[0] * lateral_axis[0] + acc[1] * lateral_axis[1]
                   + (acc[2] + GRAVITY) * lateral_axis[2])
    # feed-forward: the untilted body's floor acceleration from the bogie's measurement
    measured = track_plane * (1.0 + model.vehicle["tilt"]["roll_coefficient"])
    theta = model.tilt_controller.update(t, measured)
    model.state.tilt_history.append((t, theta))
    apply_tilt(model, theta)


def apply_tilt(model, theta: float) -> None:
    """Lift the outer body supports for the tilt angle ``theta`` [rad] (seed eq. 14)."""
    e = model.vehicle["secondary_suspension"]["lateral_semi_spacing"]
    lift = 2.0 * e * math.sin(abs(theta))
    outer = -1.0 if theta > 0.0 else 1.0  # positive theta: left curve, right side outer
    for support in model.body_supports:
        offset = [0.0] * 6
        offset[2] = support["offset"] - (lift if support["side"] == outer else 0.0)
        model.mbs.SetObjectParameter(support["object"], "offset", offset)
