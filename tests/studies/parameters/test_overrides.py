"""Tests of studies/parameters/overrides.py: ``--set`` items parsed and applied before
validation."""

from __future__ import annotations

import pytest

from studies.parameters import ParameterError, load_track, load_vehicle, parse_overrides
from tests.studies.parameters.helpers import COACH, _error


def test_overrides_change_values_before_validation():
    base = load_vehicle(COACH)
    v = load_vehicle(COACH, overrides={"wheelset.conicity": 0.1,
                                       "primary_suspension.stiffness.1": "2.5e6",
                                       "secondary_suspension.lateral_bump_stop": None})
    assert base["wheelset"]["conicity"] == 0.05 and v["wheelset"]["conicity"] == 0.1
    assert v["primary_suspension"]["stiffness"] == [3.0e7, 2.5e6, 1.0e6]
    assert v["secondary_suspension"]["lateral_bump_stop"] is None
    # an override creates an absent optional section; validation then needs all its keys
    v = load_vehicle(COACH, overrides={"primary_suspension.lateral_stop.clearance": 0.01,
                                       "primary_suspension.lateral_stop.stiffness": 1e7})
    assert v["primary_suspension"]["lateral_stop"] == {"clearance": 0.01, "stiffness": 1e7}
    err = _error(load_vehicle, COACH, overrides={"primary_suspension.lateral_stop.clearance": 0.01})
    assert "missing key 'primary_suspension.lateral_stop.stiffness'" in str(err)
    # the override is validated like the file
    assert "got 0.9" in str(_error(load_vehicle, COACH, overrides={"wheelset.conicity": 0.9}))


def test_override_of_a_list_item_by_index():
    t = load_track("curve_R350_h150", overrides={"alignment.2.radius": 650})
    assert t["alignment"][2]["radius"] == 650.0
    assert load_track("curve_R350_h150")["alignment"][2]["radius"] == 350.0  # file untouched
    err = _error(load_track, "curve_R350_h150", overrides={"alignment.9.radius": 650})
    assert ("--set track.alignment.9.radius: index 9 out of range: 'alignment' has 5 items"
            in str(err))
    err = _error(load_track, "curve_R350_h150", overrides={"alignment.0.radius": 650})
    assert "(an item of type 'straight' has keys type, length)" in str(err)


def test_override_of_an_unknown_key_names_set_and_suggests():
    err = _error(load_vehicle, COACH, overrides={"wheelset.conicty": 0.1})
    assert str(err) == (f"{COACH}.yaml: --set vehicle.wheelset.conicty: unknown key "
                        "'wheelset.conicty' (did you mean 'conicity'?)")
    err = _error(load_track, "straight", overrides={"contact.friction": 0.2})
    assert "--set track.contact.friction" in str(err)
    assert "(did you mean 'friction_coefficient'?)" in str(err)


def test_parse_overrides():
    parsed = parse_overrides(["vehicle.wheelset.conicity=0.1",
                              "track.contact.friction_coefficient=0.25",
                              "track.alignment.2.radius = 650", "vehicle.car_body.mass=4.5e4"])
    assert parsed == {"vehicle": {"wheelset.conicity": 0.1, "car_body.mass": "4.5e4"},
                      "track": {"contact.friction_coefficient": 0.25, "alignment.2.radius": 650}}
    assert parse_overrides([]) == {"vehicle": {}, "track": {}}
    v = load_vehicle(COACH, overrides=parse_overrides(["vehicle.car_body.mass=4.5e4"])["vehicle"])
    assert v["car_body"]["mass"] == 45000.0


@pytest.mark.parametrize("item, fragment", [
    ("train.wheelset.conicity=0.1", "prefix must be 'vehicle' or 'track', got 'train'"),
    ("vehicle.wheelset.conicity", "missing '='"),
    ("vehicle=0.1", "expected a dotted key after 'vehicle'"),
    ("track.rail.lateral_stiffness=[1", "not valid YAML"),
])
def test_parse_overrides_errors(item, fragment):
    with pytest.raises(ParameterError) as info:
        parse_overrides([item])
    message = str(info.value)
    assert "\n" not in message and item in message and fragment in message, message
