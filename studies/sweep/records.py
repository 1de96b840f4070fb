"""The files of a sweep folder and resume: the paths of a case's files, the record of its
inputs (``cases/<case_id>.inputs``), whether a case is finished (:func:`_finished`,
:func:`record_complete`), ``sweep_info.json`` and a case's line of ``sweep_timing.json``."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from studies.sweep.cases import Case

TIMING_KEYS = ("wall_time_s", "initial_state_wall_time_s")
"""Top-level summary fields that depend on the machine; they go to the timing file."""


def case_path(out_dir: Path, case_id: str) -> Path:
    """File holding a finished case's summary."""
    return Path(out_dir) / "cases" / f"{case_id}.json"


def timing_path(out_dir: Path, case_id: str) -> Path:
    """File holding a case's wall times and worker."""
    return Path(out_dir) / "cases" / f"{case_id}.timing.json"


def series_path(out_dir: Path, case_id: str) -> Path:
    """File holding a case's compact time series."""
    return Path(out_dir) / "cases" / f"{case_id}.npz"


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
