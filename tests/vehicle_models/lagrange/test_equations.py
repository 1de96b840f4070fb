"""Terms of Lagrange's equations (vehicle_models/lagrange/equations.py): kinetic energy and
the linear contact terms; each test names its independent reference (a hand sum or the exact
contact geometry)."""

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

from studies.parameters import load_vehicle
from track.kinematics import GRAVITY
from vehicle_models.lagrange import LagrangeModel


def test_mass_matrix_hand_values(uz, straight):
    """Reference: hand sums of the parameter file's masses (seed eq. 6 and eq. 11, row 1).

    In the seed's relative coordinates the body-lateral row of the mass matrix holds the total
    mass, the body roll coupling sum m_i (h_c - h_i) and the frame masses with their wheelsets;
    the wheelset roll phi = lambda y / e adds (lambda/e)^2 I_x per wheelset to the lateral mass.
    """
    model = LagrangeModel(uz, straight, speed=30.0)
    m = model.mass_matrix()
    assert np.allclose(m, m.T)
    assert np.all(np.linalg.eigvalsh(m) > 0.0)
    veh = uz
    mb, mf, mw = veh["car_body"]["mass"], veh["bogie_frame"]["mass"], veh["wheelset"]["mass"]
    hb, hf, r0 = (veh["car_body"]["cg_height"], veh["bogie_frame"]["cg_height"],
                  veh["wheelset"]["rolling_radius"])
    roll_mass = (model.conicity / model.e) ** 2 * veh["wheelset"]["inertia"][0]
    total = mb + 2 * mf + 4 * mw
    assert total == pytest.approx(56400.0)
    t = model.relative_coordinate_transform()
    mr = t.T @ m @ t
    names = model.dof_names
    eta, theta = names.index("body.y"), names.index("body.roll")
    assert mr[eta, eta] == pytest.approx(total + 4 * roll_mass, rel=1e-12)
    assert mr[eta, theta] == pytest.approx(2 * mf * (hb - hf) + 4 * (mw + roll_mass) * (hb - r0),
                                           rel=1e-12)
    assert mr[eta, names.index("body.yaw")] == pytest.approx(0.0, abs=1e-9)   # symmetric
    assert mr[eta, names.index("bogie1.y")] == pytest.approx(mf + 2 * (mw + roll_mass))
    assert mr[eta, names.index("bogie1.roll")] == pytest.approx(2 * (mw + roll_mass) * (hf - r0))
    assert mr[eta, names.index("ws1.y")] == pytest.approx(mw + roll_mass)
    # rigid lateral translation: kinetic energy of the whole vehicle
    u = np.zeros(model.n)
    u[[names.index(n) for n in names if n.endswith(".y")]] = 1.0
    assert u @ m @ u == pytest.approx(total + 4 * roll_mass)


def test_gravitational_stiffness_against_rigid_contact_geometry(straight):
    """Reference: the exact centre rise z(y) of a rigid conical wheelset on knife-edge rails
    (both cones touching the rails, solved here with fsolve), k = 2 W z''/2: the model's
    (2 + lambda^2) W lambda / e agrees within 5 % (it uses the multibody model's roll
    phi = lambda y / e instead of the rigid lambda y / (e - r0 lambda)) and is twice the
    tilt-only value W lambda / e."""
    veh = load_vehicle("single_wheelset")
    model = LagrangeModel(veh, straight, speed=10.0, spin_creep=False)
    _, _, k = model.linear_matrices()
    w = model.total_mass * GRAVITY
    lam, e, r0 = model.conicity, model.e, model.r0
    d = math.atan(lam)
    c = e * math.sin(d) + r0 * math.cos(d)

    def contact(u, y):
        z, phi = u
        return [(e - y) * -math.sin(phi + d) - z * math.cos(phi + d) + c,
                (-e - y) * math.sin(d - phi) - z * math.cos(d - phi) + c]

    y = 1.0e-3
    z, _ = fsolve(contact, [r0, 0.0], args=(y,), xtol=1e-14)
    k_rigid = 2.0 * w * (z - r0) / y ** 2
    assert k[0, 0] == pytest.approx(k_rigid, rel=0.05)
    assert k[0, 0] == pytest.approx((2.0 + lam * lam) * w * lam / e, rel=1e-3)
