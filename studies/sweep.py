"""Runs the cases of a study in parallel workers, writing each result as it finishes.

Each case's summary goes atomically to ``<out>/cases/<case_id>.json`` the moment it is done, so
a crash, a divergence or a kill never loses finished cases, and a re-run skips them (resume)
unless their inputs changed (:func:`case_inputs_digest`: a case file records the digest of
its case and of the resolved parameter sets, so an edited parameter file re-runs its cases).
A case that raises is recorded with ``status: error`` and the sweep goes on; a re-run runs
such cases again (cases that diverged or derailed are results and are kept).

Files of a sweep folder ``<out>``:

- ``cases/<case_id>.json``: the case's summary, without machine-dependent fields, so that the
  file (and every table built from these files) is byte-identical across runs, job counts,
  backends and finishing orders. It is written last: its presence marks the case finished.
- ``cases/<case_id>.inputs``: the SHA-256 digest of the case's inputs
  (:func:`case_inputs_digest`); a re-run skips the case only while it matches.
- ``cases/<case_id>.timing.json``: wall times (``wall_time_s`` of the simulation,
  ``initial_state_wall_time_s`` of its settling run, ``runner_wall_time_s`` of the whole
  case), host and process of the worker.
- ``cases/<case_id>.npz``: only for a :class:`Case` with ``series_step_s``: the case's time
  series down-sampled to that step, ``t`` and ``s`` as float64 and every other column as
  float32 (written deterministically: no time stamps in the archive). Read with
  :func:`load_series`.
- ``sweep_info.json``: counts by status and the bytes per case on disk (deterministic), of
  the cases of the last ``run_cases`` call; ``sweep_timing.json``: wall time of that call,
  backend and workers. Inside a study (:func:`study_sweep`, opened by
  :func:`studies.registry.run_study`) both cover every ``run_cases`` call of the study (its
  sub-sweeps): ``sweep_info.json`` all cases of the folder, ``sweep_timing.json`` the totals
  (same keys, plus ``sub_sweeps``, ``cases``, ``sweep_wall_time_s``) and ``sweeps``, one
  record per sub-sweep with its own totals and ``cases``: each case's ``status``,
  ``skipped`` and wall times. The study shows one progress bar over all its sub-sweeps.

Backends: ``process`` (a pool of spawned worker processes on this machine) or ``dask`` (Dask
distributed: a ``LocalCluster`` of ``jobs`` single-threaded worker processes, or the existing
cluster whose scheduler address is given). Both submit the same module-level function and the
files are written by the calling process, so a cluster needs no shared file system; its
workers must be able to import this package and the runner's module. A study selects neither:
:func:`sweep_backend` (used by ``python -m studies run NAME --backend dask --scheduler ADDR``)
sets the default for every ``run_cases`` call inside it.
"""

from __future__ import annotations

import hashlib
import io
import json
import logging
import os
import platform
import sys
import time
import uuid
import zipfile
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from studies.results import json_text, prepare_output, write_atomic

BACKENDS = ("process", "dask")
"""Names accepted by ``run_cases(backend=...)``."""

SERIES_KEY = "_timeseries"
"""Key under which a runner may return a compact time series (dict of arrays) with its
summary; the sweep moves it into ``cases/<case_id>.npz``."""

TIMING_KEYS = ("wall_time_s", "initial_state_wall_time_s")
"""Top-level summary fields that depend on the machine; they go to the timing file."""

DOUBLE_COLUMNS = ("t", "s")
"""Time-series columns kept in float64 (time and station need more than float32's 7 digits
over a long run); all others are stored as float32."""

_DEFAULT_BACKEND: dict[str, Any] = {"backend": "process", "scheduler": None}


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


# --------------------------------------------------------------------------------------------
# compact time series


def compact_series(table: Mapping[str, np.ndarray], step_s: float,
                   columns: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """Down-sample a time-series table to about ``step_s`` and narrow its floats.

    Every k-th sample is kept, k = round(step_s / recorded step) (at least 1; no filtering:
    use the full series for maxima), and the last one. ``t`` and ``s`` stay float64, other columns become
    float32 (relative precision 6e-8, ample for forces, displacements and angles).

    Raises
    ------
    KeyError
        A requested column is not in the table.
    ValueError
        ``step_s`` is not positive.
    """
    if not (step_s is not None and step_s > 0.0):
        raise ValueError(f"series_step_s: expected a positive number [s], got {step_s!r}")
    names = list(table) if columns is None else list(columns)
    missing = [c for c in names if c not in table]
    if missing:
        raise KeyError(f"series column(s) not in the time series: {', '.join(missing)}")
    t = np.asarray(table["t"], dtype=float)
    stride = 1
    if len(t) > 1:
        recorded = float(np.median(np.diff(t)))
        if recorded > 0.0:
            stride = max(1, int(round(step_s / recorded)))
    keep = ["t", *[c for c in names if c != "t"]] if "t" in table else names
    rows = np.arange(0, len(t), stride)
    if len(t) and rows[-1] != len(t) - 1:  # the run's last instant, whatever the stride
        rows = np.append(rows, len(t) - 1)
    return {c: np.ascontiguousarray(np.asarray(table[c])[rows],
                                    dtype=np.float64 if c in DOUBLE_COLUMNS else np.float32)
            for c in keep}


def series_npz_bytes(series: Mapping[str, np.ndarray]) -> bytes:
    """A ``.npz`` archive (deflate) of ``series``, byte-identical for identical arrays.

    Layout (few archive members, so that the per-column overhead stays small): the float64
    columns under their own names (``t``, ``s``), all other columns stacked into one float32
    array ``float32_values`` (one row per column) named by the string array
    ``float32_columns``. Unlike :func:`numpy.savez_compressed` no clock time is stored.
    :func:`load_series` turns it back into a dict of columns.
    """
    wide = {k: np.asarray(v) for k, v in series.items() if np.asarray(v).dtype == np.float64}
    narrow = [k for k in series if k not in wide]
    members = dict(wide)
    if narrow:
        members["float32_columns"] = np.asarray(narrow, dtype=str)
        members["float32_values"] = np.stack([np.asarray(series[k], dtype=np.float32)
                                              for k in narrow])
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED,
                         compresslevel=9) as archive:
        for name, values in members.items():
            array = io.BytesIO()
            np.lib.format.write_array(array, np.ascontiguousarray(values), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, array.getvalue(), compresslevel=9)
    return buffer.getvalue()


def load_series(out_dir: str | os.PathLike, case_id: str) -> dict[str, np.ndarray]:
    """The compact time series of a finished case (``cases/<case_id>.npz``): a dict of
    columns, ``t`` first (float64 ``t`` and ``s``, float32 for the others)."""
    with np.load(series_path(Path(out_dir), case_id), allow_pickle=False) as data:
        out = {name: data[name] for name in data.files
               if name not in ("float32_columns", "float32_values")}
        if "float32_columns" in data.files:
            values = data["float32_values"]
            out.update({str(name): values[i] for i, name in enumerate(data["float32_columns"])})
    return out


# --------------------------------------------------------------------------------------------
# running one case (in a worker)


def steady_outer_wear_index(table: Mapping[str, np.ndarray]) -> dict[str, float] | None:
    """Per wheelset, the mean wear index of the wheel on the outer rail over the steady
    curving window (:func:`studies.metrics.steady_curve_mask`) [N]; None on straight track."""
    from studies.metrics import steady_curve_mask, wheelset_names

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


# --------------------------------------------------------------------------------------------
# files


def case_path(out_dir: Path, case_id: str) -> Path:
    """File holding a finished case's summary."""
    return Path(out_dir) / "cases" / f"{case_id}.json"


def timing_path(out_dir: Path, case_id: str) -> Path:
    """File holding a case's wall times and worker."""
    return Path(out_dir) / "cases" / f"{case_id}.timing.json"


def series_path(out_dir: Path, case_id: str) -> Path:
    """File holding a case's compact time series."""
    return Path(out_dir) / "cases" / f"{case_id}.npz"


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


def inputs_path(out_dir: Path, case_id: str) -> Path:
    """File holding the digest of a finished case's inputs (:func:`case_inputs_digest`)."""
    return Path(out_dir) / "cases" / f"{case_id}.inputs"


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _inputs_record(digest: str, case_text: str, npz: bytes | None) -> str:
    """Text of ``cases/<case_id>.inputs``: the inputs digest and the SHA-256 of the case file
    and of its ``.npz`` (``-`` without), so that a resume recognises a truncated or edited
    file (issue 14)."""
    series = _sha256(npz) if npz is not None else "-"
    return f"inputs {digest}\ncase {_sha256(case_text.encode('utf-8'))}\nseries {series}\n"


def _finished(out: Path, case: Case, digest: str) -> bool:
    """The case file holds a result (not a recorded error) of the same inputs, and it and
    the compact series (if the case asks for one) are the files written then: their
    SHA-256 match the record beside them (a truncated ``.npz``, or a case file that is valid
    JSON but incomplete, runs the case again)."""
    try:
        record = dict(line.split(" ", 1) for line in
                      inputs_path(out, case.case_id).read_text(encoding="utf-8").splitlines())
        raw = case_path(out, case.case_id).read_bytes()
        if record.get("inputs") != digest or record.get("case") != _sha256(raw):
            return False
        summary = json.loads(raw.decode("utf-8"))
        if (not isinstance(summary, dict) or summary.get("status") in (None, "error")
                or not record_complete(summary)):
            return False
        if case.series_step_s is not None:
            return record.get("series") == _sha256(series_path(out, case.case_id).read_bytes())
        return True
    except (OSError, ValueError):
        return False


def record_complete(summary: Mapping) -> bool:
    """Whether a case's summary of a :func:`studies.simulation.simulate` run that says ``ok``
    recorded up to its requested duration (``recorded_until_s`` equal to ``duration_s`` to
    1 us): a case file written before the summary had these keys, or by a run that lost its
    end, is run again. Another runner's summary (without ``simulated_time_s``) and a run
    that stopped (derailed, diverged) count as complete."""
    if summary.get("status") != "ok" or "simulated_time_s" not in summary:
        return True
    until, duration = summary.get("recorded_until_s"), summary.get("duration_s")
    return (isinstance(until, (int, float)) and isinstance(duration, (int, float))
            and abs(until - duration) <= 1.0e-6)


def _sweep_info(out: Path, cases: Sequence[Case], summaries: Sequence[dict]) -> dict:
    statuses: dict[str, int] = {}
    for s in summaries:
        statuses[s.get("status", "?")] = statuses.get(s.get("status", "?"), 0) + 1
    json_bytes = [case_path(out, c.case_id).stat().st_size for c in cases]
    npz_bytes = [series_path(out, c.case_id).stat().st_size for c in cases
                 if series_path(out, c.case_id).is_file()]
    n = len(cases)
    return {
        "cases": n,
        "status_counts": dict(sorted(statuses.items())),
        "cases_with_series": len(npz_bytes),
        "bytes": {
            "case_json_total": sum(json_bytes),
            "series_npz_total": sum(npz_bytes),
            "total": sum(json_bytes) + sum(npz_bytes),
            "per_case_mean": (sum(json_bytes) + sum(npz_bytes)) / n if n else 0.0,
            "case_json_per_case_mean": sum(json_bytes) / n if n else 0.0,
            "series_npz_per_case_mean": sum(npz_bytes) / len(npz_bytes) if npz_bytes else 0.0,
            "series_npz_per_case_max": max(npz_bytes, default=0),
        },
    }


# --------------------------------------------------------------------------------------------
# progress


def _clock(seconds: float) -> str:
    seconds = int(round(max(0.0, seconds)))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class _Progress:
    """One-line progress bar with an estimate of the time left, on stderr.

    On a terminal the line is redrawn in place; otherwise (a log file) one line per update.
    A study's bar (:class:`StudySweep`) also counts the cases found finished (``found``) and
    runs over every sub-sweep: :meth:`expect` grows its total when a sub-sweep has more cases
    than planned; while ``at_most`` the total is an upper bound (a bisection may need fewer).
    """

    WIDTH = 24

    def __init__(self, total: int, skipped: int, enabled: bool, stream=None) -> None:
        self.total, self.skipped, self.enabled = total, skipped, enabled
        self.stream = stream if stream is not None else sys.stderr
        self.done = self.errors = self.found = 0
        self.at_most = False
        self.start = time.perf_counter()
        self.width = 0
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        if enabled and skipped:
            print(f"  {skipped} finished case(s) found, skipped", file=self.stream, flush=True)

    @property
    def count(self) -> int:
        """Cases accounted for: run now, and (in a study's bar) found finished."""
        return self.done + self.found

    def expect(self, pending: int, found: int = 0) -> None:
        """A sub-sweep starts with ``pending`` cases to run and ``found`` found finished."""
        self.found += found
        self.total = max(self.total, self.count + pending)

    def line(self, last: str = "") -> str:
        elapsed = time.perf_counter() - self.start
        share = min(1.0, self.count / self.total) if self.total else 1.0
        filled = int(round(self.WIDTH * share))
        left = self.total - self.count
        eta = elapsed / self.done * left if self.done else float("nan")
        eta_text = _clock(eta) if self.done else "?"
        bound = " at most" if self.at_most and left else ""
        text = (f"  [{'#' * filled}{'.' * (self.WIDTH - filled)}] {self.count}/{self.total}"
                f"{bound}  elapsed {_clock(elapsed)}  left ~{eta_text}")
        if self.found:
            text += f"  ({self.found} found finished)"
        if self.errors:
            text += f"  errors {self.errors}"
        return text + (f"  {last}" if last else "")

    def _draw(self, text: str) -> None:
        if self.tty:
            pad = max(0, self.width - len(text))
            self.stream.write("\r" + text + " " * pad)
            self.width = len(text)
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def update(self, case_id: str, status: str) -> None:
        self.done += 1
        self.errors += status == "error"
        if self.enabled:
            self._draw(self.line(f"{case_id}: {status}"))

    def finish(self) -> None:
        """End of a study: the total becomes the cases there were; the final line is drawn."""
        if self.enabled and (self.total != self.count or (self.found and not self.done)):
            self.total = self.count
            self._draw(self.line("done"))
        self.total = self.count

    def close(self) -> None:
        if self.enabled and self.tty and self.width:
            self.stream.write("\n")
            self.stream.flush()


# --------------------------------------------------------------------------------------------
# a study of many sweeps

#: The studies in progress (innermost last): :func:`study_sweep`.
_STUDIES: list["StudySweep"] = []


class StudySweep:
    """The sweeps of one study: one progress bar and one ``sweep_timing.json`` over all of them.

    Made by :func:`study_sweep`. Every :func:`run_cases` call inside it is a *sub-sweep*: its
    cases advance the study's bar (cases found finished count at once), and its record (folder,
    counts, wall time, every case with its timing) is added to the study's
    ``<out_dir>/sweep_timing.json``, rewritten after each sub-sweep. ``sweep_info.json`` of a
    folder covers every case the study ran into it. Nested in another study (a study that runs
    studies), it shares that study's bar and its sub-sweeps are recorded in both files.
    """

    def __init__(self, out_dir: str | os.PathLike, *, total: int, progress: bool,
                 parent: "StudySweep | None" = None) -> None:
        self.out = Path(out_dir)
        self.parent = parent
        self.bar = parent.bar if parent is not None else _Progress(0, 0, progress)
        self.start = time.perf_counter()
        self.sweeps: list[dict] = []
        self.folders: dict[Path, dict[str, tuple[Case, dict]]] = {}
        self.expect_cases(total)

    def expect_cases(self, cases: int, *, at_most: bool = False) -> None:
        """Add ``cases`` to the bar's total (``at_most``: an upper bound, e.g. bisections)."""
        self.bar.total += int(cases)
        self.bar.at_most = self.bar.at_most or at_most

    def _record(self, out: Path, cases: Sequence[Case], summaries: Sequence[dict],
                record: dict) -> None:
        try:
            folder = str(out.relative_to(self.out)) or "."
        except ValueError:
            folder = str(out)
        self.sweeps.append({"sweep": len(self.sweeps) + 1, "folder": folder, **record})
        known = self.folders.setdefault(out, {})
        for case, summary in zip(cases, summaries):
            known[case.case_id] = (case, summary)
        ids = sorted(known)
        write_atomic(out / "sweep_info.json", json_text(
            _sweep_info(out, [known[i][0] for i in ids], [known[i][1] for i in ids])))
        if self.sweeps:
            write_atomic(self.out / "sweep_timing.json", json_text(self.timing()))
        if self.parent is not None:
            self.parent._record(out, cases, summaries, record)

    def timing(self) -> dict:
        """The content of the study's ``sweep_timing.json``: totals, then every sub-sweep."""
        sweeps = self.sweeps
        backends = sorted({w["backend"] for w in sweeps})
        return {"backend": backends[0] if len(backends) == 1 else backends,
                "scheduler": next((w["scheduler"] for w in sweeps if w["scheduler"]), None),
                "workers": max((w["workers"] or 0 for w in sweeps), default=0) or None,
                "sub_sweeps": len(sweeps),
                "cases": sum(w["cases_run"] + w["cases_skipped"] for w in sweeps),
                "cases_run": sum(w["cases_run"] for w in sweeps),
                "cases_skipped": sum(w["cases_skipped"] for w in sweeps),
                "wall_time_s": time.perf_counter() - self.start,
                "sweep_wall_time_s": sum(w["wall_time_s"] for w in sweeps),
                "case_wall_time_sum_s": sum(w["case_wall_time_sum_s"] for w in sweeps),
                "host": platform.node(), "sweeps": sweeps}


@contextmanager
def study_sweep(out_dir: str | os.PathLike, *, total: int = 0, progress: bool = True
                ) -> Iterator[StudySweep]:
    """Run the sweeps inside as one study: one progress bar, one ``sweep_timing.json``.

    :func:`studies.registry.run_study` opens one around every study; a study declares the
    cases it plans with :func:`expect_cases` (or ``total``), else the bar grows with each
    sub-sweep.

    Parameters
    ----------
    out_dir : path
        The study's folder (``sweep_timing.json`` goes there).
    total : int
        Cases the study plans (found finished ones included); 0 if not known.
    progress : bool
        Show the bar on stderr (a nested study uses its parent's bar).
    """
    parent = _STUDIES[-1] if _STUDIES else None
    study = StudySweep(out_dir, total=total, progress=progress, parent=parent)
    _STUDIES.append(study)
    try:
        yield study
    finally:
        _STUDIES.remove(study)
        if parent is None:
            study.bar.finish()
            study.bar.close()
        if study.sweeps:
            write_atomic(study.out / "sweep_timing.json", json_text(study.timing()))


def expect_cases(cases: int, *, at_most: bool = False) -> None:
    """Tell the study in progress (:func:`study_sweep`) that it will run ``cases`` more cases
    (``at_most``: an upper bound); nothing outside a study."""
    if _STUDIES:
        _STUDIES[-1].expect_cases(cases, at_most=at_most)


# --------------------------------------------------------------------------------------------
# backends


def _check_backend(backend: str, scheduler: str | None) -> None:
    if backend not in BACKENDS:
        raise ValueError(f"sweep backend: expected one of {', '.join(BACKENDS)}, "
                         f"got {backend!r}")
    if scheduler and backend != "dask":
        raise ValueError(f"sweep backend {backend!r} takes no scheduler address "
                         f"({scheduler!r}); use backend 'dask'")


@contextmanager
def sweep_backend(backend: str = "process", scheduler: str | None = None) -> Iterator[None]:
    """Default backend (and Dask scheduler address) of the ``run_cases`` calls inside.

    Lets a study run on a Dask cluster without changing its code::

        with sweep_backend("dask", "tcp://scheduler:8786"):
            studies.registry.run_study("curving")
    """
    _check_backend(backend, scheduler)
    previous = dict(_DEFAULT_BACKEND)
    _DEFAULT_BACKEND.update(backend=backend, scheduler=scheduler)
    try:
        yield
    finally:
        _DEFAULT_BACKEND.clear()
        _DEFAULT_BACKEND.update(previous)


def _end_with_parent(parent: int) -> None:
    """Initializer of a pool worker: end it when the sweep's process ends, even by SIGKILL
    (issue 14: orphaned workers went on simulating). Linux: the kernel's parent-death
    signal; everywhere: a daemon thread that exits once the parent is gone."""
    if sys.platform.startswith("linux"):
        try:
            import ctypes
            import signal

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass
    import threading

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, name="end-with-parent", daemon=True).start()
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)


def _run_process_pool(todo, runner, jobs, finished) -> None:
    with ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn"),
                             initializer=_end_with_parent,
                             initargs=(os.getpid(),)) as pool:
        futures = {pool.submit(_execute, runner, c): c for c in todo}
        for fut in as_completed(futures):
            case = futures[fut]
            try:
                result = fut.result()
            except Exception as err:  # a worker that died
                result = (_error_summary(case, err), None, None)
            finished(case, *result)


def _run_dask(todo, runner, jobs, scheduler, finished) -> None:
    try:
        from distributed import Client, LocalCluster
        from distributed import as_completed as dask_completed
    except ImportError:
        raise ImportError("sweep backend 'dask' needs Dask distributed: "
                          "pip install 'railway-exudyn[distributed]'") from None
    token = uuid.uuid4().hex[:8]
    with ExitStack() as stack:
        if scheduler:
            client = stack.enter_context(Client(scheduler))
        else:  # single-threaded workers: one Exudyn solve per process, as in the process pool
            cluster = stack.enter_context(LocalCluster(
                n_workers=jobs, threads_per_worker=1, processes=True, dashboard_address=None,
                silence_logs=logging.ERROR))
            client = stack.enter_context(Client(cluster))
        futures = {client.submit(_execute, runner, c, key=f"case-{c.case_id}-{token}",
                                 pure=False): c for c in todo}
        for fut in dask_completed(list(futures)):
            case = futures[fut]
            try:
                result = fut.result()
            except Exception as err:  # a worker that died (KilledWorker) or lost
                result = (_error_summary(case, err), None, None)
            finished(case, *result)
            fut.release()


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


def _case_timing(out: Path, summary: dict, timing: dict | None, *, skipped: bool) -> dict:
    """A case's line of a study's ``sweep_timing.json``: status and wall times (a case found
    finished: those of the run that made it, from its timing file, and ``skipped``)."""
    if timing is None:
        try:
            timing = json.loads(timing_path(out, summary["case_id"]).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            timing = {}
    line = {"case_id": summary["case_id"], "status": summary.get("status"), "skipped": skipped}
    for key in ("runner_wall_time_s", *TIMING_KEYS):
        if key in timing:
            line[key] = timing[key]
    return line
