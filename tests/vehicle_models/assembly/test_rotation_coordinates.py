"""Rotation coordinates of the bodies (SolverSettings.rotation_coordinates): wheelsets on
Tait-Bryan angles with the axle last (the default) against rotation vectors.

Second formulation check: the same rigid-body equations in two parameterisations of the
rotation (Exudyn's Lie-group rotation vectors, Exudyn's Tait-Bryan xyz angles), integrated with
the same step, agree within their time-discretisation error.
"""

import math

import exudyn as exu
import numpy as np
import pytest

import studies
from studies.simulation import resolve_case
from vehicle_models import SolverSettings, VehicleModel

SPEED_KMH = 100.0


def test_tait_bryan_wheelsets_match_rotation_vectors():
    """4 s from the straight run-in onto the R = 350 m curve (transition, flange contact): every
    wheelset's lateral displacement within 10 um of the rotation-vector run (measured 2.3 um
    over 20 s, of 9 mm) and the outer flange forces within 0.5 % of their peak; at the 2 ms
    step and Newton tolerance 1e-4 of that measurement (given: the step policy would take 5 ms
    and 1e-3 for this case, where the two differ by 12 um)."""
    runs = {rc: studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=SPEED_KMH,
                                 duration_s=4.0, initial_station_m=40.0,
                                 rotation_coordinates=rc, step_s=2.0e-3)
            for rc in ("rotation_vector", "tait_bryan")}
    rv, tb = runs["rotation_vector"], runs["tait_bryan"]
    assert rv.status == tb.status == "ok"
    peak = np.abs(rv["ws1.right.flange"]).max()
    assert peak > 10.0e3
    for i in range(1, 5):
        assert np.abs(rv[f"ws{i}.y"] - tb[f"ws{i}.y"]).max() < 1.0e-5
        assert np.abs(rv[f"ws{i}.right.flange"] - tb[f"ws{i}.right.flange"]).max() < 5e-3 * peak


def test_tait_bryan_wheelset_rolls_about_its_axle():
    """The wheelset's Exudyn node has three angles; after 0.5 s on straight track its last
    angle (the spin) is V t / r0 within 0.5 % (rolling without creep), the first two stay
    within 1 mrad of their start, and the body axes read back (node_rotation and the recorded
    rotation) have the axle, body y, along the track's lateral axis within 1 mrad."""
    veh, trk = resolve_case("uz_highspeed_2axle", "straight")
    model = VehicleModel(veh, trk, speed=SPEED_KMH / 3.6, solver=SolverSettings())
    assert model.rotation_coordinates == "tait_bryan"
    node = model.nodes["ws1"]
    start = np.array(model.mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates))
    assert len(start) == 6
    model.solve(0.5)
    end = np.array(model.mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates))
    r0 = veh["wheelset"]["rolling_radius"]
    assert end[5] - start[5] == pytest.approx(SPEED_KMH / 3.6 * 0.5 / r0, rel=5e-3)
    assert np.abs(end[3:5] - start[3:5]).max() < 1e-3
    _, _, lateral, _ = model.alignment.frame(model.state.stations[0])
    assert model.node_rotation("ws1")[:, 1] == pytest.approx(lateral, abs=1e-3)
    recorded = model.sensor_data("ws1", "rotation")[-1, 1:].reshape(3, 3)
    assert recorded == pytest.approx(model.node_rotation("ws1"), abs=1e-3)


def test_tait_bryan_falls_back_to_rotation_vectors_beyond_80_degrees():
    """A curve turning the track by more than 80 deg (R = 350 m, 800 m long: 143 deg) would
    bring the wheelsets' middle angle near its singularity: the model uses rotation vectors."""
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150",
                            overrides=["track.alignment.2.length=800"])
    model = VehicleModel(veh, trk, speed=SPEED_KMH / 3.6, solver=SolverSettings())
    assert model.rotation_coordinates == "rotation_vector"
    assert math.degrees(model.alignment.heading_range()[1]) > 80.0
