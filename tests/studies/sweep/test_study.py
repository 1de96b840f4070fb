"""Tests of studies/sweep/study.py: a study of many sweeps has one bar and one
``sweep_timing.json``."""

from __future__ import annotations

import json

import pytest

from studies.sweep import expect_cases, run_cases, study_sweep
from tests.studies.sweep.runners import fake_cases, fake_runner, logged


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
