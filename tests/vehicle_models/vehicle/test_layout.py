"""Tests of vehicle_models/vehicle/layout.py: body stations and static loads of the shipped sets.

Independent references: the dimensions and masses written in the YAML files (read here by
hand, not through the code under test), hand statics of a symmetric vehicle (body weight
shared by 2 x n_bogies secondary supports, sprung weight by 2 x n_wheelsets axlebox springs,
total weight by 2 x n_wheelsets wheels) and the loads and static deflections stated in the
assumptions of uz_highspeed_2axle.yaml and uz_locomotive_3axle.yaml.
"""

from __future__ import annotations

import pytest

from studies.parameters import available_sets, load_vehicle
from vehicle_models.vehicle.layout import GRAVITY, vehicle_layout

VEHICLE_SETS = ["manchester_vehicle1", "uz_highspeed_2axle", "uz_locomotive_3axle"]


def layout_of(name: str, **overrides):
    return vehicle_layout(load_vehicle(name, overrides=overrides or None))


def test_gravity_is_standard():
    """Reference: standard gravity 9.80665 m/s^2 (the code uses 9.81)."""
    assert GRAVITY == pytest.approx(9.80665, rel=2e-3)


def test_uz_highspeed_2axle_stations():
    """Reference (uz_highspeed_2axle.yaml): bogie pivots at +-9.5 m, semi-wheelbase 1.25 m, so
    4 wheelsets at 10.75, 8.25, -8.25, -10.75 m, front first, two per bogie."""
    lay = layout_of("uz_highspeed_2axle")
    assert lay.bogie_x == pytest.approx((9.5, -9.5))
    assert lay.wheelset_x == pytest.approx((9.5 + 1.25, 9.5 - 1.25, -9.5 + 1.25, -9.5 - 1.25))
    assert lay.wheelset_bogie == (0, 0, 1, 1)


def test_uz_locomotive_3axle_stations():
    """Reference (uz_locomotive_3axle.yaml): pivots at +-5.75 m, outer axles 1.9 m from the
    bogie centre, the middle axle of each three-axle bogie at the bogie centre."""
    lay = layout_of("uz_locomotive_3axle")
    assert lay.bogie_x == pytest.approx((5.75, -5.75))
    assert len(lay.wheelset_x) == 6
    assert lay.wheelset_x == pytest.approx((7.65, 5.75, 3.85, -3.85, -5.75, -7.65))
    assert lay.wheelset_x[1] == lay.bogie_x[0] and lay.wheelset_x[4] == lay.bogie_x[1]
    assert lay.wheelset_bogie == (0, 0, 0, 1, 1, 1)


@pytest.mark.parametrize("name, expected_kg", [
    ("manchester_vehicle1", 32000.0 + 2 * 2615.0 + 4 * 1813.0),   # 44482 kg
    ("uz_highspeed_2axle", 42000.0 + 2 * 3000.0 + 4 * 2100.0),    # 56400 kg
    ("uz_locomotive_3axle", 85000.0 + 2 * 17000.0 + 6 * 2650.0),  # 134900 kg, "134.9 t"
])
def test_total_mass_by_hand(name, expected_kg):
    """Reference: body + bogie frames + wheelsets, masses copied by hand from the YAML file
    (the locomotive's assumptions state 134.9 t)."""
    lay = layout_of(name)
    assert lay.total_mass == pytest.approx(expected_kg, rel=1e-12)
    v = load_vehicle(name)
    n_bogies = v["bogies"]["count"]
    n_ws = n_bogies * v["bogies"]["wheelsets_per_bogie"]
    assert lay.total_mass == pytest.approx(
        v["car_body"]["mass"] + n_bogies * v["bogie_frame"]["mass"] + n_ws * v["wheelset"]["mass"])


@pytest.mark.parametrize("name", VEHICLE_SETS)
def test_static_loads_balance_weights(name):
    """Reference: vertical statics of a symmetric vehicle. Wheels: 2 n_ws Q = M g. Axlebox
    springs: 2 n_ws P1 = (body + frames) g. Body supports: 2 n_bogies P2 = body g."""
    v = load_vehicle(name)
    lay = vehicle_layout(v)
    n_ws = len(lay.wheelset_x)
    n_bogies = len(lay.bogie_x)
    body, frame = v["car_body"]["mass"], v["bogie_frame"]["mass"]
    assert lay.static_wheel_load * 2 * n_ws == pytest.approx(lay.total_mass * GRAVITY)
    assert lay.primary_load * 2 * n_ws == pytest.approx((body + n_bogies * frame) * GRAVITY)
    assert lay.secondary_load * 2 * n_bogies == pytest.approx(body * GRAVITY)


@pytest.mark.parametrize("name, wheel, primary, secondary", [
    # uz_highspeed_2axle: 56400 kg on 8 wheels; 48000 kg on 8 boxes; 42000 kg on 4 supports
    ("uz_highspeed_2axle", 56400 * 9.81 / 8, 48000 * 9.81 / 8, 42000 * 9.81 / 4),
    # uz_locomotive_3axle: 134900 kg on 12 wheels; 119000 kg on 12 boxes; 85000 kg on 4
    ("uz_locomotive_3axle", 134900 * 9.81 / 12, 119000 * 9.81 / 12, 85000 * 9.81 / 4),
])
def test_static_loads_hand_numbers(name, wheel, primary, secondary):
    """Reference: hand arithmetic with g = 9.81 m/s^2 (e.g. coach wheel load 69160.5 N,
    locomotive axlebox load 97282.5 N)."""
    lay = layout_of(name)
    assert lay.static_wheel_load == pytest.approx(wheel, rel=1e-12)
    assert lay.primary_load == pytest.approx(primary, rel=1e-12)
    assert lay.secondary_load == pytest.approx(secondary, rel=1e-12)


@pytest.mark.parametrize("name, stage, stated_load_N, stated_deflection_m", [
    ("uz_highspeed_2axle", "primary", 58.9e3, 0.059),     # "~59 mm under the 58.9 kN box load"
    ("uz_highspeed_2axle", "secondary", None, 0.17),      # "static deflection ~0.17 m"
    ("uz_locomotive_3axle", "primary", 97e3, 0.070),      # "~70 mm under the 97 kN box load"
    ("uz_locomotive_3axle", "secondary", 208e3, 0.095),   # "~95 mm under 208 kN"
])
def test_static_loads_match_stated_assumptions(name, stage, stated_load_N, stated_deflection_m):
    """Reference: the loads and static deflections stated (rounded) in the assumptions of the
    YAML sets, which their authors computed by hand from the same masses and stiffnesses."""
    v = load_vehicle(name)
    lay = vehicle_layout(v)
    load = lay.primary_load if stage == "primary" else lay.secondary_load
    kz = v[f"{stage}_suspension"]["stiffness"][2]
    if stated_load_N is not None:
        assert load == pytest.approx(stated_load_N, rel=0.005)
    assert load / kz == pytest.approx(stated_deflection_m, rel=0.03)


def test_bogie_count_spacing():
    """Requirement (docstring): bogies spaced evenly between +semi_distance and
    -semi_distance; a single bogie sits at the body centre; the statics hold for 3 bogies."""
    three = layout_of("uz_highspeed_2axle", **{"bogies.count": 3})
    assert three.bogie_x == pytest.approx((9.5, 0.0, -9.5))
    assert len(three.wheelset_x) == 6
    assert three.total_mass == pytest.approx(42000.0 + 3 * 3000.0 + 6 * 2100.0)
    assert three.primary_load * 2 * 6 == pytest.approx((42000.0 + 3 * 3000.0) * GRAVITY)
    assert three.secondary_load * 2 * 3 == pytest.approx(42000.0 * GRAVITY)
    one = layout_of("uz_highspeed_2axle", **{"bogies.count": 1})
    assert one.bogie_x == (0.0,)
    assert one.wheelset_x == pytest.approx((1.25, -1.25))


def test_single_wheelset():
    """Reference (single_wheelset.yaml): one wheelset at the origin carrying the 16 t axle load
    (wheelset included), so each wheel carries 16000 * 9.81 / 2 = 78480 N."""
    v = load_vehicle("single_wheelset")
    lay = vehicle_layout(v)
    assert lay.wheelset_x == (0.0,)
    assert lay.bogie_x == ()
    assert lay.total_mass == pytest.approx(16000.0)
    assert lay.static_wheel_load == pytest.approx(78480.0, rel=1e-12)
    assert lay.static_wheel_load == pytest.approx(v["single_wheelset"]["axle_load"] * GRAVITY / 2)
    # the guide carries the axle load less the wheelset's own weight, on two axleboxes
    assert lay.primary_load == pytest.approx((16000.0 - 1813.0) * 9.81 / 2, rel=1e-12)


def test_every_shipped_vehicle_has_a_layout():
    """Requirement: every shipped vehicle set gives positive loads, front-first stations."""
    for name in available_sets("vehicles"):
        lay = vehicle_layout(load_vehicle(name))
        assert lay.total_mass > 0.0 and lay.static_wheel_load > 0.0, name
        assert list(lay.wheelset_x) == sorted(lay.wheelset_x, reverse=True), name
        assert len(lay.wheelset_bogie) == len(lay.wheelset_x), name
