"""Tests of studies/parameters/validation.py: a value, key or section against the schema,
through the loaders.

Fast, physics-free. Error cases are made by editing a copy of a shipped file in ``tmp_path``;
every edit asserts that the text it replaces occurs exactly once, so a test cannot pass by a
replacement that silently did nothing.
"""

from __future__ import annotations

import pytest
import yaml

from studies import parameters as P
from studies.parameters import ParameterError, load_track, load_vehicle, parse_overrides
from tests.studies.parameters.helpers import COACH, TRACKS, _edited, _error


def test_numbers_written_as_strings_are_accepted(tmp_path):
    # PyYAML reads 4.2e4 (no dot-sign) as the string '4.2e4'
    path = _edited(tmp_path, "vehicles", COACH, "  mass: 42000.0 ", "  mass: 4.2e4 ")
    assert yaml.safe_load(path.read_text())["car_body"]["mass"] == "4.2e4"
    v = load_vehicle(path)
    assert v["car_body"]["mass"] == 42000.0 and isinstance(v["car_body"]["mass"], float)
    path = _edited(tmp_path, "vehicles", COACH, "[3.0e+7, 5.0e+6, 1.0e+6]", "[3e7, 5e6, 1e6]")
    assert load_vehicle(path)["primary_suspension"]["stiffness"] == [3e7, 5e6, 1e6]


ERROR_CASES = [
    # (id, old, new, key, fragment of the message)
    ("unknown key with suggestion", "  conicity: 0.05", "  conicty: 0.05", "wheelset.conicty",
     "unknown key 'wheelset.conicty' (did you mean 'conicity'?)"),
    ("wrong type", "conicity: 0.05", "conicity: abc", "wheelset.conicity",
     "wheelset.conicity: expected a number in [0, 0.5] [-], got 'abc'"),
    ("boolean is not a number", "conicity: 0.05", "conicity: true", "wheelset.conicity",
     "got true"),
    ("negative mass", "  mass: 42000.0 ", "  mass: -42000.0 ", "car_body.mass",
     "car_body.mass: expected a number in [1000, 250000] [kg], got -42000.0"),
    ("zero below the range", "semi_wheelbase: 1.25", "semi_wheelbase: 0", "bogies.semi_wheelbase",
     "expected a number in [0.5, 2.5] [m], got 0"),
    ("out of range", "rolling_radius: 0.475", "rolling_radius: 0.95", "wheelset.rolling_radius",
     "expected a number in [0.2, 0.8] [m], got 0.95"),
    ("missing key", "  rolling_radius: 0.475", "  #rolling_radius: 0.475",
     "wheelset.rolling_radius",
     "missing key 'wheelset.rolling_radius' (a number in [0.2, 0.8] [m])"),
    ("vector of 2", "[3.0e+7, 5.0e+6, 1.0e+6]", "[3.0e+7, 5.0e+6]",
     "primary_suspension.stiffness", "expected a list of 3 numbers"),
    ("vector component", "[3.0e+7, 5.0e+6, 1.0e+6]", "[3.0e+7, -5.0e+6, 1.0e+6]",
     "primary_suspension.stiffness.1", "expected a number in [10000, 1e9] [N/m]"),
    ("integer", "count: 2 ", "count: 2.5 ", "bogies.count", "expected an integer in [1, 4]"),
    ("choice", "layout: vehicle", "layout: vehicles", "layout", "(did you mean 'vehicle'?)"),
    ("table x not increasing", "[0.050, 6000.0]", "[0.044, 6000.0]",
     "secondary_suspension.lateral_bump_stop.characteristic.1", "x must increase"),
    ("bump stop table within the clearance", "[0.045, 2000.0]", "[0.035, 2000.0]",
     "secondary_suspension.lateral_bump_stop.characteristic.0", "must exceed the clearance"),
    ("section of the other layout", "layout: vehicle",
     "layout: vehicle\nsingle_wheelset:\n  axle_load: 16000.0", "single_wheelset",
     "not allowed with layout 'vehicle'"),
    ("key in the wrong section", "layout: vehicle", "layout: vehicle\nconicity: 0.1",
     "conicity", "unknown key 'conicity' (did you mean 'wheelset.conicity'?)"),
    ("name not a string", "name: uz_highspeed_2axle", "name: 42", "name",
     "name: expected a non-empty string, got 42"),
]


@pytest.mark.parametrize("case", ERROR_CASES, ids=[c[0] for c in ERROR_CASES])
def test_invalid_vehicle_files_give_one_line_errors(tmp_path, case):
    _, old, new, key, fragment = case
    path = _edited(tmp_path, "vehicles", COACH, old, new)
    err = _error(load_vehicle, path)
    message = str(err)
    assert message.startswith(f"{path}: "), message
    assert key in message and fragment in message, message
    assert err.key == key and err.file == str(path)


def test_track_errors(tmp_path):
    path = _edited(tmp_path, "tracks", "straight", "vertical_stiffness: 1.3e+8",
                   "vertical_stiffness: 0.0")
    err = _error(load_track, path)
    assert err.key == "rail.vertical_stiffness"
    assert "expected a number in [1e7, 1e10] [N/m], got 0.0" in str(err)
    path = _edited(tmp_path, "tracks", "curve_R350_h150", "direction: left", "direction: lft")
    assert "alignment.2.direction: expected one of 'left', 'right', got 'lft'" in str(
        _error(load_track, path))
    path = _edited(tmp_path, "tracks", "curve_R350_h150", "  - type: curve", "  - type: bend")
    assert "alignment.2.type" in str(_error(load_track, path))
    path = _edited(tmp_path, "tracks", "straight", "    length: 3000.0",
                   "    length: 3000.0\n    radius: 300.0")
    assert "unknown key 'alignment.0.radius' (an item of type 'straight' has keys" in str(
        _error(load_track, path))


def test_off_is_not_a_tilt_mode():
    """Requirement (issue 4): tilt.mode 'off' is read by YAML as false; the one-line error says
    so and points to 'none'."""
    with pytest.raises(ParameterError, match="use 'none'"):
        load_vehicle("uz_highspeed_2axle", overrides={"tilt.mode": False})


def test_the_calibrated_wear_coefficient_is_gone_and_the_wear_law_is_a_choice(tmp_path):
    """Issue 11 part 3: no track set carries a fitted wear coefficient; a set that still has
    one is rejected, and the wear law is one of the published ones."""
    for name in TRACKS:
        assert "wear_coefficient" not in load_track(name)["contact"]
        assert load_track(name)["contact"]["wear_law"] == "usfd"
    path = _edited(tmp_path, "tracks", "straight", "  wear_law: usfd",
                   "  wear_law: usfd\n  wear_coefficient: 6.9e-6")
    assert "unknown key 'contact.wear_coefficient'" in str(_error(load_track, path))
    path = _edited(tmp_path, "tracks", "straight", "  wear_law: usfd", "  wear_law: calibrated")
    assert "contact.wear_law: expected one of 'usfd', 'archard_jendel'" in str(
        _error(load_track, path))


def test_quoted_number_in_a_file_is_refused_as_a_string(tmp_path):
    """A quoted '0.15' is text in YAML: refused naming its type; the unquoted forms that YAML
    1.1 reads as strings (4.2e4, 1e7) are numbers."""
    line = next(t for t in (P.DATA_DIR / "vehicles" / f"{COACH}.yaml").read_text()
                .splitlines() if t.strip().startswith("conicity:"))
    value = line.split(":", 1)[1].split("#")[0].strip()
    path = _edited(tmp_path, "vehicles", COACH, line, line.replace(value, f"'{value}'", 1))
    err = _error(load_vehicle, path)
    assert str(err) == (f"{path}: wheelset.conicity: expected a number in [0, 0.5] [-], got "
                        f"the string '{value}' (a quoted value in YAML is text)")
    assert err.key == "wheelset.conicity" and "\n" not in str(err)
    path = _edited(tmp_path, "vehicles", COACH, "  mass: 42000.0 ", "  mass: '4.2e4' ")
    assert "got the string '4.2e4'" in str(_error(load_vehicle, path))
    path = _edited(tmp_path, "vehicles", COACH, "  mass: 42000.0 ", "  mass: 42e3 ")
    assert load_vehicle(path)["car_body"]["mass"] == 42000.0


def test_number_text_from_overrides_is_still_accepted():
    """--set values are text: 1.0, '1.0' and 4.5e4 keep working, from the parsed command line
    and from a Python mapping."""
    sets = parse_overrides(["vehicle.wheelset.conicity=0.25", "vehicle.car_body.mass=4.5e4",
                            "vehicle.wheelset.flange_angle='1.2'"])
    v = load_vehicle(COACH, overrides=sets["vehicle"])
    assert v["wheelset"]["conicity"] == 0.25 and v["car_body"]["mass"] == 45000.0
    assert v["wheelset"]["flange_angle"] == 1.2
    v = load_vehicle(COACH, overrides={"primary_suspension.stiffness": ["1e7", 2e6, "3e6"]})
    assert v["primary_suspension"]["stiffness"] == [1e7, 2e6, 3e6]


@pytest.mark.parametrize("key, value, expected", [
    ("track_gauge", 2.0, "track_gauge: expected a number in [1, 1.7] [m], got 2.0"),
    ("gauge_height", 0, "gauge_height: expected a number in [0.005, 0.025] [m], got 0"),
])
def test_gauge_ranges_are_those_the_contact_geometry_needs(key, value, expected):
    err = _error(load_track, "straight_1435_uic60", overrides={key: value})
    assert str(err) == f"straight_1435_uic60.yaml: {expected}" and err.key == key
    assert load_track("straight_1435_uic60", overrides={key: {"track_gauge": 1.668,
                      "gauge_height": 0.016}[key]})[key] > 0


def test_flange_back_ranges():
    err = _error(load_vehicle, "manchester_vehicle1",
                 overrides={"wheelset.flange_back_spacing": 1.8})
    assert "wheelset.flange_back_spacing: expected a number in [0.9, 1.65] [m]" in str(err)
    err = _error(load_vehicle, "manchester_vehicle1",
                 overrides={"wheelset.profile_format.flange_back_y": 0.0})
    assert "wheelset.profile_format.flange_back_y: expected a number in [-0.1, -0.03] [m]" \
        in str(err)
