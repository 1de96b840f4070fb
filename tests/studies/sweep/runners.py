"""The fake runners and helpers of the sweep tests (tests/studies/sweep/): module-level
functions, so that the spawned worker processes of ``jobs=2`` can unpickle them (by the name
``tests.studies.sweep.runners``, with the repository root on ``sys.path``), and the entry
points of the tests' subprocesses (:func:`sweep_main`, :func:`orphan_main`). The runners log
each call to a file, so that "was this case run?" is observed from outside ``run_cases``.
"""

from __future__ import annotations

import json
import os
import signal
import time
from pathlib import Path

import numpy as np

from studies.sweep import SERIES_KEY, Case, _run_case, run_cases

ROOT = Path(__file__).resolve().parents[3]
"""The repository root."""


def _log(case: Case, event: str = "") -> None:
    log = case.options.get("log") or case.labels.get("log")  # labels: not passed to simulate
    if log:
        with open(log, "a", encoding="utf-8") as handle:
            handle.write(case.case_id + event + "\n")


#: Environment variable naming a file: while it exists, the cases with label k >= 1 wait (the
#: kill test kills the sweep while they wait, whatever the machine's load).
HOLD_ENV = "RAILWAY_TEST_SWEEP_HOLD"


def fake_runner(case: Case) -> dict:
    """Deterministic summary that depends on the case; optional wait and sleep."""
    wait_for = case.options.get("wait_for")
    if wait_for:  # finish only after another case has finished (safety net: 120 s)
        deadline = time.monotonic() + 120.0
        while not os.path.exists(wait_for) and time.monotonic() < deadline:
            time.sleep(0.01)
    hold = os.environ.get(HOLD_ENV)
    if hold and case.labels.get("k", 0) >= 1:  # the kill test: only case 0 may finish
        deadline = time.monotonic() + 120.0  # safety net
        while os.path.exists(hold) and time.monotonic() < deadline:
            time.sleep(0.01)
    time.sleep(case.options.get("sleep", 0.0))
    _log(case)
    done = case.options.get("done_marker")
    if done:
        Path(done).write_text("done", encoding="utf-8")
    return {"status": "ok", "case_id": case.case_id, "labels": case.labels,
            "speed_kmh": case.speed_kmh, "value": 2.0 * case.speed_kmh + len(case.case_id)}


def mixed_runner(case: Case) -> dict:
    """The real default runner for cases whose vehicle does not exist, else the fake one."""
    if case.vehicle.startswith("no_such"):
        _log(case, " real")
        return _run_case(case)
    return fake_runner(case)


def _speed(case_id: str) -> float:
    """Speed from the digits of an id like 'v080' (10 km/h without digits)."""
    return float("".join(ch for ch in case_id if ch.isdigit()) or 10.0)


def fake_cases(log: Path, ids=("v040", "v080", "v120"), **options) -> list[Case]:
    return [Case(case_id=i, vehicle="fake", track="fake", speed_kmh=_speed(i),
                 duration_s=1.0, options={"log": str(log), **options},
                 labels={"speed_kmh": _speed(i)}) for i in ids]


def logged(log: Path) -> list[str]:
    return log.read_text(encoding="utf-8").splitlines() if log.exists() else []


def summary_paths(out: Path) -> list[Path]:
    """The case summaries cases/<id>.json (not the cases/<id>.timing.json beside them)."""
    return sorted(p for p in (out / "cases").glob("*.json")
                  if not p.name.endswith(".timing.json"))


def case_files(out: Path) -> dict[str, dict]:
    return {p.stem: json.loads(p.read_text(encoding="utf-8")) for p in summary_paths(out)}


KILL_IDS = [f"case{i:02d}" for i in range(5)]


def kill_cases(log: str) -> list[Case]:
    return [Case(case_id=i, vehicle="fake", track="fake", speed_kmh=10.0 * (k + 1),
                 duration_s=1.0, options={"log": log, "sleep": 0.25}, labels={"k": k})
            for k, i in enumerate(KILL_IDS)]


def sweep_main(out: str, log: str, jobs: int) -> list[dict]:
    """Entry point of the subprocess of the kill test (and of the uninterrupted reference)."""
    return run_cases(kill_cases(log), out, jobs=jobs, progress=False, runner=fake_runner)


def raising_runner(case: Case) -> dict:
    """A runner that logs its call and then raises (a crashed worker)."""
    _log(case)
    raise RuntimeError(f"worker crashed on {case.case_id}")


def dying_runner(case: Case) -> dict:
    """Kills its own (worker) process with SIGKILL the first time it meets the case marked
    ``die_once``; otherwise the fake runner."""
    marker = case.options.get("die_once")
    if marker and not os.path.exists(marker):
        Path(marker).write_text("died", encoding="utf-8")
        os.kill(os.getpid(), signal.SIGKILL)
    return fake_runner(case)


def timed_runner(case: Case) -> dict:
    """The fake runner plus a machine-dependent wall time and a compact series."""
    summary = fake_runner(case)
    summary["wall_time_s"] = 0.123 + time.perf_counter() % 1.0
    t = np.arange(0.0, 1.0, 0.01)
    summary[SERIES_KEY] = {"t": t, "s": 1000.0 + case.speed_kmh * t, "y": np.sin(t)}
    return summary


def orphan_main(out: str, log: str) -> list[dict]:
    """Entry point of the subprocess of the orphan test: two cases that sleep 600 s (longer
    than the test waits for the workers to end: only the parent's death ends them)."""
    cases = [Case(case_id=f"slow{k}", vehicle="fake", track="fake", speed_kmh=10.0,
                  duration_s=1.0, options={"log": log, "sleep": 600.0}) for k in range(2)]
    return run_cases(cases, out, jobs=2, progress=False, runner=fake_runner)


STEP = 0.02  # [s] output step of the compact series in the real-runner tests


def tiny_cases() -> list[Case]:
    """Three tiny real simulations: a single wheelset on straight track, 0.3 s, different
    speeds and initial lateral shifts; compact series at STEP."""
    return [Case(case_id=f"tiny_{k}", vehicle="single_wheelset", track="straight",
                 speed_kmh=40.0 + 30.0 * k, duration_s=0.3,
                 options={"initial_lateral_m": 0.002 * k}, labels={"k": k}, series_step_s=STEP)
            for k in range(3)]


def sweep_files(out: Path) -> dict[str, bytes]:
    """Bytes of the case summaries, the compact series and sweep_info.json (no timing)."""
    files = {p.name: p.read_bytes() for p in summary_paths(out)}
    files.update({p.name: p.read_bytes() for p in (out / "cases").glob("*.npz")})
    files["sweep_info.json"] = (out / "sweep_info.json").read_bytes()
    return files
