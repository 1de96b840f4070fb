"""Solving a :class:`~vehicle_models.assembly.model.VehicleModel`: Exudyn's simulation
settings, the step schedule, the run stretch by stretch with its Newton statistics, and the
check that an ``ok`` run recorded every sampling instant.

:func:`solve` calls each stretch through ``model._solve_stretch`` (so that a test may replace
that method on the class).
"""

from __future__ import annotations

import contextlib
import math
import sys
import warnings

import numpy as np

import exudyn as exu

from vehicle_models.settings.step_schedule import (GRID_TOLERANCE, alignment_kinks, on_grid,
                                                   run_to_end, step_schedule)

#: Newton's absolute tolerance with track windows (see SolverSettings) [N per coordinate].
WINDOW_ABSOLUTE_TOLERANCE = 1.0e-4

#: Newton's absolute tolerance on rigid ground (see SolverSettings) [N per coordinate]: a
#: vehicle at rest in its equilibrium (cylindrical wheels, conicity 0, on straight track) has
#: an initial residual of 2e-8 and a round-off floor of 3.5e-8, so Exudyn's 1e-10 and the
#: relative test both fail and the step size collapses (issue 14: 'diverged' at 0.09 s).
RIGID_ABSOLUTE_TOLERANCE = 1.0e-6

#: Modified Newton's contractivity (see SolverSettings.newton_jacobian_contractivity) [-]: on
#: rigid ground, and with track windows (Exudyn's default there).
RIGID_CONTRACTIVITY = 0.1
WINDOW_CONTRACTIVITY = 0.5


@contextlib.contextmanager
def exudyn_console_off():
    """Exudyn's own console output (warnings, ``DYNAMIC SOLVER FAILED``) switched off.

    The run's outcome is reported by ``state.status`` and ``state.cause`` instead, so a normal
    run prints only its status line. Exudyn 1.13.6 marks ``SetWriteToConsole`` deprecated
    (removal announced for 2029): its DeprecationWarning is silenced here.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        exu.SetWriteToConsole(False)
    try:
        yield
    finally:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            exu.SetWriteToConsole(True)


def simulation_settings(model, duration: float) -> exu.SimulationSettings:
    """Exudyn settings for a run of ``duration`` seconds at the current step
    ``model.step_s``."""
    sol = model.solver
    ss = exu.SimulationSettings()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        ss.timeIntegration.endTime = duration
        ss.timeIntegration.numberOfSteps = max(1, int(round(duration / model.step_s)))
        ss.timeIntegration.verboseMode = 0
        ss.timeIntegration.newton.relativeTolerance = sol.newton_relative_tolerance
        contractivity = sol.newton_jacobian_contractivity
        if contractivity is None:
            contractivity = (WINDOW_CONTRACTIVITY if model.windows is not None
                             else RIGID_CONTRACTIVITY)
        ss.timeIntegration.newton.modifiedNewtonContractivity = contractivity
        absolute = sol.newton_absolute_tolerance
        if absolute is None:
            absolute = (WINDOW_ABSOLUTE_TOLERANCE if model.windows is not None
                        else RIGID_ABSOLUTE_TOLERANCE)
        ss.timeIntegration.newton.absoluteTolerance = absolute
        ss.timeIntegration.generalizedAlpha.spectralRadius = (
            1.0 if sol.integrator == "trapezoidal" else sol.spectral_radius)
        ss.timeIntegration.generalizedAlpha.computeInitialAccelerations = True
        ss.solutionSettings.writeSolutionToFile = False
        ss.solutionSettings.sensorsWritePeriod = sol.output_step_s
        ss.displayComputationTime = False
        ss.displayStatistics = False
    return ss


def step_schedule_for(model, duration: float) -> tuple:
    """The stretches ``(start, end, step)`` [s] of a run of ``duration`` seconds: one at
    ``solver.step_s`` without a ``coarse_step_s``, else
    :func:`vehicle_models.settings.step_schedule.step_schedule` from the alignment's kinks,
    the body's start station and speed and the outermost wheelsets; either way with a
    short last stretch to an end off the sampling grid
    (:func:`vehicle_models.settings.step_schedule.run_to_end`)."""
    sol = model.solver
    if sol.coarse_step_s is None:
        stretches = ((0.0, float(duration), sol.step_s),)
    else:
        x = model.layout.wheelset_x
        stretches = step_schedule(alignment_kinks(model.alignment.segments_table()),
                                  start_station_m=model.initial_station,
                                  speed_mps=model.speed, duration_s=float(duration),
                                  front_m=max(x), rear_m=min(x), step_s=sol.step_s,
                                  coarse_step_s=sol.coarse_step_s,
                                  period_s=sol.output_step_s)
    return run_to_end(stretches, duration_s=float(duration), period_s=sol.output_step_s)


def set_step(model, step: float) -> None:
    """Run the next stretch with ``step`` [s]: ``model.step_s`` and every PreStep feed that
    predicts the wheelsets' positions one step ahead."""
    model.step_s = step
    for holder in (model.__dict__.get("track_ahead"), model.contact_kind,
                   model.__dict__.get("compiled_contacts")):
        if holder is not None and hasattr(holder, "step"):
            holder.step = step
    if model._step_feed:
        model._step_feed.set_step(step)


def solve(model, duration: float) -> None:
    """Integrate for ``duration`` seconds; sets ``state.status`` (``ok``, ``derailed``,
    ``diverged``, or ``error`` for a record that :func:`check_record` finds incomplete)
    instead of raising when the solver fails.

    The run is integrated stretch by stretch (:func:`step_schedule_for`, kept in
    ``model.step_schedule``): one stretch at ``solver.step_s``, or the stretches of a
    ``coarse_step_s`` schedule, and a short tail where the end is no whole number of steps
    away; each stretch is one Exudyn solve that starts from the state the one before ended
    with, its sensors appended at the same sampling instants."""
    schedule = model.step_schedule = step_schedule_for(model, duration)
    model.newton_statistics = {"time_steps": 0, "iterations": 0, "jacobians": 0}
    fine = model.solver.step_s
    for number, (start, end, step) in enumerate(schedule):
        if step != model.step_s:
            set_step(model, step)
        ss = simulation_settings(model, end - start)
        last = number == len(schedule) - 1
        if number:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", DeprecationWarning)
                ss.timeIntegration.startTime = start
                ss.timeIntegration.endTime = end
                ss.solutionSettings.sensorsAppendToFile = True
                ss.solutionSettings.writeInitialValues = False
        solved = model._solve_stretch(ss, keep_state=not last)
        count_newton(model)
        if not solved or model.state.status != "ok":
            break
    if model.step_s != fine:
        set_step(model, fine)
    if model.solver.progress:
        print(file=sys.stderr)
    check_record(model, float(duration))


def recorded_span(model) -> tuple[float, int]:
    """The last recorded instant [s] of the last :func:`solve` and its number of samples
    [-] (0.0 and 0 before the first sample), the same for every sensor."""
    spans = {(float(d[-1, 0]) if len(d) else 0.0, len(d))
             for d in (model.sensor_data(name, kind) for name, kind in model.sensors)}
    if len(spans) != 1:
        raise RuntimeError(f"sensors recorded different spans: {sorted(spans)}")
    return spans.pop()


def check_record(model, duration: float) -> None:
    """After :func:`solve`: a run that says ``ok`` has recorded from 0 to ``duration`` itself
    without a gap, every multiple of the sampling period and the end; otherwise its status
    becomes ``error`` with the cause.

    Exudyn's adaptive step halves the step where Newton's method fails at the fixed step and
    takes it up again on its own count, so that the later steps, and the samples Exudyn
    writes at them, can fall between the sampling instants; :attr:`~vehicle_models.
    VehicleModel.reduced_step_at` then holds the first such instant and the record is
    checked for its span and its gaps only (none longer than a sampling period and a step).
    """
    model.reduced_step_at = first_reduced_step(model)
    if model.state.status != "ok":
        return
    period = model.solver.output_step_s
    until, count = recorded_span(model)
    if model.reduced_step_at is None:
        expected = math.floor(duration / period + GRID_TOLERANCE) + 1 + (
            0 if on_grid(duration, period) else 1)
        complete = abs(until - duration) <= GRID_TOLERANCE * period and count == expected
        wanted = f"{expected} to {duration:.6g} s"
    else:
        name, kind = next(iter(model.sensors))
        t = model.sensor_data(name, kind)[:, 0]
        longest = period + max(step for *_, step in model.step_schedule)
        complete = (abs(until - duration) <= GRID_TOLERANCE * period and t[0] == 0.0
                    and float(np.diff(t).max(initial=0.0)) <= longest * (1.0 + GRID_TOLERANCE))
        wanted = f"samples from 0 to {duration:.6g} s no more than {longest:.6g} s apart"
    if not complete:
        model.state.status = "error"
        model.state.stop_time = until
        model.state.cause = (f"record incomplete: {count} samples to {until:.6g} s, expected "
                             f"{wanted}")


def first_reduced_step(model) -> float | None:
    """The first instant [s] Exudyn recorded off the sampling grid other than those a run in
    stretches records by design (the first step of every stretch after the first, the run's
    end): where its adaptive step left the grid; None when it did not."""
    if not model.sensors:
        return None
    raw = np.asarray(model.mbs.GetSensorStoredData(next(iter(model.sensors.values()))))
    if raw.ndim != 2 or not len(raw):
        return None
    period = model.solver.output_step_s
    expected = [start + step for start, _, step in model.step_schedule[1:]]
    expected.append(model.step_schedule[-1][1])
    t = raw[:, 0]
    ticks = t / period
    off = np.abs(ticks - np.round(ticks)) >= GRID_TOLERANCE
    off &= np.abs(t[:, None] - np.asarray(expected)[None, :]).min(axis=1) > (
        GRID_TOLERANCE * period)
    found = np.flatnonzero(off)
    return float(t[found[0]]) if len(found) else None


def count_newton(model) -> None:
    """Add the last Exudyn solve's steps, Newton iterations and Jacobians to
    ``model.newton_statistics``."""
    solver = model.mbs.sys.get("dynamicSolver")
    if solver is None:
        return
    it = solver.it
    stats = model.newton_statistics
    stats["time_steps"] += max(0, it.currentStepIndex - 1)
    stats["iterations"] += it.newtonStepsCount
    stats["jacobians"] += it.newtonJacobiCount


def solve_stretch(model, ss: exu.SimulationSettings, *, keep_state: bool) -> bool:
    """One Exudyn solve; False (and ``state`` set) when it fails. ``keep_state``: the
    final state becomes the system's initial state (the next stretch starts there)."""
    state = model.state
    try:
        with exudyn_console_off():
            ok = model.mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha,
                                        updateInitialValues=keep_state)
    except Exception as err:  # Exudyn raises RuntimeError/ValueError on Newton failure
        ok = False
        if state.status == "ok":
            state.status = "diverged"
            state.stop_time = model.mbs.systemData.GetTime()
            state.cause = " ".join(str(err).split())[:200] or type(err).__name__
    if not ok and state.status == "ok":
        state.status = "diverged"
        state.stop_time = model.mbs.systemData.GetTime()
        state.cause = "solver did not converge"
    return ok
