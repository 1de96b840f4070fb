"""The node sensors of a :class:`~vehicle_models.assembly.model.VehicleModel` and their
recorded data: every body's position, velocity, rotation, angular velocity and acceleration,
read back on the sampling grid (:func:`on_sampling_grid`) in the model's body axes."""

from __future__ import annotations

import numpy as np

import exudyn as exu
from exudyn.itemInterface import SensorNode

from vehicle_models.settings.step_schedule import GRID_TOLERANCE

#: The sensors of every node: kind -> Exudyn output variable.
SENSOR_KINDS = {
    "position": exu.OutputVariableType.Position,
    "velocity": exu.OutputVariableType.Velocity,
    "rotation": exu.OutputVariableType.RotationMatrix,
    "angular_velocity": exu.OutputVariableType.AngularVelocity,
    "acceleration": exu.OutputVariableType.Acceleration,
}


def on_sampling_grid(data: np.ndarray, period: float, *, schedule=None) -> np.ndarray:
    """The recorded rows of sensor ``data`` (time in column 0 [s]), each instant once, less
    the extra sample a run in stretches (:meth:`VehicleModel.solve`) records by design: the
    first step of every stretch after the first, when that is off the sampling grid of
    ``period`` [s]. ``schedule``: the run's stretches ``(start, end, step)`` [s].

    Every other row stays: the multiples of ``period``, the run's end when it is off the grid
    (:func:`~vehicle_models.settings.step_schedule.run_to_end`), and the rows Exudyn wrote off
    the grid after it reduced its step (:func:`vehicle_models.assembly.solve.
    first_reduced_step`: a record with such rows is complete but not equidistant, and says
    so).
    """
    t = data[:, 0]
    if not len(t):
        return data
    ticks = t / period
    keep = np.ones(len(t), dtype=bool)
    keep[1:] = np.diff(t) > GRID_TOLERANCE * period  # each instant once
    off = np.abs(ticks - np.round(ticks)) >= GRID_TOLERANCE
    stretches = tuple(schedule or ())
    for start, _, step in stretches[1:]:
        keep &= ~(off & (np.abs(t - (start + step)) <= GRID_TOLERANCE * period))
    if stretches and abs(t[-1] - stretches[-1][1]) <= GRID_TOLERANCE * period:
        keep[-1] = True  # the run's end, also a one-step tail's first step
    return data[keep]


def build_sensors(model) -> None:
    """A sensor of every kind (:data:`SENSOR_KINDS`) on every node, in ``model.sensors``."""
    for name, node in model.nodes.items():
        for kind, ovt in SENSOR_KINDS.items():
            model.sensors[(name, kind)] = model.mbs.AddSensor(SensorNode(
                nodeNumber=node, outputVariableType=ovt, storeInternal=True,
                writeToFile=False))


def sensor_data(model, name: str, kind: str) -> np.ndarray:
    """Recorded samples of a node quantity: array (n, 1 + components), first column t
    (rotation matrices row-major, of the body axes of
    :func:`~vehicle_models.assembly.bodies.add_body`)."""
    data = np.asarray(model.mbs.GetSensorStoredData(model.sensors[(name, kind)]))
    if data.ndim != 2 or not len(data):  # the solver failed before its first sample
        data = np.zeros((0, 10 if kind == "rotation" else 4))
    elif len(model.step_schedule) > 1:  # stretches: each solve also samples its first step
        data = on_sampling_grid(data, model.solver.output_step_s,
                                schedule=model.step_schedule)
    frame = model.body_frames.get(model.bodies.get(name, -1))
    if kind == "rotation" and frame is not None:
        rot = data[:, 1:].reshape(-1, 3, 3) @ frame.T
        data = np.column_stack([data[:, 0], rot.reshape(-1, 9)])
    return data
