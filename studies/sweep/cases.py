"""The cases of a sweep: :class:`Case`, the :class:`SweepResult` of a sweep, the digest of a
case's inputs (:func:`case_inputs_digest`) and the order cases are submitted in
(:func:`longest_first`)."""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from studies.results import json_text


@dataclass(frozen=True)
class Case:
    """One run of a sweep: keyword arguments of :func:`studies.simulate` and an identifier.

    ``series_step_s`` asks for the compact time series ``cases/<case_id>.npz`` at that output
    step [s] (plain down-sampling of the recorded series; the summary's maxima are taken from
    the full series first); ``series_columns`` restricts it to those columns (default: all).
    """

    case_id: str
    vehicle: str
    track: str
    speed_kmh: float
    duration_s: float
    overrides: tuple[str, ...] = ()
    options: dict[str, Any] = field(default_factory=dict)
    labels: dict[str, Any] = field(default_factory=dict)
    series_step_s: float | None = None
    series_columns: tuple[str, ...] | None = None


class SweepResult(list):
    """The summaries of a sweep sorted by ``case_id`` (a list), with the sweep's ``info``
    (the content of ``sweep_info.json``: status counts, bytes per case) and ``timing``
    (the content of ``sweep_timing.json``)."""

    info: dict
    timing: dict


def case_inputs_digest(case: Case, *, _resolved: dict | None = None) -> str:
    """SHA-256 of everything a case's result depends on: its fields and, when they resolve,
    the vehicle and track parameter sets after the overrides (without their file paths).

    Stored beside the case file (``cases/<case_id>.inputs``, :func:`inputs_path`): a re-run
    skips a finished case only if the digest is unchanged, so editing a parameter file or an
    override re-runs the cases it touches. ``_resolved`` caches resolutions within one sweep.
    """
    from studies.simulation import resolve_case

    data: dict[str, Any] = {
        "vehicle": str(case.vehicle), "track": str(case.track),
        "overrides": list(case.overrides), "speed_kmh": case.speed_kmh,
        "duration_s": case.duration_s, "options": case.options,
        "series_step_s": case.series_step_s,
        "series_columns": None if case.series_columns is None else list(case.series_columns)}
    key = (str(case.vehicle), str(case.track), tuple(case.overrides))
    cache = {} if _resolved is None else _resolved
    if key not in cache:
        try:
            vehicle, track = resolve_case(case.vehicle, case.track,
                                          overrides=list(case.overrides))
            cache[key] = {name: {k: v for k, v in d.items() if k != "file"}
                          for name, d in (("vehicle", vehicle), ("track", track))}
        except Exception:  # unresolvable: the case runs and records its error
            cache[key] = None
    data["resolved"] = cache[key]
    return hashlib.sha256(json_text(data).encode("utf-8")).hexdigest()


def longest_first(cases: Sequence[Case], resolved: dict | None = None) -> list[Case]:
    """``cases`` by their planned number of time steps, most first
    (:func:`studies.simulation.planned_steps`; a case that does not resolve counts 0 and
    runs last, ties keep their order): workers that take the next case when one is done then
    end close together. ``resolved``: the parameter sets of :func:`case_inputs_digest`'s
    cache, used instead of loading them again."""
    from studies.simulation import planned_steps

    def steps(case: Case) -> float:
        sets = (resolved or {}).get((str(case.vehicle), str(case.track), tuple(case.overrides)))
        vehicle, track, overrides = ((sets["vehicle"], sets["track"], None) if sets
                                     else (case.vehicle, case.track, list(case.overrides)))
        try:
            return planned_steps(vehicle, track, speed_kmh=case.speed_kmh,
                                 duration_s=case.duration_s, overrides=overrides,
                                 **case.options)
        except Exception:  # noqa: BLE001 - the case itself records its error
            return 0.0

    return sorted(cases, key=steps, reverse=True)
