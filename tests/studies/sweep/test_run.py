"""Tests of one sweep, studies/sweep/run.py (``run_cases``): one JSON per case, error capture,
resume, kill, machine-independent case files, timing files.

The requirements checked are those of the docstring of :mod:`studies.sweep`: each case's
summary goes atomically to ``<out>/cases/<case_id>.json`` when it finishes, a crash or kill
never loses finished cases, a re-run skips them, a case that raises is recorded with
``status: error`` and the sweep goes on; ``run_cases`` returns the summaries sorted by
``case_id``. Case files hold no wall times (those go to ``cases/<case_id>.timing.json``), so
they are byte-identical across job counts and backends. The fake runners are in
tests/studies/sweep/runners.py.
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

import pytest

from studies.sweep import (SERIES_KEY, Case, case_path, inputs_path, run_cases, series_path,
                           timing_path)
from tests.studies.sweep.runners import (HOLD_ENV, KILL_IDS, ROOT, case_files, dying_runner,
                                         fake_cases, fake_runner, logged, mixed_runner,
                                         raising_runner, summary_paths, sweep_files, sweep_main,
                                         timed_runner, tiny_cases)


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


def _start_sweep(out: Path, log: Path, jobs: int, hold: Path) -> subprocess.Popen:
    code = ("import sys; from tests.studies.sweep.runners import sweep_main; "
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
