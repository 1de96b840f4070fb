"""Compiled wheel-rail contact connectors: one traced float function per connector call.

The reference contact connector (``SolverSettings(contact_functions="python")``,
``VehicleModel._contact_function``) turns the joint quantities into global vectors, projects
the wheelset on the alignment (a Newton iteration), builds the track frame there and calls
:func:`contact.wheelset.wheelset_rail_forces`, at every call. Here (``"compiled"``, the default)
the same chain is traced once (:mod:`contact.compiled`) into a single function of plain floats
from the connector's arguments to its return vector, and the track is fed once per time step
by the PreStep function (:meth:`CompiledContacts.update`):

- the station ``s*`` of the wheelset's position predicted at the end of the step,
  ``p + h v`` (the connector is evaluated at the end of the step, during Newton's iteration),
- the track frame at ``s*`` (:meth:`track.Alignment.frame`), its derivatives along the track
  (:meth:`track.Alignment.frame_rates`), the rail irregularities, their slopes and second
  derivatives (:meth:`track.RailIrregularities.slopes`, ``curvatures``): the contact dampers
  see the rail's own rate under the moving wheel.

The stations and frames of all wheelsets come from one call of
:func:`track.alignment_tables.predicted_frames` (:mod:`vehicle_models.machine_code.track_ahead`,
machine code by default): the same functions :meth:`track.Alignment.frame` and ``frame_rates`` run.

Inside the function the frame is carried to the wheelset's actual position by
:func:`contact.wheelset.frame_ahead` over ``xi = (p - origin) . tangent``, the distance along
the tangent from the fed origin. ``xi`` is the prediction's error: micrometres (about
``h^2 a``), so the neglected second-order terms are below 1e-12 m, and the forces agree with the
reference to rounding (``tests/vehicle_models/machine_code/test_compiled_contact.py``). Everything
else is the reference's own code, on traced floats: :func:`contact.wheelset.forces_in_global_axes`
and the joint arithmetic of :mod:`vehicle_models.machine_code.joint_frames` (exact sines and cosines
of the joint angles).

By default (``SolverSettings.contact_coupling == "generic"``) the contacts of all wheelsets
act through one Exudyn ``ObjectGenericODE2`` on the wheelsets' Tait-Bryan nodes
(:meth:`CompiledContacts.generalised`): one machine-code call per evaluation
(:func:`vehicle_models.machine_code.native_code.native_generalised`) computes each wheelset's joint
quantities from its node's coordinates
(:func:`vehicle_models.machine_code.joint_frames.node_joint_inputs`), runs the same traced function
and maps its return vector to generalised forces
(:func:`vehicle_models.machine_code.joint_frames.node_generalised_load`). Exudyn converts the
arguments of every Python connector call (about 3.4 us a call, measured), so one call instead of one
per wheelset saves that three times per evaluation. Without machine code, with an imbalance (its
spin angle comes from the connector's joint rotation) or on rotation-vector wheelsets, one connector
per wheelset remains (:meth:`CompiledContacts.function`).

Tracks with seed 001 supports (the wheelsets roll on track windows,
:mod:`vehicle_models.assembly.track_windows`) and the linearisation keep the reference functions.
"""

from __future__ import annotations

import numpy as np

from contact.compiled import compile_law
from contact.wheelset import TrackFrame, forces_in_global_axes, frame_ahead
from track.alignment_tables import (CURRENT_STATION, FRAME_SIZE, LATERAL_OFFSET,
                                     PREDICTED_STATION)
from vehicle_models.machine_code.joint_frames import joint_load, joint_state
from vehicle_models.machine_code.native_code import (cached_optimise, law_cache, native,
                                                     native_generalised, packed_arguments)
from vehicle_models.machine_code.track_ahead import track_ahead

#: Names of the traced function's arguments: the connector's joint quantities, then the feed.
_JOINT_INPUTS = ("d_x", "d_y", "d_z", "alpha", "beta", "v_x", "v_y", "v_z", "w_x", "w_y",
                 "w_z")
_FEED_VECTORS = ("origin", "tangent", "lateral", "normal", "d_tangent", "d_lateral",
                 "d_normal")
_FEED_INPUTS = tuple(f"{v}_{k}" for v in _FEED_VECTORS for k in "xyz") + tuple(
    f"{kind}_{name}" for kind in ("irregularity", "slope", "curvature")
    for name in ("left_lateral", "left_vertical", "right_lateral", "right_vertical"))


def connector_law(params, joint_rows: tuple, *, spin: bool, machine_code: bool = True):
    """The traced connector function of one wheelset's contact (cached per parameter set:
    :func:`~vehicle_models.machine_code.native_code.law_cache`).

    Parameters
    ----------
    params : contact.wheelset.WheelsetContactParameters
        Frozen into the function.
    joint_rows : tuple of 9 float
        Rotation from marker 0's joint frame to global axes, row-major (``VehicleModel._g``).
    spin : bool
        Whether the function takes a last argument ``spin_angle`` [rad] (imbalance).
    machine_code : bool
        Compile the traced function to machine code
        (:func:`vehicle_models.machine_code.native_code.native`).

    Returns
    -------
    callable
        ``f(d_x, d_y, d_z, alpha, beta, v_x, ..., w_z, feed[, spin_angle])`` -> the six
        connector values (acting as ``-f`` on marker 1, in joint axes); ``feed`` as built by
        :meth:`CompiledContacts.update`, 33 floats: one float64 array (``native``'s
        ``packed``; the same convention without machine code).
    """
    return machine_law(params, ("connector", joint_rows, spin, machine_code),
                       lambda: _traced_connector(params, joint_rows, spin=spin), _PACKED,
                       machine_code=machine_code)


def machine_law(params, key: tuple, traced, packed: tuple, *, machine_code: bool):
    """``traced()`` (a traced connector function) with
    :func:`~vehicle_models.machine_code.native_code. native`'s ``packed`` calling convention, as
    machine code or not, made once per ``key`` and kept per parameter set
    (:func:`~vehicle_models.machine_code.native_code.law_cache`)."""
    cache = law_cache(params)
    if key not in cache:
        fn = traced()
        cache[key] = native(fn, packed=packed) if machine_code else packed_arguments(fn, *packed)
    return cache[key]


#: The traced connector's packed arguments
#: (:func:`vehicle_models.machine_code.native_code.native`): the joint quantities as floats, the
#: track feed as one array.
_PACKED = (len(_JOINT_INPUTS), (len(_FEED_INPUTS),))


def generalised_law(params, joint_rows: tuple):
    """The contact of every wheelset from their Tait-Bryan nodes' coordinates in one machine
    code call (:func:`vehicle_models.machine_code.native_code.native_generalised` of the traced
    connector function without imbalance; cached per parameter set:
    :func:`~vehicle_models.machine_code.native_code.law_cache`), or None without machine code."""
    return generalised_machine_law(params, ("generalised", joint_rows),
                                   lambda: _traced_connector(params, joint_rows, spin=False),
                                   _PACKED)


def generalised_machine_law(params, key: tuple, traced, packed: tuple):
    """:func:`~vehicle_models.machine_code.native_code.native_generalised` of ``traced()``, made
    once per ``key`` and kept per parameter set (None without machine code)."""
    cache = law_cache(params)
    if key not in cache:
        cache[key] = native_generalised(traced(), packed=packed)
    return cache[key]


def _traced_connector(params, joint_rows: tuple, *, spin: bool):
    """The traced float function of :func:`connector_law` (cached per parameter set:
    :func:`~vehicle_models.machine_code.native_code.law_cache`)."""
    cache = law_cache(params)
    key = ("connector traced", joint_rows, spin)
    fn = cache.get(key)
    if fn is not None:
        return fn

    def law(*args):
        *x, ops = args
        position, velocity, axle, omega = joint_state(joint_rows, x[0:3], x[3:5], x[5:8],
                                                      x[8:11], ops)
        f = x[11:]
        vec = [tuple(f[3 * i:3 * i + 3]) for i in range(len(_FEED_VECTORS))]
        origin, tangent, lateral, normal, d_tangent, d_lateral, d_normal = vec
        fed = TrackFrame(origin, tangent, lateral, normal, *f[21:25], d_lateral, d_normal,
                         *f[25:29])
        zero = (0.0, 0.0, 0.0)
        rates = TrackFrame(tangent, d_tangent, d_lateral, d_normal, *f[25:29], zero, zero,
                           *f[29:33])
        along = ((position[0] - origin[0]) * tangent[0] + (position[1] - origin[1]) * tangent[1]
                 + (position[2] - origin[2]) * tangent[2])
        frame = frame_ahead(fed, rates, along)
        out = forces_in_global_axes(position, velocity, axle, omega, frame, params, ops,
                                    spin_angle=f[33] if spin else None)
        return joint_load(joint_rows, out[0:3], out[3:6], ops)

    law.__name__ = "contact_connector"
    names = _JOINT_INPUTS + _FEED_INPUTS + (("spin_angle",) if spin else ())
    # Exudyn converts lists fast
    fn = cache[key] = compile_law(law, names, returns_list=True, optimise=cached_optimise)
    return fn


def joint_connector(law, feed, more=None, *, spin_angle=None):
    """The Exudyn connector user function that calls a traced ``law`` with the joint's
    quantities, the fed arrays ``feed`` and ``more`` (float64, read at every call: the
    PreStep updates them in place; passed as arrays, ``native``'s ``packed``) and, with
    ``spin_angle(t, joint rotation about the axle)``, the spin angle."""
    feeds = (feed,) if more is None else (feed, more)
    if spin_angle is not None:
        def contact(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                    stiffness, damping, rotJ0, rotJ1, offset):
            return law(*displacement, rotation[0], rotation[1], *velocity, *angularVelocity,
                       *feeds, spin_angle(t, rotation[2]))
    else:
        def contact(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                    stiffness, damping, rotJ0, rotJ1, offset):
            return law(*displacement, rotation[0], rotation[1], *velocity, *angularVelocity,
                       *feeds)
    return contact


class CompiledContacts:
    """The compiled contact functions of one :class:`~vehicle_models.assembly.model.VehicleModel`
    and the PreStep feed of their track (see the module docstring)."""

    #: :meth:`update` takes the wheelsets'
    #: :class:`~vehicle_models.machine_code.track_ahead.TrackAhead` rows (see
    #: :mod:`vehicle_models.contact_kinds`)
    ahead = True

    def __init__(self, model) -> None:
        self.model = model
        self.step = model.step_s
        self.feeds: list[np.ndarray] = []  # float64, updated in place (joint_connector)
        #: the generic object's track feeds, one row per wheelset (``self.feeds`` its rows;
        #: None with connectors)
        self.feed_rows: np.ndarray | None = None
        self.functions: list = []  # the connector user functions, per wheelset
        self.laws: list = []  # the traced (or machine-code) laws they call, per wheelset

    def _feed(self, index: int, station: float) -> np.ndarray:
        model = self.model
        align, irr = model.alignment, model.irregularities
        origin, tangent, lateral, normal = align.frame(station)
        rates = align.frame_rates(station)
        feed = self.feeds[index]
        feed[:] = (*origin, *tangent, *lateral, *normal, *rates[0], *rates[1], *rates[2],
                   *irr.at(station), *irr.slopes(station), *irr.curvatures(station))
        return feed

    def function(self, index: int):
        """The connector user function of wheelset ``index``, fed at its initial station."""
        model = self.model
        params = model.contact
        spin = params.imbalance_mass > 0.0
        law = connector_law(params, model._g, spin=spin,
                            machine_code=model.solver.machine_code)
        self.laws.append(law)
        self.feeds.append(np.zeros(len(_FEED_INPUTS)))
        self._feed(index, model.state.stations[index])
        contact = joint_connector(law, self.feeds[index],
                                  spin_angle=model.contact_spin_angle if spin else None)
        self.functions.append(contact)
        return contact

    def generalised(self, nodes: list[int]):
        """The ``forceUserFunction`` of one ``ObjectGenericODE2`` on the wheelsets' Tait-Bryan
        ``nodes`` (in the order of ``model.wheelset_names``) that applies every wheelset's
        contact (``SolverSettings.contact_coupling == "generic"``), fed at the initial
        stations; None when the connectors are to be used instead (another coupling, no
        machine code, an imbalance). The feeds are then rows of one array per feed, updated
        in place as before."""
        model = self.model
        if (model.solver.contact_coupling != "generic" or not model.solver.machine_code
                or model.contact.imbalance_mass > 0.0):
            return None
        kernel = self._generalised_law()
        if kernel is None:
            return None
        arrays = self._feed_arrays(len(nodes))
        refs = np.concatenate([np.asarray(model.mbs.GetNode(node)["referenceCoordinates"],
                                          dtype=float) for node in nodes])
        g = np.array(model._g, dtype=float)
        self.laws.append(kernel)

        def contacts(mbs, t, itemNumber, q, q_t):
            return kernel(np.array(q), np.array(q_t), refs, g, *arrays)

        jacobian_kernel = kernel.jacobian
        rel, minimum = numerical_differentiation_steps()

        def jacobian(mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
            return jacobian_kernel(np.array(q), np.array(q_t), refs, g, fODE2, fODE2_t, rel,
                                   minimum, *arrays)

        contacts.jacobian = jacobian  # the object's jacobianUserFunction
        self.functions.append(contacts)
        return contacts

    def _generalised_law(self):
        """The machine code of :meth:`generalised` (None without)."""
        return generalised_law(self.model.contact, self.model._g)

    def _feed_arrays(self, count: int) -> tuple[np.ndarray, ...]:
        """The feed arrays of :meth:`generalised` (one row per wheelset; ``self.feeds`` their
        rows), fed at the wheelsets' initial stations."""
        rows = self.feed_rows = np.zeros((count, len(_FEED_INPUTS)))
        self.feeds = [rows[i] for i in range(count)]
        for index in range(count):
            self._feed(index, self.model.state.stations[index])
        return (rows,)

    def _feed_row(self, index: int, row: list) -> None:
        """Feed wheelset ``index`` from a
        :class:`~vehicle_models.machine_code.track_ahead.TrackAhead` row: its frame and rates, and
        the rail irregularities at its predicted station."""
        feed = self.feeds[index]
        feed[0:FRAME_SIZE] = row[0:FRAME_SIZE]
        irr = self.model.irregularities
        if len(irr):
            station = row[PREDICTED_STATION]
            feed[FRAME_SIZE:] = (*irr.at(station), *irr.slopes(station),
                                 *irr.curvatures(station))

    def update(self, positions: list, velocities: list, *, rows: list | None = None) -> list:
        """PreStep: feed every wheelset's function at the station of its position predicted at
        the end of the step, from the wheelsets' positions and velocities [m, m/s] at its start
        (lists of 3 floats, in the order of ``model.wheelset_names``); returns the wheelsets'
        lateral offsets from the centreline [m] at their current stations. ``rows``: the
        wheelsets' :class:`~vehicle_models.machine_code.track_ahead.TrackAhead` rows of this step
        (points ``[*position, *velocity]`` from their ``model.state.stations``), when the PreStep
        computed them with other points' (None: computed here).

        Also keeps ``model.state.stations`` (the current stations, the guesses of the next
        projection and the stations of the PreStep's derailment check): the fed one less the
        step's travel along the tangent, ``h v . tangent`` (exact to second order in the step,
        micrometres of station for an offset along the tangent). The projection starts from
        that station of the last step plus two steps' travel (the position is a step ahead of
        it, the prediction two): 1.75 instead of 2.33 evaluations of the alignment per
        projection, measured on the reference case. All wheelsets in one call of
        :meth:`vehicle_models.machine_code.track_ahead.TrackAhead.rows` (with the tangential
        elements', by the PreStep).
        """
        stations = self.model.state.stations
        if rows is None:
            rows = track_ahead(self.model).rows(
                [[*p, *v] for p, v in zip(positions, velocities)], stations[:len(positions)])
        offsets = []
        for index, row in enumerate(rows):
            self._feed_row(index, row)
            stations[index] = row[CURRENT_STATION]
            offsets.append(row[LATERAL_OFFSET])
        return offsets


def numerical_differentiation_steps() -> tuple[float, float]:
    """Exudyn's numerical differentiation settings the generic object's Jacobian function
    follows (:func:`vehicle_models.machine_code.native_code.native_generalised`):
    ``relativeEpsilon`` and ``minimumCoordinateSize`` [-, m or rad], as the model's simulation
    settings have them (Exudyn's defaults, without reference coordinates in the step)."""
    import exudyn as exu

    settings = exu.SimulationSettings().timeIntegration.newton.numericalDifferentiation
    if settings.addReferenceCoordinatesToEpsilon:
        raise RuntimeError("the contacts' Jacobian function assumes Exudyn's default "
                           "addReferenceCoordinatesToEpsilon = False")
    return float(settings.relativeEpsilon), float(settings.minimumCoordinateSize)


def model_compiled_contacts(model) -> CompiledContacts | None:
    """The model's compiled contacts if it has them: its contact kind itself (the profile
    kind) or the conical kind's :func:`compiled_contacts` when they were built; else None."""
    kind = model.contact_kind
    if isinstance(kind, CompiledContacts):
        return kind
    return model.__dict__.get("compiled_contacts")


def compiled_contacts(model) -> CompiledContacts:
    """The model's :class:`CompiledContacts` (created on first use)."""
    feeder = model.__dict__.get("compiled_contacts")
    if feeder is None:
        feeder = model.__dict__["compiled_contacts"] = CompiledContacts(model)
    return feeder


def contact_code(model) -> str:
    """How the model's contact connectors run: ``numba`` (machine code), ``python: <why>``
    for traced functions kept in Python, or the ``contact_functions`` setting when they are
    not traced (``python``)."""
    from vehicle_models.machine_code.native_code import code_of

    feeder = model_compiled_contacts(model)
    if feeder is None or not feeder.laws:
        return model.solver.contact_functions
    codes = sorted({code_of(law) for law in feeder.laws})
    return ", ".join(codes)
