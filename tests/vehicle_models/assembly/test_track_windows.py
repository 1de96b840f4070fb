"""The seed 001 inertial elastic track (vehicle_models.assembly.track_windows) in the Exudyn model.

References: static equilibrium (loads sum to the weight, supports deflect by load/stiffness,
Hetenyi's superposition for neighbouring wheels), the quasi-static curving balance
(Newton's second law for the whole vehicle), and the rigid-ground model as the limit of stiff,
massless supports (a second formulation).
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import studies
from studies.parameters import load_track
from track import uncompensated_acceleration
from track.beam_foundation import characteristic_length, flexibility_matrix
from vehicle_models import IncompatibleParameters

VEHICLE = "uz_highspeed_2axle"


def _track_file(tmp_path, base: str, name: str, **changes) -> str:
    data = load_track(base)
    data = yaml.safe_load(yaml.safe_dump(data))  # plain copy
    data["name"] = name
    for key, value in changes.items():
        data[key] = value
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return str(path)


def _limit_supports(track: dict, *, support_stiffness: float = 1.0e9,
                    reduced_mass: float = 20.0) -> dict:
    """Supports that reduce to the rigid-ground model: contact and support in series equal
    to rail.vertical_stiffness (dampings in the same ratio, so the series Kelvin elements are
    exactly one), a small mass, stiff lateral supports, no friction."""
    k, c = track["rail"]["vertical_stiffness"], track["rail"]["vertical_damping"]
    k_c = 1.0 / (1.0 / k - 1.0 / support_stiffness)
    tau = c / k
    return {"contact_stiffness": k_c, "contact_damping": tau * k_c,
            "reduced_mass": reduced_mass,
            "vertical": {"stiffness": support_stiffness, "damping": tau * support_stiffness},
            "lateral": {"stiffness": support_stiffness, "damping": tau * support_stiffness}}


@pytest.fixture(scope="module")
def elastic_static(tmp_path_factory):
    """Perfect straight track on the shipped supports (beam-derived, neighbours on, no
    stiffness variation), 0.6 s."""
    tmp = tmp_path_factory.mktemp("static")
    supports = dict(load_track("straight_erri_low_elastic")["supports"])
    supports.pop("stiffness_variation")
    path = _track_file(tmp, "straight", "straight_supports", supports=supports)
    return studies.simulate(VEHICLE, path, speed_kmh=100.0, duration_s=0.6)


def test_static_loads_and_support_deflections(elastic_static):
    """Reference: statics. The wheel loads carry the weight (the track masses have none) and
    each reduced mass sinks by the beam superposition w_i = sum_j F_ij Q_j of its bogie's
    wheel loads (Hetenyi 1946), plus half the smooth-onset length of the supports' law
    (track.supports.support_reaction), within 1 %."""
    r = elastic_static
    assert r.status == "ok"
    last = -1
    loads = {ws: r[f"{ws}.left.Q"][last] + r[f"{ws}.right.Q"][last]
             for ws in ("ws1", "ws2", "ws3", "ws4")}
    weight = r.summary["vehicle_mass_kg"] * 9.81
    assert sum(loads.values()) == pytest.approx(weight, rel=1e-3)
    beam = r.summary["parameters"]["track"]["supports"]["vertical"]["beam"]
    ei, k = beam["bending_stiffness"], beam["foundation_modulus"]
    onset = r.summary["parameters"]["solver"]["contact_onset_m"]  # << static deflection / 5
    x = {"ws1": 10.75, "ws2": 8.25, "ws3": -8.25, "ws4": -10.75}
    for pair in (("ws1", "ws2"), ("ws3", "ws4")):
        flex = flexibility_matrix([x[w] for w in pair], bending_stiffness=ei,
                                  foundation_modulus=k)
        expected = flex @ np.array([0.5 * loads[w] for w in pair])  # one rail
        for w, w_beam in zip(pair, expected):
            sink = -r[f"{w}.track_vertical"][last]
            assert sink == pytest.approx(w_beam + 0.5 * onset, rel=0.01)
    # the interaction matters: 2.5 m apart, each wheel lifts its neighbour's rail (eta < 0)
    assert characteristic_length(ei, k) * 3 * np.pi / 4 < 2.5


def test_switched_off_supports_are_the_core_model(tmp_path):
    """`supports: null` builds exactly the rigid-ground model (bitwise equal series)."""
    path = _track_file(tmp_path, "straight_erri_low", "no_supports", supports=None)
    a = studies.simulate(VEHICLE, "straight_erri_low", speed_kmh=100.0, duration_s=0.3)
    b = studies.simulate(VEHICLE, path, speed_kmh=100.0, duration_s=0.3)
    assert a.columns == b.columns
    for column in ("ws1.y", "ws1.left.Q", "ws4.right.Y", "body.a_lat"):
        np.testing.assert_array_equal(a[column], b[column])


@pytest.fixture(scope="module")
def limit_pair(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("limit")
    base = load_track("straight_erri_low")
    path = _track_file(tmp, "straight_erri_low", "limit_supports",
                       supports=_limit_supports(base))
    core = studies.simulate(VEHICLE, "straight_erri_low", speed_kmh=100.0, duration_s=1.5)
    windows = studies.simulate(VEHICLE, path, speed_kmh=100.0, duration_s=1.5)
    return core, windows


def test_stiff_light_supports_reduce_to_the_rigid_ground_model(limit_pair):
    """Second formulation: with stiff lateral supports, a small reduced mass and contact +
    support stiffness in series equal to the rigid-ground model's, the window model follows
    the core model on ERRI-low irregularities (measured over 2 s: lateral 4.5 um of 4.3 mm,
    yaw 1.2 urad, Q 18 N of 73 kN). Tolerances: 0.5 % of the peaks."""
    core, windows = limit_pair
    assert windows.status == "ok"
    t = core["t"]
    assert np.array_equal(t, windows["t"])
    for column, tol in (("ws1.y", 2e-5), ("ws3.y", 2e-5), ("ws1.yaw", 3e-6),
                        ("ws1.left.Q", 350.0), ("ws2.right.Q", 350.0)):
        diff = np.max(np.abs(core[column] - windows[column]))
        assert diff < tol, column


@pytest.mark.slow
def test_curving_balance_on_elastic_track(tmp_path):
    """Reference: quasi-static balance in steady curving (Newton's second law):
    the lateral rail forces sum to M (V^2/R cos(phi) - g sin(phi)), within 2 %, with the
    shipped beam-derived supports under the curve; the leading wheelset's lateral
    displacement relative to its rails equals the rigid-ground value within 2 %."""
    supports = load_track("straight_erri_low_elastic")["supports"]
    path = _track_file(tmp_path, "curve_R350_h150", "curve_supports", supports=supports)
    # start before the transition: a vehicle put centred onto the curve itself starts far from
    # equilibrium (creepages e/R with no rolling-radius difference; on the rigid ground too, a
    # 25 mm flange hit in 0.04 s), which the compliant track does not survive
    r = studies.simulate(VEHICLE, path, speed_kmh=100.0, duration_s=8.0,
                         initial_station_m=30.0)
    assert r.status == "ok"
    steady = r.summary["steady_curving"]
    a = uncompensated_acceleration(r.summary["speed_mps"], steady["curvature_1pm"],
                                   steady["cant_m"], 1.6)
    assert steady["sum_Y_N"] == pytest.approx(r.summary["vehicle_mass_kg"] * a, rel=0.02)
    core = studies.simulate(VEHICLE, "curve_R350_h150", speed_kmh=100.0, duration_s=8.0,
                            initial_station_m=30.0)
    mask = r["t"] > 7.0
    relative = np.mean(r["ws1.y"][mask] - r["ws1.track_lateral"][mask])
    assert relative == pytest.approx(np.mean(core["ws1.y"][mask]), rel=0.02)


def test_supports_without_stiffness_or_beam_is_a_clear_error(tmp_path):
    supports = {"contact_stiffness": 1.4e9, "contact_damping": 2e4, "reduced_mass": 300.0,
                "vertical": {"damping": 1e5}, "lateral": {"stiffness": 3e7, "damping": 5e4}}
    path = _track_file(tmp_path, "straight", "bad_supports", supports=supports)
    with pytest.raises(IncompatibleParameters, match=r"supports\.vertical: give 'stiffness'"):
        studies.simulate(VEHICLE, path, speed_kmh=100.0, duration_s=0.1)


@pytest.fixture(scope="module")
def unbalanced_on_supports(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("imbalance")
    supports = dict(load_track("straight_erri_low_elastic")["supports"])
    supports.pop("stiffness_variation")
    path = _track_file(tmp, "straight", "straight_supports", supports=supports)
    imbalance = ["vehicle.wheelset.imbalance.mass=0.5", "vehicle.wheelset.imbalance.radius=0.5",
                 "vehicle.wheelset.imbalance.wheel=left"]
    return {formulation: studies.simulate(
        VEHICLE, path, speed_kmh=200.0, duration_s=1.2, output_step_s=0.002,
        overrides=imbalance + [f"vehicle.wheelset.gyroscopic={formulation}"])
        for formulation in ("engine", "none")}


def test_imbalance_on_elastic_track(unbalanced_on_supports):
    """Seed 001 eq. 18 on the inertial track: the wheel load oscillates at the wheel rotation
    frequency V / (2 pi r0) (within 2 %), with an amplitude of m Omega^2 r times the
    quasi-static amplification of the wheel on its supports (their resonance, ~58 Hz, is
    above the 18.6 Hz excitation: between 1 and 1.3); the spinning body (engine) and the
    prescribed spin (none) give the same amplitude within 3 %."""
    amplitudes = {}
    for formulation, r in unbalanced_on_supports.items():
        assert r.status == "ok"
        mask = r["t"] > 0.4
        q = r["ws1.left.Q"][mask] - np.mean(r["ws1.left.Q"][mask])
        dt = r["t"][1] - r["t"][0]
        n = 16 * len(q)  # zero padding: peak located to a fraction of the 1.25 Hz bin
        spectrum = np.abs(np.fft.rfft(q * np.hanning(len(q)), n=n))
        freq = np.fft.rfftfreq(n, dt)
        peak = freq[np.argmax(spectrum[1:]) + 1]
        v, r0 = r.summary["speed_mps"], 0.475
        assert peak == pytest.approx(v / (2 * np.pi * r0), rel=0.02)
        omega = v / r0
        force = 0.5 * omega ** 2 * 0.5
        amplitudes[formulation] = 0.5 * (q.max() - q.min())
        assert force < amplitudes[formulation] < 1.3 * force
    assert amplitudes["none"] == pytest.approx(amplitudes["engine"], rel=0.03)


def test_reduced_mass_follows_the_support_stiffness():
    """Seed 001: the reduced track mass depends on the rail deflection and changes as the car
    moves. With eq. 13 stiffness and a beam-derived mass, each window's mass is
    (3/2) m' (8 EI / k)^(1/3) for the mean stiffness of the two rails under it."""
    from studies.simulation import resolve_case
    from track.supports import reduced_mass_at_stiffness
    from vehicle_models import SolverSettings, VehicleModel

    veh, trk = resolve_case(VEHICLE, "straight_erri_low_elastic")
    model = VehicleModel(veh, trk, speed=100 / 3.6, solver=SolverSettings())
    windows = model.windows
    assert windows.varying_mass
    model.solve(0.2)
    assert model.state.status == "ok"
    t_last = model.mbs.systemData.GetTime() - model.solver.step_s  # the last PreStep
    sup = windows.supports
    for index, mass in enumerate(windows.masses):
        s = windows.station(index, t_last + model.solver.step_s)
        k = 0.5 * (windows.vertical_stiffness(s, 1.0) + windows.vertical_stiffness(s, -1.0))
        expected = 2 * reduced_mass_at_stiffness(k, mass_per_length=sup.mass_per_length,
                                                 bending_stiffness=sup.bending_stiffness)
        assert mass == pytest.approx(expected, rel=1e-12)
        assert model.mbs.GetObject(model.bodies[windows.names[index]])["mass"] == \
            pytest.approx(mass, rel=1e-12)
    assert len({round(m, 6) for m in windows.masses}) > 1


def test_linearisation_refuses_track_windows():
    """The central-difference linearisation assumes rotation-vector nodes (6 coordinates per
    body); the windows have Euler parameters, so it must refuse with a clear error."""
    from studies.simulation import resolve_case
    from vehicle_models.linear.linearization import linearized_system

    veh, trk = resolve_case(VEHICLE, "straight_erri_low_elastic")
    with pytest.raises(IncompatibleParameters, match="rotation-vector"):
        linearized_system(veh, trk, speed=50.0)
