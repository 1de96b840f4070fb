"""The initial state of a model other than the centred one, as data: each body's pose and
velocities (:class:`BodyState`) and the controllers' states (:class:`InitialState`). A
:class:`~vehicle_models.assembly.model.VehicleModel` starts from one;
:func:`vehicle_models.run.initial_state.settled_state` computes it by a settling run."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class BodyState:
    """Pose and velocities of one body in global axes (body axes as in ``VehicleModel``)."""

    position: tuple
    rotation: np.ndarray  # 3x3, body axes (x forward, y left / axle, z up) to global
    velocity: tuple
    angular_velocity: tuple


@dataclass
class InitialState:
    """Initial state of a :class:`~vehicle_models.VehicleModel` other than the centred one.

    Attributes
    ----------
    bodies : dict of str to BodyState
        By body name (``car_body``, ``bogie1``, ``ws1``, ``track1``, ...).
    steering_commands : dict of str to float
        Set point [rad] of each wheelset's steering linkage (``steering_links``).
    tilt_controller : TiltController or None
        The tilt controller in its settled state (time of its last call forgotten).
    info : dict
        How the state was obtained (for ``summary.json``; machine-independent).
    wall_time_s : float
        Wall time [s] it took.
    """

    bodies: dict = field(default_factory=dict)
    steering_commands: dict = field(default_factory=dict)
    tilt_controller: object = None
    info: dict = field(default_factory=dict)
    wall_time_s: float = 0.0
