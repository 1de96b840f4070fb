"""Tests of studies/sweep/records.py: the files that mark a case finished, and resume (a
missing or damaged file, or a record that ends early, runs the case again)."""

from __future__ import annotations

import json

import pytest

from studies.sweep import Case, case_path, inputs_path, run_cases, series_path
from tests.studies.sweep.runners import fake_cases, logged, timed_runner, tiny_cases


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
