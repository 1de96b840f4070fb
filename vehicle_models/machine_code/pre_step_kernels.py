"""The PreStep feed of a vehicle model as plain functions of arrays (compiled to machine code).

Once per time step the PreStep function of :class:`~vehicle_models.assembly.model.VehicleModel`
reads the wheelsets' centres (and the speed driver's point) from the ODE2 coordinates,
evaluates the track ahead of them (:func:`track.alignment_tables.predicted_frames`), feeds
the compiled contacts' track frames and rail irregularities
(:func:`track.irregularity_tables.feed_values`), the tangential elements' track rows and,
for the profile contact, both wheels' table feeds at the lateral shift of the predicted position
(:func:`contact.profile_feed.wheelset_feeds`), and checks for divergence and derailment. In
Python that glue cost about 50 us per step (lists built from arrays, one loop per wheelset;
measured on the profile case), more than the machine code it calls. :func:`conical_step` and
:func:`profile_step` do the same arithmetic, in the same order, on arrays: compiled together
with the kernels they call (:func:`vehicle_models.machine_code.native_code.native_module`,
``linked``) they are one call per step (:class:`vehicle_models.machine_code.step_feed.StepFeed`),
and they give the same floats as the Python PreStep (tested bit for bit).

The functions use only float arithmetic, :mod:`math`, indexing and loops. Each returns a
status ``(code, index, value, fed)``: :data:`OK`, :data:`NOT_FINITE` (wheelset ``index``'s
centre is not finite), :data:`NO_PROJECTION` (the projection of point ``index`` did not
converge) or :data:`DERAILED` (wheelset ``index``'s lateral offset ``value`` [m] exceeds the
limit), and the number ``fed`` of tangential elements whose feed rows were written (as the
Python PreStep, which feeds them before its derailment check: Exudyn evaluates the stopped
step's last sample with them).
"""

from __future__ import annotations

import math

from contact.profile_feed import wheelset_feeds
from track.alignment_tables import (CURRENT_STATION, FRAME_SIZE, LATERAL_OFFSET,
                                    PREDICTED_STATION, predicted_frames)
from track.irregularity_tables import feed_values

#: Status codes of :func:`conical_step` and :func:`profile_step` (see the module docstring).
OK, NOT_FINITE, NO_PROJECTION, DERAILED = 0, 1, 2, 3
#: Floats fed per tangential element: ``x, y`` of the track origin [m], the tangent's ``x, y``,
#: the predicted station [m] and the tangent's rate ``x, y`` [1/m]
#: (:meth:`vehicle_models.machine_code.element_functions.TangentialFeed.feed`).
ELEMENT_FEED_SIZE = 7


def _point(q, qt, index, reference, out):
    """``out[0:6]``: the position ``q[index:index + 3] + reference`` [m] and the velocity
    ``qt[index:index + 3]`` [m/s]; returns whether the position is finite (a nan or inf stays
    in the sum of its components, as the Python PreStep checks it)."""
    out[0] = q[index] + reference[0]
    out[1] = q[index + 1] + reference[1]
    out[2] = q[index + 2] + reference[2]
    out[3] = qt[index]
    out[4] = qt[index + 1]
    out[5] = qt[index + 2]
    return math.isfinite(out[0] + out[1] + out[2])


def _track_rows(tables, q, qt, wheelsets, wheelset_references, elements, element_references,
                element_slots, step, stations, points, guesses, rows, track_feeds,
                element_feeds, irregularities, slope_step):
    """The wheelsets' and tangential elements' points, their track rows in one call of
    :func:`track.alignment_tables.predicted_frames` (guessed from ``stations``, the current
    stations of the last step: the wheelsets' slots first, each element's at
    ``element_slots``), the wheelsets' track frames and the rail irregularities at their
    predicted stations (:func:`track.irregularity_tables.feed_values`) into the rows of
    ``track_feeds`` and the elements' feeds into the rows of ``element_feeds``, the current
    stations back into ``stations``. Returns ``(code, index, count)``: ``count`` points were projected (the
    elements are left out when one of their points is not finite, as in the Python PreStep)."""
    n = len(wheelsets)
    for w in range(n):
        if not _point(q, qt, wheelsets[w], wheelset_references[w], points[w]):
            return NOT_FINITE, w, n
        guesses[w] = stations[w]
    m = n
    for e in range(len(elements)):
        if not _point(q, qt, elements[e], element_references[e], points[n + e]):
            m = n
            break
        guesses[n + e] = stations[element_slots[e]]
        m += 1
    predicted_frames(tables, points[:m], step, guesses[:m], rows[:m])
    for j in range(m):
        if rows[j, CURRENT_STATION] != rows[j, CURRENT_STATION]:
            return NO_PROJECTION, j, m
    for e in range(m - n):
        row = rows[n + e]
        stations[element_slots[e]] = row[CURRENT_STATION]
        fed = element_feeds[e]
        fed[0] = row[0]
        fed[1] = row[1]
        fed[2] = row[3]
        fed[3] = row[4]
        fed[4] = row[PREDICTED_STATION]
        fed[5] = row[12]
        fed[6] = row[13]
    for w in range(n):
        row = rows[w]
        feed = track_feeds[w]
        for k in range(FRAME_SIZE):
            feed[k] = row[k]
        feed_values(irregularities, row[PREDICTED_STATION], slope_step, feed, FRAME_SIZE)
        stations[w] = row[CURRENT_STATION]
    return OK, -1, m


def _derailment(rows, n, limit, fed):
    """The first of the ``n`` wheelsets whose lateral offset exceeds ``limit`` [m] in its track
    row: ``(DERAILED, wheelset, offset, fed)``, else ``(OK, -1, 0.0, fed)``."""
    for w in range(n):
        y = rows[w, LATERAL_OFFSET]
        if abs(y) > limit:
            return DERAILED, w, y, fed
    return OK, -1, 0.0, fed


def conical_step(tables, q, qt, wheelsets, wheelset_references, elements, element_references,
                 element_slots, step, stations, points, guesses, rows, track_feeds,
                 element_feeds, irregularities, slope_step, limit):
    """One PreStep feed of compiled contacts without a table (the conical contact).

    Parameters
    ----------
    tables : tuple
        The alignment's tables (``track.Alignment.tables(arrays=True)``).
    q, qt : numpy.ndarray
        The ODE2 coordinates [m, rad] and their rates [m/s, rad/s] at the start of the step.
    wheelsets, elements : numpy.ndarray of int64
        The ODE2 index of each wheelset node's position and of each tangential element's node
        (its marker at the node's reference point).
    wheelset_references, element_references : numpy.ndarray
        Their nodes' reference positions [m], one row of 3 each.
    element_slots : numpy.ndarray of int64
        Each element's slot in ``stations``.
    step : float
        Time step [s].
    stations : numpy.ndarray
        The current stations [m] (``state.stations``), updated in place.
    points, guesses, rows : numpy.ndarray
        Work arrays of one row (element) per wheelset and element: 6, 1 and
        ``track.alignment_tables.ROW_SIZE`` wide.
    track_feeds, element_feeds : numpy.ndarray
        The contacts' track feed rows (the frame, ``FRAME_SIZE`` columns, and the 12 rail
        irregularity values after them) and the elements' feed rows
        (:data:`ELEMENT_FEED_SIZE`), written in place.
    irregularities : tuple
        The rail irregularities' tables (``track.RailIrregularities.tables(arrays=True)``).
    slope_step : float
        Half-width [m] of their slopes' and curvatures' central differences
        (``track.irregularities.SLOPE_STEP``).
    limit : float
        Lateral offset of a wheelset from the centreline beyond which it has derailed [m].

    Returns
    -------
    tuple
        The status ``(code, index, value, fed)`` (see the module docstring).
    """
    code, index, m = _track_rows(tables, q, qt, wheelsets, wheelset_references, elements,
                                 element_references, element_slots, step, stations, points,
                                 guesses, rows, track_feeds, element_feeds, irregularities,
                                 slope_step)
    if code != OK:
        return code, index, 0.0, 0
    return _derailment(rows, len(wheelsets), limit, m - len(wheelsets))


def profile_step(tables, q, qt, wheelsets, wheelset_references, elements, element_references,
                 element_slots, step, stations, points, guesses, rows, track_feeds,
                 element_feeds, irregularities, slope_step, limit, profile_tables, shifts,
                 profile_feeds, patches, patch_size):
    """:func:`conical_step` and then the profile contact's table feed: each wheel's lateral
    shift relative to its rail at the wheelset's position predicted at the end of the step,
    ``p + h v``, along the fed frame's lateral axis less that rail's fed lateral irregularity
    (``shifts``, a work array of one row of 2 per wheelset), and both wheels' feeds of every
    wheelset at those shifts into the rows of ``profile_feeds``
    (:func:`contact.profile_feed.wheelset_feeds` of ``profile_tables`` with ``patches``
    patches of ``patch_size`` floats); the derailment check comes last, as in the Python
    PreStep."""
    code, index, value, fed = conical_step(tables, q, qt, wheelsets, wheelset_references,
                                           elements, element_references, element_slots, step,
                                           stations, points, guesses, rows, track_feeds,
                                           element_feeds, irregularities, slope_step,
                                           math.inf)  # no derailment yet
    if code != OK:
        return code, index, value, fed
    n = len(wheelsets)
    for w in range(n):
        p = points[w]
        feed = track_feeds[w]
        x = p[0] + step * p[3]
        y = p[1] + step * p[4]
        z = p[2] + step * p[5]
        offset = (x - feed[0]) * feed[6] + (y - feed[1]) * feed[7] + (z - feed[2]) * feed[8]
        shifts[w, 0] = offset - feed[21]
        shifts[w, 1] = offset - feed[23]
    wheelset_feeds(profile_tables, shifts[:n], profile_feeds, patches, patch_size)
    return _derailment(rows, n, limit, fed)


__all__ = ["DERAILED", "ELEMENT_FEED_SIZE", "NOT_FINITE", "NO_PROJECTION", "OK",
           "conical_step", "profile_step"]
