"""The conical contact kind: :mod:`contact.wheelset`'s law for every wheelset.

The connector is compiled (:mod:`vehicle_models.compiled_contact`, the default), recorded for
C++ (:mod:`vehicle_models.symbolic_contact`) or the Python reference function below, by
``solver.contact_functions``; the PreStep feeds the compiled or symbolic functions' track.
Moved unchanged from ``VehicleModel`` and :mod:`vehicle_models.recording` (the interface:
:mod:`vehicle_models.contact_kinds`).
"""

from __future__ import annotations

import numpy as np

from contact.wheelset import wheelset_rail_forces
from vehicle_models.compiled_contact import compiled_contacts
from vehicle_models.recording import SIDES, _frames_along, _rotations, outer_rail_value

#: Per-wheel columns named as the contact law's details (``contact.wheelset.DETAIL_KEYS``).
_DETAIL_COLUMNS = ("wear_index", "flange_wear_index", "flange_normal_force",
                   "flange_creepage_longitudinal", "flange_creepage_lateral", "flange_spin",
                   "contact_area", "flange_contact_area")


class ConicalContactKind:
    """The conical wheel-rail contact of a :class:`~vehicle_models.assembly.VehicleModel`."""

    name = "conical"

    def __init__(self, model) -> None:
        self.model = model
        #: height of a wheelset centre above the rail tops, rigid and centred [m]
        self.rest_height = model.contact.rolling_radius

    def connector(self, index: int):
        """Connector user function of wheelset ``index``'s rail contact.

        ``solver.contact_functions == "compiled"``: the function below traced into one float
        function, its track frame fed by ``update`` (:mod:`vehicle_models.compiled_contact`);
        ``"symbolic"``: the law recorded for C++ evaluation, its track frame and axes fed by
        ``update`` (:mod:`vehicle_models.symbolic_contact`); otherwise (and for
        ``"symbolic"`` without ``exudyn.symbolic``) the Python function below, the reference.
        """
        model = self.model
        if model.solver.contact_functions == "compiled":
            return compiled_contacts(model).function(index)
        if model.solver.contact_functions == "symbolic":
            from vehicle_models.symbolic_contact import symbolic_contacts

            feeder = symbolic_contacts(model)
            if feeder is not None:
                return feeder.function(index)
        locator = model.locator
        params = model.contact
        stations = model.state.stations
        state_from_joint = model._state_from_joint
        to_joint = model._to_joint
        unbalanced = params.imbalance_mass > 0.0
        contact_spin = model.contact_spin_angle

        def contact(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                    stiffness, damping, rotJ0, rotJ1, offset):
            p, v, axle, omega = state_from_joint(displacement, rotation, velocity,
                                                 angularVelocity)
            s = locator.station(p[0], p[1], stations[index])
            stations[index] = s
            # the joint z axis is the axle: spin angle = rotation[2] (see spin_angle)
            force, moment = wheelset_rail_forces(
                p, v, axle, omega, locator.frame(s), params,
                spin_angle=contact_spin(t, rotation[2]) if unbalanced else None)
            return to_joint(force, moment)

        return contact

    def update(self, positions: list, velocities: list) -> list | None:
        """PreStep: the compiled or symbolic functions' track for this step; returns the
        wheelsets' lateral offsets [m] the compiled feed computes on the way, else None."""
        model = self.model
        offsets = None
        for feeder in (model.__dict__.get("compiled_contacts"),
                       model.__dict__.get("symbolic_contacts")):
            if feeder is not None:
                offsets = feeder.update(positions, velocities)
        return offsets

    @property
    def fed(self) -> bool:
        """Whether :meth:`update` needs the wheelsets' velocities (a compiled or symbolic
        connector)."""
        return any(self.model.__dict__.get(k) is not None
                   for k in ("compiled_contacts", "symbolic_contacts"))

    def wheelset_columns(self, name: str, out: dict) -> None:
        """The ``{name}.*`` time series of the solved model (:mod:`vehicle_models.recording`)."""
        conical_wheelset_columns(self.model, name, out)


def conical_wheelset_columns(model, name: str, out: dict) -> None:
    """The ``{name}.*`` columns of a wheelset with the conical contact (moved unchanged
    from :mod:`vehicle_models.recording`)."""
    stations, frames, _ = _frames_along(model, name)
    position = model.sensor_data(name, "position")
    times, pos = position[:, 0], position[:, 1:]
    vel = model.sensor_data(name, "velocity")[:, 1:]
    omega = model.sensor_data(name, "angular_velocity")[:, 1:]
    rot = _rotations(model, name)
    n = len(pos)
    cols = {"y": np.empty(n), "yaw": np.empty(n), "outer_rail_deflection": np.empty(n)}
    per_side = ("Y", "Q", "flange", "rail_deflection") + _DETAIL_COLUMNS
    for side in SIDES:
        for q in per_side:
            cols[f"{side}.{q}"] = np.empty(n)
    unbalanced = model.contact.imbalance_mass > 0.0
    windows = model.windows
    if windows is not None:  # seed 001 track masses: forces relative to the deflected rails
        index = model.wheelset_names.index(name)
        relative, deflection = windows.rail_relative_states(index)
        for key, column in enumerate(("track_lateral", "track_vertical", "track_roll")):
            cols[column] = deflection[:, key]
    acc = model.sensor_data(name, "acceleration")[:, 1:]
    cols["a_lat"] = np.array([float(np.dot(a, fr.lateral)) for a, fr in zip(acc, frames)])
    cols["a_vert"] = np.array([float(np.dot(a, fr.normal)) for a, fr in zip(acc, frames)])
    for k in range(n):
        spin = model.contact_spin_angle(float(times[k]), model.spin_angle(rot[k])) \
            if unbalanced else None
        if windows is None:
            axle = tuple(float(c) for c in rot[k][:, 1])
            _, _, info = wheelset_rail_forces(tuple(pos[k]), tuple(vel[k]), axle,
                                              tuple(omega[k]), frames[k], model.contact,
                                              spin_angle=spin, details=True)
            shift = 0.0
        else:
            _, _, info = wheelset_rail_forces(*relative[k], windows.contact, spin_angle=spin,
                                              details=True)
            shift = deflection[k, 0]
        cols["y"][k] = info["lateral_displacement"] + shift
        cols["yaw"][k] = info["yaw_angle"]
        for side in SIDES:
            wheel = info[side]
            cols[f"{side}.Y"][k] = wheel["Y"]
            cols[f"{side}.Q"][k] = wheel["Q"]
            cols[f"{side}.flange"][k] = wheel["flange_force"]
            cols[f"{side}.rail_deflection"][k] = wheel["rail_deflection"]
            for key in _DETAIL_COLUMNS:
                cols[f"{side}.{key}"][k] = wheel[key]
        curvature = model.alignment.curvature(stations[k])
        left, right = info["left"]["rail_deflection"], info["right"]["rail_deflection"]
        cols["outer_rail_deflection"][k] = outer_rail_value(curvature, left, right)
    for key, values in cols.items():
        out[f"{name}.{key}"] = values
