"""Turns the recorded node states of a solved model into a table of named time series.

Wheel-rail forces are evaluated again from the recorded wheelset states with the same contact
function the connectors used, so the table holds exactly the forces the integrator saw.

Every column is computed for all samples at once: the stations and track frames along each
body's path by :func:`project_along` and :class:`FramesAlong` (the functions of
:mod:`track.alignment_tables` the scalar methods of :class:`track.Alignment` run, in one loop
over the samples, as machine code by default), the contact law with details traced into one
float function and evaluated on all rows of an array of sample states at once
(:func:`contact.vectorised.row_function`: the traced statements on numpy arrays; the contact
kinds' ``wheelset_columns``).

Column names and units (i counts wheelsets and bogies from the front, side is left/right):

========================  ======  ===========================================================
``t``                     s       time
``s``                     m       station of the car-body centre (single wheelset: wheelset)
``speed``                 m/s     speed of that body along the track tangent
``track.curvature``       1/m     curvature at ``s`` (positive: curve to the left)
``track.cant``            m       cant at ``s`` (positive: right rail higher)
``body.y``                m       car-body lateral displacement from the centreline (left +)
``body.roll``             rad     car-body roll relative to the track plane (left side up +)
``body.a_lat``            m/s2    lateral acceleration in the car-body floor plane (specific
                                  force along the body's lateral axis, positive left)
``bogie{i}.y``            m       bogie-frame lateral displacement
``bogie{i}.yaw``          rad     bogie-frame yaw relative to the track tangent
``ws{i}.y``               m       wheelset lateral displacement (left +)
``ws{i}.yaw``             rad     wheelset yaw relative to the track tangent (angle of attack)
``ws{i}.{side}.Y``        N       lateral force of the rail on the wheel in the track plane
``ws{i}.{side}.Q``        N       force of the rail on the wheel normal to the track plane
                                  (rail forces only: a wheel imbalance, ``wheelset.imbalance``,
                                  is not a rail force and is not in ``Y`` or ``Q``; it shows
                                  in them through the dynamics it excites)
``ws{i}.{side}.flange``   N       lateral flange reaction of the elastic rail
``ws{i}.{side}.rail_deflection``  m  lateral deflection (push-out) of that rail
``ws{i}.{side}.wear_index``       N  T-gamma energy index of the wheel (tread and flange)
``ws{i}.{side}.flange_wear_index`` N  T-gamma of the flange contact alone
``ws{i}.{side}.flange_normal_force`` N  normal force of the flange patch (its rail's lateral
                                  reaction carries its normal force and the lateral share of
                                  its creep force)
``ws{i}.{side}.flange_creepage_longitudinal``  -  creepages of the flange patch at its contact
``ws{i}.{side}.flange_creepage_lateral``       -  point, which leads the axle by about
``ws{i}.{side}.flange_spin``      1/m     ``r tan(gamma) psi``: lateral about ``-psi/cos(gamma)``
                                  (zero without flange contact)
``ws{i}.{side}.contact_area``     m2      Hertz area of the tread patch at its load
``ws{i}.{side}.flange_contact_area`` m2   Hertz area of the flange patch (gauge corner)
``body.tilt``             rad     forced tilt angle of the body (tilting vehicles only)
``floor.{point}.a_long``, ``.a_lat``, ``.a_vert``  m/s2  acceleration felt on the car-body
                                  floor (specific force along the body's forward, lateral and
                                  up axes; ``a_vert`` less g, so 0 at rest) at the named points
                                  ``centre`` and ``bogie{i}`` (above each bogie centre), on
                                  the body's centre line at ``FLOOR_HEIGHT_M`` above the rail
``ws{i}.outer_rail_deflection``   m  deflection of the rail on the outside of the curve at the
                                  wheelset (on straight track the larger of the two)
``ws{i}.a_lat``, ``ws{i}.a_vert``  m/s2  acceleration of the wheelset centre along the track's
                                  lateral and normal axes (no gravity)
``ws{i}.track_lateral``   m       tracks with ``supports`` (seed 001): lateral displacement of
                                  the reduced track mass under the wheelset (left +)
``ws{i}.track_vertical``  m       its vertical displacement (up +; static deflection < 0)
``ws{i}.track_roll``      rad     its roll (left rail up +)
========================  ======  ===========================================================
"""

from __future__ import annotations

import numpy as np

from track import alignment_tables as tables
from track.irregularities import SLOPE_STEP
from vehicle_models.layout import GRAVITY
from vehicle_models.track_ahead import alignment_kernels

SIDES = ("left", "right")

#: Height of the car-body floor above the top of rail where the floor accelerations are taken
#: [m] (an assumption: a main-line coach floor; the vehicle sets have no floor key).
FLOOR_HEIGHT_M = 1.25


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


def _relative_angles(model, name: str, frames: FramesAlong) -> tuple[np.ndarray, np.ndarray]:
    """Yaw and roll of a non-spinning body relative to the track frames at its stations."""
    lat_axis = _rotations(model, name)[:, :, 1]
    yaw = np.arctan2(-dot3(lat_axis, frames.tangent), dot3(lat_axis, frames.lateral))
    roll = np.arcsin(np.clip(dot3(lat_axis, frames.normal), -1.0, 1.0))
    return yaw, roll


def timeseries(model) -> dict[str, np.ndarray]:
    """Named time series of a solved :class:`vehicle_models.assembly.VehicleModel`.

    Parameters
    ----------
    model : VehicleModel
        A model after :meth:`~vehicle_models.assembly.VehicleModel.solve`.

    Returns
    -------
    dict of str to numpy.ndarray
        Columns as listed in the module docstring, all of the same length.
    """
    single = model.vehicle.get("layout", "vehicle") == "single_wheelset"
    lead = "ws1" if single else "car_body"
    t = model.sensor_data(lead, "position")[:, 0]
    out: dict[str, np.ndarray] = {"t": t}
    stations, frames, lateral = _frames_along(model, lead, irregularities=False)
    vel = model.sensor_data(lead, "velocity")[:, 1:]
    out["s"] = stations
    out["speed"] = dot3(vel, frames.tangent)
    out["track.curvature"] = frames.curvature
    out["track.cant"] = frames.cant
    if not single:
        yaw, roll = _relative_angles(model, "car_body", frames)
        acc = model.sensor_data("car_body", "acceleration")[:, 1:]
        rot = _rotations(model, "car_body")
        specific = acc + np.array([0.0, 0.0, GRAVITY])
        out["body.y"] = lateral
        out["body.roll"] = roll
        out["body.yaw"] = yaw
        out["body.a_lat"] = np.einsum("ki,ki->k", specific, rot[:, :, 1])
        _add_floor_columns(model, t, acc, rot, out)
        if model.state.tilt_history:
            history = np.asarray(model.state.tilt_history)
            out["body.tilt"] = np.interp(t, history[:, 0], history[:, 1])
        for name in model.frame_names:
            _, fr_frames, fr_lat = _frames_along(model, name, irregularities=False)
            fr_yaw, _ = _relative_angles(model, name, fr_frames)
            out[f"{name}.y"] = fr_lat
            out[f"{name}.yaw"] = fr_yaw
    for name in model.wheelset_names:
        model.contact_kind.wheelset_columns(name, out)
    return out


def _add_floor_columns(model, t: np.ndarray, acc: np.ndarray, rot: np.ndarray,
                       out: dict) -> None:
    """Floor accelerations of the rigid car body at its named points (rigid-body kinematics
    ``a_P = a_C + alpha x r + omega x (omega x r)``; alpha is the time derivative of the
    recorded angular velocity, by second-order differences over the output samples: Exudyn's
    rotation-vector nodes do not offer an angular-acceleration sensor)."""
    omega = model.sensor_data("car_body", "angular_velocity")[:, 1:]
    alpha = (np.gradient(omega, t, axis=0) if len(t) > 2 and np.all(np.diff(t) > 0.0)
             else np.zeros_like(omega))
    height = FLOOR_HEIGHT_M - model.vehicle["car_body"]["cg_height"]
    points = {"centre": 0.0}
    points.update({f"bogie{i + 1}": x for i, x in enumerate(model.layout.bogie_x)})
    gravity = np.array([0.0, 0.0, GRAVITY])
    for point, x in points.items():
        r = np.einsum("kij,j->ki", rot, np.array([x, 0.0, height]))
        a = acc + np.cross(alpha, r) + np.cross(omega, np.cross(omega, r)) + gravity
        out[f"floor.{point}.a_long"] = np.einsum("ki,ki->k", a, rot[:, :, 0])
        out[f"floor.{point}.a_lat"] = np.einsum("ki,ki->k", a, rot[:, :, 1])
        out[f"floor.{point}.a_vert"] = np.einsum("ki,ki->k", a, rot[:, :, 2]) - GRAVITY


def outer_rail_value(curvature: float, left: float, right: float) -> float:
    """The value of the rail on the outside of a curve (curvature > 0: a left curve, the
    right rail), or the larger of the two on straight track."""
    return right if curvature > 0.0 else left if curvature < 0.0 else max(left, right)


def outer_rail_values(curvature: np.ndarray, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """:func:`outer_rail_value` over arrays of samples."""
    return np.where(curvature > 0.0, right,
                    np.where(curvature < 0.0, left, np.maximum(left, right)))
