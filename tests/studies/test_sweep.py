"""Tests of the sweep runner studies/sweep.py: one JSON per case, error capture, resume, kill,
machine-independent case files, timing files, compact series, the Dask backend.

The requirements checked are those of the module docstring: each case's summary goes
atomically to ``<out>/cases/<case_id>.json`` when it finishes, a crash or kill never loses
finished cases, a re-run skips them, a case that raises is recorded with ``status: error`` and
the sweep goes on; ``run_cases`` returns the summaries sorted by ``case_id``. Case files hold
no wall times (those go to ``cases/<case_id>.timing.json``), so they are byte-identical across
job counts and backends; a Dask ``LocalCluster`` gives the same files as the process pool.

The fake runners are module-level functions so that the spawned worker processes of
``jobs=2`` can unpickle them (by the name ``tests.studies.test_sweep``, with the repository
root on ``sys.path``). They log each call to a file, so that "was this case run?" is observed
from outside ``run_cases``.
"""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from studies.sweep import (SERIES_KEY, Case, _run_case, case_path, expect_cases, inputs_path,
                           load_series, run_cases, series_path, study_sweep, sweep_backend,
                           timing_path)

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _root_on_path(monkeypatch):
    """Spawned workers import this module by name; they inherit the parent's sys.path."""
    monkeypatch.syspath_prepend(str(ROOT))


# --------------------------------------------------------------------------------------------
# fake runners (module level: they must pickle)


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


# --------------------------------------------------------------------------------------------
# tests


@pytest.mark.parametrize("jobs", [1, 2])
def test_every_case_gets_its_own_json(tmp_path, jobs):
    """Requirement: one file cases/<case_id>.json per case holding that case's summary, and
    the returned summaries are those files."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    cases = fake_cases(log)
    summaries = run_cases(cases, out, jobs=jobs, progress=False, runner=fake_runner)
    files = case_files(out)
    assert sorted(files) == ["v040", "v080", "v120"]
    for case in cases:
        data = files[case.case_id]
        assert case_path(out, case.case_id).is_file()
        assert data["case_id"] == case.case_id
        assert data["value"] == 2.0 * case.speed_kmh + 4
        assert data["labels"] == {"speed_kmh": case.speed_kmh}
    assert summaries == [files[i] for i in sorted(files)]
    assert sorted(logged(log)) == ["v040", "v080", "v120"]
    leftovers = [p.name for p in (out / "cases").iterdir()
                 if not p.name.endswith((".json", ".inputs"))]
    assert leftovers == []  # no temporary files


@pytest.mark.parametrize("jobs", [1, 2])
def test_failing_case_is_recorded_and_others_finish(tmp_path, jobs):
    """Requirement: a case that raises inside the default runner ``_run_case`` (here: a vehicle
    set that does not exist) is recorded with status 'error' and its cause, and the other
    cases still finish."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    good = fake_cases(log, ids=("a_ok", "c_ok"))
    bad = Case(case_id="b_bad", vehicle="no_such_vehicle", track="straight", speed_kmh=50.0,
               duration_s=1.0, labels={"what": "bad", "log": str(log)})
    summaries = run_cases([good[0], bad, good[1]], out, jobs=jobs, progress=False,
                          runner=mixed_runner)
    by_id = {s["case_id"]: s for s in summaries}
    assert [s["case_id"] for s in summaries] == ["a_ok", "b_bad", "c_ok"]
    assert by_id["b_bad"]["status"] == "error"
    assert "ParameterError" in by_id["b_bad"]["cause"]
    assert "no_such_vehicle" in by_id["b_bad"]["cause"]
    assert by_id["b_bad"]["labels"] == {"what": "bad", "log": str(log)}
    assert by_id["a_ok"]["status"] == by_id["c_ok"]["status"] == "ok"
    assert "b_bad real" in logged(log)  # the real runner handled the bad case
    assert case_files(out)["b_bad"]["status"] == "error"


def test_default_runner_error_and_success(tmp_path):
    """Requirement: with the default runner, bad parameter sets and bad overrides become
    'error' records naming the cause, and a good (tiny) simulation beside them is 'ok' with
    the leading-wheelset rail deflection added to its summary."""
    out = tmp_path / "study"
    cases = [
        Case("bad_override", "single_wheelset", "straight", 30.0, 0.05,
             overrides=("vehicle.wheelset.conicty=0.1",)),
        Case("bad_track", "single_wheelset", "no_such_track", 30.0, 0.05),
        Case("good", "single_wheelset", "straight", 30.0, 0.05, options={"progress": False},
             labels={"v": 30}),
    ]
    summaries = {s["case_id"]: s for s in run_cases(cases, out, jobs=1, progress=False)}
    assert summaries["bad_override"]["status"] == "error"
    assert "conicity" in summaries["bad_override"]["cause"]
    assert summaries["bad_track"]["status"] == "error"
    assert "no_such_track" in summaries["bad_track"]["cause"]
    good = summaries["good"]
    assert good["status"] == "ok", good.get("cause")
    assert good["labels"] == {"v": 30}
    assert good["leading_wheelset_outer_rail_deflection_max_m"] == pytest.approx(0.0, abs=1e-9)
    assert sorted(case_files(out)) == ["bad_override", "bad_track", "good"]


@pytest.mark.parametrize("jobs", [1, 2])
def test_rerun_skips_finished_cases(tmp_path, jobs):
    """Requirement (resume): a re-run runs only the cases without a file, leaves the finished
    files untouched and still returns every summary."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    first = fake_cases(log, ids=("v040", "v080", "v120"))
    run_cases(first, out, jobs=jobs, progress=False, runner=fake_runner)
    assert sorted(logged(log)) == ["v040", "v080", "v120"]
    before = {p.name: p.read_bytes() for p in (out / "cases").iterdir()}

    case_path(out, "v080").unlink()  # as if that case had never finished
    more = fake_cases(log, ids=("v040", "v080", "v120", "v160"))
    summaries = run_cases(more, out, jobs=jobs, progress=False, runner=fake_runner)
    assert sorted(logged(log)[3:]) == ["v080", "v160"]
    assert [s["case_id"] for s in summaries] == ["v040", "v080", "v120", "v160"]
    after = {p.name: p.read_bytes() for p in (out / "cases").iterdir()}
    for name in ("v040.json", "v120.json"):
        assert after[name] == before[name]
    assert after["v080.json"] == before["v080.json"]  # deterministic runner: same result

    run_cases(more, out, jobs=jobs, progress=False, runner=fake_runner)
    assert len(logged(log)) == 5  # everything finished: nothing runs


def test_duplicate_case_ids_raise(tmp_path):
    """Requirement: case ids must be unique (each names its own file): ValueError, and nothing
    is run or written."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    cases = fake_cases(log, ids=("v040", "v080", "v040"))
    with pytest.raises(ValueError, match="unique"):
        run_cases(cases, out, jobs=1, progress=False, runner=fake_runner)
    assert logged(log) == []
    assert not out.exists()


def test_results_sorted_by_case_id_serial(tmp_path):
    """Requirement: the summaries come back sorted by case_id, not in the order given or run."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    cases = fake_cases(log, ids=("v120", "v040", "v080"))
    summaries = run_cases(cases, out, jobs=1, progress=False, runner=fake_runner)
    assert logged(log) == ["v120", "v040", "v080"]  # run in the order given
    assert [s["case_id"] for s in summaries] == ["v040", "v080", "v120"]


def test_results_sorted_by_case_id_parallel(tmp_path):
    """Requirement: with two workers, a case finishing last (it waits for the one after it)
    still comes back in case_id order."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    marker = tmp_path / "b_done"
    a, b, c = fake_cases(log, ids=("v040", "v080", "v120"))
    a = Case(a.case_id, a.vehicle, a.track, a.speed_kmh, a.duration_s,
             options={**a.options, "wait_for": str(marker)}, labels=a.labels)
    b = Case(b.case_id, b.vehicle, b.track, b.speed_kmh, b.duration_s,
             options={**b.options, "done_marker": str(marker)}, labels=b.labels)
    summaries = run_cases([a, b, c], out, jobs=2, progress=False, runner=fake_runner)
    order = logged(log)
    assert order.index("v080") < order.index("v040")  # the scenario: a finished after b
    assert [s["case_id"] for s in summaries] == ["v040", "v080", "v120"]


# --------------------------------------------------------------------------------------------
# kill and resume

KILL_IDS = [f"case{i:02d}" for i in range(5)]


def kill_cases(log: str) -> list[Case]:
    return [Case(case_id=i, vehicle="fake", track="fake", speed_kmh=10.0 * (k + 1),
                 duration_s=1.0, options={"log": log, "sleep": 0.25}, labels={"k": k})
            for k, i in enumerate(KILL_IDS)]


def sweep_main(out: str, log: str, jobs: int) -> list[dict]:
    """Entry point of the subprocess of the kill test (and of the uninterrupted reference)."""
    return run_cases(kill_cases(log), out, jobs=jobs, progress=False, runner=fake_runner)


def _start_sweep(out: Path, log: Path, jobs: int, hold: Path) -> subprocess.Popen:
    code = ("import sys; from tests.studies.test_sweep import sweep_main; "
            "sweep_main(sys.argv[1], sys.argv[2], int(sys.argv[3]))")
    env = dict(os.environ)
    env[HOLD_ENV] = str(hold)
    env["PYTHONPATH"] = str(ROOT)
    return subprocess.Popen([sys.executable, "-c", code, str(out), str(log), str(jobs)],
                            cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)


@pytest.mark.skipif(sys.platform == "win32", reason="kills a POSIX process group")
@pytest.mark.parametrize("jobs", [1, 2])
def test_killed_sweep_resumes_to_the_same_result(tmp_path, jobs):
    """Requirement: a kill (SIGKILL, no clean-up) never loses finished cases nor leaves a
    partial case file; re-running finishes the sweep without redoing the finished cases, and
    the final summaries equal those of an uninterrupted run, byte for byte."""
    out, log = tmp_path / "killed", tmp_path / "killed.log"
    hold = tmp_path / "hold"  # cases 1-4 wait while it exists: the kill finds them unfinished
    hold.write_text("hold", encoding="utf-8")
    proc = _start_sweep(out, log, jobs, hold)
    try:
        deadline = time.monotonic() + 120.0  # safety net
        while not summary_paths(out):
            if proc.poll() is not None:
                pytest.fail(f"sweep ended before the kill: {proc.stderr.read().decode()}")
            assert time.monotonic() < deadline, "no case finished within 120 s"
            time.sleep(0.005)
        os.kill(proc.pid, signal.SIGKILL)  # the sweep first: it must not see its workers die
        proc.wait(timeout=120)
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # then its workers, which we started
        except ProcessLookupError:  # jobs=1: the sweep had none
            pass
    finally:
        hold.unlink()
        proc.wait(timeout=120)
        proc.stdout.close()
        proc.stderr.close()
    assert proc.returncode == -signal.SIGKILL
    survived = case_files(out)  # every file there parses: none is partial
    assert 1 <= len(survived) < len(KILL_IDS), (
        "all cases were on disk when the first file appeared: are files written only at the end?")
    calls_before = len(logged(log))

    resumed = sweep_main(str(out), str(log), jobs)
    rerun = logged(log)[calls_before:]
    assert not set(rerun) & set(survived), "finished cases were run again"
    assert set(rerun) | set(survived) == set(KILL_IDS)

    ref_out, ref_log = tmp_path / "reference", tmp_path / "reference.log"
    reference = sweep_main(str(ref_out), str(ref_log), 1)
    assert resumed == reference
    files = {p.name: p.read_bytes() for p in summary_paths(out)}
    ref_files = {p.name: p.read_bytes() for p in summary_paths(ref_out)}
    assert files == ref_files


def raising_runner(case: Case) -> dict:
    """A runner that logs its call and then raises (a crashed worker)."""
    _log(case)
    raise RuntimeError(f"worker crashed on {case.case_id}")


@pytest.mark.parametrize("jobs", [1, 2])
def test_errors_are_recorded_and_retried(tmp_path, jobs):
    """Requirement: a runner that raises loses no finished case: it is recorded as 'error' with
    its cause, and a re-run runs it again (an error is not a result), while cases with results
    are skipped."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    cases = fake_cases(log, ids=("v040", "v080"))
    run_cases(cases[:1], out, jobs=1, progress=False, runner=fake_runner)
    summaries = run_cases(cases, out, jobs=jobs, progress=False, runner=raising_runner)
    assert [s["status"] for s in summaries] == ["ok", "error"]
    assert "worker crashed on v080" in summaries[1]["cause"]
    run_cases(cases, out, jobs=jobs, progress=False, runner=fake_runner)
    assert logged(log) == ["v040", "v080", "v080"]
    assert case_files(out)["v080"]["status"] == "ok"


# --------------------------------------------------------------------------------------------
# a worker process killed part-way


def dying_runner(case: Case) -> dict:
    """Kills its own (worker) process with SIGKILL the first time it meets the case marked
    ``die_once``; otherwise the fake runner."""
    marker = case.options.get("die_once")
    if marker and not os.path.exists(marker):
        Path(marker).write_text("died", encoding="utf-8")
        os.kill(os.getpid(), signal.SIGKILL)
    return fake_runner(case)


@pytest.mark.skipif(sys.platform == "win32", reason="SIGKILL")
def test_killed_worker_is_recorded_and_rerun_matches_uninterrupted(tmp_path):
    """Requirement: a worker process killed in the middle of a case (SIGKILL, no clean-up)
    does not stop the sweep or lose finished cases: the cases it took down are recorded as
    errors, and a re-run gives the files of an uninterrupted sweep, byte for byte."""
    out, log, marker = tmp_path / "study", tmp_path / "calls.log", tmp_path / "died"
    ids = ("v040", "v080", "v120", "v160")
    cases = fake_cases(log, ids=ids, sleep=0.2)
    cases[2] = Case(**{**cases[2].__dict__, "options": {**cases[2].options,
                                                          "die_once": str(marker)}})
    first = run_cases(cases, out, jobs=2, progress=False, runner=dying_runner)
    assert marker.exists()
    errors = [s for s in first if s["status"] == "error"]
    assert "v120" in [s["case_id"] for s in errors]
    assert all("BrokenProcessPool" in s["cause"] for s in errors)
    second = run_cases(cases, out, jobs=2, progress=False, runner=dying_runner)
    assert [s["status"] for s in second] == ["ok"] * 4
    reference = run_cases(cases, tmp_path / "reference", jobs=1, progress=False,
                          runner=dying_runner)
    assert second == reference
    assert ({p.name: p.read_bytes() for p in summary_paths(out)}
            == {p.name: p.read_bytes() for p in summary_paths(tmp_path / "reference")})


# --------------------------------------------------------------------------------------------
# machine-independent case files, timing files, compact series (real and fake runners)


def timed_runner(case: Case) -> dict:
    """The fake runner plus a machine-dependent wall time and a compact series."""
    summary = fake_runner(case)
    summary["wall_time_s"] = 0.123 + time.perf_counter() % 1.0
    t = np.arange(0.0, 1.0, 0.01)
    summary[SERIES_KEY] = {"t": t, "s": 1000.0 + case.speed_kmh * t, "y": np.sin(t)}
    return summary


def test_wall_times_go_to_timing_files(tmp_path):
    """Requirement: wall-time fields leave the case JSON for cases/<id>.timing.json; a series
    returned under SERIES_KEY goes to cases/<id>.npz and not into the JSON."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    summaries = run_cases(fake_cases(log, ids=("v040", "v080")), out, jobs=1, progress=False,
                          runner=timed_runner)
    for s in summaries:
        assert "wall_time_s" not in s and SERIES_KEY not in s
        text = case_path(out, s["case_id"]).read_text(encoding="utf-8")
        assert "wall_time" not in text and SERIES_KEY not in text
        timing = json.loads(timing_path(out, s["case_id"]).read_text(encoding="utf-8"))
        assert timing["case_id"] == s["case_id"]
        assert timing["wall_time_s"] >= 0.123
        assert timing["runner_wall_time_s"] > 0.0
        assert series_path(out, s["case_id"]).is_file()
    assert "wall_time_s" in json.loads((out / "sweep_timing.json").read_text())
    assert "wall" not in (out / "sweep_info.json").read_text()


def test_missing_series_reruns_the_case(tmp_path):
    """Requirement (resume): a case that asks for a compact series is finished only when its
    .npz exists too."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    cases = [Case(**{**c.__dict__, "series_step_s": 0.01})
             for c in fake_cases(log, ids=("v040", "v080"))]
    run_cases(cases, out, jobs=1, progress=False, runner=timed_runner)
    series_path(out, "v080").unlink()
    run_cases(cases, out, jobs=1, progress=False, runner=timed_runner)
    assert logged(log) == ["v040", "v080", "v080"]
    assert series_path(out, "v080").is_file()


def test_progress_bar_with_time_left(tmp_path, capsys):
    """Requirement: progress on stderr as a bar with the count and an estimate of the time
    left; nothing on stdout."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    run_cases(fake_cases(log), out, jobs=1, progress=True, runner=fake_runner)
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = [line for line in captured.err.replace("\r", "\n").splitlines() if line.strip()]
    assert lines[-1].lstrip().startswith("[" + "#" * 24 + "] 3/3")
    assert "left ~0:00" in lines[-1] and "v120: ok" in lines[-1]
    assert "1/3" in lines[0] and "left ~" in lines[0]
    run_cases(fake_cases(log), out, jobs=1, progress=True, runner=fake_runner)
    assert "3 finished case(s) found, skipped" in capsys.readouterr().err


def _bar_lines(err: str) -> list[str]:
    return [line for line in err.replace("\r", "\n").splitlines() if line.strip()]


def test_a_study_of_two_sweeps_has_one_bar_and_one_timing_file(tmp_path, capsys):
    """Issue 13: a study that runs several sweeps (here two of fake cases, 2 + 3) shows one bar
    over all 5 cases (not a bar per sweep), its declared upper bound (7) shrinks to the cases
    there were, and sweep_timing.json lists both sweeps' cases with their timing and the
    totals; sweep_info.json counts all 5 cases."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    first = fake_cases(log, ids=("a040", "a080"))
    second = fake_cases(log, ids=("b040", "b080", "b120"), sleep=0.01)
    with study_sweep(out, progress=True):
        expect_cases(7, at_most=True)
        run_cases(first, out, jobs=1, progress=True, runner=fake_runner)
        run_cases(second, out, jobs=1, progress=True, runner=fake_runner)
    lines = _bar_lines(capsys.readouterr().err)
    counts = [line.split("]")[1].split()[0] for line in lines]
    assert counts == ["1/7", "2/7", "3/7", "4/7", "5/7", "5/5"]
    assert "at most" in lines[0] and "at most" not in lines[-1]
    assert lines[-1].lstrip().startswith("[" + "#" * 24 + "] 5/5")

    timing = json.loads((out / "sweep_timing.json").read_text(encoding="utf-8"))
    assert timing["sub_sweeps"] == 2 and timing["cases"] == 5
    assert timing["cases_run"] == 5 and timing["cases_skipped"] == 0
    assert [w["folder"] for w in timing["sweeps"]] == [".", "."]
    assert [[c["case_id"] for c in w["cases"]] for w in timing["sweeps"]] == [
        ["a040", "a080"], ["b040", "b080", "b120"]]
    every = [c for w in timing["sweeps"] for c in w["cases"]]
    assert all(c["status"] == "ok" and not c["skipped"] for c in every)
    assert all(c["runner_wall_time_s"] >= 0.01 for c in every[2:])  # they sleep 10 ms
    assert timing["case_wall_time_sum_s"] == pytest.approx(
        sum(c["runner_wall_time_s"] for c in every))
    assert timing["sweep_wall_time_s"] == pytest.approx(
        sum(w["wall_time_s"] for w in timing["sweeps"]))
    assert timing["wall_time_s"] >= timing["sweep_wall_time_s"]
    assert json.loads((out / "sweep_info.json").read_text(encoding="utf-8"))["cases"] == 5

    with study_sweep(out, total=5, progress=True):  # a re-run finds every case finished
        run_cases(first, out, jobs=1, progress=True, runner=fake_runner)
        run_cases(second, out, jobs=1, progress=True, runner=fake_runner)
    lines = _bar_lines(capsys.readouterr().err)
    assert len(lines) == 1 and "5/5" in lines[0] and "5 found finished" in lines[0]
    again = json.loads((out / "sweep_timing.json").read_text(encoding="utf-8"))
    assert again["cases_run"] == 0 and again["cases_skipped"] == 5
    assert [c["runner_wall_time_s"] for w in again["sweeps"] for c in w["cases"]] == [
        c["runner_wall_time_s"] for c in every]  # the times of the runs that made them
    assert logged(log) == ["a040", "a080", "b040", "b080", "b120"]


def test_a_study_of_studies_records_its_sub_studies_sweeps(tmp_path, capsys):
    """A study that runs studies (paper_reproduction): one bar; each sub-study writes its own
    sweep_timing.json and the outer one lists every sweep with its folder."""
    out, log = tmp_path / "all", tmp_path / "calls.log"
    with study_sweep(out, progress=True):
        for name, ids in (("one", ("v040",)), ("two", ("v040", "v080"))):
            with study_sweep(out / name, total=len(ids), progress=True):
                run_cases(fake_cases(log, ids=ids), out / name, jobs=1, runner=fake_runner)
    counts = [line.split("]")[1].split()[0] for line in _bar_lines(capsys.readouterr().err)]
    assert counts == ["1/1", "2/3", "3/3"]
    outer = json.loads((out / "sweep_timing.json").read_text(encoding="utf-8"))
    assert [w["folder"] for w in outer["sweeps"]] == ["one", "two"] and outer["cases"] == 3
    inner = json.loads((out / "two" / "sweep_timing.json").read_text(encoding="utf-8"))
    assert inner["sub_sweeps"] == 1 and inner["cases_run"] == 2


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


@pytest.fixture(scope="module")
def serial_tiny(tmp_path_factory):
    """The tiny real sweep with jobs=1 (in this process): folder and summaries."""
    out = tmp_path_factory.mktemp("serial") / "study"
    return out, run_cases(tiny_cases(), out, jobs=1, progress=False)


def test_real_case_files_identical_across_job_counts(serial_tiny, tmp_path):
    """Requirement: with the real runner, case files (JSON and .npz) and sweep_info.json are
    byte-identical for jobs=1 and jobs=2 (finishing orders differ), wall times are only in the
    timing files."""
    out1, summaries1 = serial_tiny
    out2 = tmp_path / "parallel"
    summaries2 = run_cases(tiny_cases(), out2, jobs=2, progress=False)
    assert [s["status"] for s in summaries1] == ["ok"] * 3, [s.get("cause") for s in summaries1]
    assert summaries1 == summaries2
    files1, files2 = sweep_files(out1), sweep_files(out2)
    assert sorted(files1) == sorted(["sweep_info.json"] + [f"tiny_{k}.{ext}" for k in range(3)
                                                           for ext in ("json", "npz")])
    assert files1 == files2
    for out in (out1, out2):
        for k in range(3):
            assert "wall_time" not in case_path(out, f"tiny_{k}").read_text(encoding="utf-8")
            timing = json.loads(timing_path(out, f"tiny_{k}").read_text(encoding="utf-8"))
            assert timing["wall_time_s"] > 0.0


def test_compact_series_and_bytes_per_case(serial_tiny):
    """Requirement: the compact series is decimated to the case's output step, t and s in
    float64, the other columns float32 equal to the full series at those samples; the bytes
    per case are reported in sweep_info.json and on the result."""
    from studies.simulation import simulate

    out, summaries = serial_tiny
    series = load_series(out, "tiny_1")
    full = simulate("single_wheelset", "straight", speed_kmh=70.0, duration_s=0.3,
                    initial_lateral_m=0.002).timeseries
    assert list(series) == list(full)
    assert series["t"].dtype == series["s"].dtype == np.float64
    assert {series[c].dtype for c in series if c not in ("t", "s")} == {np.dtype(np.float32)}
    assert np.allclose(np.diff(series["t"]), STEP, rtol=1e-9)
    stride = int(round(STEP / (full["t"][1] - full["t"][0])))
    np.testing.assert_array_equal(series["t"], full["t"][::stride])
    np.testing.assert_array_equal(series["ws1.y"], full["ws1.y"][::stride].astype(np.float32))
    info = json.loads((out / "sweep_info.json").read_text(encoding="utf-8"))
    assert info == summaries.info
    npz = [series_path(out, f"tiny_{k}").stat().st_size for k in range(3)]
    js = [case_path(out, f"tiny_{k}").stat().st_size for k in range(3)]
    assert info["cases"] == info["cases_with_series"] == 3
    assert info["status_counts"] == {"ok": 3}
    assert info["bytes"]["series_npz_per_case_mean"] == pytest.approx(sum(npz) / 3)
    assert info["bytes"]["per_case_mean"] == pytest.approx((sum(npz) + sum(js)) / 3)
    assert 0 < info["bytes"]["series_npz_per_case_max"] == max(npz)


def test_dask_local_cluster_gives_the_process_pool_files(serial_tiny, tmp_path):
    """Requirement: the same cases submitted to Dask distributed (a LocalCluster of two
    single-threaded worker processes) give byte-identical case files and the same summaries
    as the process pool; the sweep_backend context selects Dask without touching the call."""
    pytest.importorskip("distributed")
    out1, summaries1 = serial_tiny
    out = tmp_path / "dask"
    summaries = run_cases(tiny_cases(), out, jobs=2, progress=False, backend="dask")
    assert summaries == summaries1
    assert sweep_files(out) == sweep_files(out1)
    assert summaries.timing["backend"] == "dask" and summaries.timing["cases_run"] == 3
    with sweep_backend("dask"):  # all finished: resolves the backend, starts no cluster
        again = run_cases(tiny_cases(), out, jobs=2, progress=False)
    assert again.timing["backend"] == "dask" and again.timing["cases_run"] == 0
    assert run_cases(tiny_cases(), out, progress=False).timing["backend"] == "process"


def test_unknown_backend_raises(tmp_path):
    with pytest.raises(ValueError, match="backend"):
        run_cases(tiny_cases(), tmp_path, backend="spark")
    with pytest.raises(ValueError, match="backend"):
        with sweep_backend("spark"):
            pass
    with pytest.raises(ValueError, match="scheduler"):
        run_cases(tiny_cases(), tmp_path, backend="process", scheduler="tcp://localhost:8786")


def test_dask_scheduler_address(tmp_path):
    """Requirement: with a scheduler address the sweep submits to that existing cluster (here
    a LocalCluster started by the test) and writes the same files as the process pool; the
    cluster's own workers are used and it stays up afterwards."""
    distributed = pytest.importorskip("distributed")
    log = tmp_path / "calls.log"
    cases = fake_cases(log, ids=("v040", "v080", "v120"))
    reference = run_cases(cases, tmp_path / "pool", jobs=2, progress=False, runner=timed_runner)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=40) as cluster:
        out = tmp_path / "cluster"
        summaries = run_cases(cases, out, progress=False, runner=timed_runner,
                              scheduler=cluster.scheduler_address)
        assert summaries.timing["backend"] == "dask"
        assert summaries.timing["scheduler"] == cluster.scheduler_address
        with distributed.Client(cluster.scheduler_address) as client:
            assert len(client.scheduler_info()["workers"]) == 2  # still there
    assert summaries == reference
    assert sweep_files(out) == sweep_files(tmp_path / "pool")


def test_changed_inputs_rerun_the_case(tmp_path):
    """Requirement (resume must not serve stale results): a finished case whose inputs change
    (here an override; equally an edited parameter file, whose resolved content is part of
    the digest) runs again; unchanged cases are skipped."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    cases = fake_cases(log, ids=("v040", "v080"))
    run_cases(cases, out, jobs=1, progress=False, runner=fake_runner)
    assert sorted(logged(log)) == ["v040", "v080"]
    digest = inputs_path(out, "v080").read_text(encoding="utf-8")
    changed = [cases[0], dataclasses.replace(cases[1], overrides=("vehicle.wheelset.mass=1",))]
    run_cases(changed, out, jobs=1, progress=False, runner=fake_runner)
    assert logged(log)[2:] == ["v080"]
    assert inputs_path(out, "v080").read_text(encoding="utf-8") != digest


def test_inputs_digest_follows_the_resolved_parameter_file(tmp_path):
    """The digest holds the resolved sets: the same case id and name with an edited YAML file
    gives another digest; the same inputs give the same digest."""
    import yaml

    from studies.parameters import load_track
    from studies.sweep import case_inputs_digest

    data = yaml.safe_load(yaml.safe_dump(load_track("straight")))
    data.pop("file", None)
    path = tmp_path / "straight.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    case = Case(case_id="c", vehicle="uz_highspeed_2axle", track=str(path), speed_kmh=100.0,
                duration_s=1.0)
    first = case_inputs_digest(case)
    assert case_inputs_digest(case) == first
    data["rail"]["lateral_stiffness"] *= 2.0
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    assert case_inputs_digest(case) != first


# --------------------------------------------------------------------------------------------
# issue 14: orphaned workers, damaged case files


def orphan_main(out: str, log: str) -> list[dict]:
    """Entry point of the subprocess of the orphan test: two cases that sleep 600 s (longer
    than the test waits for the workers to end: only the parent's death ends them)."""
    cases = [Case(case_id=f"slow{k}", vehicle="fake", track="fake", speed_kmh=10.0,
                  duration_s=1.0, options={"log": log, "sleep": 600.0}) for k in range(2)]
    return run_cases(cases, out, jobs=2, progress=False, runner=fake_runner)


def _children(pid: int) -> list[int]:
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_workers_end_with_a_killed_parent(tmp_path):
    """Requirement (issue 14, item 11): after SIGKILL of the sweep's process, its worker
    processes end too (they kept simulating as orphans): before their cases end (600 s),
    without logging a finished case."""
    code = ("import sys; from tests.studies.test_sweep import orphan_main; "
            "orphan_main(sys.argv[1], sys.argv[2])")
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT)
    proc = subprocess.Popen([sys.executable, "-c", code, str(tmp_path / "out"),
                             str(tmp_path / "log")], cwd=ROOT, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 120.0  # safety net
        workers: list[int] = []
        while len(workers) < 2:  # the pool's two workers (and the resource tracker)
            assert proc.poll() is None and time.monotonic() < deadline, "no workers started"
            workers = [p for p in _children(proc.pid)
                       if b"spawn_main" in Path(f"/proc/{p}/cmdline").read_bytes()]
            time.sleep(0.05)
        time.sleep(1.0)  # the workers run their initializer and start their 600 s cases
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=120)
        deadline = time.monotonic() + 120.0  # safety net, far below the cases' 600 s
        while any(_alive(p) for p in workers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(_alive(p) for p in workers), "workers outlived their parent"
        log = tmp_path / "log"
        assert not log.exists() or log.read_text(encoding="utf-8") == "", \
            "a case finished: the workers were not ended by their parent's death"
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # whatever is left of the group we started
        except ProcessLookupError:
            pass
        proc.wait(timeout=120)


@pytest.mark.parametrize("damage", ["truncated npz", "incomplete json", "edited json"])
def test_damaged_case_files_rerun_the_case(tmp_path, damage):
    """Requirement (issue 14, item 11): a truncated .npz, or a case file that is valid JSON
    but not the one written, is detected on resume and the case runs again."""
    out, log = tmp_path / "study", tmp_path / "calls.log"
    cases = [Case(**{**c.__dict__, "series_step_s": 0.01})
             for c in fake_cases(log, ids=("v040", "v080"))]
    run_cases(cases, out, jobs=1, progress=False, runner=timed_runner)
    reference = case_path(out, "v080").read_bytes(), series_path(out, "v080").read_bytes()
    if damage == "truncated npz":
        series_path(out, "v080").write_bytes(reference[1][: len(reference[1]) // 2])
    elif damage == "incomplete json":
        case_path(out, "v080").write_text('{"status": "ok"}\n', encoding="utf-8")
    else:
        summary = json.loads(reference[0])
        summary.pop("value")
        case_path(out, "v080").write_text(json.dumps(summary), encoding="utf-8")
    run_cases(cases, out, jobs=1, progress=False, runner=timed_runner)
    assert logged(log) == ["v040", "v080", "v080"]
    assert (case_path(out, "v080").read_bytes(), series_path(out, "v080").read_bytes()) == \
        reference


def test_planned_steps_follow_the_step_policy():
    """``planned_steps`` is the duration over the step the run takes (the step policy's for a
    case given no step: 5 ms for the quasi-static conical case at 100 km/h, 1.25 ms for the
    profile contact; a given step as given)."""
    from studies.simulation import planned_steps

    assert planned_steps("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                         duration_s=10.0) == pytest.approx(2000.0)
    assert planned_steps("manchester_vehicle1", "curve_R600_h150_1435", speed_kmh=120.0,
                         duration_s=10.0) == pytest.approx(8000.0)
    assert planned_steps("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                         duration_s=10.0, step_s=2.0e-3) == pytest.approx(5000.0)


def test_longest_first_orders_by_planned_steps():
    """Most steps first, an unresolvable case last, ties in their given order."""
    from studies.sweep import longest_first

    short = Case("short", "uz_highspeed_2axle", "curve_R350_h150", 100.0, 5.0)
    tie = Case("tie", "uz_highspeed_2axle", "curve_R350_h150", 120.0, 5.0)
    profile = Case("profile", "manchester_vehicle1", "curve_R600_h150_1435", 120.0, 5.0)
    long = Case("long", "uz_highspeed_2axle", "curve_R350_h150", 100.0, 15.0)
    broken = Case("broken", "no_such_vehicle", "curve_R350_h150", 100.0, 50.0)
    order = [c.case_id for c in longest_first([broken, short, tie, profile, long])]
    assert order == ["profile", "long", "short", "tie", "broken"]


def test_compact_series_keeps_the_runs_end():
    """Issue 24: a run whose end is off the sampling grid records it as its last sample; the
    compact series keeps it whatever the stride (here 2 over 0.00-0.30 s and the end at
    0.305 s), so that a case's series ends where its run did."""
    from studies.sweep import compact_series

    t = np.r_[np.arange(31) * 0.01, 0.305]
    series = compact_series({"t": t, "x": t ** 2}, 0.02)
    np.testing.assert_array_equal(series["t"], np.r_[t[:31:2], 0.305])
    assert series["x"][-1] == np.float32(0.305 ** 2)


def test_a_case_file_whose_record_ends_early_runs_again(serial_tiny, tmp_path):
    """Issue 24: a finished case file (its digest and hash record intact) whose run says ok
    but whose ``recorded_until_s`` falls short of ``duration_s`` (a record that lost its end,
    or a file written before those keys) is not a result: a re-run runs it again."""
    import shutil

    from studies.sweep import _inputs_record, case_inputs_digest, record_complete

    src, _ = serial_tiny
    out = tmp_path / "study"
    shutil.copytree(src, out)
    case = tiny_cases()[1]
    path = case_path(out, case.case_id)
    summary = json.loads(path.read_text(encoding="utf-8"))
    assert record_complete(summary) and summary["recorded_until_s"] == 0.3
    summary["recorded_until_s"] = 0.15
    text = json.dumps(summary)
    path.write_text(text, encoding="utf-8")
    npz = series_path(out, case.case_id).read_bytes()
    inputs_path(out, case.case_id).write_text(
        _inputs_record(case_inputs_digest(case), text, npz), encoding="utf-8")
    assert not record_complete(summary)
    rerun = run_cases(tiny_cases(), out, jobs=1, progress=False)
    assert [s["recorded_until_s"] for s in rerun] == [0.3] * 3
    assert json.loads(path.read_text(encoding="utf-8"))["recorded_until_s"] == 0.3
    timing = json.loads((out / "sweep_timing.json").read_text(encoding="utf-8"))
    assert (timing["cases_run"], timing["cases_skipped"]) == (1, 2)
