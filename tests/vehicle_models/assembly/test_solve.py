"""Solving a model stretch by stretch (vehicle_models.assembly.solve) and the record it leaves.

References: a run in stretches against the same run in one stretch (the machine-code PreStep
against its Python path bit for bit, so that every feed predicts with the stretch's own step)
and against one fine stretch (the stretches restart Exudyn's integrator; the run must stay
close); the record against its definition (every multiple of the sampling period up to the
duration and the end itself, issue 24), over random durations, steps and sampling periods.
Accuracy against 1 ms / Newton 1e-6 runs: benchmarks/step_accuracy.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import studies
import vehicle_models.assembly.model as assembly
import vehicle_models.assembly.solve as solve

#: Sampling periods [s] and the divisions of a period into fine and coarse steps drawn by the
#: property checks below: (period / fine step, period / coarse step), the coarse a multiple
#: of the fine step.
PERIODS = (0.004, 0.005, 0.008, 0.01, 0.02)
DIVISIONS = ((1, 1), (2, 1), (2, 2), (4, 2), (4, 1), (5, 5), (5, 1), (8, 4), (10, 5), (10, 2))


#: The profile case from the start for 2.5 s at 120 km/h: coarse steps on the straight until
#: the leading wheelset nears the entry transition at 50 m (1.0 s), then fine.
STRETCHES = dict(speed_kmh=120.0, duration_s=2.5, step_s=1.25e-3, coarse_step_s=2.5e-3,
                 newton_relative_tolerance=1e-3, output_step_s=0.005)


def _profile_run(monkeypatch, *, python: bool = False, **options):
    with monkeypatch.context() as patch:
        if python:
            patch.setattr(assembly, "step_feed", lambda model: None)
        return studies.simulate("manchester_vehicle1", "curve_R600_h150_1435",
                                **{**STRETCHES, **options})


@pytest.fixture(scope="module")
def stretched():
    with pytest.MonkeyPatch.context() as patch:
        return _profile_run(patch)


def test_a_run_in_stretches_samples_on_one_grid(stretched):
    schedule = stretched.summary["step_policy"]["schedule"]
    assert [h for *_, h in schedule] == [2.5e-3, 1.25e-3]
    t = stretched["t"]
    assert len(t) == round(STRETCHES["duration_s"] / STRETCHES["output_step_s"]) + 1
    np.testing.assert_allclose(np.diff(t), STRETCHES["output_step_s"], rtol=1e-6)


def test_a_run_in_stretches_feeds_as_the_python_path(monkeypatch, stretched):
    """Both PreStep paths predict with each stretch's step: bit for bit."""
    pytest.importorskip("numba")
    slow = _profile_run(monkeypatch, python=True)
    assert stretched.summary["pre_step_code"] == "numba"
    assert slow.summary["pre_step_code"] == "python"
    for column in stretched.timeseries:
        np.testing.assert_array_equal(stretched[column], slow[column], err_msg=column)


def test_a_run_in_stretches_stays_close_to_one_fine_stretch(monkeypatch, stretched):
    """The coarse first stretch and the restart change the leading wheelset's lateral
    forces and wheel loads little: within 1 % of their largest value (the issue's tolerance
    on peaks), its lateral displacement within 2 %."""
    fine = _profile_run(monkeypatch, coarse_step_s=None)
    assert "schedule" not in fine.summary["step_policy"]
    for column, tolerance in (("ws1.right.Y", 0.01), ("ws1.left.Y", 0.01),
                              ("ws1.right.Q", 0.01), ("ws1.y", 0.02)):
        scale = np.abs(fine[column]).max()
        assert scale > 0.0
        assert np.abs(stretched[column] - fine[column]).max() <= tolerance * scale, column


def test_a_track_without_kinks_runs_at_the_coarse_step(monkeypatch):
    """Straight track: nothing asks for the fine step, the whole run takes the coarse one (200
    steps of 2.5 ms in 0.5 s) and summary.json says so."""
    counted = []
    solve = assembly.VehicleModel.solve

    def counting_solve(model, duration):
        solve(model, duration)
        counted.append(dict(model.newton_statistics))

    monkeypatch.setattr(assembly.VehicleModel, "solve", counting_solve)
    result = studies.simulate("manchester_vehicle1", "straight_1435_uic60", speed_kmh=120.0,
                              duration_s=0.5, step_s=1.25e-3, coarse_step_s=2.5e-3,
                              output_step_s=0.005)
    assert counted[-1]["time_steps"] == 200
    assert result.summary["step_policy"]["schedule"] == [[0.0, 0.5, 2.5e-3]]
    assert result.summary["step_policy"]["coarse_step_s"] == 2.5e-3
    assert result.summary["parameters"]["solver"]["step_s"] == 1.25e-3
    np.testing.assert_allclose(np.diff(result["t"]), 0.005, rtol=1e-6)


@settings(max_examples=25, deadline=None)
@given(duration=st.floats(0.05, 2.5), station=st.floats(-10.0, 60.0),
       speed=st.floats(40.0, 160.0), period=st.sampled_from(PERIODS),
       division=st.sampled_from(DIVISIONS), coarse=st.booleans())
def test_a_run_records_every_sample_up_to_its_end(duration, station, speed, period, division,
                                                  coarse):
    """Real runs (``uz_highspeed_2axle`` starting centred on the straight before the curve's
    entry transition at 50 m, so that a kink falls into many of them): status ok, the time
    column strictly increasing, every sample but the last on the sampling grid, and the last
    at the requested duration; ``summary.json``'s span says the same. Where a centred start's
    flange impact makes Exudyn reduce a coarse step (its adaptive step leaves the grid), the
    record is still complete (from 0 to the end, no gap over a period and a step) and the
    summary warns of it."""
    fine, wide = period / division[0], period / division[1]
    options = {"coarse_step_s": wide} if coarse else {}
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=speed,
                              duration_s=duration, initial_station_m=station,
                              initial_state="centred", step_s=fine, output_step_s=period,
                              newton_relative_tolerance=1e-3, **options)
    assert result.status == "ok", result.summary["cause"]
    t = result["t"]
    assert np.all(np.diff(t) > 0.0)
    assert result.summary["recorded_until_s"] == t[-1]
    assert abs(t[-1] - duration) <= 1e-9 * max(1.0, duration)
    if result.summary["reduced_step_at_s"] is not None:
        assert any("reduced the time step" in w for w in result.summary["warnings"])
        assert t[0] == 0.0 and np.diff(t).max() <= (period + fine) * (1 + 1e-6)
        return
    ticks = t[:-1] / period
    np.testing.assert_allclose(ticks, np.arange(len(ticks)), atol=1e-6)
    assert abs(t[-1] - duration) <= 1e-9 * max(1.0, duration)
    expected = int(np.floor(duration / period + 1e-6)) + 1
    if abs(duration / period - round(duration / period)) >= 1e-6:
        expected += 1  # the end itself, off the grid
    assert len(t) == expected == result.summary["samples"]
    assert result.summary["recorded_until_s"] == t[-1]
    assert result.summary["duration_s"] == duration


@pytest.mark.slow
def test_the_steering_wear_case_that_lost_its_last_stretch():
    """Issue 24's case: ``steering_wear`` at 70 km/h to 75 % of the curve (20.1857 s, off the
    10 ms grid, the last stretch at 10 ms) recorded 1 034 samples ending at 10.33 s and said
    ok; it must record 2 020 (2 019 grid instants from 0 to 20.18 s and the end)."""
    duration = 20.185714285714283
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=70,
                              duration_s=duration, step_s=0.005, coarse_step_s=0.01,
                              newton_relative_tolerance=1e-3)
    assert result.status == "ok"
    assert [h for *_, h in result.summary["step_policy"]["schedule"]][:3] == [0.01, 0.005, 0.01]
    assert len(result["t"]) == 2020 and result["t"][-1] == duration
    assert result["t"][-2] == pytest.approx(20.18)


def test_a_record_that_ends_early_is_an_error(monkeypatch):
    """A run whose record stops short of its duration for any reason but derailment or
    divergence says ``error``, not ``ok``: here the last stretch is skipped."""
    solve_stretch = assembly.VehicleModel._solve_stretch

    def skip_last(model, ss, *, keep_state):
        return True if not keep_state else solve_stretch(model, ss, keep_state=keep_state)

    monkeypatch.setattr(assembly.VehicleModel, "_solve_stretch", skip_last)
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100,
                              duration_s=1.5, initial_station_m=20.0, initial_state="centred",
                              step_s=2e-3, coarse_step_s=4e-3, output_step_s=8e-3)
    assert len(result.summary["step_policy"]["schedule"]) > 1
    assert result.status == "error"
    assert result.summary["cause"].startswith("record incomplete")
    assert result.summary["recorded_until_s"] < 1.5


@pytest.mark.parametrize("duration", [1.0, 0.5])
def test_a_step_that_exudyn_reduced_keeps_every_sample(duration):
    """Found by the property check above: at 8 ms, started centred at 54 m (in the entry
    transition) at 40 km/h, the flange impact makes Newton fail; Exudyn halves the step at
    0.068 s and takes it up again one step later, so the later samples fall 4 ms off the
    8 ms grid (0.076, 0.084, ...). With the end off the grid (0.5 s, two stretches) the grid
    filter used to drop them (11 of 64 samples left). Now every sample stays, the record is
    complete to the end, and the summary says where the step was reduced."""
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=40.0,
                              duration_s=duration, initial_station_m=54.0,
                              initial_state="centred", step_s=0.008, output_step_s=0.008,
                              newton_relative_tolerance=1e-3)
    assert result.status == "ok", result.summary["cause"]
    assert result.summary["reduced_step_at_s"] == pytest.approx(0.076)
    assert "Exudyn reduced the time step near 0.076 s" in result.summary["warnings"][-1]
    t = result["t"]
    assert t[0] == 0.0 and t[-1] == pytest.approx(duration, abs=1e-9)
    assert np.all(np.diff(t) > 0.0)
    assert np.diff(t).max() <= 0.016 + 1e-9
    np.testing.assert_allclose(t[:9], 0.008 * np.arange(9))  # to 0.064 s on the grid
    assert t[9] == pytest.approx(0.076)  # off the grid from there
    assert len(t) == (64 if duration == 0.5 else 126)  # 0.5 s: ..., 0.492, 0.496, 0.5


def test_the_first_step_of_every_stretch_is_no_reduced_step():
    """A run in stretches records the first step of each stretch after the first off the grid
    by design: that is not taken for a reduced step (the one sample that is, is)."""

    class Model:
        solver = type("S", (), {"output_step_s": 0.01})()
        step_schedule = ((0.0, 1.0, 0.005), (1.0, 2.0, 0.0025), (2.0, 2.004, 0.002))
        sensors = {("ws1", "position"): 0}

        class mbs:
            times = [0.0, 0.5, 1.0, 1.0025, 1.01, 1.5, 2.0, 2.002, 2.004]

            @classmethod
            def GetSensorStoredData(cls, sensor):
                return np.column_stack([cls.times, np.zeros(len(cls.times))])

    assert solve.first_reduced_step(Model) is None
    Model.mbs.times = Model.mbs.times[:5] + [1.515] + Model.mbs.times[5:]
    assert solve.first_reduced_step(Model) == 1.515

