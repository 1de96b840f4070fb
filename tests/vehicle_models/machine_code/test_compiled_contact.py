"""Compiled contact connectors (the default) against the Python reference connector.

Second formulation check: the reference connector (``contact_functions="python"``) projects
the wheelset on the alignment at every call (a Newton iteration on the tabulated centreline)
and calls :func:`contact.wheelset.wheelset_rail_forces`; the compiled one
(:mod:`vehicle_models.machine_code.compiled_contact`) is one traced float function fed once per step
with the frame at a predicted station and carrying it to the state to first order. They share the
law, not the track geometry nor the code path (joint rotation, frame expansion, tracing), so
their agreement checks the tracing and the fed geometry.
"""

import math

import numpy as np
import pytest

import studies
from studies.simulation import resolve_case
from vehicle_models import SolverSettings, VehicleModel
from vehicle_models.machine_code.compiled_contact import compiled_contacts

SPEED = 100.0 / 3.6


def _joint(model, vec):
    g = model._g
    return [g[0] * vec[0] + g[3] * vec[1] + g[6] * vec[2], g[1] * vec[0] + g[4] * vec[1]
            + g[7] * vec[2], g[2] * vec[0] + g[5] * vec[1] + g[8] * vec[2]]


def _state(model, station, lateral, sink, yaw, roll, lateral_speed=0.0, vertical_speed=0.0):
    """Joint-frame state of a wheelset at a station, relative to the track frame there."""
    origin, t, lat, nrm = model.alignment.frame(station)
    r0 = model.contact.rolling_radius
    c, s = math.cos(yaw), math.sin(yaw)
    axle = [c * lat[k] - s * t[k] for k in range(3)]
    axle = [math.cos(roll) * axle[k] + math.sin(roll) * nrm[k] for k in range(3)]
    pos = [origin[k] + lateral * lat[k] + (r0 - sink) * nrm[k] for k in range(3)]
    vel = [SPEED * t[k] + lateral_speed * lat[k] + vertical_speed * nrm[k] for k in range(3)]
    yaw_rate = SPEED * model.alignment.curvature(station)
    omega = [SPEED / r0 * 1.001 * axle[k] + (yaw_rate + 0.02) * nrm[k] + 0.01 * t[k]
             for k in range(3)]
    a_j = _joint(model, axle)
    beta = math.asin(a_j[0])
    alpha = math.atan2(-a_j[1], a_j[2])
    return (_joint(model, pos), [alpha, beta, 0.7], _joint(model, vel), _joint(model, omega))


CASES = {  # name: (station, lateral, sink, yaw, roll, lateral speed, vertical speed)
    "tread only, straight": (20.0, 0.002, 5.0e-4, 0.002, 0.0, 0.01, 0.0),
    "flange contact, curve": (300.0, -0.0105, 5.5e-4, -0.006, 0.001, -0.02, 0.005),
    "lifted wheel": (300.0, 0.001, 1.0e-5, 0.001, 0.004, 0.0, 0.01),
    "transition": (90.0, -0.004, 5.0e-4, -0.003, -0.0005, 0.0, -0.003),
}


def _models(track="curve_R350_h150", overrides=None, vehicle="uz_highspeed_2axle"):
    """The reference and the compiled model, the compiled one with a connector per wheelset
    (whose user functions these tests call)."""
    veh, trk = resolve_case(vehicle, track, overrides=overrides)
    return tuple(VehicleModel(veh, trk, speed=SPEED,
                              solver=SolverSettings(contact_functions=m,
                                                    contact_coupling="connectors"))
                 for m in ("python", "compiled"))


def _compare(python, compiled, case, *, shift, index=0):
    """Reference and compiled connector outputs at one state, the compiled one fed at a station
    ``shift`` [m] before the state's own (the prediction error within a step)."""
    station, *rest = case
    args = _state(python, station, *rest)
    python.state.stations[index] = station
    extra = (None,) * 5
    reference = python._contact_function(index)(python.mbs, 0.0, 0, *args, *extra)
    feeder = compiled_contacts(compiled)
    feeder._feed(index, station - shift)
    function = feeder.functions[index]
    return np.array(reference), np.array(function(compiled.mbs, 0.0, 0, *args, *extra))


@pytest.fixture(scope="module")
def curve_models():
    return _models()


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("shift", [0.0, 1.0e-4])
def test_compiled_law_matches_python_law(curve_models, name, shift):
    """Same six connector values on the same state, fed at the state's station or 0.1 mm
    before it (20 times a typical prediction error): within 1e-7 of the largest force or
    moment component (the first-order expansion's remainder, ~(kappa xi)^2 times the
    stiffness) plus 1e-3 N."""
    python, compiled = curve_models
    reference, value = _compare(python, compiled, CASES[name], shift=shift)
    assert np.abs(reference).max() > 100.0
    for part in (slice(0, 3), slice(3, 6)):
        scale = np.abs(reference[part]).max()
        assert np.abs(value[part] - reference[part]).max() <= 1e-7 * scale + 1e-3


@pytest.mark.parametrize("overrides", [
    {"track": {"irregularities": [{"type": "periodic_dip", "rail": "both", "period": 12.5,
                                   "start": 0.0, "length": 1.0, "depth": 0.002}]}},
    {"track": {"contact.falling_friction": {"ratio_A": 0.4, "coefficient_B": 0.6}}},
    {"vehicle": {"wheelset.imbalance": {"mass": 0.5, "radius": 0.5, "wheel": "left"}}},
], ids=["rail_joint_dip", "falling_friction", "imbalance"])
def test_compiled_law_with_irregularities_falling_friction_and_imbalance(overrides):
    """Second formulation check in a rail-joint dip (fed with its slope, 0.1 mm before the
    state), with falling friction and with an imbalance (the spin angle passed through)."""
    python, compiled = _models(overrides=overrides)
    for case in (CASES["tread only, straight"], CASES["flange contact, curve"]):
        reference, value = _compare(python, compiled, (12.8,) + case[1:], shift=1.0e-4)
        scale = np.abs(reference[:3]).max()
        assert np.abs(value[:3] - reference[:3]).max() <= 1e-7 * scale + 1e-3


def test_compiled_curving_run_matches_python():
    """A 4 s run onto the R = 350 m curve with both settings: every recorded wheelset
    displacement within 1 nm and the flange forces within 1 N of 50 kN (rounding and the
    neglected expansion terms, which feed back through the dynamics)."""
    runs = {mode: studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                                   duration_s=4.0, initial_station_m=40.0,
                                   contact_functions=mode)
            for mode in ("python", "compiled")}
    py, fast = runs["python"], runs["compiled"]
    assert py.status == fast.status == "ok"
    assert py["ws1.right.flange"].max() > 10.0e3  # flanging on the outer rail
    for i in range(1, 5):
        assert np.abs(py[f"ws{i}.y"] - fast[f"ws{i}.y"]).max() < 1.0e-9
        for side in ("left", "right"):
            assert np.abs(py[f"ws{i}.{side}.flange"] - fast[f"ws{i}.{side}.flange"]).max() < 1.0


def test_generic_coupling_runs_as_the_connectors():
    """Second formulation: the contacts of all wheelsets in one generic object, evaluated
    from the nodes' coordinates (:func:`vehicle_models.machine_code.joint_frames.node_joint_inputs`,
    :func:`node_generalised_load`), and one connector per wheelset (Exudyn's own joint
    kinematics) run the same 4 s in flange contact on the R = 350 m curve to rounding: every
    wheelset's and the body's lateral displacement [m] and yaw or roll [rad] within 1e-10,
    the flange forces within 1e-8 of their largest value (measured 2e-12 m and 1.1e-10),
    Newton converged tightly (1e-6) so that where its iteration stops does not decide the
    difference."""
    runs = {c: studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                                duration_s=4.0, initial_station_m=150.0, contact_coupling=c,
                                step_s=5.0e-3, newton_relative_tolerance=1.0e-6)
            for c in ("generic", "connectors")}
    generic, connectors = runs["generic"], runs["connectors"]
    assert generic.summary["contact_coupling"] == "generic"
    assert connectors.summary["contact_coupling"] == "connectors"
    assert connectors["ws1.right.flange"].min() > 10.0e3  # flanging on the outer rail
    for key in [f"ws{i}.{q}" for i in range(1, 5) for q in ("y", "yaw")] + ["body.y",
                                                                           "body.roll"]:
        assert np.abs(generic[key] - connectors[key]).max() <= 1e-10, key
    for key in [f"ws{i}.{side}.flange" for i in range(1, 5) for side in ("left", "right")]:
        scale = np.abs(connectors[key]).max()
        assert np.abs(generic[key] - connectors[key]).max() <= 1e-8 * scale, key


def _object_types(model) -> list[str]:
    mbs = model.mbs
    return [mbs.GetObject(i)["objectType"] for i in range(mbs.systemData.NumberOfObjects())]


@pytest.mark.parametrize("options, overrides", [
    ({"contact_coupling": "connectors"}, None),
    ({"machine_code": False}, None),
    ({"rotation_coordinates": "rotation_vector"}, None),
    ({"contact_functions": "python"}, None),
    ({}, {"vehicle": {"wheelset.imbalance": {"mass": 0.5, "radius": 0.5,
                                             "wheel": "left"}}}),
], ids=["asked", "no_machine_code", "rotation_vectors", "python_law", "imbalance"])
def test_connectors_where_the_generic_object_does_not_apply(options, overrides):
    """The generic object needs machine code, Tait-Bryan wheelsets and no imbalance (the spin
    angle): otherwise one connector per wheelset, and the model says so."""
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150", overrides=overrides)
    model = VehicleModel(veh, trk, speed=SPEED, solver=SolverSettings(**options))
    assert model.contact_coupling == "connectors"
    assert "GenericODE2" not in _object_types(model)


def test_generic_object_by_default():
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    model = VehicleModel(veh, trk, speed=SPEED, solver=SolverSettings())
    assert model.contact_coupling == "generic"
    types = _object_types(model)
    assert types.count("GenericODE2") == 1
    # the remaining user-function connectors: the speed driver and the two lateral elements
    assert types.count("ConnectorRigidBodySpringDamper") == 14 + 3


def _without_jacobian_function(monkeypatch):
    """Models built now leave the generic object's Jacobian to Exudyn's numerical
    differentiation."""
    from vehicle_models.machine_code.compiled_contact import CompiledContacts

    generalised = CompiledContacts.generalised

    def plain(self, nodes):
        function = generalised(self, nodes)
        if function is None:
            return None

        def contacts(mbs, t, itemNumber, q, q_t):
            return function(mbs, t, itemNumber, q, q_t)

        return contacts

    monkeypatch.setattr(CompiledContacts, "generalised", plain)


@pytest.mark.parametrize("vehicle, track, speed", [
    ("uz_highspeed_2axle", "curve_R350_h150", 100.0),
    ("manchester_vehicle1", "curve_R600_h150_1435", 120.0)], ids=["conical", "profile"])
def test_jacobian_function_runs_as_exudyns_numerical_jacobian(monkeypatch, vehicle, track,
                                                              speed):
    """Second formulation: the generic object's ``jacobianUserFunction``
    (``native_code._jacobian_source``, one machine-code call per Jacobian) against Exudyn's
    own numerical differentiation of the object (48 calls of its force function): started
    centred in the transition curve (the leading wheelset thrown onto its flange, Newton
    updating its Jacobian dozens of times), the runs are the same bit for bit."""
    runs = []
    for plain in (False, True):
        with monkeypatch.context() as patch:
            if plain:
                _without_jacobian_function(patch)
            runs.append(studies.simulate(vehicle, track, speed_kmh=speed, duration_s=0.6,
                                         initial_station_m=90.0, initial_state="centred",
                                         progress=False))
    with_function, numerical = runs
    assert max(numerical[f"ws1.{s}.flange"].max() for s in ("left", "right")) > 1.0e3
    for column in numerical.timeseries:
        np.testing.assert_array_equal(with_function[column], numerical[column], err_msg=column)


def test_jacobian_function_is_the_one_sided_difference_of_the_forces():
    """The Jacobian function against a brute-force construction from the force function of
    the same object: column c is ``((1 / eps) (-f)) ((0 - F(q)) - (0 - F(q + eps e_c)))``
    with ``eps = 1e-7 max(0.01, |q_c|)``, and likewise with ``f_t`` on the rates (Exudyn's
    numerical differentiation, ``CSystem::JacobianODE2RHS``), at a flanging state of all four
    wheelsets; blocks between different wheelsets are zero."""
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    model = VehicleModel(veh, trk, speed=SPEED, solver=SolverSettings())
    feeder = compiled_contacts(model)
    contacts = feeder.functions[-1]
    rng = np.random.default_rng(7)
    n = 6 * len(model.wheelset_names)
    q = np.zeros(n)
    qt = np.zeros(n)
    for k in range(0, n, 6):  # flanging to the right (y = -9 mm), yawed, rolling at speed
        q[k:k + 6] = [rng.normal(0, 1e-3), -0.0095 + rng.normal(0, 2e-4), 5e-4, 1e-3, -2e-3,
                      0.3]
        qt[k:k + 6] = [SPEED, rng.normal(0, 0.02), 0.0, 0.0, 0.01, SPEED / 0.46]
    f, f_t = 1.7e6, 3.1e3

    def forces(qq, vv):
        return np.asarray(contacts(model.mbs, 0.0, 0, qq.tolist(), vv.tolist()))

    base = forces(q, qt)
    expected = np.zeros((n, n))
    for c in range(n):
        for factor, which in ((f, 0), (f_t, 1)):
            x = (q, qt)[which][c]
            eps = 1e-7 * (0.01 if 0.01 > abs(x) else abs(x))
            moved = [q.copy(), qt.copy()]
            moved[which][c] = x + eps
            column = ((1.0 / eps) * (-factor)) * ((0.0 - base) - (0.0 - forces(*moved)))
            expected[:, c] = column if which == 0 else expected[:, c] + column
    got = np.asarray(contacts.jacobian(model.mbs, 0.0, 0, q.tolist(), qt.tolist(), f, f_t))
    assert np.abs(base).max() > 1.0e3  # the flanges carry load
    np.testing.assert_array_equal(got, expected)
    blocks = np.kron(np.eye(n // 6), np.ones((6, 6)))
    assert not got[blocks == 0].any()
