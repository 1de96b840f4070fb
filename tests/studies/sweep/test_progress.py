"""Tests of studies/sweep/progress.py: the progress bar of a sweep."""

from __future__ import annotations

from studies.sweep import run_cases
from tests.studies.sweep.runners import fake_cases, fake_runner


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
