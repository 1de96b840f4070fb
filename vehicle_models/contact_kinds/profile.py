"""The profile contact kind: real wheel and rail profiles through a rigid contact table.

Each wheelset's connector is the law of :mod:`contact.profile_wheelset` traced once into a
float function (:mod:`contact.compiled`), like the conical compiled connector
(:mod:`vehicle_models.compiled_contact`): the PreStep feeds the track frame at the predicted
station and, per wheel, the table's candidate patches at the predicted lateral shift relative
to that wheel's rail (values and slopes, :meth:`contact.profile_wheelset.ProfileContact.feed`);
the traced law expands them to first order about that shift. No table lookup runs per call.

Columns (besides the conical kind's ``y``, ``yaw``, ``{side}.Y``, ``{side}.Q``, ...):
``ws{i}.{side}.patches`` (loaded patches, 0-2) and per patch ``ws{i}.{side}.patch{j}.
normal_force`` [N], ``.contact_angle`` [rad] (0 when unloaded), ``.longitudinal_creepage``,
``.lateral_creepage`` [-], ``.spin_creepage`` [1/m], ``.creep_force_longitudinal``,
``.creep_force_lateral`` [N], ``.contact_area`` [m2], ``.wear_index`` [N]; ``patch0`` is the
field-side one. ``{side}.normal_force`` is the sum of the patches' normal forces,
``{side}.flange_normal_force`` that of patches steeper than 45 deg, ``{side}.contact_angle``
the largest loaded patch's angle; ``{side}.flange`` the lateral share ``N sin(gamma)`` of the
normal forces of those steep patches [N]; ``{side}.rail_deflection`` the rail's quasi-static
lateral deflection ``sum N sin(gamma) / k_l`` [m] (the rail's support along each patch's normal:
:func:`contact.profile_wheelset.patch_normal_support`).
"""

from __future__ import annotations

import math

import numpy as np

from contact import profile_feed
from contact.compiled import compile_law
from contact.contact_geometry import FLANGE_ANGLE_RAD
from contact.ops import FLOAT
from contact.profile_wheelset import (PATCH_DETAIL_KEYS, PATCH_FEED, PATCHES,
                                      PROFILE_DETAIL_KEYS, WHEEL_FEED_SIZE, ProfileContact,
                                      profile_forces_in_global_axes)
from contact.wheelset import TrackFrame, frame_ahead
from vehicle_models.compiled_contact import (_FEED_INPUTS, _JOINT_INPUTS, CompiledContacts,
                                             joint_connector)
from vehicle_models.joint_frames import joint_load, joint_state
from vehicle_models.native_code import cached_optimise, native, native_module
from vehicle_models.recording import SIDES, _frames_along, _rotations, outer_rail_value

_PROFILE_INPUTS = tuple(f"profile{k}" for k in range(2 * WHEEL_FEED_SIZE))
#: The functions of :mod:`contact.profile_feed` compiled together for the PreStep feed.
FEED_KERNELS = ("roll_and_rate", "wheel_feed", "wheelset_feeds")


def _unpack_frame(f):
    vec = [tuple(f[3 * i:3 * i + 3]) for i in range(7)]
    origin, tangent, lateral, normal, d_tangent, d_lateral, d_normal = vec
    fed = TrackFrame(origin, tangent, lateral, normal, *f[21:25], d_lateral, d_normal,
                     *f[25:29])
    zero = (0.0, 0.0, 0.0)
    rates = TrackFrame(tangent, d_tangent, d_lateral, d_normal, *f[25:29], zero, zero,
                       *f[29:33])
    return fed, rates


def profile_connector_law(params, joint_rows: tuple, *, spin: bool = False,
                          machine_code: bool = True):
    """The traced connector function of one wheelset's profile contact (cached on
    ``params``): ``f(joint quantities (11), track feed (33), profile feed[, spin_angle])`` ->
    6 values (``spin``: the last argument is the spin angle for the imbalance force;
    ``machine_code``: compiled by :func:`vehicle_models.native_code.native`)."""
    cache = params.__dict__.setdefault("_traced_laws", {})
    key = ("profile_connector", joint_rows, spin, machine_code)
    fn = cache.get(key)
    if fn is not None:
        return fn
    n_track = len(_FEED_INPUTS)

    def law(*args):
        *x, ops = args
        position, velocity, axle, omega = joint_state(joint_rows, x[0:3], x[3:5], x[5:8],
                                                      x[8:11], ops)
        f = x[11:11 + n_track]
        fed, rates = _unpack_frame(f)
        along = sum((position[k] - fed.origin[k]) * fed.tangent[k] for k in range(3))
        frame = frame_ahead(fed, rates, along)
        n_profile = 11 + n_track + len(_PROFILE_INPUTS)
        out = profile_forces_in_global_axes(position, velocity, axle, omega, frame, params,
                                            x[11 + n_track:n_profile], ops,
                                            spin_angle=x[n_profile] if spin else None)
        return joint_load(joint_rows, out[0:3], out[3:6], ops)

    law.__name__ = "profile_contact_connector"
    names = _JOINT_INPUTS + _FEED_INPUTS + _PROFILE_INPUTS + (("spin_angle",) if spin else ())
    fn = compile_law(law, names, returns_list=True, optimise=cached_optimise)
    fn = cache[key] = native(fn) if machine_code else fn
    return fn


class ProfileContactKind(CompiledContacts):
    """Profile wheel-rail contact of a :class:`~vehicle_models.assembly.VehicleModel`."""

    name = "profile"
    fed = True

    def __init__(self, model, table) -> None:
        super().__init__(model)
        params = model.contact
        if params.explicit_spin_inertia is not None:
            from vehicle_models.assembly import IncompatibleParameters

            raise IncompatibleParameters(
                "wheelset.gyroscopic: the profile contact needs 'engine' (a spinning body): "
                "'explicit' and 'none' prescribe the spin V/r0, which a profile's rolling "
                "radii, varying with the shift, do not keep")
        if model.windows is not None:
            from vehicle_models.assembly import IncompatibleParameters

            raise IncompatibleParameters("wheelset.profile: the profile contact runs on tracks "
                                         "without supports (track windows)")
        self.profile = ProfileContact(table, params)
        #: height of a wheelset centre above the rail tops, rigid and centred [m]
        self.rest_height = self.profile.rigid_height(0.0)
        self.profile_feeds: list[list[float]] = []

    def _profile_feed(self, index: int, station: float, position) -> None:
        feed = self.feeds[index]
        origin, lateral = feed[0:3], feed[6:9]
        y = sum((position[k] - origin[k]) * lateral[k] for k in range(3))
        self.profile_feeds[index][:] = self.profile.feed(y - feed[21], y - feed[23])

    def connector(self, index: int):
        """The compiled connector user function of wheelset ``index``."""
        model = self.model
        spin = model.contact.imbalance_mass > 0.0
        law = profile_connector_law(model.contact, model._g, spin=spin,
                                    machine_code=model.solver.machine_code)
        self.laws.append(law)
        self.feeds.append([0.0] * len(_FEED_INPUTS))
        self.profile_feeds.append([0.0] * (2 * WHEEL_FEED_SIZE))
        station = model.state.stations[index]
        self._feed(index, station)
        origin = model.alignment.frame(station)[0]
        lateral = model.alignment.frame(station)[2]
        start = [origin[k] + model.initial_lateral * lateral[k] for k in range(3)]
        self._profile_feed(index, station, start)
        contact = joint_connector(law, self.feeds[index], self.profile_feeds[index],
                                  spin_angle=model.contact_spin_angle if spin else None)
        self.functions.append(contact)
        return contact

    def update(self, positions: list, velocities: list) -> list:
        """PreStep: track frame and table at the predicted end-of-step position; returns the
        wheelsets' lateral offsets [m] (:meth:`CompiledContacts.update`)."""
        offsets = super().update(positions, velocities)
        h = self.step
        shifts = []
        for feed, p, v in zip(self.feeds, positions, velocities):
            origin, lateral = feed[0:3], feed[6:9]
            y = ((p[0] + h * v[0] - origin[0]) * lateral[0]
                 + (p[1] + h * v[1] - origin[1]) * lateral[1]
                 + (p[2] + h * v[2] - origin[2]) * lateral[2])
            shifts.append([y - feed[21], y - feed[23]])
        for fed, row in zip(self.profile_feeds, self._wheelset_feeds(shifts)):
            fed[:] = row
        return offsets

    def _wheelset_feeds(self, shifts: list) -> list:
        """Both wheels' table feeds for each wheelset's ``[left, right]`` shift [m] in one
        call of :func:`contact.profile_feed.wheelset_feeds` (machine code by default)."""
        kernels = self.__dict__.get("_kernels")
        if kernels is None:
            kernels = (native_module(profile_feed, FEED_KERNELS)
                       if self.model.solver.machine_code else profile_feed)
            self._kernels = kernels
        size = len(PATCH_FEED)
        if getattr(kernels, "machine_code", False):
            out = np.empty((len(shifts), 2 * WHEEL_FEED_SIZE))
            kernels.wheelset_feeds(self.profile.feed_tables(arrays=True),
                                   np.array(shifts, dtype=float), out, PATCHES, size)
            return out.tolist()
        out = [[0.0] * (2 * WHEEL_FEED_SIZE) for _ in shifts]
        kernels.wheelset_feeds(self.profile.feed_tables(), shifts, out, PATCHES, size)
        return out

    def details_at(self, position, velocity, axle, omega, frame: TrackFrame):
        """Forces and per-wheel details (floats) at a state, the table taken at its shift (the
        per-wheel values have no imbalance force: it acts on the wheelset, not a patch)."""
        y = sum((position[k] - frame.origin[k]) * frame.lateral[k] for k in range(3))
        feed = self.profile.feed(y - frame.left_lateral_irregularity,
                                 y - frame.right_lateral_irregularity)
        return profile_forces_in_global_axes(position, velocity, axle, omega, frame,
                                             self.model.contact, feed, FLOAT, details=True)

    def wheelset_columns(self, name: str, out: dict) -> None:
        """The ``{name}.*`` time series of the solved model (see the module docstring)."""
        model = self.model
        stations, frames, _ = _frames_along(model, name)
        pos = model.sensor_data(name, "position")[:, 1:]
        vel = model.sensor_data(name, "velocity")[:, 1:]
        omega = model.sensor_data(name, "angular_velocity")[:, 1:]
        rot = _rotations(model, name)
        acc = model.sensor_data(name, "acceleration")[:, 1:]
        n = len(pos)
        keys = ("Y", "Q", "normal_force", "flange_normal_force", "contact_angle", "flange",
                "wear_index", "flange_wear_index") + PROFILE_DETAIL_KEYS
        cols = {"y": np.empty(n), "yaw": np.empty(n), "outer_rail_deflection": np.zeros(n)}
        for side in SIDES:
            for q in keys:
                cols[f"{side}.{q}"] = np.zeros(n)
        cols["a_lat"] = np.array([float(np.dot(a, fr.lateral)) for a, fr in zip(acc, frames)])
        cols["a_vert"] = np.array([float(np.dot(a, fr.normal)) for a, fr in zip(acc, frames)])
        stride = len(PATCH_DETAIL_KEYS)
        for k in range(n):
            axle = tuple(float(c) for c in rot[k][:, 1])
            _, (lateral, wheels) = self.details_at(tuple(pos[k]), tuple(vel[k]), axle,
                                                   tuple(omega[k]), frames[k])
            cols["y"][k] = lateral
            cols["yaw"][k] = math.atan2(-float(np.dot(axle, frames[k].tangent)),
                                        float(np.dot(axle, frames[k].lateral)))
            for side in SIDES:
                y_force, q_force, total, values = wheels[side]
                cols[f"{side}.Y"][k] = y_force
                cols[f"{side}.Q"][k] = q_force
                cols[f"{side}.normal_force"][k] = total
                for key, value in zip(PROFILE_DETAIL_KEYS, values):
                    cols[f"{side}.{key}"][k] = value
                flange_n = flange_lateral = wear = flange_wear = angle = 0.0
                for j in range(PATCHES):
                    load, gamma = values[1 + j * stride], values[2 + j * stride]
                    wear += values[9 + j * stride]
                    if load > 0.0:
                        angle = max(angle, gamma)
                    if load > 0.0 and gamma > FLANGE_ANGLE_RAD:
                        flange_n += load
                        flange_lateral += load * math.sin(gamma)
                        flange_wear += values[9 + j * stride]
                cols[f"{side}.flange_normal_force"][k] = flange_n
                cols[f"{side}.flange"][k] = flange_lateral
                cols[f"{side}.contact_angle"][k] = angle
                cols[f"{side}.wear_index"][k] = wear
                cols[f"{side}.flange_wear_index"][k] = flange_wear
            cols["outer_rail_deflection"][k] = outer_rail_value(
                model.alignment.curvature(stations[k]), cols["left.rail_deflection"][k],
                cols["right.rail_deflection"][k])
        for key, values in cols.items():
            out[f"{name}.{key}"] = values
