"""The PreStep function of a :class:`~vehicle_models.assembly.model.VehicleModel`, called by
Exudyn before every time step: the control set points, the feed of the track ahead to the
contacts and the tangential elements, and the divergence and derailment checks that stop a
run (:func:`lateral_limit`).

:func:`pre_step` is the model's ``_pre_step`` method itself (bound in the class, not wrapped),
so a step costs one method call as it did when the function lived in the class.
"""

from __future__ import annotations

import math
import sys

from vehicle_models.assembly.steering_and_tilt import update_steering, update_tilt
from vehicle_models.machine_code.pre_step_kernels import DERAILED, NOT_FINITE
from vehicle_models.machine_code.track_ahead import track_ahead


def pre_step(model, mbs, t: float) -> bool:
    """Exudyn's PreStep function: the steering and tilt set points, then from one read
    of the ODE2 coordinates (and, for fed functions, their rates) the wheelsets' and the
    tangential elements' points, the track ahead of them all in one
    :meth:`~vehicle_models.machine_code.track_ahead.TrackAhead.grouped_rows` call fed to the
    contacts (:mod:`vehicle_models.contact_kinds`) and the tangential elements, and the
    divergence and derailment checks (False stops the run). Where it covers the case
    (:func:`vehicle_models.machine_code.step_feed.step_feed`), all of that after the set points
    is one machine-code call with the same floats
    (:class:`~vehicle_models.machine_code.step_feed.StepFeed`)."""
    state = model.state
    if model.steering_links:
        update_steering(model, t)
    if model.tilt_controller is not None:
        update_tilt(model, t)
    if model.windows is not None and model.windows.varying_mass:
        model.windows.update(mbs, t)
    if model.solver.progress and t >= state.next_progress:
        print(f"\r  simulated {t:7.2f} s", end="", file=sys.stderr, flush=True)
        state.next_progress = t + 1.0
    # all wheelset centres from one read of the coordinates (each GetNodeOutput allocates
    # an array, and Exudyn warns of allocations in every step from 10 per step on)
    current = mbs.systemData.GetODE2Coordinates()
    fast = model._step_feed
    if fast is None:  # the first step: machine code for the feed when it covers the case
        fast = model._step_feed = model._plan_step_feed()
    if fast:
        code, index, value = fast.run(current, mbs.systemData.GetODE2Coordinates_t())
        if code == NOT_FINITE:
            return diverged(model, t, index)
        if code == DERAILED:
            return derailed(model, t, index, value)
        return True
    positions = []
    for i, ref in zip(model.position_indices, model.position_references):
        q = current[i:i + 3].tolist()  # floats, not numpy's (several times slower)
        p = [q[0] + ref[0], q[1] + ref[1], q[2] + ref[2]]
        if not math.isfinite(p[0] + p[1] + p[2]):  # a nan or inf stays in the sum
            return diverged(model, t, len(positions))
        positions.append(p)
    kind, tangential = model.contact_kind, model.tangential_feed
    fed = kind.fed
    rates = velocities = points = None
    if fed or tangential.elements:
        rates = mbs.systemData.GetODE2Coordinates_t()
    if tangential.elements:  # None: not finite (the wheelsets' check reports it)
        points = tangential.points(mbs, current, rates)
    # the track ahead of the wheelsets (compiled contacts) and of the tangential elements
    # in one call
    groups = []
    if fed:
        velocities = [rates[i:i + 3].tolist() for i in model.position_indices]
        if kind.ahead:
            groups.append(([[*p, *v] for p, v in zip(positions, velocities)],
                           state.stations[:len(positions)]))
    if points:
        groups.append((points, tangential.guesses(state.stations)))
    rows = track_ahead(model).grouped_rows(groups) if groups else []
    if points:
        tangential.feed(rows[-1], state.stations)
    offsets = None
    if fed:  # the track under each wheelset (and its axes) for this step
        offsets = kind.update(positions, velocities, rows=rows[0] if kind.ahead else None)
    if offsets is None:  # lateral offsets at the current stations
        offsets = []
        for index, p in enumerate(positions):
            origin, _, lateral, _ = model.alignment.frame(state.stations[index])
            offsets.append((p[0] - origin[0]) * lateral[0] + (p[1] - origin[1]) * lateral[1]
                           + (p[2] - origin[2]) * lateral[2])
    limit = lateral_limit(model)
    for index, y in enumerate(offsets):
        if abs(y) > limit:
            return derailed(model, t, index, y)
    return True


def lateral_limit(model) -> float:
    """Lateral offset of a wheelset from the centreline [m] beyond which the run stops as
    derailed: the flange clearance plus ``solver.derailment_lateral_m``, or the edge of
    the profile contact's table where that is nearer (beyond it the table would be
    extrapolated: the flange has climbed past every tabulated shift)."""
    limit = model.contact.flange_clearance + model.solver.derailment_lateral_m
    edge = getattr(model.contact_kind, "table_edge_m", None)
    return limit if edge is None else min(limit, edge)


def diverged(model, t: float, index: int) -> bool:
    """PreStep: wheelset ``index``'s centre is not finite at ``t`` [s]; stops the run."""
    state = model.state
    state.status, state.stop_time = "diverged", t
    state.cause = f"{model.wheelset_names[index]}: not finite"
    return False


def derailed(model, t: float, index: int, y: float) -> bool:
    """PreStep: wheelset ``index``'s lateral offset ``y`` [m] exceeds the flange clearance
    and the derailment margin at ``t`` [s]; stops the run."""
    state = model.state
    state.status, state.stop_time = "derailed", t
    limit = model.contact.flange_clearance + model.solver.derailment_lateral_m
    beyond = (f"flange clearance + {model.solver.derailment_lateral_m * 1e3:.0f} mm"
              if lateral_limit(model) == limit else
              f"the contact table's {lateral_limit(model) * 1e3:.1f} mm (the flange has "
              f"climbed past every tabulated shift)")
    state.cause = (f"{model.wheelset_names[index]} lateral displacement {y * 1e3:.1f} mm "
                   f"exceeds {beyond}")
    return False
