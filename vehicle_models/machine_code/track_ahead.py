"""The track one time step ahead of the wheelsets and markers, for the PreStep feed.

The compiled contact connectors (:mod:`vehicle_models.machine_code.compiled_contact`, the profile
contact) and the tangential forces
(:class:`vehicle_models.machine_code.element_functions.TangentialFeed`) get the track frame at the
station of their point's position predicted at the end of the step, fed once per step.
:class:`TrackAhead` evaluates it for all those points in one call of
:func:`track.alignment_tables.predicted_frames` (the PreStep's :meth:`TrackAhead.grouped_rows`: the
wheelsets and the tangential elements): as machine code
(:func:`vehicle_models.machine_code.native_code.native_module`, ``SolverSettings.machine_code``, the
default) or the same function in Python. On the reference case (4 wheelsets and the speed driver, 5
ms steps) this replaced about 19 evaluations of the alignment per step in Python (two projections'
Newton iterations, the frame, its rates and the derailment check's frame per point) by one call.
"""

from __future__ import annotations

import numpy as np

from track import alignment_tables
from track.alignment_tables import CURRENT_STATION, ROW_SIZE
from vehicle_models.machine_code.native_code import native_module

#: The functions of :mod:`track.alignment_tables` compiled together.
KERNELS = ("segment", "centre_point", "state", "frame_values", "rate_values", "project",
           "predicted_frames", "path_stations", "frames_at")


def alignment_kernels(*, machine_code: bool = True):
    """:mod:`track.alignment_tables` with :data:`KERNELS` as machine code
    (:func:`vehicle_models.machine_code.native_code.native_module`; its ``machine_code`` attribute
    is then True), or the module itself (``machine_code`` False, numba missing or switched off)."""
    return native_module(alignment_tables, KERNELS) if machine_code else alignment_tables


class TrackAhead:
    """The track ahead of moving points on one alignment (see the module docstring).

    Parameters
    ----------
    alignment : track.Alignment
        The track's alignment.
    step : float
        Time step [s].
    machine_code : bool
        Run :func:`track.alignment_tables.predicted_frames` as machine code (falls back to
        Python when numba is missing or switched off).
    """

    def __init__(self, alignment, step: float, *, machine_code: bool = True) -> None:
        self.alignment = alignment
        self.step = float(step)
        kernels = alignment_kernels(machine_code=machine_code)
        self.compiled = bool(getattr(kernels, "machine_code", False))
        self._kernel = kernels.predicted_frames
        self._tables = alignment.tables(arrays=self.compiled)

    def rows(self, points: list, stations: list) -> list:
        """For each point (``[x, y, z, v_x, v_y, v_z]`` [m, m/s] at the start of the step)
        and its current station [m], a row of :data:`track.alignment_tables.ROW_SIZE` floats
        (see :func:`track.alignment_tables.predicted_frames`): the frame and its rates at the
        predicted station, the predicted and current stations and the lateral offset.

        Raises
        ------
        RuntimeError
            If the projection of a point does not converge (as :meth:`track.Alignment.
            project`).
        """
        if self.compiled:
            out = np.empty((len(points), ROW_SIZE))
            self._kernel(self._tables, np.array(points, dtype=float),
                         self.step, np.array(stations, dtype=float), out)
            rows = out.tolist()
        else:
            rows = [[0.0] * ROW_SIZE for _ in points]
            self._kernel(self._tables, points, self.step, stations, rows)
        for row, point, station in zip(rows, points, stations):
            if row[CURRENT_STATION] != row[CURRENT_STATION]:
                raise projection_error(point, station)
        return rows

    def grouped_rows(self, groups: list) -> list:
        """:meth:`rows` of several groups ``(points, stations)`` in one call (the PreStep:
        the wheelsets and the tangential elements): per group the list of its rows, the same
        floats as one call per group (:func:`track.alignment_tables.predicted_frames` treats
        each point on its own)."""
        points, stations, ends = [], [], []
        for group_points, group_stations in groups:
            points += group_points
            stations += group_stations
            ends.append(len(points))
        rows = self.rows(points, stations) if points else []
        return [rows[start:end] for start, end in zip([0, *ends[:-1]], ends)]


def projection_error(point, station: float) -> RuntimeError:
    """The error of a projection of ``point`` (x, y, ... [m]) from ``station`` [m] that did
    not converge (as :meth:`track.Alignment.project`)."""
    return RuntimeError(f"Alignment.project did not converge for point ({point[0]}, "
                        f"{point[1]}) from station {station}")


def track_ahead(model) -> TrackAhead:
    """The model's :class:`TrackAhead` (created on first use, one per model)."""
    ahead = model.__dict__.get("track_ahead")
    if ahead is None:
        ahead = model.__dict__["track_ahead"] = TrackAhead(
            model.alignment, model.step_s, machine_code=model.solver.machine_code)
    return ahead


__all__ = ["KERNELS", "TrackAhead", "alignment_kernels", "projection_error", "track_ahead"]
