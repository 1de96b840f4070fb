"""Element user functions (vehicle_models/machine_code/element_functions.py): the symbolic (C++)
recordings against the Python functions and against hand-computed characteristics.

Second formulation check: the same law on two backends (plain floats, Exudyn symbolic), and for
the force along the track the fed first-order frame against the exact projection at each call.
"""

import math

import exudyn as exu
import numpy as np
import pytest

from contact.ops import FLOAT
from studies.simulation import resolve_case
from vehicle_models import SolverSettings, VehicleModel
from vehicle_models.machine_code.element_functions import axlebox_stop_law, secondary_lateral_law
from vehicle_models.machine_code.symbolic_functions import (ESYM_OPS, evaluate_recorded,
                                                            record_connector)

pytestmark = pytest.mark.skipif(ESYM_OPS is None, reason="this Exudyn has no symbolic module")

SECONDARY = {"lateral_preload": 2000.0, "lateral_friction_force": 500.0,
             "friction_regularisation_speed": 1.0e-3,
             "lateral_bump_stop": {"clearance": 0.04,
                                   "characteristic": [[0.045, 2000.0], [0.050, 6000.0]]}}
ZERO = [0.0, 0.0, 0.0]


def _both(law):
    """The Python function and the recorded one evaluated from Python, as f(u, v) -> 6 values,
    for a law acting on joint y (u [m], v [m/s])."""
    mbs = exu.SystemContainer().AddSystem()
    python = law(FLOAT)
    _, recorded = record_connector(mbs, law(ESYM_OPS))
    return (lambda d, v: list(python(mbs, 0.0, 0, d, ZERO, v, ZERO, None, None, None, None,
                                     None)),
            lambda d, v: evaluate_recorded(recorded, 0.0, d, ZERO, v, ZERO))


@pytest.mark.parametrize("u, v, expected", [
    (0.01, 0.0, 2000.0 * math.tanh(100.0)),            # pretension only
    (-0.0425, 0.0, -2000.0 * math.tanh(425.0) - 1000.0),  # stop: 0.0025 of 0.005 to 2 kN
    (0.0475, 0.0, 2000.0 * math.tanh(475.0) + 4000.0),    # half way from 2 kN to 6 kN
    (0.055, 0.0, 2000.0 * math.tanh(550.0) + 10000.0),    # extrapolated last slope
    (0.0, 0.02, 500.0 * math.tanh(20.0)),                 # sliding friction
    (0.0, -5.0e-4, -500.0 * math.tanh(0.5)),              # regularised stick
])
def test_secondary_lateral_symbolic_matches_python_and_hand_values(u, v, expected):
    """Pretension P tanh(u / 0.1 mm), friction T tanh(v / v_reg) and the bump stop's table
    (linear between its points, zero force at the clearance, last slope extrapolated): the
    recorded function equals the Python one to rounding and both the hand-computed value."""
    python, symbolic = _both(lambda ops: secondary_lateral_law(SECONDARY, ops))
    ref = python([0.0, u, 0.0], [0.0, v, 0.0])
    rec = symbolic([0.0, u, 0.0], [0.0, v, 0.0])
    assert rec == pytest.approx(ref, rel=1e-12, abs=1e-9)
    assert ref[1] == pytest.approx(expected, rel=1e-12)
    assert ref[0] == ref[2] == ref[3] == ref[4] == ref[5] == 0.0


@pytest.mark.parametrize("w, expected", [(0.003, 0.0), (0.012, 4.0e5), (-0.015, -1.0e6)])
def test_axlebox_stop_symbolic_matches_python_and_hand_values(w, expected):
    """Linear stop k (|w| - l) sign(w) beyond l = 10 mm, k = 2e8 N/m, on joint z."""
    python, symbolic = _both(lambda ops: axlebox_stop_law(
        {"clearance": 0.01, "stiffness": 2.0e8}, ops))
    ref, rec = python([0.0, 0.0, w], ZERO), symbolic([0.0, 0.0, w], ZERO)
    assert rec == pytest.approx(ref, rel=1e-12, abs=1e-9)
    assert ref[2] == pytest.approx(expected, rel=1e-12, abs=1e-9)


def test_speed_driver_symbolic_matches_exact_projection():
    """The speed driver's force along the tangent in the R = 350 m curve: the recorded function
    (track fed at a station 0.1 mm behind the point, carried to first order) against the Python
    function projecting exactly, at a point 2 mm off the centreline running 1 % fast, 3.5 s into
    the run: equal within 1e-6 relative (the remainder ~(kappa xi)^2)."""
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    speed = 100.0 / 3.6
    models = {mode: VehicleModel(veh, trk, speed=speed,
                                 solver=SolverSettings(element_functions=mode))
              for mode in ("python", "symbolic")}
    python, symbolic = models["python"], models["symbolic"]
    index = len(python.state.stations) - 1  # the speed driver is the last tangential element
    marker, fed_index, _ = symbolic.tangential_feed.elements[-1]
    assert fed_index == index
    t, station = 3.5, 300.0
    (ox, oy, _), (tx, ty, _), lat, _ = python.alignment.frame(station)
    p = [ox + 0.002 * lat[0], oy + 0.002 * lat[1], 1.2]
    v = [1.01 * speed * tx, 1.01 * speed * ty, 0.0]
    g = np.array(python._g).reshape(3, 3)
    d, vj = (g.T @ p).tolist(), (g.T @ v).tolist()
    python.state.stations[index] = station
    reference = python._speed_function(index, 1.0e6, 2.0e4, marker)(
        python.mbs, t, 0, d, ZERO, vj, ZERO, None, None, None, None, None)
    # the model's own recording uses its mass-scaled gains: rebuild with the same gains
    symbolic._speed_function(index, 1.0e6, 2.0e4, marker)
    symbolic.tangential_feed.elements[-1][2].SetVector(
        symbolic.tangential_feed.values(station - 1.0e-4))
    recorded = evaluate_recorded(symbolic.element_recordings[-1], t, d, ZERO, vj, ZERO)
    assert abs(reference[0]) + abs(reference[1]) > 1.0e4
    assert recorded == pytest.approx(list(reference), rel=1e-6, abs=1e-6)


def test_feed_points_from_the_coordinates_are_the_marker_outputs():
    """The PreStep reads the speed driver's point (a marker at the car body's reference
    point) from the ODE2 coordinates and their rates (``TangentialFeed.points``); reference:
    Exudyn's own ``GetMarkerOutput`` of the marker, equal bit for bit, 0.1 s into a run in
    the R = 350 m curve (the body displaced, moving). The couplers' offset markers read
    ``GetMarkerOutput`` themselves."""
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    veh = {**veh, "coupler": {**(veh.get("coupler") or {}), "force": 1.0e5, "height": 1.0,
                              "end_distance": 12.0}}
    model = VehicleModel(veh, trk, speed=100.0 / 3.6, solver=SolverSettings(),
                         initial_station=150.0)
    feed = model.tangential_feed
    assert len(feed.elements) == 3  # two couplers, the speed driver
    model.solve(0.1)
    assert model.state.status == "ok"
    data = model.mbs.systemData
    points = feed.points(model.mbs, data.GetODE2Coordinates(), data.GetODE2Coordinates_t())
    pos_t, vel_t = exu.OutputVariableType.Position, exu.OutputVariableType.Velocity
    for (marker, _, _), point in zip(feed.elements, points):
        expected = (model.mbs.GetMarkerOutput(marker, pos_t).tolist()
                    + model.mbs.GetMarkerOutput(marker, vel_t).tolist())
        assert point == expected
    assert feed._located[-1] is not None and all(feed._located[k] is None for k in (0, 1))
    assert min(abs(c) for c in points[-1][0:2] + points[-1][3:5]) > 1.0e-3
