"""Exudyn's console output is off during a run: a solver failure is the run's status, not a
banner on stdout (issue 13)."""

from __future__ import annotations

import contextlib

import studies
import vehicle_models.assembly.solve as solve

# Newton cannot reach these tolerances: the first step fails (a diverged run in 0.1 s).
FAILING = {"newton_relative_tolerance": 1e-300, "newton_absolute_tolerance": 1e-300}


def _failing_run():
    return studies.simulate("single_wheelset", "straight", speed_kmh=100, duration_s=0.1,
                            progress=False, **FAILING)


def test_solver_failure_prints_nothing_and_is_the_status(capfd, monkeypatch):
    result = _failing_run()
    out, _ = capfd.readouterr()
    assert result.status == "diverged" and result.summary["cause"]
    assert "DYNAMIC SOLVER FAILED" not in out and out == ""
    # the premise: without the switch Exudyn prints its banner on stdout
    monkeypatch.setattr(solve, "exudyn_console_off", contextlib.nullcontext)
    _failing_run()
    out, _ = capfd.readouterr()
    assert "DYNAMIC SOLVER FAILED" in out
