"""Connector user functions of the nonlinear suspension elements and of the forces along the
track, written once on :mod:`contact.ops`.

Each ``*_law`` returns a ``springForceTorqueUserFunction`` of an
``ObjectConnectorRigidBodySpringDamper`` (joint quantities in, six values acting as ``-f`` on
marker 1 out) computing with the given ``ops``: :data:`contact.ops.FLOAT` gives the Python
function, :data:`vehicle_models.machine_code.symbolic_functions.ESYM_OPS` the expression recorded
for Exudyn's C++ evaluation (``SolverSettings(element_functions="symbolic")``, the default; see
``vehicle_models.assembly.suspension.element_function``). The characteristics are those of
:mod:`vehicle_models.vehicle.suspension_laws`.

The force along the track tangent (:func:`tangential_law`: the speed driver and the couplers)
needs the track under the marker, which a symbolic function cannot look up: the PreStep
function feeds it once per step (:class:`TangentialFeed`, at the marker's position predicted at
the end of the step, as :mod:`vehicle_models.machine_code.compiled_contact` feeds the contacts), and
the function carries it to the actual position to first order. The Python function for
``element_functions="python"`` projects exactly at every call instead
(``vehicle_models.assembly.ground_forces.tangential_force_function``), which is the reference of
``tests/vehicle_models/machine_code/test_element_functions.py``.
"""

from __future__ import annotations

import math

import exudyn as exu

from contact.ops import FLOAT, sparse_matvec
from track.alignment_tables import CURRENT_STATION, PREDICTED_STATION
from vehicle_models.vehicle.suspension_laws import (bump_stop_force, dry_friction_force,
                                                    linear_stop_force, preload_force)


def secondary_lateral_law(sec: dict, ops=FLOAT):
    """User function of the nonlinear lateral body-bogie element (joint axes = body axes):
    pretension, slider friction and bump stop of seed 000 eq. (11) on the joint y axis."""
    stop = sec.get("lateral_bump_stop")
    preload = sec["lateral_preload"]
    friction = sec["lateral_friction_force"]
    v_reg = sec["friction_regularisation_speed"]

    def lateral(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                stiffness, damping, rotJ0, rotJ1, offset):
        u, v = displacement[1], velocity[1]
        f = preload_force(u, preload=preload, ops=ops) + dry_friction_force(
            v, friction_force=friction, regularisation_speed=v_reg, ops=ops)
        if stop is not None:
            f = f + bump_stop_force(u, clearance=stop["clearance"],
                                    characteristic=stop["characteristic"], ops=ops)
        return ops.vector(0.0, f, 0.0, 0.0, 0.0, 0.0)

    return lateral


def axlebox_stop_law(stop: dict, ops=FLOAT):
    """User function of an axlebox lateral stop (joint z = axle)."""
    clearance, stiffness = stop["clearance"], stop["stiffness"]

    def axlebox_stop(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                     k, c, rotJ0, rotJ1, offset):
        f = linear_stop_force(displacement[2], clearance=clearance, stiffness=stiffness, ops=ops)
        return ops.vector(0.0, 0.0, f, 0.0, 0.0, 0.0)

    return axlebox_stop


#: Entries of a :class:`TangentialFeed` vector: origin x, y [m], unit tangent x, y, station [m];
#: then the tangent's rate along the track x, y [1/m].
FEED_SIZE = 7


def tangential_law(joint_rows: tuple, magnitude, fed, ops=FLOAT):
    """User function of a force ``magnitude(t, s, speed_along)`` [N] along the horizontal track
    tangent at the marker (ground marker 0 with joint rotation ``joint_rows``, row-major).

    ``fed`` holds the :data:`FEED_SIZE` values fed by :class:`TangentialFeed` (a list, or for
    symbolic recording named symbolic values); the station ``s`` and the tangent at the marker
    are the fed ones carried by ``xi = (p - origin) . tangent``: ``s = s_fed + xi``, tangent
    ``t + xi dt/ds`` (first order, as :func:`contact.wheelset.frame_ahead`).
    """
    # the horizontal rows of g, and the joint force -g^T (f tx, f ty, 0) = f u; products
    # with the zero entries of g are skipped (sparse_matvec: a recorded expression is a tree
    # without shared nodes, every term and every use of a value is evaluated again, so the
    # speed driver's tree is 4 times smaller)
    rows = (tuple(joint_rows[0:3]), tuple(joint_rows[3:6]))
    axis = tuple((-joint_rows[j], -joint_rows[3 + j]) for j in range(3))

    def tangential(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                   k, c, rotJ0, rotJ1, offset):
        px, py = sparse_matvec(rows, [displacement[i] for i in range(3)])
        vx, vy = sparse_matvec(rows, [velocity[i] for i in range(3)])
        xi = (px - fed[0]) * fed[2] + (py - fed[1]) * fed[3]
        tx, ty = fed[2] + xi * fed[5], fed[3] + xi * fed[6]
        f = magnitude(t, fed[4] + xi, vx * tx + vy * ty)
        u = sparse_matvec(axis, (tx, ty))
        if ops.symbolic:  # one evaluation of f for the whole vector
            return f * ops.vector(*u, 0.0, 0.0, 0.0)
        return [f * u[0], f * u[1], f * u[2], 0.0, 0.0, 0.0]

    return tangential


class TangentialFeed:
    """PreStep feed of the :func:`tangential_law` functions of one model: for each element the
    track at the station of its marker's position predicted at the end of the step.

    The PreStep function asks :meth:`points` for the elements' points, gets their track rows
    with the wheelsets' in one call
    (:meth:`vehicle_models.machine_code.track_ahead.TrackAhead.grouped_rows`) and hands them to
    :meth:`feed`. A marker at its body's reference point (the speed driver) is read from
    the ODE2 coordinates the PreStep reads anyway (:meth:`locate`); an offset one (the
    couplers) by ``GetMarkerOutput`` (two allocating reads).
    """

    def __init__(self, alignment) -> None:
        self.alignment = alignment
        self.elements: list[tuple[int, int, object]] = []  # (marker, station index, fed)
        #: per element: its body's node (None: marker offset from the body's reference
        #: point), and after :meth:`locate` the node's ODE2 index and reference position
        self._nodes: list[int | None] = []
        self._located: list[tuple[int, list] | None] = []

    def add(self, marker: int, index: int, fed, station: float, *,
            node: int | None = None) -> None:
        """Register ``fed`` (with ``SetVector``) for ``marker``, fed now at ``station`` [m];
        ``index`` is the element's slot in ``state.stations``; ``node``: the node of the
        marker's body when the marker is at the body's reference point (localPosition 0)."""
        self.elements.append((marker, index, fed))
        self._nodes.append(node)
        self._located.append(None)
        fed.SetVector(self.values(station))

    def locate(self, mbs, reference) -> None:
        """After ``mbs.Assemble()``: the ODE2 index and reference position (from
        ``reference``, the ODE2 reference coordinates) of the nodes given to :meth:`add`."""
        for k, node in enumerate(self._nodes):
            if node is not None:
                i = mbs.GetNodeODE2Index(node)
                self._located[k] = (i, reference[i:i + 3].tolist())

    def located(self) -> list[tuple[int, list, int, object]] | None:
        """Per element its node's ODE2 index, the node's reference position [m], the element's
        slot in ``state.stations`` and its fed values (after :meth:`locate`), for a PreStep
        that reads the points itself (:class:`vehicle_models.machine_code.step_feed.StepFeed`); None
        when an element's marker is offset from its body's reference point (read by
        ``GetMarkerOutput``, :meth:`points`)."""
        if any(located is None for located in self._located):
            return None
        return [(*located, index, fed)
                for (_, index, fed), located in zip(self.elements, self._located)]

    def values(self, station: float) -> list[float]:
        """The fed values at ``station`` [m] (see :data:`FEED_SIZE`)."""
        (x, y, _), (tx, ty, _), _, _ = self.alignment.frame(station)
        rate = self.alignment.frame_rates(station)[0]
        return [x, y, tx, ty, station, rate[0], rate[1]]

    def points(self, mbs, coordinates, rates) -> list | None:
        """Each element's marker position and velocity ``[x, y, z, v_x, v_y, v_z]`` [m, m/s]
        at the start of the step: from the ODE2 ``coordinates`` and their ``rates`` (arrays
        as read by the PreStep) for a located marker at its body's reference point (node
        coordinates plus reference position, the coordinates' rates: the same floats
        ``GetMarkerOutput`` gives), else from ``GetMarkerOutput``; None if a position is not
        finite (the PreStep function reports the divergence)."""
        pos_t, vel_t = exu.OutputVariableType.Position, exu.OutputVariableType.Velocity
        points = []
        for (marker, _, _), located in zip(self.elements, self._located):
            if located is None:
                p = mbs.GetMarkerOutput(marker, pos_t).tolist()
            else:
                i, ref = located
                q = coordinates[i:i + 3].tolist()
                p = [q[0] + ref[0], q[1] + ref[1], q[2] + ref[2]]
            if not math.isfinite(p[0] + p[1] + p[2]):  # a nan or inf stays in the sum
                return None
            if located is None:
                p += mbs.GetMarkerOutput(marker, vel_t).tolist()
            else:
                p += rates[i:i + 3].tolist()
            points.append(p)
        return points

    def guesses(self, stations: list) -> list[float]:
        """The elements' current stations [m] in ``stations`` (``state.stations``), the
        guesses of their projections."""
        return [stations[index] for _, index, _ in self.elements]

    def feed(self, rows: list, stations: list) -> None:
        """Feed every element from its :class:`~vehicle_models.machine_code.track_ahead.TrackAhead`
        row (of its :meth:`points`): the station of the position predicted at the end of the step
        is fed; ``stations`` (``state.stations``) gets the current one, that less the step's
        travel along the tangent (as
        :meth:`vehicle_models.machine_code.compiled_contact.CompiledContacts. update`)."""
        for (_, index, fed), row in zip(self.elements, rows):
            stations[index] = row[CURRENT_STATION]
            fed.SetVector([row[0], row[1], row[3], row[4], row[PREDICTED_STATION],
                           row[12], row[13]])
