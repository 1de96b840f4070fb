"""Set points of the radial steering linkages (vehicle_models/control/steering_linkage.py).

References: exact constructions. ``relative_yaw`` against rotation matrices built from known
angles; the set points of a model standing centred in the circular curve of
``curve_R350_h150`` against the yaw of one track frame relative to another, computed in
closed form: both bodies are rolled by the cant angle phi (sin phi = cant / rail centre
distance) about their tangents, whose headings differ by ``dx / R`` on a circular curve, so
the lateral axis of the second seen in the first's axes is
``(-sin dh cos phi, cos dh cos^2 phi + sin^2 phi, .)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from studies.simulation import resolve_case
from vehicle_models.assembly import VehicleModel
from vehicle_models.control.steering_linkage import relative_yaw
from vehicle_models.settings.solver import SolverSettings

RADIUS_M = 350.0
STATION_M = 300.0  # in the circular curve (130-480 m) of curve_R350_h150


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def test_relative_yaw_of_exact_rotations():
    """b = a Rz(psi) Rx(roll): b's lateral axis is a's turned by psi about a's vertical and
    tilted out of a's plane, so its yaw relative to a is psi whatever the roll."""
    rng = np.random.default_rng(7)
    for _ in range(200):
        a = _rz(rng.uniform(-3, 3)) @ _ry(rng.uniform(-0.5, 0.5)) @ _rx(rng.uniform(-0.5, 0.5))
        psi = rng.uniform(-3.0, 3.0)
        b = a @ _rz(psi) @ _rx(rng.uniform(-1.2, 1.2))
        assert relative_yaw(a[:, 0], a[:, 1], b[:, 1]) == pytest.approx(psi, abs=1e-13)


def _curve_yaw(heading_change: float, cant_angle: float) -> float:
    """Yaw of a canted track frame relative to another one ``heading_change`` [rad] behind."""
    c = math.cos(cant_angle)
    return math.atan2(math.sin(heading_change) * c,
                      math.cos(heading_change) * c * c + math.sin(cant_angle) ** 2)


def _centred_model(vehicle: str, mode: str) -> tuple[VehicleModel, float]:
    veh, trk = resolve_case(vehicle, "curve_R350_h150",
                            overrides=[f"vehicle.steering.mode={mode}"])
    model = VehicleModel(veh, trk, speed=30.0, initial_station=STATION_M,
                         solver=SolverSettings(step_s=0.005, newton_relative_tolerance=1e-3))
    cant = trk["alignment"][2]["cant"]
    return model, math.asin(cant / trk["rail_centre_distance"])


def _offset(model: VehicleModel, link: dict) -> float:
    return model.mbs.GetObjectParameter(link["object"], "offset")[4]


def test_forced_set_point_follows_the_frame_yaw_through_its_lag():
    """SFIWS (seed 000): target gain dx / x_b times the frame's yaw to the body (x_b / R
    of heading), reached through the first-order lag: no change at the first step (dt = 0),
    then dt / lag of the remaining difference per step."""
    model, phi = _centred_model("uz_highspeed_2axle", "forced")
    st = model.vehicle["steering"]
    bogie = dict(zip(model.wheelset_names, model.layout.wheelset_bogie))
    model._update_steering(0.0)
    assert all(link["command"] == 0.0 for link in model.steering_links.values())
    dt = 0.01
    share = dt / st["lag_s"]
    previous = {}
    for step in (1, 2):
        model._update_steering(step * dt)
        for ws, link in model.steering_links.items():
            xb = model.layout.bogie_x[bogie[ws]]
            target = st["gain"] * link["dx"] / xb * _curve_yaw(xb / RADIUS_M, phi)
            expected = previous.get(ws, 0.0) + (target - previous.get(ws, 0.0)) * share
            assert link["command"] == pytest.approx(expected, rel=1e-12, abs=1e-16)
            assert _offset(model, link) == -link["command"]
            previous[ws] = link["command"]


@pytest.mark.parametrize("vehicle", ["uz_highspeed_2axle", "uz_locomotive_3axle"])
def test_self_steering_set_point_is_the_radial_yaw(vehicle):
    """RSASW (seed 000): the set point is minus the other wheelsets' yaw on the frame; with
    every wheelset on the track (radial), that is the wheelset's own radial yaw dx / R (the
    3-axle bogie's middle wheelset: zero), so the springs are relaxed."""
    model, phi = _centred_model(vehicle, "self_steering")
    model._update_steering(0.0)
    for link in model.steering_links.values():
        assert link["command"] == pytest.approx(_curve_yaw(link["dx"] / RADIUS_M, phi),
                                                rel=1e-12, abs=1e-15)
        assert _offset(model, link) == -link["command"]
