"""Running one case where it is submitted (a worker process, a Dask worker or this process):
the default runner :func:`_run_case` (:func:`studies.simulation.simulate` and the summary
fields a sweep adds) and :func:`_execute`, which splits a runner's result into summary,
``.npz`` bytes and timing."""

from __future__ import annotations

import os
import platform
import time
from collections.abc import Callable, Mapping

import numpy as np

from studies.sweep.cases import Case
from studies.sweep.records import TIMING_KEYS
from studies.sweep.series import SERIES_KEY, compact_series, series_npz_bytes



def steady_outer_wear_index(table: Mapping[str, np.ndarray]) -> dict[str, float] | None:
    """Per wheelset, the mean wear index of the wheel on the outer rail over the steady
    curving window (:func:`studies.evaluation.metrics.steady_curve_mask`) [N]; None on
    straight track."""
    from studies.evaluation.metrics import steady_curve_mask, wheelset_names

    mask = steady_curve_mask(table)
    if not mask.any():
        return None
    outer = "right" if np.mean(table["track.curvature"][mask]) > 0.0 else "left"
    return {ws: float(np.mean(table[f"{ws}.{outer}.wear_index"][mask]))
            for ws in wheelset_names(table) if f"{ws}.{outer}.wear_index" in table}


def _run_case(case: Case) -> dict:
    from studies.simulation import simulate

    try:
        result = simulate(case.vehicle, case.track, speed_kmh=case.speed_kmh,
                          duration_s=case.duration_s, overrides=list(case.overrides),
                          **case.options)
        summary = dict(result.summary)
        summary["leading_wheelset_outer_rail_deflection_max_m"] = float(
            result["ws1.outer_rail_deflection"].max())
        summary["steady_outer_wear_index_N"] = steady_outer_wear_index(result.timeseries)
        if case.series_step_s is not None:
            summary[SERIES_KEY] = compact_series(result.timeseries, case.series_step_s,
                                                 case.series_columns)
    except Exception as err:  # a failed case is data, not the end of the sweep
        return _error_summary(case, err)
    summary["case_id"] = case.case_id
    summary["labels"] = case.labels
    return summary


def _error_summary(case: Case, err: BaseException) -> dict:
    return {"status": "error", "cause": f"{type(err).__name__}: {err}", "case_id": case.case_id,
            "labels": case.labels}


def _execute(runner: Callable[[Case], dict], case: Case) -> tuple[dict, bytes | None, dict]:
    """Run one case where it is submitted (worker process, Dask worker or this process).

    Returns the machine-independent summary, the ``.npz`` bytes of its compact series (or
    None) and its timing record.
    """
    start = time.perf_counter()
    try:
        summary = dict(runner(case))
    except Exception as err:
        summary = _error_summary(case, err)
    series = summary.pop(SERIES_KEY, None)
    npz = None
    if series is not None:
        try:
            npz = series_npz_bytes(series)
        except Exception as err:
            summary = _error_summary(case, err)
    timing = {"case_id": case.case_id, "host": platform.node(), "pid": os.getpid()}
    for key in TIMING_KEYS:
        if key in summary:
            timing[key] = summary.pop(key)
    timing["runner_wall_time_s"] = time.perf_counter() - start
    return summary, npz, timing
