"""The quasi-static initial state of a run started off the straight
(vehicle_models.run.initial_state)."""

import numpy as np
import pytest

import studies
from studies.simulation import resolve_case
from track import uncompensated_acceleration
from vehicle_models.run.initial_state import starts_off_straight

#: The curving study's solver settings (5 ms, Newton 1e-3): both routes below use them.
FAST = {"step_s": 0.005, "newton_relative_tolerance": 1.0e-3}
KMH = 1.0 / 3.6


def _sum_lateral_rail_forces(table: dict) -> np.ndarray:
    return sum(table[c] for c in table if c.startswith("ws") and c.endswith(".Y"))


@pytest.mark.parametrize("initial_state, tolerance", [("equilibrium", 0.01), ("centred", None)])
def test_lateral_force_balance_at_the_first_instant(initial_state, tolerance):
    """Reference: quasi-static curving balance (the uncompensated acceleration): in steady
    curving the lateral track-plane rail forces on all wheels sum to
    ``M (V^2/R cos(phi) - g sin(phi))``. The equilibrium start satisfies it at t = 0 within
    1 % (measured 0.01 %); the centred start carries almost no lateral force then (measured
    -1.4 % of the balance), which is why its flanges hit."""
    speed = 80.0
    r = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=speed,
                         duration_s=0.05, initial_station_m=250.0, initial_state=initial_state)
    a = uncompensated_acceleration(speed * KMH, r["track.curvature"][0], r["track.cant"][0],
                                   r.summary["parameters"]["track"]["rail_centre_distance"])
    balance = r.summary["vehicle_mass_kg"] * a
    first = _sum_lateral_rail_forces(r.timeseries)[0]
    if tolerance is None:
        assert abs(first) < 0.1 * balance
    else:
        assert first == pytest.approx(balance, rel=tolerance)


def _state_at(table: dict, station: float, columns) -> dict:
    return {c: float(np.interp(station, table["s"], table[c])) for c in columns}


@pytest.mark.parametrize("speed, station, wheelset_m, body_m, body_rad", [
    pytest.param(80.0, 250.0, 5e-5, 1.5e-3, 0.5e-3, id="circular-curve"),
    pytest.param(80.0, 520.0, 5e-5, 1.5e-3, 0.5e-3, id="exit-transition",
                 marks=pytest.mark.slow),
    pytest.param(20.0, 125.0, 2e-4, 2.5e-3, 1.0e-3, id="deep-in-transition-20kmh",
                 marks=pytest.mark.slow),
])
def test_equals_the_state_reached_by_running_in_from_the_straight(speed, station, wheelset_m,
                                                                  body_m, body_rad):
    """Reference: a second route to the same state: the run that starts centred on the
    straight run-in (a true equilibrium) and runs through the real transition to ``station``.
    At t = 0 the equilibrium start equals that run's state at the station: every wheelset's
    lateral displacement within ``wheelset_m`` and yaw within 5e-5 rad, the leading outer
    flange force within 0.5 %, the car body within ``body_m`` and ``body_rad``. Measured: in
    the curve 8 um, 4e-6 rad, 0.02 %, 0.51 mm, 0.11 mrad (the run-in's own lightly damped body
    sway is not over yet); in the exit transition (settled in the curve, then run through the
    transition's first 40 m) 1.5 um, 1e-7 rad, 0.12 %, 0.03 mm, 0.01 mrad; 45 m into the
    entry transition at 20 km/h, too deep to run through from its start (the copy starts
    inside it, no settling damper) 79 um, 2.9e-5 rad, 0.12 %, 0.94 mm, 0.45 mrad."""
    run_in = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=speed,
                              duration_s=(station + 2.0) / (speed * KMH),
                              initial_station_m=0.0, **FAST)
    start = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=speed,
                             duration_s=0.05, initial_station_m=station, **FAST)
    assert run_in.status == start.status == "ok"
    assert start.summary["initial_state"]["method"] == "settled"
    assert start.summary["initial_state"]["ramp_length_m"] > 0.0  # not a run-in from straight
    wheelsets = [f"ws{i}" for i in range(1, 5)]
    columns = ([f"{w}.y" for w in wheelsets] + [f"{w}.yaw" for w in wheelsets]
               + ["ws1.right.flange", "body.y", "body.roll"])
    expected = _state_at(run_in.timeseries, station, columns)
    got = {c: float(start[c][0]) for c in columns}
    for w in wheelsets:
        assert got[f"{w}.y"] == pytest.approx(expected[f"{w}.y"], abs=wheelset_m)
        assert got[f"{w}.yaw"] == pytest.approx(expected[f"{w}.yaw"], abs=5e-5)
    assert got["ws1.right.flange"] == pytest.approx(expected["ws1.right.flange"], rel=0.005)
    assert got["body.y"] == pytest.approx(expected["body.y"], abs=body_m)
    assert got["body.roll"] == pytest.approx(expected["body.roll"], abs=body_rad)


def _elastic_curve() -> dict:
    """curve_R350_h150's alignment on the seed 001 inertial elastic track."""
    _, curve = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    _, elastic = resolve_case("uz_highspeed_2axle", "straight_erri_low_elastic")
    return dict(elastic, name="curve_R350_h150_elastic", alignment=curve["alignment"],
                irregularities=[])


@pytest.mark.slow
@pytest.mark.parametrize("vehicle, track, overrides, speed", [
    pytest.param("uz_highspeed_2axle", "curve_R350_h150",
                 ["vehicle.steering.mode=self_steering"], 80.0, id="self-steering"),
    pytest.param("uz_highspeed_2axle", "curve_R350_h150", ["vehicle.steering.mode=forced"],
                 80.0, id="forced-steering"),
    pytest.param("uz_highspeed_2axle", "curve_R350_h150", ["vehicle.tilt.mode=continuous"],
                 110.0, id="continuous-tilt"),
    pytest.param("uz_highspeed_2axle", "curve_R350_h150", ["vehicle.tilt.mode=on_off"],
                 110.0, id="on-off-tilt"),
    pytest.param("uz_highspeed_2axle", "curve_R650_h150", [], 140.0, id="R650-140kmh"),
    pytest.param("uz_highspeed_2axle", "curve_R350_h150", [], 40.0, id="cant-excess-40kmh"),
    pytest.param("uz_locomotive_3axle", "curve_R350_h150", [], 80.0, id="locomotive"),
    pytest.param("manchester_vehicle1", "curve_R350_h150", ["track.rail_centre_distance=1.5"],
                 80.0, id="manchester"),
    pytest.param("single_wheelset", "curve_R350_h150", [], 80.0, id="single-wheelset"),
    pytest.param("uz_highspeed_2axle", "elastic", [], 80.0, id="seed001-elastic-track"),
])
def test_every_vehicle_starts_quasi_static_in_the_curve(vehicle, track, overrides, speed):
    """Requirement (issue 11 part 5): started at 250 m in the circular curve, the largest
    leading flange force of a 3 s run stays within 15 % of its mean over the last second
    (measured at most 2.4 %, on the elastic track), and the leading wheelset's lateral
    displacement, the body's and the tilt angle start within 0.2 mm / 2 mm / 2 % of their
    last-second means (a steady state, reference: itself, 2 s later)."""
    if track == "elastic":
        veh, _ = resolve_case(vehicle, "straight")
        r = studies.simulate(veh, _elastic_curve(), speed_kmh=speed, duration_s=3.0,
                             initial_station_m=250.0)
    else:
        r = studies.simulate(vehicle, track, speed_kmh=speed, duration_s=3.0,
                             initial_station_m=250.0, overrides=overrides)
    assert r.status == "ok"
    assert r.summary["initial_state"]["method"] == "settled"
    last = r["t"] >= r["t"][-1] - 1.0
    flange = np.maximum(r["ws1.left.flange"], r["ws1.right.flange"])
    assert flange.max() <= 1.15 * flange[last].mean()
    assert r["ws1.y"][0] == pytest.approx(r["ws1.y"][last].mean(), abs=2e-4)
    if "body.y" in r.timeseries:
        assert r["body.y"][0] == pytest.approx(r["body.y"][last].mean(), abs=2e-3)
    if "body.tilt" in r.timeseries:
        assert r["body.tilt"][0] == pytest.approx(r["body.tilt"][last].mean(), rel=0.02)


def test_straight_detection_covers_the_whole_vehicle():
    """Requirement: the equilibrium start applies as soon as one wheelset stands on curved or
    canted track (the transition of curve_R350_h150 starts at 50 m; the UZ vehicle's leading
    wheelset is 10.75 m ahead of the body centre) and never on the straight run-in."""
    vehicle, track = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    assert not starts_off_straight(track, vehicle, initial_station=0.0)
    assert not starts_off_straight(track, vehicle, initial_station=39.0)
    assert starts_off_straight(track, vehicle, initial_station=40.0)
    assert starts_off_straight(track, vehicle, initial_station=250.0)
    assert not starts_off_straight(track, vehicle, initial_station=700.0)


def test_initial_lateral_disturbance_adds_to_the_settled_state():
    """Requirement: ``initial_lateral_m`` (a disturbance) shifts every wheelset of the settled
    state by that much (reference: the undisturbed settled state, the same settling run)."""
    kwargs = dict(speed_kmh=80.0, duration_s=0.02, initial_station_m=250.0, **FAST)
    base = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", **kwargs)
    shifted = studies.simulate("uz_highspeed_2axle", "curve_R350_h150",
                               initial_lateral_m=0.002, **kwargs)
    for i in range(1, 5):
        assert shifted[f"ws{i}.y"][0] - base[f"ws{i}.y"][0] == pytest.approx(0.002, abs=1e-9)
    assert shifted["body.y"][0] == pytest.approx(base["body.y"][0], abs=1e-12)
