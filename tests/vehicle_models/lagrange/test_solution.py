"""Steady curving and time integration (vehicle_models/lagrange/solution.py): each test names
its independent reference (a d'Alembert balance, the curve geometry, an eigenvalue, the
quasi-static solution, the rail geometry)."""

import math

import numpy as np
import pytest

from studies.parameters import load_vehicle
from track.kinematics import GRAVITY
from vehicle_models.lagrange import LagrangeModel

SPRUNG_WHEELSET = {"single_wheelset.lateral_stiffness": 1.0e6,
                   "single_wheelset.yaw_stiffness": 1.0e6}


# ------------------------------------------------------------------------------ curving
@pytest.mark.parametrize("speed_kmh", [60.0, 100.0])
def test_steady_curving_lateral_force_balance(uz, curve, speed_kmh):
    """Reference: d'Alembert balance of the whole vehicle on a uniform canted curve, sum of
    the lateral rail forces = M (V^2/R cos(phi) - g sin(phi)), sin(phi) = h / 2S. 1 %."""
    v = speed_kmh / 3.6
    model = LagrangeModel(uz, curve, speed=v)
    res = model.equilibrium_curving(1.0 / 350.0, 0.15)
    assert res["success"]
    phi = math.asin(0.15 / 1.6)
    expected = model.total_mass * (v * v / 350.0 * math.cos(phi) - GRAVITY * math.sin(phi))
    assert res["sum_lateral_rail_force"] == pytest.approx(expected, rel=0.01,
                                                          abs=0.01 * model.total_mass)
    lead = res["wheelsets"][0]
    assert lead["right"]["flange_force"] > 10.0e3           # outer rail of a left curve
    assert lead["left"]["flange_force"] == 0.0
    assert lead["y"] < -model.flange_clearance
    assert lead["yaw"] < 0.0                                  # angle of attack outwards


def test_balance_speed_body_sits_on_the_chord(uz, curve):
    """Reference: curve geometry. At the cant's balance speed (no uncompensated
    acceleration) the straight car body spans the bogies on the chord, so its centre lies the
    versine x_b^2 / 2R inside the centreline. Tolerance 3 mm."""
    radius, cant = 350.0, 0.15
    phi = math.asin(cant / 1.6)
    v = math.sqrt(GRAVITY * math.tan(phi) * radius)
    model = LagrangeModel(uz, curve, speed=v)
    res = model.equilibrium_curving(1.0 / radius, cant)
    xb = uz["bogies"]["semi_distance"]
    assert res["q"]["body.y"] == pytest.approx(xb * xb / (2.0 * radius), abs=3.0e-3)
    assert abs(res["sum_lateral_rail_force"]) < 0.01 * model.total_mass


# ------------------------------------------------------------------------------ simulation
def test_simulation_decay_matches_tangent_eigenvalue(straight):
    """Reference: the least damped eigenvalue of the tangent linearisation (eigen); the
    nonlinear time integration of a 1 mm initial offset decays and oscillates alike. 3 %."""
    veh = load_vehicle("single_wheelset", overrides=SPRUNG_WHEELSET)
    model = LagrangeModel(veh, straight, speed=30.0, linearisation="tangent")
    mode = [md for md in model.eigen() if md.frequency_hz > 0.0][0]
    t, q = model.simulate(2.0, initial_state={"ws1.y": 1.0e-3},
                          t_eval=np.linspace(0.0, 2.0, 2001))
    y = q[:, 0]
    crossings = [t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
                 for i in range(len(y) - 1) if y[i] * y[i + 1] < 0.0]
    assert 1.0 / (2.0 * np.mean(np.diff(crossings))) == pytest.approx(mode.frequency_hz,
                                                                      rel=0.03)
    peaks = [(t[i], abs(y[i])) for i in range(1, len(y) - 1)
             if abs(y[i]) >= abs(y[i - 1]) and abs(y[i]) >= abs(y[i + 1]) and abs(y[i]) > 0]
    (t1, a1), (t2, a2) = peaks[1], peaks[5]
    assert math.log(a2 / a1) / (t2 - t1) == pytest.approx(mode.eigenvalue.real, rel=0.03)


@pytest.mark.slow
def test_simulation_on_canted_curve_reaches_equilibrium(uz, curve):
    """Reference: equilibrium_curving (quasi-static solve) against the time integration
    through the transition into the circular curve at 100 km/h, 10 s after entering it (the
    body's lower sway, 0.46 Hz with 13 % damping, has decayed to ~2 %). Tolerance 0.3 mm for
    the wheelsets and frames, 1 mm for the body, 1 mrad for the angles."""
    model = LagrangeModel(uz, curve, speed=100.0 / 3.6)
    t, q = model.simulate(14.0, start_station=20.0, t_eval=[0.0, 14.0])
    res = model.equilibrium_curving(1.0 / 350.0, 0.15)
    for i, name in enumerate(model.dof_names):
        tol = (1.0e-3 if name == "body.y" else 3.0e-4) if name.endswith(".y") else 1.0e-3
        assert q[-1, i] == pytest.approx(res["q"][name], abs=tol), name


def test_simulation_of_a_lateral_cosine_kink(uz, straight):
    """Reference: the rail geometry and the linear stability at 100 km/h (all modes damped,
    eigen): the leading wheelset follows a 5 mm, 10 m one-cosine kink of both rails with a
    peak between 0.5 and 1.5 times the amplitude, and 1.8 s after the last wheelset has left
    the kink every wheelset is back within 20 % of the amplitude."""
    amplitude = 0.005
    track = dict(straight)
    track["irregularities"] = [{"type": "lateral_cosine_kink", "rail": "both", "start": 40.0,
                                "length": 10.0, "amplitude": amplitude}]
    model = LagrangeModel(uz, track, speed=100.0 / 3.6)
    assert min(md.damping_ratio for md in model.eigen()) > 0.0
    t, q = model.simulate(4.0, t_eval=np.linspace(0.0, 4.0, 401))
    lead = q[:, model.dof_names.index("ws1.y")]
    assert 0.5 * amplitude < np.max(lead) < 1.5 * amplitude
    for name in model.dof_names:
        if name.startswith("ws") and name.endswith(".y"):
            assert abs(q[-1, model.dof_names.index(name)]) < 0.2 * amplitude
