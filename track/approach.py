"""An auxiliary track that leads gently from straight track into the geometry at a station.

A vehicle put centred onto a curve starts far from its quasi-static curving state (see the
docs/limitations.md). The settling run of :mod:`vehicle_models.run.initial_state` instead
runs the vehicle over an *approach track*: a straight, then a clothoid ramp of curvature and
cant up to the values of the real track at the station ``s_a = station - copy_length``, then an
exact copy of the real track from ``s_a`` on. Beyond the ramp the approach track is congruent
to the real one (same curvature and cant as functions of the distance travelled), so a state
reached on it maps onto the real track by one rigid transformation.

Pure geometry: segment lists in the format of :class:`track.alignment.Alignment`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

from track.alignment import STRAIGHT_RADIUS, Alignment

__all__ = ["HOLD_LENGTH", "Approach", "approach_segments"]

#: Length [m] of the short constant piece that holds the ramp's end values before a copied
#: transition (an ``Alignment`` transition takes its end values from its neighbours).
HOLD_LENGTH = 0.01


class Approach(NamedTuple):
    """An approach track (see :func:`approach_segments`)."""

    segments: list
    """Alignment segments of the approach track."""
    offset: float
    """Station shift [m]: the approach track at ``s + offset`` is congruent to the real track
    at ``s`` for every ``s >= copy_start``."""
    copy_start: float
    """Real station [m] from which the approach track copies the real one."""
    ramp_length: float
    """Length [m] of the clothoid ramp (0 when the copy starts on straight track)."""


def _constant(curvature: float, cant: float, length: float) -> dict[str, Any]:
    """A straight or circular segment of the given signed curvature [1/m] and cant [m]."""
    if curvature == 0.0 and cant == 0.0:
        return {"type": "straight", "length": length}
    sign = curvature if curvature != 0.0 else cant
    radius = 1.0 / abs(curvature) if curvature != 0.0 else 2.0 * STRAIGHT_RADIUS
    return {"type": "curve", "radius": radius, "direction": "left" if sign > 0.0 else "right",
            "cant": abs(cant), "length": length}


def _expressible(curvature: float, cant: float) -> bool:
    """Whether one curve or straight segment has exactly this curvature and cant."""
    if curvature == 0.0:
        return True
    return curvature * cant >= 0.0 and 1.0 / abs(curvature) < STRAIGHT_RADIUS


def approach_segments(segments: Sequence[Mapping[str, Any]], *, rail_centre_distance: float,
                      station: float, copy_length: float, ramp_length: float
                      ) -> Approach:
    """Segments of an approach track whose end copies the real track before ``station``.

    Parameters
    ----------
    segments : sequence of mapping
        The real track's alignment segments (:class:`~track.alignment.Alignment` format).
    rail_centre_distance : float
        ``2 S`` [m].
    station : float
        Station of the real track to be reached [m].
    copy_length : float
        Length [m] of real track copied before ``station`` (at least this much; more when the
        copy has to start at the beginning of a transition, see Notes), >= 0.
    ramp_length : float
        Length [m] of the clothoid ramp from straight track to the curvature and cant at the
        start of the copy, > 0 (left out when those are zero).

    Returns
    -------
    Approach
        ``segments``: straight before ``s = 0`` (by construction of ``Alignment``), the ramp
        (when the copy starts off the straight), then the copy; ``offset``: the approach track
        at ``s + offset`` is congruent to the real track at ``s`` for ``s >= copy_start``
        (``station - copy_length`` or earlier, see Notes); ``ramp_length``.

    Notes
    -----
    A copy that starts inside a transition starts with a piece of ``HOLD_LENGTH`` of the
    transition's values there (the ramp's end), where one curve segment can hold them;
    otherwise (cant and curvature of opposite signs, or a radius of 10 km or more, which
    ``Alignment`` counts as straight) the copy starts at the beginning of that transition.
    """
    if not (copy_length >= 0.0 and math.isfinite(copy_length)):
        raise ValueError(f"copy_length must be >= 0, got {copy_length!r}")
    if not (ramp_length > 0.0 and math.isfinite(ramp_length)):
        raise ValueError(f"ramp_length must be positive, got {ramp_length!r}")
    segments = [dict(seg) for seg in segments]
    alignment = Alignment(segments, rail_centre_distance)
    table = alignment.segments_table()
    s_a = float(station) - float(copy_length)
    if s_a < 0.0:  # the level straight before the track's start, then the whole track
        return Approach([{"type": "straight", "length": -s_a}] + segments, -s_a, s_a, 0.0)
    index = next((i for i, row in enumerate(table) if row["start"] <= s_a < row["end"]), None)
    if index is None:  # beyond the last segment: level straight
        return Approach([], -s_a, s_a, 0.0)
    row = table[index]
    kind = row["type"]
    if kind == "straight":
        return Approach([{"type": "straight", "length": row["end"] - s_a}]
                        + segments[index + 1:], -s_a, s_a, 0.0)
    ramp = {"type": "transition", "length": float(ramp_length)}
    if kind == "curve":
        rest = dict(segments[index], length=row["end"] - s_a)
        return Approach([ramp, rest] + segments[index + 1:], ramp_length - s_a, s_a,
                        ramp_length)
    # a transition: the copy runs to the end of the run of transitions holding s_a
    first = index
    while first > 0 and table[first - 1]["type"] == "transition":
        first -= 1
    last = index
    while last + 1 < len(table) and table[last + 1]["type"] == "transition":
        last += 1
    curvature, cant = alignment.curvature(s_a), alignment.cant(s_a)
    if not _expressible(curvature, cant):
        s_a = table[first]["start"]
        curvature, cant = table[first]["curvature_start"], table[first]["cant_start"]
    rest = {"type": "transition", "length": table[last]["end"] - s_a}
    if curvature == 0.0 and cant == 0.0:  # the copied transition starts from straight
        return Approach([rest] + segments[last + 1:], -s_a, s_a, 0.0)
    hold = _constant(curvature, cant, HOLD_LENGTH)
    return Approach([ramp, hold, rest] + segments[last + 1:], ramp_length + HOLD_LENGTH - s_a,
                    s_a, ramp_length)
