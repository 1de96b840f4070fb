"""The profile contact kind in the Exudyn model (vehicle_models.contact_kinds.profile).

Independent references: the float law on the recorded state (the compiled connector is a
traced copy fed once per step, with the joint arithmetic and the first-order expansions; the
float law takes the table at the state's own shift), and the vertical equilibrium (the wheel
loads of a vehicle at rest on straight track sum to its weight).
"""

from __future__ import annotations

import numpy as np
import pytest

from studies.contact_geometry import MODEL_TOLERANCE_M, MODEL_ZONE_ANGLE_RAD, table_for
from studies.simulation import resolve_case
from tests.vehicle_models.machine_code.test_compiled_contact import _state
from vehicle_models import SolverSettings, VehicleModel
from vehicle_models.run.recording import timeseries
from vehicle_models.vehicle.layout import GRAVITY

SPEED = 100.0 / 3.6
#: The profile contact's step with a tight Newton tolerance (two formulations compared).
TIGHT_NEWTON = {"step_s": 1.25e-3, "newton_relative_tolerance": 1.0e-6}


@pytest.fixture(scope="module")
def straight():
    veh, trk = resolve_case("manchester_vehicle1", "straight_1435_uic60")
    table = table_for(veh, trk, contact_tolerance_m=MODEL_TOLERANCE_M,
                      zone_angle=MODEL_ZONE_ANGLE_RAD)
    return veh, trk, table


@pytest.mark.slow
@pytest.mark.parametrize("lateral, yaw, lateral_speed", [(0.0, 0.0, 0.0),
                                                         (0.003, 0.002, 0.01),
                                                         (-0.0063, -0.003, -0.02)])
def test_compiled_profile_connector_matches_the_float_law(straight, lateral, yaw,
                                                          lateral_speed):
    """Same six connector values: the compiled function fed at the state's station and
    shift against the float law, to 1e-9 of the largest component."""
    veh, trk, table = straight
    model = VehicleModel(veh, trk, speed=SPEED,
                         solver=SolverSettings(contact_coupling="connectors"),
                         contact_table=table)
    kind = model.contact_kind
    station = 20.0
    args = _state(model, station, lateral, 5.0e-4, yaw, 0.0005, lateral_speed, 0.002)
    p, v, axle, omega = model._state_from_joint(*args)
    kind._feed(0, station)
    kind.profile_feeds[0][:] = kind.profile.feed(*kind._shifts(0, p))
    value = np.array(kind.functions[0](model.mbs, 0.0, 0, *args, None, None, None, None,
                                       None))
    out, _ = kind.details_at(p, v, axle, omega, model.locator.frame(station))
    reference = np.array(model._to_joint(out[:3], out[3:6]))
    assert np.abs(reference).max() > 1000.0
    assert np.abs(value - reference).max() < 1e-9 * np.abs(reference).max()


@pytest.mark.slow
def test_static_wheel_loads_sum_to_the_weight(straight):
    """Reference: vertical equilibrium. After 1 s at 10 km/h on straight track the wheels'
    Q sum to the vehicle's weight within 0.1 %, each wheel within 1 % of the static load."""
    veh, trk, table = straight
    model = VehicleModel(veh, trk, speed=10.0 / 3.6, solver=SolverSettings(),
                         contact_table=table)
    model.solve(1.0)
    assert model.state.status == "ok"
    out = timeseries(model)
    loads = [out[f"{ws}.{side}.Q"][-1] for ws in model.wheelset_names
             for side in ("left", "right")]
    weight = model.layout.total_mass * GRAVITY
    assert sum(loads) == pytest.approx(weight, rel=1e-3)
    for q in loads:
        assert q == pytest.approx(model.layout.static_wheel_load, rel=1e-2)
    assert out["ws1.left.patches"][-1] >= 1
    assert "ws1.right.patch1.contact_angle" in out


def _wheelset_on_uic60(profile: str, *extra: str, duration_s: float = 1.2,
                       initial_lateral_m: float = 0.0):
    import studies

    return studies.simulate(
        "single_wheelset", "straight_1435_uic60", speed_kmh=150.0, duration_s=duration_s,
        output_step_s=0.002, initial_lateral_m=initial_lateral_m,
        overrides=[f"vehicle.wheelset.profile={profile}",
                   "vehicle.wheelset.flange_back_spacing=1.36",
                   "vehicle.wheelset.rail_centre_distance=1.5", *extra])


def _fit_at(t, values, omega):
    keep = t >= 0.3
    basis = np.column_stack([np.ones(keep.sum()), np.cos(omega * t[keep]),
                             np.sin(omega * t[keep])])
    coef, *_ = np.linalg.lstsq(basis, values[keep], rcond=None)
    return complex(coef[1], coef[2])


@pytest.mark.slow
def test_imbalance_on_the_profile_contact_matches_the_conical_contact():
    """Second formulation: the conical contact, whose imbalance response is checked against
    seed 001 eq. (18) and the analytic forced response in test_model_wheelset_terms. A 2 kg
    mass at r0 on the left S1002 wheel at 150 km/h on UIC60: the left wheel load's oscillation
    at the wheel rotation frequency V/r0 agrees with the conical contact's on the same track
    within 5 % in amplitude and 0.05 rad in phase (measured 2.8 %, 0.015 rad: the tread
    patch's normal support is the vertical one up to its contact angle), and is near
    m Omega^2 r (between 1 and 1.3 times: the support's dynamic amplification)."""
    imbalance = ("vehicle.wheelset.imbalance.mass=2.0", "vehicle.wheelset.imbalance.radius=0.46",
                 "vehicle.wheelset.imbalance.wheel=left")
    omega = 150.0 / 3.6 / 0.46
    fits = {}
    for profile in ("S1002", "conical"):
        r = _wheelset_on_uic60(profile, *imbalance)
        assert r.status == "ok"
        assert r.summary["contact_kind"] == ("profile" if profile == "S1002" else "conical")
        fits[profile] = _fit_at(r["t"], r["ws1.left.Q"], omega)
    assert abs(fits["S1002"]) == pytest.approx(abs(fits["conical"]), rel=0.05)
    assert abs(np.angle(fits["S1002"] / fits["conical"])) < 0.05
    assert 1.0 < abs(fits["S1002"]) / (2.0 * omega ** 2 * 0.46) < 1.3


def test_prescribed_spin_is_refused_on_the_profile_contact():
    """The explicit and 'none' gyroscopic formulations prescribe the spin V/r0, which the
    profile's varying rolling radii do not keep: a clear parameter error, not a run."""
    from vehicle_models.errors import IncompatibleParameters

    for formulation in ("explicit", "none"):
        with pytest.raises(IncompatibleParameters, match="engine"):
            _wheelset_on_uic60("S1002", f"vehicle.wheelset.gyroscopic={formulation}",
                               duration_s=0.01)


@pytest.mark.slow
def test_generic_coupling_runs_as_the_connectors_on_profiles():
    """Second formulation, as for the conical contact
    (``tests/vehicle_models/machine_code/test_compiled_contact.py``): the profile contacts in one
    generic object and one connector per wheelset run the same 1.5 s in flange contact on the
    R = 600 m curve to rounding (displacements and yaw within 1e-10, flange forces within
    1e-8 of their largest value; measured 2e-13 and 1.5e-10), Newton converged tightly so
    that where its iteration stops does not decide the difference."""
    import studies

    runs = {c: studies.simulate("manchester_vehicle1", "curve_R600_h150_1435",
                                speed_kmh=120.0, duration_s=1.5, initial_station_m=150.0,
                                contact_coupling=c, **TIGHT_NEWTON)
            for c in ("generic", "connectors")}
    generic, connectors = runs["generic"], runs["connectors"]
    assert generic.summary["contact_coupling"] == "generic"
    assert connectors.summary["contact_coupling"] == "connectors"
    assert connectors["ws1.right.flange"].max() > 1.0e3
    for key in [f"ws{i}.{q}" for i in range(1, 5) for q in ("y", "yaw")]:
        assert np.abs(generic[key] - connectors[key]).max() <= 1e-10, key
    for key in [f"ws{i}.{side}.flange" for i in range(1, 5) for side in ("left", "right")]:
        scale = np.abs(connectors[key]).max()
        assert np.abs(generic[key] - connectors[key]).max() <= 1e-8 * scale, key


def test_a_wheelset_that_leaves_the_contact_table_stops_the_run(monkeypatch):
    """Issue 24: the table ends at +-15 mm and was extrapolated beyond it (a 20 mm start
    derailed at 0.09 s with no flange force). A wheelset past the table's edge stops the run
    with that cause, in the machine-code PreStep and in its Python path alike; here the edge
    is moved to 4 mm, which the leading wheelset, pressed into its flange (about 6 mm) in the
    R = 600 m curve, must cross."""
    import studies
    import vehicle_models.assembly.model as assembly
    from vehicle_models.contact_kinds.profile import ProfileContactKind

    build = ProfileContactKind.__init__

    def narrow(kind, model, table):
        build(kind, model, table)
        kind.table_edge_m = 0.004

    monkeypatch.setattr(ProfileContactKind, "__init__", narrow)
    causes = []
    for python in (False, True):
        with monkeypatch.context() as patch:
            if python:
                patch.setattr(assembly, "step_feed", lambda model: None)
            result = studies.simulate("manchester_vehicle1", "curve_R600_h150_1435",
                                      speed_kmh=120.0, duration_s=1.0,
                                      initial_station_m=300.0, initial_state="centred")
        assert result.status == "derailed"
        assert result.summary["pre_step_code"] == ("python" if python else "numba")
        causes.append(result.summary["cause"])
    assert causes[0] == causes[1] and "the contact table's 4.0 mm" in causes[0]


def test_a_start_beyond_the_contact_table_is_refused(straight):
    """A 20 mm initial displacement on the +-15 mm table: refused before the run, naming the
    option and the table's range."""
    from vehicle_models.errors import IncompatibleParameters

    veh, trk, table = straight
    with pytest.raises(IncompatibleParameters, match=r"initial_lateral_m 0.02 m: expected less "
                                                     r"than the contact table's 0.015 m"):
        VehicleModel(veh, trk, speed=SPEED, solver=SolverSettings(), initial_lateral=0.02,
                     contact_table=table)
