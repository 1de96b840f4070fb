"""Builds the Exudyn multibody model of a railway vehicle on curved, canted track.

Car body, bogie frames and wheelsets are Exudyn rigid bodies (Euler-parameter nodes) moving in
an inertial frame along the real track geometry. Suspensions are Exudyn rigid-body spring-damper
connectors: linear stiffness and damping in C++, nonlinear characteristics (bump stops,
pretension, dry friction, seed 000 eq. 11) in Python user functions. Each wheelset has one
connector to ground whose user function returns the rail forces of :mod:`contact.wheelset`;
connectors (not loads) are used so that Exudyn's numerical Jacobian contains the contact
stiffness and creep damping (see the project notes on Exudyn).

Running speed: a longitudinal spring-damper along the track tangent pulls the car body (or a
single wheelset) towards the station ``s0 + V t`` (a driver with natural frequency
``speed_control_frequency_hz`` for the whole vehicle mass). Wheelsets spin freely, driven by
their longitudinal creep forces.

Joint frames: wheelset-side markers are rotated so that the axle is the joint z axis, the last
Tait-Bryan angle, so that the unbounded spin angle never reaches the singular middle angle. The
ground marker of the contact connectors is also turned to the mid heading of the track, so the
middle angle stays at most half the track's total heading change.
"""

from __future__ import annotations

import contextlib
import copy
import math
import sys
import warnings
from dataclasses import dataclass, field

import numpy as np

import exudyn as exu
import exudyn.graphics as graphics
from exudyn.itemInterface import (LoadForceVector, MarkerBodyRigid,
                                  ObjectConnectorRigidBodySpringDamper, ObjectGenericODE2,
                                  SensorNode)
from exudyn.rigidBodyUtilities import RigidBodyInertia

from contact.ops import FLOAT
from track import Alignment, RailIrregularities
from vehicle_models.body_graphics import car_body_graphics, frame_graphics, wheelset_graphics
from vehicle_models.contact_kinds import contact_kind
from vehicle_models.joint_frames import AXLE_TO_JOINT_Z, joint_load, joint_state
from vehicle_models.layout import GRAVITY, Layout, vehicle_layout
from vehicle_models.pre_step_kernels import DERAILED, NOT_FINITE
from vehicle_models.solver_settings import (GRID_TOLERANCE, SolverSettings, alignment_kinks,
                                           on_grid, run_to_end, step_schedule)
from vehicle_models.steering_linkage import SteeringUpdate
from vehicle_models.step_feed import step_feed
from vehicle_models.initial_state import InitialState
from vehicle_models.element_functions import (FEED_SIZE, TangentialFeed, axlebox_stop_law,
                                              secondary_lateral_law, tangential_law)
from vehicle_models.symbolic_functions import ESYM_OPS, PackedValues, record_connector
from vehicle_models.tilt_control import TiltController
from vehicle_models.track_ahead import track_ahead
from vehicle_models.track_windows import TrackWindows
from vehicle_models.wheel_rail import (TrackLocator, contact_parameters,
                                      track_support_parameters)

#: Exudyn node types for the rotation coordinates a solver setting may choose.
NODE_TYPES = {"euler_parameters": exu.NodeType.RotationEulerParameters,
              "rotation_vector": exu.NodeType.RotationRotationVector,
              "tait_bryan": exu.NodeType.RotationRotationVector}  # wheelsets: see _add_body

#: Largest track heading [rad] (from the x axis) for wheelsets on Tait-Bryan angles: their
#: middle angle is minus the heading, singular at 90 deg (beyond, rotation vectors are used).
MAX_TAIT_BRYAN_HEADING = math.radians(80.0)

#: Largest heading change along a track that the contact joint frames accept [rad].
MAX_HEADING_RANGE = math.radians(150.0)

#: Newton's absolute tolerance with track windows (see SolverSettings) [N per coordinate].
WINDOW_ABSOLUTE_TOLERANCE = 1.0e-4

#: Newton's absolute tolerance on rigid ground (see SolverSettings) [N per coordinate]: a
#: vehicle at rest in its equilibrium (cylindrical wheels, conicity 0, on straight track) has
#: an initial residual of 2e-8 and a round-off floor of 3.5e-8, so Exudyn's 1e-10 and the
#: relative test both fail and the step size collapses (issue 14: 'diverged' at 0.09 s).
RIGID_ABSOLUTE_TOLERANCE = 1.0e-6

#: Modified Newton's contractivity (see SolverSettings.newton_jacobian_contractivity) [-]: on
#: rigid ground, and with track windows (Exudyn's default there).
RIGID_CONTRACTIVITY = 0.1
WINDOW_CONTRACTIVITY = 0.5

#: Largest mismatch between a wheelset's design rail-centre distance and the track's [m].
GAUGE_TOLERANCE = 0.01


def on_sampling_grid(data: np.ndarray, period: float, *, end: float | None = None
                     ) -> np.ndarray:
    """The rows of sensor ``data`` (time in column 0 [s]) at multiples of ``period`` [s], each
    instant once, and the row at the run's ``end`` [s] when that is off the grid: a run in
    stretches (:meth:`VehicleModel.solve`) also records the first step of every stretch,
    and its last stretch ends at ``end`` (:func:`~vehicle_models.solver_settings.run_to_end`).
    """
    t = data[:, 0]
    ticks = t / period
    keep = np.abs(ticks - np.round(ticks)) < GRID_TOLERANCE
    rows = np.flatnonzero(keep)  # each grid instant once (a stretch's end and the next start)
    keep[rows[1:]] = np.diff(np.round(ticks[rows])) > 0
    if end is not None and len(t) and not keep[-1] and abs(t[-1] - end) <= (
            GRID_TOLERANCE * period):
        keep[-1] = True
    return data[keep]


@contextlib.contextmanager
def exudyn_console_off():
    """Exudyn's own console output (warnings, ``DYNAMIC SOLVER FAILED``) switched off.

    The run's outcome is reported by ``state.status`` and ``state.cause`` instead, so a normal
    run prints only its status line. Exudyn 1.13.6 marks ``SetWriteToConsole`` deprecated
    (removal announced for 2029): its DeprecationWarning is silenced here.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        exu.SetWriteToConsole(False)
    try:
        yield
    finally:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            exu.SetWriteToConsole(True)


class IncompatibleParameters(ValueError):
    """A vehicle and a track (or options) that cannot be simulated together."""


@dataclass
class RunState:
    """Mutable state shared by the user functions of one model."""

    stations: list = field(default_factory=list)
    status: str = "ok"
    stop_time: float | None = None
    cause: str = ""
    next_progress: float = 0.0
    tilt_history: list = field(default_factory=list)


def _rz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _diag6(values) -> list:
    m = np.zeros((6, 6))
    for i, v in enumerate(values):
        m[i, i] = v
    return m.tolist()


class VehicleModel:
    """An assembled Exudyn model of a vehicle on a track at a running speed.

    Parameters
    ----------
    vehicle, track : dict
        Resolved parameter sets (:func:`studies.parameters.load_vehicle` / ``load_track``).
    speed : float
        Running speed [m/s].
    solver : SolverSettings
        Numerical settings.
    initial_lateral : float
        Initial lateral displacement of every wheelset from the track centreline [m].
    initial_station : float
        Station of the car-body centre (or the single wheelset) at t = 0 [m].
    initial_state : InitialState, optional
        Poses and velocities of the bodies, steering and tilt states at t = 0, e.g. the
        quasi-static state of :func:`vehicle_models.initial_state.settled_state`; None (the
        default): every body centred on the track at its station, moving at the running
        speed (``initial_lateral`` applies only then).
    contact_table : contact.contact_geometry.ContactTable, optional
        Contact geometry of the wheels' and rails' real profiles
        (``studies.contact_geometry.table_for``): the wheels then have the ``profile`` contact
        kind (:mod:`vehicle_models.contact_kinds.profile`); None (default): ``conical``.
    """

    def __init__(self, vehicle: dict, track: dict, *, speed: float, solver: SolverSettings,
                 initial_lateral: float = 0.0, initial_station: float = 0.0,
                 initial_state: InitialState | None = None, contact_table=None) -> None:
        if not speed > 0.0:
            raise IncompatibleParameters(f"speed: expected a positive number [m/s], got {speed!r}")
        gauge_v = vehicle["wheelset"]["rail_centre_distance"]
        gauge_t = track["rail_centre_distance"]
        if abs(gauge_v - gauge_t) > GAUGE_TOLERANCE:
            raise IncompatibleParameters(
                f"vehicle {vehicle['name']!r} is built for rail_centre_distance {gauge_v} m but "
                f"track {track['name']!r} has {gauge_t} m (use --set "
                f"track.rail_centre_distance={gauge_v} or another track)")
        self.vehicle = vehicle
        self.track = track
        self.speed = float(speed)
        self.solver = solver
        self.initial_lateral = float(initial_lateral)
        self.initial_station = float(initial_station)
        self.initial_state = initial_state
        self.layout: Layout = vehicle_layout(vehicle)
        self.alignment = Alignment(track["alignment"], track["rail_centre_distance"])
        self.irregularities = RailIrregularities(track.get("irregularities") or [])
        self.locator = TrackLocator(self.alignment, self.irregularities)
        self.contact = contact_parameters(vehicle, track,
                                          static_wheel_load=self.layout.static_wheel_load,
                                          onset_length=solver.contact_onset_m)
        #: contact geometry of real wheel and rail profiles (None: conical wheels)
        self.contact_table = contact_table
        h_min, h_max = self.alignment.heading_range()
        if h_max - h_min > MAX_HEADING_RANGE:
            raise IncompatibleParameters(
                f"track {track['name']!r}: heading changes by {math.degrees(h_max - h_min):.0f} "
                f"deg; at most {math.degrees(MAX_HEADING_RANGE):.0f} deg are supported")
        self.mid_heading = 0.5 * (h_min + h_max)
        #: Rotation coordinates of the bodies: the solver setting, except for a single
        #: wheelset on a track that turns, which gets Euler parameters. Measured: with
        #: rotation-vector (Lie group) nodes the free or sprung single wheelset on
        #: ``curve_R350_h150`` stops as diverged after 0.33 s (Newton stalls; Exudyn's
        #: numerical Jacobian of a connector user function misses its rotation dependence, and
        #: such a wheelset's yaw is held by the contact alone), while with Euler parameters it
        #: curves (14 s at 100 km/h: -8.16 mm, 28.8 kN flange force). Vehicles, whose
        #: wheelsets the suspension holds, are not affected.
        #: Tait-Bryan wheelsets only in a vehicle, whose suspension holds them: measured, a
        #: free single wheelset on Tait-Bryan angles stops as diverged after 0.29 s on straight
        #: track at 30 km/h (as on rotation vectors in a curve, above).
        self.rotation_coordinates = solver.rotation_coordinates
        if solver.rotation_coordinates == "tait_bryan" and (
                max(abs(h_min), abs(h_max)) > MAX_TAIT_BRYAN_HEADING
                or vehicle.get("layout", "vehicle") == "single_wheelset"):
            self.rotation_coordinates = "rotation_vector"
        if (vehicle.get("layout", "vehicle") == "single_wheelset" and h_max > h_min
                and self.rotation_coordinates == "rotation_vector"):
            self.rotation_coordinates = "euler_parameters"
        self.state = RunState()
        self.SC = exu.SystemContainer()
        self.mbs = self.SC.AddSystem()
        self.nodes: dict[str, int] = {}
        self.bodies: dict[str, int] = {}
        self.sensors: dict[tuple[str, str], int] = {}
        self.steering_links: dict[str, dict] = {}
        self.body_supports: list[dict] = []
        #: Rotation from the frame of the Exudyn body to the model's body axes, for bodies
        #: whose Exudyn frame differs (wheelsets on Tait-Bryan angles, see ``_add_body``).
        self.body_frames: dict[int, np.ndarray] = {}
        self.tilt_controller = None
        self._keep_alive: list = []
        self.tangential_feed = TangentialFeed(self.alignment)
        #: Exudyn's recordings of the symbolic element functions, in the order built (kept
        #: alive with the model; ``symbolic_functions.evaluate_recorded`` evaluates them).
        self.element_recordings: list[dict] = []
        #: ODE2 index of each wheelset node's first coordinate (set by ``mbs.Assemble``), in
        #: the order of :attr:`wheelset_names`
        self.position_indices: list[int] = []
        #: reference position [m] of each wheelset node: its centre is this plus
        #: ``q[i:i + 3]`` of the ODE2 coordinates
        self.position_references: list[list[float]] = []
        #: the PreStep's machine-code feed (:func:`vehicle_models.step_feed.step_feed`; None
        #: until the first step, False when the Python path runs)
        self._step_feed = None
        #: the stretches ``(start, end, step)`` [s] of the last :meth:`solve`
        self.step_schedule: tuple = ()
        #: the time step [s] being integrated: ``solver.step_s`` but in a stretch of another
        #: step (:meth:`solve`)
        self.step_s: float = solver.step_s
        #: time steps, Newton iterations and Jacobians of the last :meth:`solve`, summed over
        #: its stretches
        self.newton_statistics: dict[str, int] = {}
        #: the PreStep's steering set-point update (planned at the first step)
        self._steering_update: SteeringUpdate | None = None
        try:
            supports = track_support_parameters(track)
        except ValueError as err:
            raise IncompatibleParameters(str(err)) from None
        self.windows: TrackWindows | None = None if supports is None else TrackWindows(
            self, supports)
        #: the wheel-rail contact (:mod:`vehicle_models.contact_kinds`): ``profile`` with a
        #: contact table, else ``conical``
        self.contact_kind = contact_kind(self, contact_table)
        edge = getattr(self.contact_kind, "table_edge_m", None)
        if edge is not None and abs(self.initial_lateral) >= edge:
            raise IncompatibleParameters(
                f"initial_lateral_m {self.initial_lateral:g} m: expected less than the "
                f"contact table's {edge:g} m lateral shifts (the wheels would start beyond "
                f"the tabulated profile contact)")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            self._build()

    # ------------------------------------------------------------------ geometry helpers
    @property
    def wheelset_names(self) -> list[str]:
        """Names of the wheelsets, front first: ``ws1``, ``ws2``, ..."""
        return [f"ws{i + 1}" for i in range(len(self.layout.wheelset_x))]

    @property
    def frame_names(self) -> list[str]:
        """Names of the bogie frames, front first: ``bogie1``, ..."""
        return [f"bogie{i + 1}" for i in range(len(self.layout.bogie_x))]

    def _pose(self, x: float, height: float, lateral: float = 0.0, *, on_rails: bool = False):
        """Position, rotation matrix and track frame of a body at vehicle station x.

        A wheelset (``on_rails``) follows the rail irregularities at its station: centred
        between the shifted rails, lifted by their mean height and rolled by their difference,
        so that no wheel starts with a penetration error.
        """
        s = self.initial_station + x
        origin, t, l, u = self.alignment.frame(s)
        axes_l, axes_u = l, u
        if on_rails:
            lat_l, vert_l, lat_r, vert_r = self.irregularities.at(s)
            lateral += 0.5 * (lat_l + lat_r)
            height += 0.5 * (vert_l + vert_r)
            phi = (vert_l - vert_r) / (2.0 * self.contact.contact_half_distance)
            c, sn = math.cos(phi), math.sin(phi)
            # rolled about its own centre: centred between the rails (equal rolling radii)
            axes_l, axes_u = (tuple(c * l[k] + sn * u[k] for k in range(3)),
                              tuple(-sn * l[k] + c * u[k] for k in range(3)))
        pos = [origin[k] + height * u[k] + lateral * l[k] for k in range(3)]
        rot = np.array([t, axes_l, axes_u]).T
        l, u = axes_l, axes_u
        return s, pos, rot, t, l, u

    # ------------------------------------------------------------------ building
    def _add_body(self, name: str, mass: float, inertia, x: float, height: float, *,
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
        4 for a non-spinning wheelset). ``_marker`` and the rotation read-outs convert, so the
        rest of the model keeps the axes above.
        """
        given = self.initial_state.bodies.get(name) if self.initial_state else None
        if given is None:
            s, pos, rot, t, l, u = self._pose(x, height, lateral,
                                              on_rails=spin_radius is not None)
            v = self.speed
            yaw_rate = v * self.alignment.curvature(s)
            omega = [yaw_rate * u[k] for k in range(3)]
            if spin_radius is not None and spin:
                omega = [omega[k] + v / spin_radius * l[k] for k in range(3)]
            velocity = [v * t[k] for k in range(3)]
        else:
            pos, rot = list(given.position), np.asarray(given.rotation, dtype=float)
            velocity, omega = list(given.velocity), list(given.angular_velocity)
        node_type = NODE_TYPES[self.rotation_coordinates]
        frame = None
        inertia_tensor = np.diag(inertia)
        if spin_radius is not None and self.rotation_coordinates == "tait_bryan":
            node_type, frame = exu.NodeType.RotationRxyz, AXLE_TO_JOINT_Z
            rot = rot @ frame
            inertia_tensor = frame.T @ inertia_tensor @ frame
            shapes = [graphics.Move(shape, [0.0, 0.0, 0.0], frame.T) for shape in shapes or []]
        body = self.mbs.CreateRigidBody(
            inertia=RigidBodyInertia(mass=mass, inertiaTensor=inertia_tensor),
            referencePosition=pos, referenceRotationMatrix=rot,
            initialVelocity=velocity, initialAngularVelocity=omega,
            gravity=[0.0, 0.0, -GRAVITY], nodeType=node_type,
            graphicsDataList=shapes or [])
        self.bodies[name] = body
        self.nodes[name] = self.mbs.GetObject(body)["nodeNumber"]
        if frame is not None:
            self.body_frames[body] = frame
        return body

    def _marker(self, body: int, position, rotation=None) -> int:
        """Rigid marker at ``position`` [m] with joint axes ``rotation`` in the body's axes."""
        rot = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
        frame = self.body_frames.get(body)
        if frame is not None:  # to the Exudyn body's own frame
            position, rot = frame.T @ np.asarray(position, dtype=float), frame.T @ rot
        return self.mbs.AddMarker(MarkerBodyRigid(
            bodyNumber=body, localHT=exu.HT(rotation=rot, translation=list(position))))

    def node_rotation(self, name: str) -> np.ndarray:
        """Current rotation matrix (body axes to global, 3x3) of body ``name``."""
        rot = self.mbs.GetNodeOutput(self.nodes[name], exu.OutputVariableType.RotationMatrix)
        rot = np.asarray(rot, dtype=float).reshape(3, 3)
        frame = self.body_frames.get(self.bodies[name])
        return rot if frame is None else rot @ frame.T

    def _connector(self, m0: int, m1: int, *, stiffness=(0,) * 6, damping=(0,) * 6,
                   offset=(0,) * 6, user_function=None) -> int:
        kwargs = {}
        if user_function is not None:
            self._keep_alive.append(user_function)
            kwargs["springForceTorqueUserFunction"] = user_function
        return self.mbs.AddObject(ObjectConnectorRigidBodySpringDamper(
            markerNumbers=[m0, m1], stiffness=_diag6(stiffness), damping=_diag6(damping),
            offset=list(offset), useIntrinsicFormulation=False,
            **kwargs))

    def _build(self) -> None:
        mbs = self.mbs
        veh = self.vehicle
        ws = veh["wheelset"]
        r0 = ws["rolling_radius"]
        # static penetration of the wheels (the smooth contact onset adds half its length)
        vertical = (self.track["rail"]["vertical_stiffness"] if self.windows is None
                    else self.windows.supports.contact_stiffness)
        contact_sink = self.layout.static_wheel_load / vertical + 0.5 * self.solver.contact_onset_m
        rest = self.contact_kind.rest_height  # r0 for a cone
        under = [0.0] * len(self.layout.wheelset_x)
        if self.windows is not None:  # the supports under the wheels are compressed too
            under = [self.windows.static_deflection(i) for i in range(len(under))]
        sink = contact_sink + sum(under) / len(under) - (rest - r0)
        self.ground = mbs.CreateGround()
        ground_rot = _rz(self.mid_heading) @ AXLE_TO_JOINT_Z
        self.ground_contact_marker = self._marker(self.ground, (0.0, 0.0, 0.0), ground_rot)
        self._ground_rotation = ground_rot
        self._g = tuple(float(v) for v in ground_rot.flatten())  # row-major, for user functions

        # the wheelsets' stations first: slots 0 .. n - 1 are the contacts', the tangential
        # elements (couplers, speed driver) append theirs
        self.state.stations = [self.initial_station + x for x in self.layout.wheelset_x]
        explicit = self.contact.explicit_spin_inertia is not None
        for name, x, extra in zip(self.wheelset_names, self.layout.wheelset_x, under):
            self._add_body(name, ws["mass"], ws["inertia"], x, rest - contact_sink - extra,
                           lateral=self.initial_lateral, spin_radius=r0, spin=not explicit,
                           shapes=wheelset_graphics(veh, self.contact.contact_half_distance))
        if veh.get("layout", "vehicle") == "single_wheelset":
            self._build_single_wheelset_guide()
            driven = "ws1"
        else:
            body = veh["car_body"]
            self._add_body("car_body", body["mass"], body["inertia"], 0.0,
                           body["cg_height"] - sink, shapes=car_body_graphics(veh))
            frame = veh["bogie_frame"]
            for name, x in zip(self.frame_names, self.layout.bogie_x):
                self._add_body(name, frame["mass"], frame["inertia"], x,
                               frame["cg_height"] - sink, shapes=frame_graphics(veh))
            self._build_primary()
            self._build_secondary()
            self._build_tilt()
            self._build_couplers()
            driven = "car_body"
        self._build_contacts()
        self._build_speed_control(driven)
        self._build_sensors()
        mbs.SetPreStepUserFunction(self._pre_step)
        with exudyn_console_off():
            mbs.Assemble()
        self.position_indices = [mbs.GetNodeODE2Index(self.nodes[name])
                                  for name in self.wheelset_names]
        # reference positions of the wheelset nodes: the PreStep function adds them to the
        # current coordinates (Exudyn 1.13.6's GetODE2CoordinatesTotal corrupts the heap of
        # systems with more than 99 ODE2 coordinates, e.g. 4 bogies of 3 wheelsets: issue 14)
        reference = mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Reference)
        self.position_references = [reference[i:i + 3].tolist() for i in self.position_indices]
        self.tangential_feed.locate(mbs, reference)

    def _stage(self, section: str) -> tuple[dict, tuple, tuple]:
        """A suspension section with its stiffness and damping triples; it must carry load."""
        stage = self.vehicle[section]
        if stage["stiffness"][2] <= 0.0:
            raise IncompatibleParameters(f"vehicle {self.vehicle['name']!r}: {section}.stiffness"
                                         " needs a positive vertical component [N/m]")
        return stage, tuple(stage["stiffness"]), tuple(stage["damping"])

    @property
    def steering_mode(self) -> str:
        """``standard``, ``self_steering`` or ``forced``."""
        steering = self.vehicle.get("steering")
        return steering["mode"] if steering else "standard"

    @property
    def tilt_mode(self) -> str:
        """``none``, ``on_off`` or ``continuous``."""
        tilt = self.vehicle.get("tilt")
        return tilt["mode"] if tilt else "none"

    def _build_primary(self) -> None:
        veh = self.vehicle
        prim, (kx, ky, kz), (cx, cy, cz) = self._stage("primary_suspension")
        if self.steering_mode != "standard":  # radial wheelsets need a soft longitudinal guide
            kx = veh["steering"]["longitudinal_stiffness"]
        d = prim["lateral_semi_spacing"]
        r0 = veh["wheelset"]["rolling_radius"]
        h_frame = veh["bogie_frame"]["cg_height"]
        # joint axes: x forward, y down, z lateral (axle) -- see AXLE_TO_JOINT_Z
        preload = self.layout.primary_load / kz
        stop = prim.get("lateral_stop")
        for name, x, ib in zip(self.wheelset_names, self.layout.wheelset_x,
                               self.layout.wheelset_bogie):
            frame = self.bodies[self.frame_names[ib]]
            dx = x - self.layout.bogie_x[ib]
            for side in (1.0, -1.0):
                m0 = self._marker(frame, (dx, side * d, r0 - h_frame), AXLE_TO_JOINT_Z)
                m1 = self._marker(self.bodies[name], (0.0, side * d, 0.0), AXLE_TO_JOINT_Z)
                self._connector(m0, m1, stiffness=(kx, kz, ky, 0, 0, 0),
                                damping=(cx, cz, cy, 0, 0, 0), offset=(0, preload, 0, 0, 0, 0))
            if stop is not None:
                m0 = self._marker(frame, (dx, 0.0, r0 - h_frame), AXLE_TO_JOINT_Z)
                m1 = self._marker(self.bodies[name], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
                self._connector(m0, m1, user_function=self._element_function(
                    lambda ops: axlebox_stop_law(stop, ops)))
            if self.steering_mode != "standard":
                self._build_steering_link(name, frame, dx, r0 - h_frame)

    def _build_steering_link(self, wheelset: str, frame: int, dx: float, dz: float) -> None:
        """Yaw spring between a frame and a wheelset whose set point PreStep updates.

        Joint axes are those of the primary springs (x forward, y down, z axle), so the
        wheelset's yaw relative to the frame is minus the middle Tait-Bryan angle; the spring
        acts only on that angle (no rotational damping on a spinning body). ``self_steering``:
        the set point is minus the other wheelset's relative yaw, so the spring resists the
        sum of the two yaws (same-direction yaw) and leaves the radial, opposite yaw free.
        ``forced``: the set point is the lagged radial command (seed 000 SFIWS).
        """
        st = self.vehicle["steering"]
        k = st["coupling_stiffness"] if self.steering_mode == "self_steering" \
            else st["linkage_stiffness"]
        m0 = self._marker(frame, (dx, 0.0, dz), AXLE_TO_JOINT_Z)
        m1 = self._marker(self.bodies[wheelset], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
        command = (self.initial_state.steering_commands.get(wheelset, 0.0)
                   if self.initial_state else 0.0)
        obj = self._connector(m0, m1, stiffness=(0, 0, 0, 0, k, 0),
                              offset=(0, 0, 0, 0, -command, 0))
        self.steering_links[wheelset] = {"object": obj, "dx": dx, "command": command}

    def _build_secondary(self) -> None:
        veh = self.vehicle
        sec, (kx, ky, kz), (cx, cy, cz) = self._stage("secondary_suspension")
        e = sec["lateral_semi_spacing"]
        h = sec["height"]
        h_body = veh["car_body"]["cg_height"]
        h_frame = veh["bogie_frame"]["cg_height"]
        preload = -self.layout.secondary_load / kz
        body = self.bodies["car_body"]
        nonlinear = (sec.get("lateral_bump_stop") is not None or sec["lateral_preload"] > 0.0
                     or sec["lateral_friction_force"] > 0.0)
        for name, xb in zip(self.frame_names, self.layout.bogie_x):
            frame = self.bodies[name]
            for side in (1.0, -1.0):
                m0 = self._marker(body, (xb, side * e, h - h_body))
                m1 = self._marker(frame, (0.0, side * e, h - h_frame))
                obj = self._connector(m0, m1, stiffness=(kx, ky, kz, 0, 0, 0),
                                      damping=(cx, cy, cz, 0, 0, 0),
                                      offset=(0, 0, preload, 0, 0, 0))
                self.body_supports.append({"object": obj, "side": side, "offset": preload})
            m0 = self._marker(body, (xb, 0.0, h - h_body))
            m1 = self._marker(frame, (0.0, 0.0, h - h_frame))
            self._connector(m0, m1,
                            stiffness=(sec["traction_rod_stiffness"], 0, 0,
                                       sec["anti_roll_stiffness"], 0, sec["yaw_stiffness"]),
                            damping=(0, 0, 0, 0, 0, sec["yaw_damping"]))
            if nonlinear:
                m0 = self._marker(body, (xb, 0.0, h - h_body))
                m1 = self._marker(frame, (0.0, 0.0, h - h_frame))
                self._connector(m0, m1, user_function=self._element_function(
                    lambda ops: secondary_lateral_law(sec, ops)))

    def _build_tilt(self) -> None:
        """Forced tilt (seed 000 eq. 12-14): PreStep raises the outer body supports.

        The controller (:class:`vehicle_models.tilt_control.TiltController`) reads the lateral
        specific force in the track plane measured on the front bogie frame, times
        ``1 + roll_coefficient`` (the untilted body's floor acceleration, its suspension roll
        included), and returns the body tilt angle theta. Feed-forward on purpose: feeding back
        the body's own floor acceleration destabilised the body's lower-sway mode (measured:
        roll swinging by +-0.15 rad at 110 km/h on R = 350 m); PreStep lifts the outer supports by ``2 e sin(theta)`` (the body
        turns about the inner supports, seed eq. 14) by shifting the offsets of their vertical
        springs, so the tilt acts through the suspension.
        """
        if self.tilt_mode == "none":
            return
        tilt = self.vehicle["tilt"]
        if self.initial_state is not None and self.initial_state.tilt_controller is not None:
            self.tilt_controller = copy.deepcopy(self.initial_state.tilt_controller)
            self._apply_tilt(self.tilt_controller.angle_rad)
            return
        self.tilt_controller = TiltController(
            tilt["mode"], limit_mps2=tilt["limit_mps2"], max_angle_rad=tilt["max_angle_rad"],
            time_constant_s=tilt["time_constant_s"], rate_limit_rad_s=tilt["rate_limit_rad_s"],
            rail_centre_distance=self.track["rail_centre_distance"])

    def _build_couplers(self) -> None:
        """Train force at the two couplers, along the track tangent at each coupler."""
        coupler = self.vehicle.get("coupler")
        if not coupler or coupler["force"] == 0.0:
            return
        body = self.bodies["car_body"]
        dz = coupler["height"] - self.vehicle["car_body"]["cg_height"]
        for sign in (1.0, -1.0):
            m1 = self._marker(body, (sign * coupler["end_distance"], 0.0, dz))
            self.state.stations.append(self.initial_station + sign * coupler["end_distance"])
            self._connector(self.ground_contact_marker, m1, user_function=self._coupler_function(
                len(self.state.stations) - 1, sign * coupler["force"], m1))

    def _coupler_function(self, index: int, force: float, marker: int):
        """Constant ``force`` along the local track tangent (forward for the front coupler
        under traction), so its lateral component in the body follows the coupler angle."""
        return self._tangential_force_function(index, lambda t, s, speed_along: force, marker)

    def _element_function(self, law):
        """The connector user function ``law(ops)``: recorded for C++ evaluation with
        ``solver.element_functions == "symbolic"`` (where ``exudyn.symbolic`` exists), else
        the Python function (:mod:`vehicle_models.element_functions`)."""
        if self.solver.element_functions == "symbolic" and ESYM_OPS is not None:
            function, recorded = record_connector(self.mbs, law(ESYM_OPS))
            self.element_recordings.append(recorded)
            return function
        return law(FLOAT)

    def _tangential_force_function(self, index: int, magnitude, marker: int, *,
                                   node: int | None = None):
        """Connector user function of a force along the track tangent at the marker's station.

        ``magnitude(t, s, speed_along)`` [N] gets the time, the station of the point and its
        velocity along the tangent (arithmetic only, so that it can be recorded); the station
        is remembered in ``state.stations[index]``. Symbolic element functions get the track
        from :class:`~vehicle_models.element_functions.TangentialFeed`; the Python function
        below projects the point exactly at every call. ``node``: the node of the marker's
        body when the marker is at the body's reference point (the feed then reads the point
        from the PreStep's ODE2 coordinates,
        :meth:`~vehicle_models.element_functions.TangentialFeed.locate`).
        """
        if self.solver.element_functions == "symbolic" and ESYM_OPS is not None:
            fed = PackedValues(f"tangential{index}_", FEED_SIZE)
            self.tangential_feed.add(marker, index, fed, self.state.stations[index], node=node)
            return self._element_function(
                lambda ops: tangential_law(self._g, magnitude, fed, ops))
        alignment = self.alignment
        stations = self.state.stations
        state_from_joint = self._state_from_joint
        to_joint = self._to_joint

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

    def _update_steering(self, t: float) -> None:
        """The steering links' set points (:class:`vehicle_models.steering_linkage.
        SteeringUpdate`, planned at the first step)."""
        update = self._steering_update
        if update is None:
            update = self._steering_update = SteeringUpdate(self)
        update(t)

    def _update_tilt(self, t: float) -> None:
        frame = self.nodes[self.frame_names[0]]
        acc = self.mbs.GetNodeOutput(frame, exu.OutputVariableType.Acceleration)
        rot = self.mbs.GetNodeOutput(frame, exu.OutputVariableType.RotationMatrix)
        lateral_axis = (rot[1], rot[4], rot[7])
        track_plane = (acc[0] * lateral_axis[0] + acc[1] * lateral_axis[1]
                       + (acc[2] + GRAVITY) * lateral_axis[2])
        # feed-forward: the untilted body's floor acceleration from the bogie's measurement
        measured = track_plane * (1.0 + self.vehicle["tilt"]["roll_coefficient"])
        theta = self.tilt_controller.update(t, measured)
        self.state.tilt_history.append((t, theta))
        self._apply_tilt(theta)

    def _apply_tilt(self, theta: float) -> None:
        """Lift the outer body supports for the tilt angle ``theta`` [rad] (seed eq. 14)."""
        e = self.vehicle["secondary_suspension"]["lateral_semi_spacing"]
        lift = 2.0 * e * math.sin(abs(theta))
        outer = -1.0 if theta > 0.0 else 1.0  # positive theta: left curve, right side outer
        for support in self.body_supports:
            offset = [0.0] * 6
            offset[2] = support["offset"] - (lift if support["side"] == outer else 0.0)
            self.mbs.SetObjectParameter(support["object"], "offset", offset)

    def _build_single_wheelset_guide(self) -> None:
        """Vertical axle load and the springs to a frame moving at the running speed."""
        sw = self.vehicle["single_wheelset"]
        load = (sw["axle_load"] - self.vehicle["wheelset"]["mass"]) * GRAVITY
        if load > 0.0:
            marker = self.mbs.AddMarker(exu.itemInterface.MarkerBodyPosition(
                bodyNumber=self.bodies["ws1"], localPosition=[0.0, 0.0, 0.0]))
            self.mbs.AddLoad(LoadForceVector(markerNumber=marker, loadVector=[0.0, 0.0, -load]))
        k_y, k_yaw = sw["lateral_stiffness"], sw["yaw_stiffness"]
        if k_y > 0.0 or k_yaw > 0.0:
            m1 = self._marker(self.bodies["ws1"], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
            self._connector(self.ground_contact_marker, m1,
                            user_function=self._guide_function(k_y, k_yaw))

    def _build_contacts(self) -> None:
        """The wheel-rail contacts: one ``ObjectGenericODE2`` on all wheelset nodes when the
        contact kind offers it (``generalised``, :attr:`SolverSettings.contact_coupling`),
        else one connector per wheelset; sets :attr:`contact_coupling` to the one built."""
        self.contact_coupling = "connectors"
        if self.windows is not None:  # seed 001 track masses: each wheelset on its window
            self.windows.build()
            return
        generalised = getattr(self.contact_kind, "generalised", None)
        if generalised is not None and self.rotation_coordinates == "tait_bryan":
            nodes = [self.nodes[name] for name in self.wheelset_names]
            function = generalised(nodes)
            if function is not None:  # all wheelsets' contacts in one object
                self.contact_coupling = "generic"
                self._keep_alive.append(function)
                empty = np.zeros((0, 0))
                jacobian = getattr(function, "jacobian", None)
                extra = {} if jacobian is None else {"jacobianUserFunction": jacobian}
                self.mbs.AddObject(ObjectGenericODE2(
                    nodeNumbers=nodes, massMatrix=empty, stiffnessMatrix=empty,
                    dampingMatrix=empty, forceVector=np.zeros(0), forceUserFunction=function,
                    **extra))
                return
        for index, name in enumerate(self.wheelset_names):
            m1 = self._marker(self.bodies[name], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
            self._connector(self.ground_contact_marker, m1,
                            user_function=self._contact_function(index))

    def _build_speed_control(self, driven: str) -> None:
        mass = self.layout.total_mass if driven == "car_body" else self.vehicle["wheelset"]["mass"]
        omega = 2.0 * math.pi * self.solver.speed_control_frequency_hz
        stiffness = mass * omega * omega
        damping = 2.0 * self.solver.speed_control_damping_ratio * mass * omega
        m1 = self._marker(self.bodies[driven], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
        self.state.stations.append(self.initial_station)
        self._connector(self.ground_contact_marker, m1,
                        user_function=self._speed_function(len(self.state.stations) - 1,
                                                           stiffness, damping, m1,
                                                           node=self.nodes[driven]))

    def _build_sensors(self) -> None:
        kinds = {
            "position": exu.OutputVariableType.Position,
            "velocity": exu.OutputVariableType.Velocity,
            "rotation": exu.OutputVariableType.RotationMatrix,
            "angular_velocity": exu.OutputVariableType.AngularVelocity,
            "acceleration": exu.OutputVariableType.Acceleration,
        }
        for name, node in self.nodes.items():
            for kind, ovt in kinds.items():
                self.sensors[(name, kind)] = self.mbs.AddSensor(SensorNode(
                    nodeNumber=node, outputVariableType=ovt, storeInternal=True,
                    writeToFile=False))

    # ------------------------------------------------------------------ user functions
    def _state_from_joint(self, displacement, rotation, velocity, angular_velocity):
        """Global position, velocity, axle and angular velocity of a wheelset from the joint
        quantities of a connector whose marker 0 is ``ground_contact_marker``."""
        return joint_state(self._g, displacement, rotation, velocity, angular_velocity)

    def _to_joint(self, force, moment) -> list:
        """Connector return vector for a force and moment [global] acting ON marker 1."""
        return joint_load(self._g, force, moment)

    def contact_spin_angle(self, t: float, joint_angle: float) -> float:
        """Spin angle [rad] the contact law gets for the imbalance force.

        The body's own angle (``joint_angle``, the last Tait-Bryan angle of its contact joint,
        see :meth:`spin_angle`) for a spinning wheelset; for the non-spinning body of
        ``wheelset.gyroscopic`` ``explicit`` or ``none`` the nominal ``V t / r0`` of the
        prescribed spin (both start at zero).
        """
        if self.contact.explicit_spin_inertia is None:
            return joint_angle
        return self.speed * t / self.contact.rolling_radius

    @property
    def pre_step_code(self) -> str:
        """How the PreStep fed the last run: ``"numba"`` (one machine-code call per step,
        :mod:`vehicle_models.step_feed`) or ``"python"``."""
        return "numba" if self._step_feed else "python"

    def spin_angle(self, rotation) -> float:
        """Spin angle [rad] of a wheelset about its axle from its global rotation matrix.

        The same number the contact connector passes to :func:`wheelset_rail_forces`: the
        last Tait-Bryan angle (``rotation[2]``, about the joint z axis = the axle, see
        ``AXLE_TO_JOINT_Z``) of the body's marker frame relative to ``ground_contact_marker``;
        positive in the sense of forward rolling.
        """
        rel = self._ground_rotation.T @ np.asarray(rotation, dtype=float).reshape(3, 3) \
            @ AXLE_TO_JOINT_Z
        return math.atan2(-rel[0, 1], rel[0, 0])

    def _contact_function(self, index: int):
        """Connector user function of wheelset ``index``'s rail contact: the contact kind's
        (:mod:`vehicle_models.contact_kinds`)."""
        return self.contact_kind.connector(index)

    def _guide_function(self, lateral_stiffness: float, yaw_stiffness: float):
        locator = self.locator
        state_from_joint = self._state_from_joint
        to_joint = self._to_joint
        guess = [self.initial_station]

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

    def _speed_function(self, index: int, stiffness: float, damping: float, marker: int, *,
                        node: int | None = None):
        """The speed driver's connector user function (``node``: as
        :meth:`_tangential_force_function`)."""
        s0 = self.initial_station
        speed = self.speed

        def driver(t: float, s: float, speed_along: float) -> float:
            return -stiffness * (s - s0 - speed * t) - damping * (speed_along - speed)

        return self._tangential_force_function(index, driver, marker, node=node)

    def _pre_step(self, mbs, t: float) -> bool:
        """Exudyn's PreStep function: the steering and tilt set points, then from one read
        of the ODE2 coordinates (and, for fed functions, their rates) the wheelsets' and the
        tangential elements' points, the track ahead of them all in one
        :meth:`~vehicle_models.track_ahead.TrackAhead.grouped_rows` call fed to the contacts
        (:mod:`vehicle_models.contact_kinds`) and the tangential elements, and the
        divergence and derailment checks (False stops the run). Where it covers the case
        (:func:`vehicle_models.step_feed.step_feed`), all of that after the set points is
        one machine-code call with the same floats (:class:`~vehicle_models.step_feed.
        StepFeed`)."""
        state = self.state
        if self.steering_links:
            self._update_steering(t)
        if self.tilt_controller is not None:
            self._update_tilt(t)
        if self.windows is not None and self.windows.varying_mass:
            self.windows.update(mbs, t)
        if self.solver.progress and t >= state.next_progress:
            print(f"\r  simulated {t:7.2f} s", end="", file=sys.stderr, flush=True)
            state.next_progress = t + 1.0
        # all wheelset centres from one read of the coordinates (each GetNodeOutput allocates
        # an array, and Exudyn warns of allocations in every step from 10 per step on)
        current = mbs.systemData.GetODE2Coordinates()
        fast = self._step_feed
        if fast is None:  # the first step: machine code for the feed when it covers the case
            fast = self._step_feed = step_feed(self) or False
        if fast:
            code, index, value = fast.run(current, mbs.systemData.GetODE2Coordinates_t())
            if code == NOT_FINITE:
                return self._diverged(t, index)
            if code == DERAILED:
                return self._derailed(t, index, value)
            return True
        positions = []
        for i, ref in zip(self.position_indices, self.position_references):
            q = current[i:i + 3].tolist()  # floats, not numpy's (several times slower)
            p = [q[0] + ref[0], q[1] + ref[1], q[2] + ref[2]]
            if not math.isfinite(p[0] + p[1] + p[2]):  # a nan or inf stays in the sum
                return self._diverged(t, len(positions))
            positions.append(p)
        kind, tangential = self.contact_kind, self.tangential_feed
        fed = kind.fed
        rates = velocities = points = None
        if fed or tangential.elements:
            rates = mbs.systemData.GetODE2Coordinates_t()
        if tangential.elements:  # None: not finite (the wheelsets' check reports it)
            points = tangential.points(mbs, current, rates)
        # the track ahead of the wheelsets (compiled contacts) and of the tangential elements
        # in one call
        groups = []
        if fed:
            velocities = [rates[i:i + 3].tolist() for i in self.position_indices]
            if kind.ahead:
                groups.append(([[*p, *v] for p, v in zip(positions, velocities)],
                               state.stations[:len(positions)]))
        if points:
            groups.append((points, tangential.guesses(state.stations)))
        rows = track_ahead(self).grouped_rows(groups) if groups else []
        if points:
            tangential.feed(rows[-1], state.stations)
        offsets = None
        if fed:  # the track under each wheelset (and its axes) for this step
            offsets = kind.update(positions, velocities, rows=rows[0] if kind.ahead else None)
        if offsets is None:  # lateral offsets at the current stations
            offsets = []
            for index, p in enumerate(positions):
                origin, _, lateral, _ = self.alignment.frame(state.stations[index])
                offsets.append((p[0] - origin[0]) * lateral[0] + (p[1] - origin[1]) * lateral[1]
                               + (p[2] - origin[2]) * lateral[2])
        limit = self.lateral_limit()
        for index, y in enumerate(offsets):
            if abs(y) > limit:
                return self._derailed(t, index, y)
        return True

    def lateral_limit(self) -> float:
        """Lateral offset of a wheelset from the centreline [m] beyond which the run stops as
        derailed: the flange clearance plus ``solver.derailment_lateral_m``, or the edge of
        the profile contact's table where that is nearer (beyond it the table would be
        extrapolated: the flange has climbed past every tabulated shift)."""
        limit = self.contact.flange_clearance + self.solver.derailment_lateral_m
        edge = getattr(self.contact_kind, "table_edge_m", None)
        return limit if edge is None else min(limit, edge)

    def _diverged(self, t: float, index: int) -> bool:
        """PreStep: wheelset ``index``'s centre is not finite at ``t`` [s]; stops the run."""
        state = self.state
        state.status, state.stop_time = "diverged", t
        state.cause = f"{self.wheelset_names[index]}: not finite"
        return False

    def _derailed(self, t: float, index: int, y: float) -> bool:
        """PreStep: wheelset ``index``'s lateral offset ``y`` [m] exceeds the flange clearance
        and the derailment margin at ``t`` [s]; stops the run."""
        state = self.state
        state.status, state.stop_time = "derailed", t
        limit = self.contact.flange_clearance + self.solver.derailment_lateral_m
        beyond = (f"flange clearance + {self.solver.derailment_lateral_m * 1e3:.0f} mm"
                  if self.lateral_limit() == limit else
                  f"the contact table's {self.lateral_limit() * 1e3:.1f} mm (the flange has "
                  f"climbed past every tabulated shift)")
        state.cause = (f"{self.wheelset_names[index]} lateral displacement {y * 1e3:.1f} mm "
                       f"exceeds {beyond}")
        return False

    # ------------------------------------------------------------------ solving
    def simulation_settings(self, duration: float) -> exu.SimulationSettings:
        """Exudyn settings for a run of ``duration`` seconds at the current step
        :attr:`step_s`."""
        sol = self.solver
        ss = exu.SimulationSettings()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            ss.timeIntegration.endTime = duration
            ss.timeIntegration.numberOfSteps = max(1, int(round(duration / self.step_s)))
            ss.timeIntegration.verboseMode = 0
            ss.timeIntegration.newton.relativeTolerance = sol.newton_relative_tolerance
            contractivity = sol.newton_jacobian_contractivity
            if contractivity is None:
                contractivity = (WINDOW_CONTRACTIVITY if self.windows is not None
                                 else RIGID_CONTRACTIVITY)
            ss.timeIntegration.newton.modifiedNewtonContractivity = contractivity
            absolute = sol.newton_absolute_tolerance
            if absolute is None:
                absolute = (WINDOW_ABSOLUTE_TOLERANCE if self.windows is not None
                            else RIGID_ABSOLUTE_TOLERANCE)
            ss.timeIntegration.newton.absoluteTolerance = absolute
            ss.timeIntegration.generalizedAlpha.spectralRadius = (
                1.0 if sol.integrator == "trapezoidal" else sol.spectral_radius)
            ss.timeIntegration.generalizedAlpha.computeInitialAccelerations = True
            ss.solutionSettings.writeSolutionToFile = False
            ss.solutionSettings.sensorsWritePeriod = sol.output_step_s
            ss.displayComputationTime = False
            ss.displayStatistics = False
        return ss

    def step_schedule_for(self, duration: float) -> tuple:
        """The stretches ``(start, end, step)`` [s] of a run of ``duration`` seconds: one at
        ``solver.step_s`` without a ``coarse_step_s``, else
        :func:`vehicle_models.solver_settings.step_schedule` from the alignment's kinks,
        the body's start station and speed and the outermost wheelsets; either way with a
        short last stretch to an end off the sampling grid
        (:func:`vehicle_models.solver_settings.run_to_end`)."""
        sol = self.solver
        if sol.coarse_step_s is None:
            stretches = ((0.0, float(duration), sol.step_s),)
        else:
            x = self.layout.wheelset_x
            stretches = step_schedule(alignment_kinks(self.alignment.segments_table()),
                                      start_station_m=self.initial_station,
                                      speed_mps=self.speed, duration_s=float(duration),
                                      front_m=max(x), rear_m=min(x), step_s=sol.step_s,
                                      coarse_step_s=sol.coarse_step_s,
                                      period_s=sol.output_step_s)
        return run_to_end(stretches, duration_s=float(duration), period_s=sol.output_step_s)

    def _set_step(self, step: float) -> None:
        """Run the next stretch with ``step`` [s]: :attr:`step_s` and every PreStep feed that
        predicts the wheelsets' positions one step ahead."""
        self.step_s = step
        for holder in (self.__dict__.get("track_ahead"), self.contact_kind,
                       self.__dict__.get("compiled_contacts"),
                       self.__dict__.get("symbolic_contacts")):
            if holder is not None and hasattr(holder, "step"):
                holder.step = step
        if self._step_feed:
            self._step_feed.set_step(step)

    def solve(self, duration: float) -> None:
        """Integrate for ``duration`` seconds; sets ``state.status`` (``ok``, ``derailed``,
        ``diverged``) instead of raising when the solver fails.

        With ``solver.coarse_step_s`` the run is integrated stretch by stretch
        (:meth:`step_schedule_for`, kept in :attr:`step_schedule`): each stretch is one
        Exudyn solve that starts from the state the one before ended with, its sensors
        appended at the same sampling instants."""
        schedule = self.step_schedule = self.step_schedule_for(duration)
        self.newton_statistics = {"time_steps": 0, "iterations": 0, "jacobians": 0}
        fine = self.solver.step_s
        for number, (start, end, step) in enumerate(schedule):
            if step != self.step_s:
                self._set_step(step)
            ss = self.simulation_settings(end - start)
            last = number == len(schedule) - 1
            if number:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", DeprecationWarning)
                    ss.timeIntegration.startTime = start
                    ss.timeIntegration.endTime = end
                    ss.solutionSettings.sensorsAppendToFile = True
                    ss.solutionSettings.writeInitialValues = False
            solved = self._solve_stretch(ss, keep_state=not last)
            self._count_newton()
            if not solved or self.state.status != "ok":
                break
        if self.step_s != fine:
            self._set_step(fine)
        if self.solver.progress:
            print(file=sys.stderr)
        self._check_record(float(duration))

    def recorded_span(self) -> tuple[float, int]:
        """The last recorded instant [s] of the last :meth:`solve` and its number of samples
        [-] (0.0 and 0 before the first sample), the same for every sensor."""
        spans = {(float(d[-1, 0]) if len(d) else 0.0, len(d))
                 for d in (self.sensor_data(name, kind) for name, kind in self.sensors)}
        if len(spans) != 1:
            raise RuntimeError(f"sensors recorded different spans: {sorted(spans)}")
        return spans.pop()

    def _check_record(self, duration: float) -> None:
        """After :meth:`solve`: a run that says ``ok`` has recorded every sampling instant of
        ``[0, duration]`` and ``duration`` itself; otherwise its status becomes ``error``."""
        if self.state.status != "ok":
            return
        period = self.solver.output_step_s
        until, count = self.recorded_span()
        expected = math.floor(duration / period + GRID_TOLERANCE) + 1 + (
            0 if on_grid(duration, period) else 1)
        if abs(until - duration) > GRID_TOLERANCE * period or count != expected:
            self.state.status = "error"
            self.state.stop_time = until
            self.state.cause = (f"record incomplete: {count} samples to {until:.6g} s, expected "
                                f"{expected} to {duration:.6g} s")

    def _count_newton(self) -> None:
        """Add the last Exudyn solve's steps, Newton iterations and Jacobians to
        :attr:`newton_statistics`."""
        solver = self.mbs.sys.get("dynamicSolver")
        if solver is None:
            return
        it = solver.it
        stats = self.newton_statistics
        stats["time_steps"] += max(0, it.currentStepIndex - 1)
        stats["iterations"] += it.newtonStepsCount
        stats["jacobians"] += it.newtonJacobiCount

    def _solve_stretch(self, ss: exu.SimulationSettings, *, keep_state: bool) -> bool:
        """One Exudyn solve; False (and ``state`` set) when it fails. ``keep_state``: the
        final state becomes the system's initial state (the next stretch starts there)."""
        try:
            with exudyn_console_off():
                ok = self.mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha,
                                           updateInitialValues=keep_state)
        except Exception as err:  # Exudyn raises RuntimeError/ValueError on Newton failure
            ok = False
            if self.state.status == "ok":
                self.state.status = "diverged"
                self.state.stop_time = self.mbs.systemData.GetTime()
                self.state.cause = " ".join(str(err).split())[:200] or type(err).__name__
        if not ok and self.state.status == "ok":
            self.state.status = "diverged"
            self.state.stop_time = self.mbs.systemData.GetTime()
            self.state.cause = "solver did not converge"
        return ok

    def sensor_data(self, name: str, kind: str) -> np.ndarray:
        """Recorded samples of a node quantity: array (n, 1 + components), first column t
        (rotation matrices row-major, of the body axes of ``_add_body``)."""
        data = np.asarray(self.mbs.GetSensorStoredData(self.sensors[(name, kind)]))
        if data.ndim != 2 or not len(data):  # the solver failed before its first sample
            data = np.zeros((0, 10 if kind == "rotation" else 4))
        elif len(self.step_schedule) > 1:  # stretches: each solve also samples its first step
            data = on_sampling_grid(data, self.solver.output_step_s,
                                    end=self.step_schedule[-1][1])
        frame = self.body_frames.get(self.bodies.get(name, -1))
        if kind == "rotation" and frame is not None:
            rot = data[:, 1:].reshape(-1, 3, 3) @ frame.T
            data = np.column_stack([data[:, 0], rot.reshape(-1, 9)])
        return data
