"""The conical contact kind: :mod:`contact.wheelset`'s law for every wheelset.

The connector is compiled (:mod:`vehicle_models.machine_code.compiled_contact`, the default)
or the Python reference function below, by ``solver.contact_functions``; the PreStep feeds the
compiled functions' track. (The law recorded for C++ with Exudyn's symbolic module,
``contact_functions="symbolic"``, minutes per simulated second, is retired: issue 25.)
Moved unchanged from ``VehicleModel`` and :mod:`vehicle_models.run.recording` (the interface:
:mod:`vehicle_models.contact_kinds`).
"""

from __future__ import annotations

import numpy as np

from contact.vectorised import row_function
from contact.wheelset import DETAIL_KEYS, details_function, wheelset_rail_forces
from vehicle_models.machine_code.compiled_contact import compiled_contacts
from vehicle_models.machine_code.frames_along import (SIDES, _frames_along, _rotations, dot3,
                                                      outer_rail_values)
from vehicle_models.machine_code.native_code import cached_optimise, law_cache

#: Per-wheel columns named as the contact law's details (``contact.wheelset.DETAIL_KEYS``).
_DETAIL_COLUMNS = ("wear_index", "flange_wear_index", "flange_normal_force",
                   "flange_creepage_longitudinal", "flange_creepage_lateral", "flange_spin",
                   "contact_area", "flange_contact_area")


class ConicalContactKind:
    """The conical wheel-rail contact of a :class:`~vehicle_models.assembly.model.VehicleModel`."""

    name = "conical"

    def __init__(self, model) -> None:
        self.model = model
        #: height of a wheelset centre above the rail tops, rigid and centred [m]
        self.rest_height = model.contact.rolling_radius

    def connector(self, index: int):
        """Connector user function of wheelset ``index``'s rail contact.

        ``solver.contact_functions == "compiled"``: the function below traced into one float
        function, its track frame fed by ``update``
        (:mod:`vehicle_models.machine_code.compiled_contact`); ``"python"``: the Python function
        below, the reference.
        """
        model = self.model
        if model.solver.contact_functions == "compiled":
            return compiled_contacts(model).function(index)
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

    def generalised(self, nodes: list[int]):
        """The compiled contacts of all wheelsets as one generic object's function
        (:meth:`vehicle_models.machine_code.compiled_contact.CompiledContacts.generalised`), or
        None: then :meth:`connector` per wheelset."""
        if self.model.solver.contact_functions != "compiled":
            return None
        return compiled_contacts(self.model).generalised(nodes)

    def update(self, positions: list, velocities: list, *,
               rows: list | None = None) -> list | None:
        """PreStep: the compiled functions' track for this step; returns the
        wheelsets' lateral offsets [m] the compiled feed computes on the way, else None.
        ``rows``: the compiled feed's track rows when the PreStep computed them
        (:meth:`vehicle_models.machine_code.compiled_contact.CompiledContacts.update`)."""
        model = self.model
        offsets = None
        compiled = model.__dict__.get("compiled_contacts")
        if compiled is not None:
            offsets = compiled.update(positions, velocities, rows=rows)
        return offsets

    @property
    def ahead(self) -> bool:
        """Whether :meth:`update` takes the wheelsets' track rows (compiled connectors)."""
        return self.model.__dict__.get("compiled_contacts") is not None

    @property
    def fed(self) -> bool:
        """Whether :meth:`update` needs the wheelsets' velocities (a compiled connector)."""
        return self.model.__dict__.get("compiled_contacts") is not None

    def wheelset_columns(self, name: str, out: dict) -> None:
        """The ``{name}.*`` time series of the solved model
        (:mod:`vehicle_models.run.recording`)."""
        conical_wheelset_columns(self.model, name, out)


def details_rows(params, *, spin: bool):
    """``contact.wheelset.details_function`` over the rows of an array of states
    (:func:`contact.vectorised.row_function`; cached per parameter set:
    :func:`~vehicle_models.machine_code.native_code.law_cache`)."""
    cache = law_cache(params)
    key = ("details_rows", spin)
    if key not in cache:
        law = details_function(params, spin=spin, optimise=cached_optimise)
        cache[key] = row_function(law)
    return cache[key]


def spin_angles(model, name: str, times: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """The spin angle the contact law got at every sample (``model.contact_spin_angle``)."""
    return np.array([model.contact_spin_angle(float(t), model.spin_angle(r))
                     for t, r in zip(times, rot)])


def conical_wheelset_columns(model, name: str, out: dict) -> None:
    """The ``{name}.*`` columns of a wheelset with the conical contact: the contact law
    with details (``contact.wheelset.details_function``, the one ``wheelset_rail_forces``
    evaluates) on every sample at once (:func:`details_rows`)."""
    windows = model.windows  # seed 001 track masses: the frames of the windows below
    stations, frames, _ = _frames_along(model, name, irregularities=windows is None)
    position = model.sensor_data(name, "position")
    times, pos = position[:, 0], position[:, 1:]
    vel = model.sensor_data(name, "velocity")[:, 1:]
    omega = model.sensor_data(name, "angular_velocity")[:, 1:]
    rot = _rotations(model, name)
    cols = {}
    unbalanced = model.contact.imbalance_mass > 0.0
    if windows is not None:  # seed 001 track masses: forces relative to the deflected rails
        index = model.wheelset_names.index(name)
        states, deflection = windows.rail_relative_states(index)
        for key, column in enumerate(("track_lateral", "track_vertical", "track_roll")):
            cols[column] = deflection[:, key]
        inputs = [states]
        axle, tangent, lateral = states[:, 6:9], states[:, 15:18], states[:, 18:21]
        shift = deflection[:, 0]
        params = windows.contact
    else:
        axle = rot[:, :, 1]
        inputs = [pos, vel, axle, omega, frames.inputs()]
        tangent, lateral = frames.tangent, frames.lateral
        shift = 0.0
        params = model.contact
    acc = model.sensor_data(name, "acceleration")[:, 1:]
    cols["a_lat"] = dot3(acc, frames.lateral)
    cols["a_vert"] = dot3(acc, frames.normal)
    spin = unbalanced and params.imbalance_mass > 0.0
    if spin:
        inputs.append(spin_angles(model, name, times, rot)[:, None])
    rows = details_rows(params, spin=spin)
    values = rows(np.column_stack(inputs))
    cols["y"] = values[:, 6] + shift
    cols["yaw"] = np.arctan2(-dot3(axle, tangent), dot3(axle, lateral))
    for i, side in enumerate(SIDES):
        wheel = values[:, 7 + i * _WHEEL_VALUES:7 + (i + 1) * _WHEEL_VALUES]
        cols[f"{side}.Y"] = wheel[:, 0]
        cols[f"{side}.Q"] = wheel[:, 1]
        cols[f"{side}.flange"] = wheel[:, 2 + DETAIL_KEYS.index("flange_force")]
        cols[f"{side}.rail_deflection"] = wheel[:, 2 + DETAIL_KEYS.index("rail_deflection")]
        for key in _DETAIL_COLUMNS:
            cols[f"{side}.{key}"] = wheel[:, 2 + DETAIL_KEYS.index(key)]
    cols["outer_rail_deflection"] = outer_rail_values(
        frames.curvature, cols["left.rail_deflection"],
        cols["right.rail_deflection"])
    order = (("y", "yaw", "outer_rail_deflection")
             + tuple(f"{side}.{q}" for side in SIDES for q in _PER_SIDE)
             + (("track_lateral", "track_vertical", "track_roll") if windows is not None
                else ()) + ("a_lat", "a_vert"))
    for key in order:  # the columns' order of the per-sample code (the table's)
        out[f"{name}.{key}"] = np.ascontiguousarray(cols[key])


#: Per-wheel columns, in the table's order.
_PER_SIDE = ("Y", "Q", "flange", "rail_deflection") + _DETAIL_COLUMNS
#: Per wheel: ``Y``, ``Q`` and the values of ``DETAIL_KEYS``.
_WHEEL_VALUES = 2 + len(DETAIL_KEYS)

