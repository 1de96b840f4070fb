"""One sweep: :func:`run_cases` runs the cases not yet finished in a folder and writes each
case's files as it finishes (see :mod:`studies.sweep`)."""

from __future__ import annotations

import json
import os
import platform
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from studies.results import json_text, prepare_output, write_atomic
from studies.sweep.backends import (_DEFAULT_BACKEND, _check_backend, _run_dask,
                                    _run_process_pool)
from studies.sweep.cases import Case, SweepResult, case_inputs_digest, longest_first
from studies.sweep.one_case import _execute, _run_case
from studies.sweep.progress import _Progress
from studies.sweep.records import (_case_timing, _finished, _inputs_record, _sweep_info,
                                   case_path, inputs_path, series_path, timing_path)
from studies.sweep.study import _STUDIES

def run_cases(cases: Sequence[Case], out_dir: str | os.PathLike, *, jobs: int | None = None,
              progress: bool = True, runner: Callable[[Case], dict] = _run_case,
              backend: str | None = None, scheduler: str | None = None) -> SweepResult:
    """Run ``cases`` (skipping those already finished in ``out_dir``) and return all summaries.

    Parameters
    ----------
    cases : sequence of Case
        Cases with unique ``case_id``.
    out_dir : path
        Study folder; summaries go to ``cases/<case_id>.json`` (see the module docstring).
    jobs : int, optional
        Worker processes (default: all cores; 1 with the process backend runs in this
        process). Ignored with a ``scheduler`` address (the cluster has its own workers).
    progress : bool
        Show a one-line progress bar with the estimated time left on stderr.
    runner : callable
        Module-level function running one case (for tests and special studies); it returns
        the summary, optionally with a compact series under :data:`SERIES_KEY`.
    backend : ``"process"`` or ``"dask"``, optional
        Where cases run (default: the :func:`sweep_backend` in force, else ``process``; a
        ``scheduler`` alone implies ``dask``).
    scheduler : str, optional
        Dask scheduler address (``tcp://host:8786``); without it the Dask backend starts a
        ``LocalCluster`` of ``jobs`` single-threaded worker processes.

    Returns
    -------
    SweepResult
        Summaries sorted by ``case_id`` (a list), with ``.info`` and ``.timing``.
    """
    out = Path(out_dir)
    ids = [c.case_id for c in cases]
    if len(set(ids)) != len(ids):
        raise ValueError("case ids of a sweep must be unique")
    if backend is None:
        backend = "dask" if scheduler else _DEFAULT_BACKEND["backend"]
    if scheduler is None and backend == "dask":
        scheduler = _DEFAULT_BACKEND["scheduler"]
    _check_backend(backend, scheduler)
    resolved: dict = {}
    digests = {c.case_id: case_inputs_digest(c, _resolved=resolved) for c in cases}
    todo = [c for c in cases if not _finished(out, c, digests[c.case_id])]
    if todo:  # a folder that cannot take the results is found before any case runs
        prepare_output(out / "cases")
    jobs = max(1, min(jobs or os.cpu_count() or 1, len(todo) or 1))
    start = time.perf_counter()
    study = _STUDIES[-1] if _STUDIES else None
    if study is None:
        bar = _Progress(len(todo), len(cases) - len(todo), progress)
    else:  # one bar over the study's sub-sweeps
        bar = study.bar
        bar.expect(len(todo), len(cases) - len(todo))
    runner_time = [0.0]
    timings: dict[str, dict] = {}

    def finished(case: Case, summary: dict, npz: bytes | None, timing: dict | None) -> None:
        if npz is not None:
            write_atomic(series_path(out, case.case_id), npz)
        if timing is not None:
            runner_time[0] += timing.get("runner_wall_time_s", 0.0)
            timings[case.case_id] = timing
            write_atomic(timing_path(out, case.case_id), json_text(timing))
        text = json_text(summary)
        write_atomic(inputs_path(out, case.case_id),
                     _inputs_record(digests[case.case_id], text, npz))
        write_atomic(case_path(out, case.case_id), text)  # last: marks it done
        bar.update(case.case_id, summary.get("status", "?"))

    if runner is _run_case and (backend == "dask" or jobs > 1):
        todo = longest_first(todo, resolved)  # the last worker to finish finishes sooner
    try:
        if not todo:
            pass
        elif backend == "dask":
            _run_dask(todo, runner, jobs, scheduler, finished)
        elif jobs == 1:
            for case in todo:
                finished(case, *_execute(runner, case))
        else:
            _run_process_pool(todo, runner, jobs, finished)
    finally:
        if study is None:
            bar.close()
    by_id = {c.case_id: c for c in cases}
    result = SweepResult(json.loads(case_path(out, i).read_text(encoding="utf-8"))
                         for i in sorted(ids))
    result.info = _sweep_info(out, [by_id[i] for i in sorted(ids)], result)
    result.timing = {"backend": backend, "scheduler": scheduler,
                     "workers": jobs if not (backend == "dask" and scheduler) else None,
                     "cases_run": len(todo), "cases_skipped": len(cases) - len(todo),
                     "wall_time_s": time.perf_counter() - start,
                     "case_wall_time_sum_s": runner_time[0], "host": platform.node()}
    if study is not None and cases:
        ran = {c.case_id for c in todo}
        study._record(out, [by_id[i] for i in sorted(ids)], result, {
            **result.timing, "cases": [_case_timing(out, s, timings.get(s["case_id"]),
                                                    skipped=s["case_id"] not in ran)
                                       for s in result]})
    elif cases:
        write_atomic(out / "sweep_info.json", json_text(result.info))
        write_atomic(out / "sweep_timing.json", json_text(result.timing))
    return result
