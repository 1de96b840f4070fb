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

The class holds the model's data and its public face; the work is done by the parts of this
package, each a set of functions taking the model: :mod:`.bodies` (the rigid bodies, markers
and connectors), :mod:`.suspension` (primary and secondary stages and their nonlinear
elements), :mod:`.steering_and_tilt` (the control laws), :mod:`.ground_forces` (contacts,
speed driver, couplers, single-wheelset guide), :mod:`.pre_step` (the PreStep function),
:mod:`.solve` (settings, step schedule, solving) and :mod:`.sensors` (the recorded data).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

import exudyn as exu

from track import Alignment, RailIrregularities
from vehicle_models.assembly import (bodies, ground_forces, pre_step, sensors, solve,
                                     steering_and_tilt, suspension)
from vehicle_models.assembly.sensors import on_sampling_grid
from vehicle_models.assembly.solve import exudyn_console_off
from vehicle_models.assembly.state import InitialState
from vehicle_models.assembly.track_windows import TrackWindows
from vehicle_models.contact_kinds import contact_kind
from vehicle_models.control.steering_linkage import SteeringUpdate
from vehicle_models.errors import IncompatibleParameters
from vehicle_models.machine_code.element_functions import TangentialFeed
from vehicle_models.machine_code.joint_frames import AXLE_TO_JOINT_Z, joint_load, joint_state
from vehicle_models.machine_code.step_feed import step_feed
from vehicle_models.settings.solver import SolverSettings
from vehicle_models.vehicle.layout import Layout, vehicle_layout
from vehicle_models.vehicle.wheel_rail import (TrackLocator, contact_parameters,
                                               track_support_parameters)

__all__ = ["GAUGE_TOLERANCE", "MAX_HEADING_RANGE", "RunState", "VehicleModel",
           "exudyn_console_off", "on_sampling_grid", "step_feed"]

#: Largest heading change along a track that the contact joint frames accept [rad].
MAX_HEADING_RANGE = math.radians(150.0)

#: Largest mismatch between a wheelset's design rail-centre distance and the track's [m].
GAUGE_TOLERANCE = 0.01


@dataclass
class RunState:
    """Mutable state shared by the user functions of one model."""

    stations: list = field(default_factory=list)
    status: str = "ok"
    stop_time: float | None = None
    cause: str = ""
    next_progress: float = 0.0
    tilt_history: list = field(default_factory=list)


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
        quasi-static state of :func:`vehicle_models.run.initial_state.settled_state`; None (the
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
        #: the bodies' rotation coordinates (:func:`.bodies.rotation_coordinates`)
        self.rotation_coordinates = bodies.rotation_coordinates(solver, vehicle, h_min, h_max)
        self.state = RunState()
        self.SC = exu.SystemContainer()
        self.mbs = self.SC.AddSystem()
        self.nodes: dict[str, int] = {}
        self.bodies: dict[str, int] = {}
        self.sensors: dict[tuple[str, str], int] = {}
        self.steering_links: dict[str, dict] = {}
        self.body_supports: list[dict] = []
        #: Rotation from the frame of the Exudyn body to the model's body axes, for bodies
        #: whose Exudyn frame differs (wheelsets on Tait-Bryan angles, see :func:`.bodies.add_body`).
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
        #: the PreStep's machine-code feed (:func:`vehicle_models.machine_code.step_feed.step_feed`;
        #: None
        #: until the first step, False when the Python path runs)
        self._step_feed = None
        #: the stretches ``(start, end, step)`` [s] of the last :meth:`solve`
        self.step_schedule: tuple = ()
        #: the first instant [s] the last :meth:`solve` recorded off the sampling grid because
        #: Exudyn reduced its step there (None: it did not; ``solve.check_record``)
        self.reduced_step_at: float | None = None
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

    # ------------------------------------------------------------------ names and modes
    @property
    def wheelset_names(self) -> list[str]:
        """Names of the wheelsets, front first: ``ws1``, ``ws2``, ..."""
        return [f"ws{i + 1}" for i in range(len(self.layout.wheelset_x))]

    @property
    def frame_names(self) -> list[str]:
        """Names of the bogie frames, front first: ``bogie1``, ..."""
        return [f"bogie{i + 1}" for i in range(len(self.layout.bogie_x))]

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

    @property
    def pre_step_code(self) -> str:
        """How the PreStep fed the last run: ``"numba"`` (one machine-code call per step,
        :mod:`vehicle_models.machine_code.step_feed`) or ``"python"``."""
        return "numba" if self._step_feed else "python"

    # ------------------------------------------------------------------ building
    def _build(self) -> None:
        """Every item of the Exudyn system, in this order (it fixes the coordinates' order),
        then ``mbs.Assemble`` and the wheelset nodes' ODE2 indices and reference positions."""
        mbs = self.mbs
        contact_sink, under, sink = bodies.static_sinks(self)
        bodies.add_ground(self)
        # the wheelsets' stations first: slots 0 .. n - 1 are the contacts', the tangential
        # elements (couplers, speed driver) append theirs
        self.state.stations = [self.initial_station + x for x in self.layout.wheelset_x]
        bodies.add_wheelsets(self, contact_sink, under)
        if self.vehicle.get("layout", "vehicle") == "single_wheelset":
            ground_forces.build_single_wheelset_guide(self)
            driven = "ws1"
        else:
            bodies.add_car_body_and_frames(self, sink)
            suspension.build_primary(self)
            suspension.build_secondary(self)
            steering_and_tilt.build_tilt(self)
            ground_forces.build_couplers(self)
            driven = "car_body"
        ground_forces.build_contacts(self)
        ground_forces.build_speed_control(self, driven)
        sensors.build_sensors(self)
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

    def _marker(self, body: int, position, rotation=None) -> int:
        """Rigid marker at ``position`` [m] with joint axes ``rotation`` in the body's axes
        (:func:`.bodies.marker`)."""
        return bodies.marker(self, body, position, rotation)

    def _connector(self, m0: int, m1: int, *, stiffness=(0,) * 6, damping=(0,) * 6,
                   offset=(0,) * 6, user_function=None) -> int:
        """A rigid-body spring-damper between two markers (:func:`.bodies.connector`)."""
        return bodies.connector(self, m0, m1, stiffness=stiffness, damping=damping,
                                offset=offset, user_function=user_function)

    def node_rotation(self, name: str) -> np.ndarray:
        """Current rotation matrix (body axes to global, 3x3) of body ``name``."""
        return bodies.node_rotation(self, name)

    def _contact_function(self, index: int):
        """Connector user function of wheelset ``index``'s rail contact: the contact kind's
        (:mod:`vehicle_models.contact_kinds`)."""
        return self.contact_kind.connector(index)

    def _speed_function(self, index: int, stiffness: float, damping: float, marker: int, *,
                        node: int | None = None):
        """The speed driver's connector user function (:func:`.ground_forces.speed_function`)."""
        return ground_forces.speed_function(self, index, stiffness, damping, marker, node=node)

    # ------------------------------------------------------------------ joint frames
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

    # ------------------------------------------------------------------ every time step
    #: Exudyn's PreStep function (:func:`.pre_step.pre_step`), bound as a method, not
    #: wrapped: the hot path costs one method call per step.
    _pre_step = pre_step.pre_step

    def _plan_step_feed(self):
        """The PreStep's machine-code feed, planned at the first step: ``step_feed(self)``
        (looked up in this module, where tests replace it), False where it does not cover
        the case."""
        return step_feed(self) or False

    def _update_steering(self, t: float) -> None:
        """The steering links' set points at ``t`` [s]
        (:func:`.steering_and_tilt.update_steering`)."""
        steering_and_tilt.update_steering(self, t)

    def lateral_limit(self) -> float:
        """Lateral offset of a wheelset from the centreline [m] beyond which the run stops as
        derailed (:func:`.pre_step.lateral_limit`)."""
        return pre_step.lateral_limit(self)

    # ------------------------------------------------------------------ solving
    def simulation_settings(self, duration: float) -> exu.SimulationSettings:
        """Exudyn settings for a run of ``duration`` seconds at the current step
        :attr:`step_s` (:func:`.solve.simulation_settings`)."""
        return solve.simulation_settings(self, duration)

    def step_schedule_for(self, duration: float) -> tuple:
        """The stretches ``(start, end, step)`` [s] of a run of ``duration`` seconds
        (:func:`.solve.step_schedule_for`)."""
        return solve.step_schedule_for(self, duration)

    def solve(self, duration: float) -> None:
        """Integrate for ``duration`` seconds (stretch by stretch with
        ``solver.coarse_step_s``); sets ``state.status`` (``ok``, ``derailed``, ``diverged``,
        ``error``) instead of raising when the solver fails (:func:`.solve.solve`)."""
        solve.solve(self, duration)

    def _solve_stretch(self, ss: exu.SimulationSettings, *, keep_state: bool) -> bool:
        """One Exudyn solve; False (and ``state`` set) when it fails
        (:func:`.solve.solve_stretch`)."""
        return solve.solve_stretch(self, ss, keep_state=keep_state)

    def recorded_span(self) -> tuple[float, int]:
        """The last recorded instant [s] of the last :meth:`solve` and its number of samples
        [-], the same for every sensor (:func:`.solve.recorded_span`)."""
        return solve.recorded_span(self)

    def sensor_data(self, name: str, kind: str) -> np.ndarray:
        """Recorded samples of a node quantity: array (n, 1 + components), first column t
        (:func:`.sensors.sensor_data`)."""
        return sensors.sensor_data(self, name, kind)
