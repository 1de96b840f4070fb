"""Track frames along a body's path, for all samples at once: the stations of its recorded
positions (:func:`project_along`) and the track frames there (:class:`FramesAlong`), by the
functions of :mod:`track.alignment_tables` the scalar methods of :class:`track.Alignment` run,
in one loop over the samples, as machine code by default
(:func:`vehicle_models.machine_code.track_ahead.alignment_kernels`). The time series of
:mod:`vehicle_models.run.recording` and the contact kinds' ``wheelset_columns`` build on them.
"""

from __future__ import annotations

import numpy as np

from track import alignment_tables as tables
from track.irregularities import SLOPE_STEP
from vehicle_models.machine_code.track_ahead import alignment_kernels

SIDES = ("left", "right")


def _rotations(model, name: str) -> np.ndarray:
    return model.sensor_data(name, "rotation")[:, 1:].reshape(-1, 3, 3)


def dot3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot products of arrays of 3-vectors (last axis), summed in the order
    ``a0 b0 + a1 b1 + a2 b2`` of the scalar code."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


class FramesAlong:
    """Track frames at many stations, as arrays (row ``k``: :meth:`TrackLocator.frame` of
    ``stations[k]``, :class:`contact.wheelset.TrackFrame`'s fields, the same floats).

    Attributes
    ----------
    origin, tangent, lateral, normal, d_lateral, d_normal : numpy.ndarray, shape (n, 3)
        [m], [-], [-], [-], [1/m], [1/m].
    irregularities, slopes : numpy.ndarray, shape (n, 4)
        Rail irregularities [m] and their slopes along the track [-], in the order of
        :meth:`track.RailIrregularities.at` (left lateral, left vertical, right lateral,
        right vertical; zeros with ``irregularities=False``).
    curvature, cant : numpy.ndarray, shape (n,)
        Curvature of the centreline [1/m] and signed cant [m] (as :meth:`track.Alignment.
        curvature`, ``cant``).

    The frames come from :func:`track.alignment_tables.frames_at` over all stations, as
    machine code unless ``machine_code`` is False (or numba is missing).
    """

    def __init__(self, locator, stations: np.ndarray, *, irregularities: bool = True,
                 machine_code: bool = True) -> None:
        stations = np.ascontiguousarray(stations, dtype=float)
        kernels = alignment_kernels(machine_code=machine_code)
        compiled = getattr(kernels, "machine_code", False)
        rows = np.empty((len(stations), tables.FRAMES_AT_SIZE))
        if compiled:
            kernels.frames_at(locator.alignment.tables(arrays=True), stations, rows)
        else:
            out = [[0.0] * tables.FRAMES_AT_SIZE for _ in stations]
            kernels.frames_at(locator.alignment.tables(), stations.tolist(), out)
            rows[:] = out
        self.origin, self.tangent = rows[:, 0:3], rows[:, 3:6]
        self.lateral, self.normal = rows[:, 6:9], rows[:, 9:12]
        self.d_lateral, self.d_normal = rows[:, 15:18], rows[:, 18:21]
        #: curvature [1/m] and cant [m] of the track at the stations
        self.curvature, self.cant = rows[:, tables.CURVATURE], rows[:, tables.CANT]
        self.irregularities, self.slopes = irregularities_along(
            locator.irregularities if irregularities else (), stations)

    def inputs(self) -> np.ndarray:
        """The fields as the columns of ``contact.wheelset.details_function``'s frame
        arguments (after the wheelset state): shape (n, 26)."""
        return np.column_stack((self.origin, self.tangent, self.lateral, self.normal,
                                self.d_lateral, self.d_normal, self.irregularities,
                                self.slopes))


_IRREGULARITY_KEYS = ("lateral_left", "vertical_left", "lateral_right", "vertical_right")


def irregularities_along(irregularities, stations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:meth:`track.RailIrregularities.at` and ``slopes`` at many stations [m], shape (n, 4)
    each (``sample``: the same floats; zeros without irregularities)."""
    n = len(stations)
    if not len(irregularities):
        return np.zeros((n, 4)), np.zeros((n, 4))

    def at(s):
        values = irregularities.sample(s)
        return np.column_stack([values[key] for key in _IRREGULARITY_KEYS])

    ahead, behind = at(stations + SLOPE_STEP), at(stations - SLOPE_STEP)
    return at(stations), (ahead - behind) * (0.5 / SLOPE_STEP)  # central differences


def project_along(alignment, x: np.ndarray, y: np.ndarray, first_guess: float, *,
                  machine_code: bool = True) -> np.ndarray:
    """Stations [m] of the horizontal points ``(x[k], y[k])`` [m] of a path: point ``k``
    projected (:meth:`track.Alignment.project`) from the station of point ``k - 1``, point 0
    from ``first_guess`` (:func:`track.alignment_tables.path_stations`, as machine code by
    default).

    Raises
    ------
    RuntimeError
        If a projection does not converge (as :meth:`track.Alignment.project`).
    """
    kernels = alignment_kernels(machine_code=machine_code)
    n = len(x)
    if getattr(kernels, "machine_code", False):
        stations = np.empty(n)
        done = kernels.path_stations(alignment.tables(arrays=True),
                                     np.ascontiguousarray(x, dtype=float),
                                     np.ascontiguousarray(y, dtype=float),
                                     float(first_guess), stations)
    else:
        out = [0.0] * n
        done = kernels.path_stations(alignment.tables(), np.asarray(x, dtype=float).tolist(),
                                     np.asarray(y, dtype=float).tolist(), float(first_guess),
                                     out)
        stations = np.array(out)
    if done < n:
        raise RuntimeError(f"Alignment.project did not converge for point ({x[done]}, "
                           f"{y[done]}) of a path")
    return stations


def _frames_along(model, name: str, *, irregularities: bool = True
                  ) -> tuple[np.ndarray, FramesAlong, np.ndarray]:
    """Stations, track frames (with the rail irregularities, or zeros in their place) and
    lateral displacements of a body over the samples."""
    pos = model.sensor_data(name, "position")[:, 1:]
    guess = model.alignment.project(pos[0, 0], pos[0, 1], 0.0) if len(pos) else 0.0
    machine_code = model.solver.machine_code
    stations = project_along(model.locator.alignment, pos[:, 0], pos[:, 1], guess,
                             machine_code=machine_code)
    frames = FramesAlong(model.locator, stations, irregularities=irregularities,
                         machine_code=machine_code)
    return stations, frames, dot3(pos - frames.origin, frames.lateral)


def outer_rail_value(curvature: float, left: float, right: float) -> float:
    """The value of the rail on the outside of a curve (curvature > 0: a left curve, the
    right rail), or the larger of the two on straight track."""
    return right if curvature > 0.0 else left if curvature < 0.0 else max(left, right)


def outer_rail_values(curvature: np.ndarray, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """:func:`outer_rail_value` over arrays of samples."""
    return np.where(curvature > 0.0, right,
                    np.where(curvature < 0.0, left, np.maximum(left, right)))
