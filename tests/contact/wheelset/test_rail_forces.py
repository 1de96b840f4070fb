"""Rail forces on a conical wheelset (contact.wheelset.rail_forces, through
wheelset_rail_forces), against hand-derived limits."""

import math

import pytest

from contact import nadal_limit
from contact.wheelset import TrackFrame, WheelsetContactParameters, wheelset_rail_forces

R0, LAM, CLEAR, S = 0.46, 0.05, 0.007, 0.8
KV = 1.3e8
V = 30.0
LOAD = 70000.0


def _params(**changes):
    base = dict(rolling_radius=R0, conicity=LAM, flange_clearance=CLEAR, flange_angle=math.radians(70),
                flange_height=0.028, contact_half_distance=S, head_half_width=0.0375,
                rail_lateral_stiffness=2.5e7, rail_lateral_damping=0.0, vertical_stiffness=KV,
                vertical_damping=0.0, friction_coefficient=0.3, contact_onset_length=0.0,
                reference_normal_force=LOAD,
                f11=9.0e6, f22=8.0e6, f23=1.0e4)
    base.update(changes)
    return WheelsetContactParameters(**base)


FRAME = TrackFrame(origin=(0.0, 0.0, 0.0), tangent=(1.0, 0.0, 0.0), lateral=(0.0, 1.0, 0.0),
                   normal=(0.0, 0.0, 1.0))


def _state(y=0.0, yaw=0.0, sink=LOAD / KV, lateral_speed=0.0):
    """Wheelset at lateral shift y, yaw angle yaw, rolling at V with the pure-rolling spin."""
    axle = (-math.sin(yaw), math.cos(yaw), 0.0)
    roll = 0.0
    centre = (0.0, y, R0 - sink)
    spin = V / R0
    omega = (spin * axle[0], spin * axle[1], spin * axle[2] + roll)
    return centre, (V, lateral_speed, 0.0), axle, omega


def test_centred_wheelset_rolls_without_creep():
    """Reference: pure rolling. A centred, unyawed wheelset spinning at V/r0 has zero
    longitudinal and lateral creepage: no longitudinal force, no yaw moment, and a vertical
    force equal to the two wheel loads k_v * sink."""
    force, moment, info = wheelset_rail_forces(*_state(), FRAME, _params(), details=True)
    assert force[0] == pytest.approx(0.0, abs=1e-6)
    assert moment[2] == pytest.approx(0.0, abs=1e-6)
    assert force[2] == pytest.approx(2 * LOAD, rel=1e-3)
    assert info["left"]["longitudinal_creepage"] == pytest.approx(0.0, abs=1e-12)
    assert info["left"]["Q"] == pytest.approx(info["right"]["Q"], rel=1e-9)


def test_yaw_gives_lateral_creep_force():
    """Reference: Kalker linear theory, lateral creepage xi_y = -psi for a yawed wheelset moving
    straight ahead, so the lateral force of both wheels is 2 f22 psi (small psi, below
    saturation; spin terms cancel between the wheels). psi = 1e-5 keeps the Shen-Hedrick-Elkins
    reduction (about t/3 with t = |F|/(mu N)) below 0.2 %."""
    psi = 1.0e-5
    force, _ = wheelset_rail_forces(*_state(yaw=psi), FRAME, _params(f23=0.0))
    assert force[1] == pytest.approx(2 * 8.0e6 * psi, rel=0.01)


def test_creep_force_saturates_at_mu_n():
    """Reference: Coulomb limit of Shen-Hedrick-Elkins saturation: for a large yaw angle the
    tangential force of a wheel tends to mu*N (here within 1 %)."""
    psi = 0.05
    _, _, info = wheelset_rail_forces(*_state(yaw=psi), FRAME, _params(f23=0.0), details=True)
    wheel = info["left"]
    tangential = math.hypot(wheel["creep_force_longitudinal"], wheel["creep_force_lateral"])
    assert tangential == pytest.approx(0.3 * wheel["normal_force"], rel=0.01)


@pytest.mark.parametrize("side, sign", [("left", 1.0), ("right", -1.0)])
def test_flange_contact_starts_at_the_clearance(side, sign):
    """Reference: seed 000 eq. (9)-(10): no push-out before the flange touches; beyond the
    flange clearance the rail deflects by the excess and pushes back with k_r times it."""
    below = sign * (CLEAR - 1.0e-4)
    above = sign * (CLEAR + 1.0e-3)
    _, _, info = wheelset_rail_forces(*_state(y=below), FRAME, _params(), details=True)
    assert info[side]["flange_force"] == 0.0 and info[side]["rail_deflection"] == 0.0
    _, _, info = wheelset_rail_forces(*_state(y=above), FRAME, _params(), details=True)
    assert info[side]["rail_deflection"] == pytest.approx(1.0e-3, rel=1e-9)
    assert info[side]["flange_force"] == pytest.approx(2.5e7 * 1.0e-3, rel=1e-9)
    # the rail pushes the flanging wheel back towards the track centre
    assert -sign * info[side]["Y"] > 0.0


def test_smooth_onset_keeps_contact_closed_below_clearance():
    """Requirement: the numerical onset (contact.flange_force) leaves the force exactly zero
    before the flange touches and shifts the elastic force by k*l/2 beyond the onset."""
    onset = 2.0e-5
    _, _, info = wheelset_rail_forces(*_state(y=CLEAR - 1e-6), FRAME,
                                      _params(contact_onset_length=onset), details=True)
    assert info["left"]["flange_force"] == 0.0
    _, _, info = wheelset_rail_forces(*_state(y=CLEAR + 1e-3), FRAME,
                                      _params(contact_onset_length=onset), details=True)
    assert info["left"]["flange_force"] == pytest.approx(2.5e7 * (1e-3 - onset / 2), rel=1e-9)


def test_lifted_wheel_carries_nothing():
    """Requirement (seed 001, unilateral contact): a wheel above its rail has no normal force
    and no creep force, never a negative (pulling) one."""
    force, _, info = wheelset_rail_forces(*_state(sink=-0.001), FRAME, _params(), details=True)
    assert force == (0.0, 0.0, 0.0)
    assert info["left"]["Q"] == 0.0 and info["right"]["normal_force"] == 0.0


def test_flange_force_ratio_below_nadal_for_modest_push():
    """Reference: Nadal (1908): with flange contact at gamma = 70 deg and mu = 0.3, a wheel
    held by its flange with the tread still loaded has Y/Q below the Nadal limit."""
    _, _, info = wheelset_rail_forces(*_state(y=-(CLEAR + 5e-4)), FRAME, _params(),
                                      details=True)
    wheel = info["right"]
    assert 0.0 < wheel["Y"] / wheel["Q"] < nadal_limit(math.radians(70), 0.3)
