"""Segment laws of a track alignment (:class:`track.alignment.Alignment`), pure functions.

A segment list as loaded from YAML is checked (:func:`parse`), its transitions resolved into
linear ramps of curvature and cant between their neighbours (:func:`resolve_ramps`), and every
segment given its laws in the local station ``u = s - s0`` (:func:`laws`): curvature
``k0 + dk u``, cant ``c0 + dc u`` and the exact heading ``h0 + k0 u + dk u^2 / 2``. The
summaries of :class:`~track.alignment.Alignment` (heading range, segment table) are read off
these laws. Sign conventions: :mod:`track.alignment`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

__all__ = ["STRAIGHT_RADIUS", "SEGMENT_KEYS", "parse", "resolve_ramps", "laws",
           "heading_range", "segments_table"]

#: Radius [m] from which a ``curve`` segment counts as straight (seed paper 000).
STRAIGHT_RADIUS = 10_000.0

#: Required and optional keys of each segment type.
SEGMENT_KEYS = {
    "straight": ({"type", "length"}, set()),
    "transition": ({"type", "length"}, set()),
    "curve": ({"type", "length", "radius", "direction"}, {"cant"}),
}


def number(seg: Mapping[str, Any], key: str, index: int, *, positive: bool = False) -> float:
    """``seg[key]`` as a finite (``positive``: and positive) float, else ValueError."""
    try:
        value = float(seg[key])
    except (TypeError, ValueError):
        raise ValueError(f"segment {index}: {key!r} must be a number, got {seg[key]!r}") from None
    if not math.isfinite(value) or (positive and value <= 0.0):
        cond = "a positive finite number" if positive else "a finite number"
        raise ValueError(f"segment {index}: {key!r} must be {cond}, got {value!r}")
    return value


def parse(segments: Sequence[Mapping[str, Any]], two_s: float
          ) -> tuple[list[str], list[float], list[float], list[float]]:
    """Checked segment types, lengths [m] and end curvatures [1/m] and cants [m] (signed;
    0 for straights and transitions) of a segment list; ``two_s`` [m] is the rail centre
    distance. Raises ValueError as documented in :class:`~track.alignment.Alignment`."""
    if isinstance(segments, (str, bytes, Mapping)):
        raise ValueError("segments must be a list of segment mappings")
    types, lengths, k_ends, c_ends = [], [], [], []
    for index, seg in enumerate(segments):
        if not isinstance(seg, Mapping):
            raise ValueError(f"segment {index} must be a mapping, got {seg!r}")
        kind = seg.get("type")
        if kind not in SEGMENT_KEYS:
            raise ValueError(
                f"segment {index}: unknown segment type {kind!r} "
                f"(expected one of {sorted(SEGMENT_KEYS)})"
            )
        required, optional = SEGMENT_KEYS[kind]
        missing = required - set(seg)
        if missing:
            raise ValueError(f"segment {index} ({kind}): missing key(s) {sorted(missing)}")
        extra = set(seg) - required - optional
        if extra:
            raise ValueError(f"segment {index} ({kind}): unexpected key(s) {sorted(extra)}")
        length = number(seg, "length", index, positive=True)
        k = 0.0
        c = 0.0
        if kind == "curve":
            radius = number(seg, "radius", index, positive=True)
            direction = seg["direction"]
            if direction not in ("left", "right"):
                raise ValueError(
                    f"segment {index}: direction must be 'left' or 'right', got {direction!r}"
                )
            h = number(seg, "cant", index) if "cant" in seg else 0.0
            if h < 0.0:
                raise ValueError(f"segment {index}: cant must be >= 0, got {h!r}")
            if h >= two_s:
                raise ValueError(
                    f"segment {index}: cant {h} m is not smaller than the rail centre "
                    f"distance {two_s} m"
                )
            sign = 1.0 if direction == "left" else -1.0
            k = 0.0 if radius >= STRAIGHT_RADIUS else sign / radius
            c = sign * h
        types.append(kind)
        lengths.append(length)
        k_ends.append(k)
        c_ends.append(c)
    return types, lengths, k_ends, c_ends


def resolve_ramps(types: Sequence[str], lengths: Sequence[float], k_ends: Sequence[float],
                  c_ends: Sequence[float]
                  ) -> tuple[list[float], list[float], list[float], list[float]]:
    """Curvature and cant at the start and end of every segment ``(k0, k1, c0, c1)``: a run
    of transitions is one linear ramp between the neighbouring non-transition values (0
    where there is no neighbour)."""
    n = len(types)
    k0 = [0.0] * n
    k1 = [0.0] * n
    c0 = [0.0] * n
    c1 = [0.0] * n
    i = 0
    while i < n:
        if types[i] != "transition":
            k0[i] = k1[i] = k_ends[i]
            c0[i] = c1[i] = c_ends[i]
            i += 1
            continue
        j = i
        while j < n and types[j] == "transition":
            j += 1
        ka = k_ends[i - 1] if i > 0 else 0.0
        ca = c_ends[i - 1] if i > 0 else 0.0
        kb = k_ends[j] if j < n else 0.0
        cb = c_ends[j] if j < n else 0.0
        total = sum(lengths[i:j])
        acc = 0.0
        for m in range(i, j):
            fa = acc / total
            acc += lengths[m]
            fb = 1.0 if m == j - 1 else acc / total
            k0[m], k1[m] = ka + (kb - ka) * fa, ka + (kb - ka) * fb
            c0[m], c1[m] = ca + (cb - ca) * fa, ca + (cb - ca) * fb
        i = j
    return k0, k1, c0, c1


def laws(lengths: Sequence[float], k0: Sequence[float], k1: Sequence[float],
         c0: Sequence[float], c1: Sequence[float]
         ) -> tuple[list[float], list[float], list[float], list[float], list[float]]:
    """Per segment its start and end stations ``s0``, ``s1`` [m], curvature and cant rates
    ``dk`` [1/m^2], ``dc`` [-] and start heading ``h0`` [rad] (the exact integral of the
    curvature ramps)."""
    nseg = len(lengths)
    s0 = []
    acc = 0.0
    for L in lengths:
        s0.append(acc)
        acc += L
    s1 = s0[1:] + [acc]
    dk = [(k1[m] - k0[m]) / lengths[m] for m in range(nseg)]
    dc = [(c1[m] - c0[m]) / lengths[m] for m in range(nseg)]
    h0 = [0.0] * nseg
    for m in range(1, nseg):
        L = lengths[m - 1]
        h0[m] = h0[m - 1] + k0[m - 1] * L + 0.5 * dk[m - 1] * L * L
    return s0, s1, dk, dc, h0


def heading_range(s0: Sequence[float], s1: Sequence[float], k0: Sequence[float],
                  dk: Sequence[float], h0: Sequence[float], end_heading: float
                  ) -> tuple[float, float]:
    """Smallest and largest heading [rad] over the segments (segment ends, the extremum of
    a ramp's quadratic heading inside it, the start heading 0 and ``end_heading``)."""
    values = [0.0, end_heading]
    for i in range(len(s0)):
        L = s1[i] - s0[i]
        k0_i, dk_i, h0_i = k0[i], dk[i], h0[i]
        values.append(h0_i)
        values.append(h0_i + k0_i * L + 0.5 * dk_i * L * L)
        if dk_i != 0.0:
            u = -k0_i / dk_i
            if 0.0 < u < L:
                values.append(h0_i + k0_i * u + 0.5 * dk_i * u * u)
    return (min(values), max(values))


def segments_table(types: Sequence[str], s0: Sequence[float], s1: Sequence[float],
                   k_start: Sequence[float], k_end: Sequence[float],
                   c_start: Sequence[float], c_end: Sequence[float], k0: Sequence[float],
                   dk: Sequence[float], h0: Sequence[float]) -> list[dict[str, Any]]:
    """One dict per segment (:meth:`track.alignment.Alignment.segments_table`)."""
    table = []
    for i, kind in enumerate(types):
        L = s1[i] - s0[i]
        table.append(
            {
                "type": kind,
                "start": s0[i],
                "end": s1[i],
                "curvature_start": k_start[i],
                "curvature_end": k_end[i],
                "cant_start": c_start[i],
                "cant_end": c_end[i],
                "heading_start": h0[i],
                "heading_end": h0[i] + k0[i] * L + 0.5 * dk[i] * L * L,
            }
        )
    return table
