"""Turns the recorded node states of a solved model into a table of named time series.

Wheel-rail forces are evaluated again from the recorded wheelset states with the same contact
function the connectors used, so the table holds exactly the forces the integrator saw.

Every column is computed for all samples at once: the stations and track frames along each
body's path by :func:`project_along` and :class:`FramesAlong` (numpy, repeating the scalar
arithmetic of :mod:`track.alignment_tables`, so the same floats as a point-by-point
evaluation), the contact law with details traced into one float function and evaluated over
the rows of an array of sample states (:func:`vehicle_models.native_code.native_rows`: one
loop in machine code, or in Python without numba; the contact kinds' ``wheelset_columns``).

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


class _AlignmentRows:
    """:mod:`track.alignment_tables`' ``state``, ``frame_values``, ``rate_values`` and
    ``project`` over arrays of stations, operation for operation on the alignment's tables
    (:meth:`track.Alignment.tables`): the same IEEE results as the scalar calls, so that the
    columns equal those of a point-by-point evaluation bit for bit."""

    def __init__(self, alignment) -> None:
        t = alignment.tables(arrays=True)
        self.s0, self.s1 = t[tables.S0], t[tables.S1]
        self.k0, self.dk = t[tables.K0], t[tables.DK]
        self.c0, self.dc = t[tables.C0], t[tables.DC]
        self.h0 = t[tables.H0]
        self.off, self.cells = t[tables.NODE_OFF], t[tables.CELLS]
        self.step, self.inv_step = t[tables.STEP], t[tables.INV_STEP]
        self.nx, self.ny = t[tables.NX], t[tables.NY]
        self.nc, self.ns = t[tables.NC], t[tables.NS]
        self.last, self.end = t[tables.LAST], t[tables.END_S]
        self.end_x, self.end_y = t[tables.END_X], t[tables.END_Y]
        self.end_cos, self.end_sin = t[tables.END_COS], t[tables.END_SIN]
        self.inv_2s = t[tables.INV_2S]

    @classmethod
    def of(cls, alignment) -> "_AlignmentRows":
        rows = alignment.__dict__.get("_recording_rows")
        if rows is None:
            rows = alignment.__dict__["_recording_rows"] = cls(alignment)
        return rows

    def segment(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Inside mask, segment index and local coordinate ``u`` (``alignment_tables.
        segment``)."""
        inside = (s >= 0.0) & (s <= self.end)
        i = np.minimum(np.searchsorted(self.s1, s, side="right"), self.last)
        return inside, i, s - self.s0[i]

    def state(self, s: np.ndarray) -> tuple:
        """``(x, y, cos H, sin H, curvature, cant)`` (``alignment_tables.state``)."""
        inside, i, u = self.segment(s)
        dk, k0 = self.dk[i], self.k0[i]
        hd = self.h0[i] + u * (k0 + 0.5 * dk * u)
        t = u * self.inv_step[i]
        m = np.minimum(np.floor(np.maximum(t, 0.0)), self.cells[i] - 1)
        t = t - m
        k = self.off[i] + m.astype(int)
        t2 = t * t
        t3 = t2 * t
        h01 = 3.0 * t2 - 2.0 * t3
        h00 = 1.0 - h01
        h = self.step[i]
        h10 = h * (t3 - 2.0 * t2 + t)
        h11 = h * (t3 - t2)
        k1 = np.minimum(k + 1, len(self.nx) - 1)
        x = h00 * self.nx[k] + h01 * self.nx[k1] + h10 * self.nc[k] + h11 * self.nc[k1]
        y = h00 * self.ny[k] + h01 * self.ny[k1] + h10 * self.ns[k] + h11 * self.ns[k1]
        c, sn = np.cos(hd), np.sin(hd)
        kappa = k0 + dk * u
        cant = self.c0[i] + self.dc[i] * u
        before, d = s < 0.0, s - self.end
        after = s > self.end
        zero, one = np.zeros_like(s), np.ones_like(s)
        x = np.where(before, s, np.where(after, self.end_x + d * self.end_cos, x))
        y = np.where(before, 0.0, np.where(after, self.end_y + d * self.end_sin, y))
        c = np.where(before, one, np.where(after, self.end_cos, c))
        sn = np.where(before, zero, np.where(after, self.end_sin, sn))
        return (x, y, c, sn, np.where(inside, kappa, 0.0), np.where(inside, cant, 0.0))

    def project(self, x: np.ndarray, y: np.ndarray, guess: np.ndarray) -> np.ndarray | None:
        """``alignment_tables.project`` of every point from its own guess (None if one has
        not converged in 50 steps)."""
        s = np.array(guess, dtype=float)
        active = np.arange(len(s))
        for _ in range(50):
            px, py, c, sn, k, _ = self.state(s[active])
            dx, dy = x[active] - px, y[active] - py
            along = dx * c + dy * sn
            den = 1.0 - k * (dy * c - dx * sn)
            den = np.where(den < 0.2, 0.2, den)
            ds = along / den
            s[active] += ds
            active = active[~((-1e-9 < ds) & (ds < 1e-9))]
            if not len(active):
                return s
        return None

    def rates(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``d_lateral`` and ``d_normal`` (``alignment_tables.rate_values``), shape (n, 3)
        each."""
        inside, i, u = self.segment(s)
        dk, k0 = self.dk[i], self.k0[i]
        kappa = k0 + dk * u
        hd = self.h0[i] + u * (k0 + 0.5 * dk * u)
        c, sn = np.cos(hd), np.sin(hd)
        sp = -(self.c0[i] + self.dc[i] * u) * self.inv_2s
        dsp = -self.dc[i] * self.inv_2s
        cp = np.sqrt(1.0 - sp * sp)
        dcp = -sp * dsp / cp
        d_lateral = np.column_stack((-dcp * sn - cp * kappa * c, dcp * c - cp * kappa * sn,
                                     dsp))
        d_normal = np.column_stack((dsp * sn + sp * kappa * c, -dsp * c + sp * kappa * sn,
                                    dcp))
        return (np.where(inside[:, None], d_lateral, 0.0),
                np.where(inside[:, None], d_normal, 0.0))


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
    curvature : numpy.ndarray, shape (n,)
        Curvature of the centreline [1/m].
    """

    def __init__(self, locator, stations: np.ndarray, *, irregularities: bool = True) -> None:
        rows = _AlignmentRows.of(locator.alignment)
        x, y, c, sn, curvature, cant = rows.state(stations)
        #: curvature of the centreline at the stations [1/m]
        self.curvature = curvature
        sp = -cant * rows.inv_2s  # sin(phi), phi the track roll (Alignment.frame)
        cp = np.sqrt(1.0 - sp * sp)
        zero = np.zeros(len(stations))
        self.origin = np.column_stack((x, y, zero))
        self.tangent = np.column_stack((c, sn, zero))
        self.lateral = np.column_stack((-cp * sn, cp * c, sp))
        self.normal = np.column_stack((sp * sn, -sp * c, cp))
        self.d_lateral, self.d_normal = rows.rates(stations)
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


def project_along(alignment, x: np.ndarray, y: np.ndarray, first_guess: float) -> np.ndarray:
    """Stations [m] of the horizontal points ``(x[k], y[k])`` [m] of a path: point ``k``
    projected (:meth:`track.Alignment.project`) from the station of point ``k - 1``, point 0
    from ``first_guess``, as point by point, with the same floats.

    All points are projected at once (:class:`_AlignmentRows`), first from their distance
    along the path, then again from their predecessor's station, repeated for the points
    whose predecessor's station changed (a different last bit of the starting point can
    change the last bit of the result) until none changes: then every station is the
    projection from its predecessor's, the point-by-point recursion. Point by point from the
    first unsettled point if that takes more than :data:`_ROUNDS` rounds or a projection
    does not converge.
    """
    n = len(x)
    if n == 0:
        return np.empty(0)
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    rows = _AlignmentRows.of(alignment)
    s0 = alignment.project(float(x[0]), float(y[0]), first_guess)
    path = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))))
    stations = rows.project(x, y, s0 + path)
    todo = np.arange(1, n)
    if stations is not None:
        stations[0] = s0
        for _ in range(_ROUNDS):
            if not len(todo):
                return stations
            again = rows.project(x[todo], y[todo], stations[todo - 1])
            if again is None:
                break
            changed = todo[again != stations[todo]]
            stations[todo] = again
            todo = changed[changed < n - 1] + 1
    else:
        stations = np.full(n, s0)
    first = int(todo[0]) if len(todo) else n
    for k in range(max(first, 1), n):
        stations[k] = alignment.project(float(x[k]), float(y[k]), float(stations[k - 1]))
    return stations


#: Rounds of :func:`project_along` before it goes on point by point.
_ROUNDS = 64


def _frames_along(model, name: str, *, irregularities: bool = True
                  ) -> tuple[np.ndarray, FramesAlong, np.ndarray]:
    """Stations, track frames (with the rail irregularities, or zeros in their place) and
    lateral displacements of a body over the samples."""
    pos = model.sensor_data(name, "position")[:, 1:]
    guess = model.alignment.project(pos[0, 0], pos[0, 1], 0.0) if len(pos) else 0.0
    stations = project_along(model.locator.alignment, pos[:, 0], pos[:, 1], guess)
    frames = FramesAlong(model.locator, stations, irregularities=irregularities)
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
    along = model.alignment.sample(stations)
    out["track.curvature"] = along["curvature"]
    out["track.cant"] = along["cant"]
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
