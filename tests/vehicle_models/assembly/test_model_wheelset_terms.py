"""Optional wheelset terms of seed 001 in the Exudyn model: gyroscopic formulation, imbalance,
falling friction (the last one as a pure test of contact.wheelset)."""

import math

import numpy as np
import pytest

import studies
from contact.creep import falling_friction
from contact.wheelset import TrackFrame, WheelsetContactParameters, wheelset_rail_forces
from studies.parameters import ParameterError
from studies.simulation import resolve_case
from vehicle_models import SolverSettings
from vehicle_models.assembly import VehicleModel

V_KMH = 150.0
V = V_KMH / 3.6
R0 = 0.46                                   # single_wheelset rolling radius [m]
SPRINGS = ["vehicle.single_wheelset.lateral_stiffness=1e6",
           "vehicle.single_wheelset.yaw_stiffness=1e6"]


def _gyro_run(formulation: str):
    return studies.simulate("single_wheelset", "straight", speed_kmh=V_KMH, duration_s=1.5,
                            initial_lateral_m=0.003, output_step_s=0.005,
                            overrides=SPRINGS + [f"vehicle.wheelset.gyroscopic={formulation}"])


@pytest.fixture(scope="module")
def gyro_pair():
    return _gyro_run("engine"), _gyro_run("explicit")


def test_explicit_gyroscopic_matches_free_spinning_body(gyro_pair):
    """Reference: the free-spinning rigid body (Exudyn's Euler equations with omega x J omega,
    the 'engine' formulation) against the explicit moments of seed 001 eq. (17) on a body
    without spin. Sprung wheelset at 150 km/h after a 3 mm lateral disturbance on straight
    track: lateral displacement and yaw agree within 5 % of their peaks (measured 0.6 % and
    1.0 %). The roll moment the rails supply shows in the left-right wheel load difference
    Q_l - Q_r, which is dominated by the gyroscopic roll moment J_y (V/r0) yaw_rate / (2e): it
    agrees within 5 % of its peak (measured 1.9 %; without the gyroscopic moments it is off by
    76 %, with their sign flipped by 150 %, so this checks sign and size)."""
    engine, explicit = gyro_pair
    assert engine.status == "ok" and explicit.status == "ok"
    for column in ("ws1.y", "ws1.yaw"):
        peak = np.abs(engine[column]).max()
        assert np.abs(engine[column] - explicit[column]).max() < 0.05 * peak, column
    after = engine["t"] >= 0.1                        # past the initial load settling

    def load_difference(r):
        return (r["ws1.left.Q"] - r["ws1.right.Q"])[after]

    peak = np.abs(load_difference(engine)).max()
    assert peak > 100.0                               # a roll moment worth comparing [N]
    assert np.abs(load_difference(engine) - load_difference(explicit)).max() < 0.05 * peak


def test_explicit_wheelset_does_not_spin():
    """Reference: the definition of the explicit formulation (spin prescribed, not a degree of
    freedom): the wheelset body gets no initial spin and no contact moment about its axle, so
    it rolls along the track without turning (spin rate below 0.1 % of V/r0), while the
    engine formulation's body spins at V/r0; the creepages of the explicit one are
    nevertheless those of the spinning wheel, so it runs at the driver's speed."""
    veh, trk = resolve_case("single_wheelset", "straight",
                            overrides=SPRINGS + ["vehicle.wheelset.gyroscopic=explicit"])
    model = VehicleModel(veh, trk, speed=V, solver=SolverSettings(), initial_lateral=0.003)
    model.solve(0.3)
    assert model.state.status == "ok"
    rot = model.sensor_data("ws1", "rotation")[:, 1:].reshape(-1, 3, 3)
    omega = model.sensor_data("ws1", "angular_velocity")[:, 1:]
    spin = np.einsum("ki,ki->k", omega, rot[:, :, 1])
    assert np.abs(spin).max() < 1.0e-3 * V / R0
    speed = model.sensor_data("ws1", "velocity")[-1, 1]
    assert speed == pytest.approx(V, rel=0.005)


IMBALANCE_MASS = 2.0                        # [kg] at the rolling radius, left wheel


@pytest.fixture(scope="module")
def unbalanced():
    return studies.simulate(
        "single_wheelset", "straight", speed_kmh=V_KMH, duration_s=1.2, output_step_s=0.002,
        overrides=[f"vehicle.wheelset.imbalance.mass={IMBALANCE_MASS}",
                   f"vehicle.wheelset.imbalance.radius={R0}",
                   "vehicle.wheelset.imbalance.wheel=left"])


def test_imbalance_load_oscillation(unbalanced):
    """Reference: seed 001 eq. (18), a force m Omega^2 r rotating at the wheel rotation
    frequency V/(2 pi r0) = 14.42 Hz, and the analytic forced response of the wheelset on its
    vertical contact supports (k_v, c_v per wheel, from the track set): a force F at the left
    wheel excites bounce (2 k_v, 2 c_v, mass m_w) and roll (2 k_v e^2, 2 c_v e^2, J_x), and the
    left rail force is F/2 |H_bounce + H_roll| with H = (k + i w c)/(k - m w^2 + i w c), 1.06 F
    here. Required: dominant FFT frequency of Q_left within 2 %, amplitude within 10 % of that
    response (measured 14.42 Hz, +4 %), and the load rising while the mass is in the lower
    half of the wheel (in phase with sin(Omega t) to within the small support lag)."""
    r = unbalanced
    assert r.status == "ok"
    veh = r.summary["parameters"]["vehicle"]
    rail = r.summary["parameters"]["track"]["rail"]
    e = 0.5 * r.summary["parameters"]["track"]["rail_centre_distance"]
    omega = V / R0
    force = IMBALANCE_MASS * omega ** 2 * R0
    t = r["t"]
    keep = t >= 0.3
    tt, q = t[keep], r["ws1.left.Q"][keep]
    q = q - q.mean()
    window = np.hanning(len(q))
    spectrum = np.abs(np.fft.rfft(q * window))
    freqs = np.fft.rfftfreq(len(q), tt[1] - tt[0])
    k = int(spectrum[1:].argmax()) + 1
    a, b, c = np.log(spectrum[k - 1:k + 2])
    peak_freq = (k + 0.5 * (a - c) / (a - 2.0 * b + c)) * (freqs[1] - freqs[0])
    assert peak_freq == pytest.approx(V / (2.0 * math.pi * R0), rel=0.02)

    kv, cv = rail["vertical_stiffness"], rail["vertical_damping"]

    def h(k_, c_, m_):
        return (k_ + 1j * omega * c_) / (k_ - m_ * omega ** 2 + 1j * omega * c_)

    expected = 0.5 * force * abs(h(2 * kv, 2 * cv, veh["wheelset"]["mass"])
                                 + h(2 * kv * e * e, 2 * cv * e * e, veh["wheelset"]["inertia"][0]))
    basis = np.column_stack([np.ones_like(tt), np.cos(omega * tt), np.sin(omega * tt)])
    coef, *_ = np.linalg.lstsq(basis, q, rcond=None)
    amplitude = math.hypot(coef[1], coef[2])
    assert amplitude == pytest.approx(expected, rel=0.10)
    assert coef[2] > 2.0 * abs(coef[1])               # pressing down at theta = pi/2


def test_imbalance_not_in_rail_forces_of_balanced_wheel(unbalanced):
    """Reference: the same response model (previous test): the imbalance on the left wheel
    barely loads the right one (|H_bounce - H_roll| is small since bounce and roll have
    nearly the same natural frequency). The right wheel's oscillation stays below 10 % of
    m Omega^2 r (measured 6 %), i.e. the imbalance is not booked as a rail force there."""
    r = unbalanced
    t = r["t"]
    keep = t >= 0.3
    omega = V / R0
    tt, q = t[keep], r["ws1.right.Q"][keep]
    basis = np.column_stack([np.ones_like(tt), np.cos(omega * tt), np.sin(omega * tt)])
    coef, *_ = np.linalg.lstsq(basis, q, rcond=None)
    assert math.hypot(coef[1], coef[2]) < 0.10 * IMBALANCE_MASS * omega ** 2 * R0


@pytest.mark.parametrize("formulation", ["explicit", "none"])
def test_imbalance_with_prescribed_spin_matches_the_spinning_body(unbalanced, formulation):
    """Second formulation: without a spin degree of freedom the imbalance turns with the
    nominal spin angle V t / r0 (seed 001 eq. 6); the left wheel load's oscillation at the
    wheel rotation frequency equals that of the freely spinning body (whose spin is V/r0 up
    to the creepage) within 2 % in amplitude and 0.05 rad in phase."""
    other = studies.simulate(
        "single_wheelset", "straight", speed_kmh=V_KMH, duration_s=1.2, output_step_s=0.002,
        overrides=[f"vehicle.wheelset.imbalance.mass={IMBALANCE_MASS}",
                   f"vehicle.wheelset.imbalance.radius={R0}",
                   "vehicle.wheelset.imbalance.wheel=left",
                   f"vehicle.wheelset.gyroscopic={formulation}"])
    assert other.status == "ok"
    omega = V / R0
    fits = []
    for r in (unbalanced, other):
        t = r["t"]
        keep = t >= 0.3
        tt, q = t[keep], r["ws1.left.Q"][keep]
        basis = np.column_stack([np.ones_like(tt), np.cos(omega * tt), np.sin(omega * tt)])
        coef, *_ = np.linalg.lstsq(basis, q, rcond=None)
        fits.append(complex(coef[1], coef[2]))
    assert abs(fits[1]) == pytest.approx(abs(fits[0]), rel=0.02)
    assert abs(np.angle(fits[1] / fits[0])) < 0.05


def test_bad_gyroscopic_choice_is_a_parameter_error():
    """Reference: studies.schema (choice engine|explicit)."""
    with pytest.raises(ParameterError):
        studies.simulate("single_wheelset", "straight", speed_kmh=V_KMH, duration_s=0.01,
                         overrides=["vehicle.wheelset.gyroscopic=implicit"])


# ---------------------------------------------------------------- falling friction (pure)
LOAD = 70000.0
KV = 1.3e8
MU0, A, B = 0.55, 0.40, 0.60                # Polach (2005) dry-rail values, as POLACH_2005_DRY
FRAME = TrackFrame(origin=(0.0, 0.0, 0.0), tangent=(1.0, 0.0, 0.0), lateral=(0.0, 1.0, 0.0),
                   normal=(0.0, 0.0, 1.0))


def _params(**changes):
    base = dict(rolling_radius=R0, conicity=0.05, flange_clearance=0.007,
                flange_angle=math.radians(70), flange_height=0.028, contact_half_distance=0.8,
                head_half_width=0.0375, rail_lateral_stiffness=2.5e7, rail_lateral_damping=0.0,
                vertical_stiffness=KV, vertical_damping=0.0, friction_coefficient=MU0,
                contact_onset_length=0.0, reference_normal_force=LOAD,
                f11=9.0e6, f22=8.0e6, f23=1.0e4)
    base.update(changes)
    return WheelsetContactParameters(**base)


@pytest.mark.parametrize("slip", [0.05, 0.2, 0.5])
def test_falling_friction_limits_saturated_creep_force(slip):
    """Reference: Polach's falling friction law mu = mu0 ((1 - A) exp(-B w) + A) evaluated by
    hand at the sliding speed of seed 001 eq. (14)-(16): a centred, unyawed wheelset moving at
    V and spinning at (1 - slip) V/r0 slides at w = slip V at both wheels (the contact point
    velocity V - Omega r0 along the rolling direction, nothing across). The creepage is far
    beyond saturation (Shen-Hedrick-Elkins gives exactly mu N beyond u = 3), so the resultant
    creep force of each wheel is mu(w) N, and falling friction reduces it by mu(w)/mu0."""
    spin = (1.0 - slip) * V / R0
    state = ((0.0, 0.0, R0 - LOAD / KV), (V, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, spin, 0.0))
    _, _, dry = wheelset_rail_forces(*state, FRAME, _params(), details=True)
    _, _, falling = wheelset_rail_forces(
        *state, FRAME, _params(falling_friction_A=A, falling_friction_B=B), details=True)
    w = V - spin * R0
    mu = MU0 * ((1.0 - A) * math.exp(-B * w) + A)
    assert mu == pytest.approx(falling_friction(w, static_friction=MU0, ratio_A=A,
                                                coefficient_B=B))
    for side in ("left", "right"):
        n = falling[side]["normal_force"]
        resultant = math.hypot(falling[side]["creep_force_longitudinal"],
                               falling[side]["creep_force_lateral"])
        constant = math.hypot(dry[side]["creep_force_longitudinal"],
                              dry[side]["creep_force_lateral"])
        assert resultant == pytest.approx(mu * n, rel=1e-9)
        assert constant == pytest.approx(MU0 * n, rel=1e-9)
        assert resultant < constant
        assert falling[side]["creep_force_longitudinal"] < 0.0   # opposes the sliding


def test_falling_friction_off_by_default():
    """Reference: the "off" defaults (A = None) leave the rail forces unchanged; with B = 0
    the law is mu0 at every sliding speed, so it is a no-op too."""
    state = ((0.0, 0.001, R0 - LOAD / KV), (V, 0.1, 0.0), (0.0, 1.0, 0.0),
             (0.0, 0.9 * V / R0, 0.0))
    f0, m0 = wheelset_rail_forces(*state, FRAME, _params())
    f1, m1 = wheelset_rail_forces(*state, FRAME, _params(falling_friction_A=0.4,
                                                         falling_friction_B=0.0))
    assert f1 == pytest.approx(f0, rel=1e-12) and m1 == pytest.approx(m0, rel=1e-12)
