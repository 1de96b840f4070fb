"""Tests of the validating parameter loader (studies/parameters.py) and the shipped data sets.

Fast, physics-free. Error cases are made by editing a copy of a shipped file in ``tmp_path``;
every edit asserts that the text it replaces occurs exactly once, so a test cannot pass by a
replacement that silently did nothing.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest
import yaml

from studies import parameters as P
from studies.parameters import (
    ParameterError,
    available_sets,
    load_track,
    load_vehicle,
    parse_overrides,
    resolve_schema_doc,
)
from studies.schema import TRACK_SCHEMA, VEHICLE_SCHEMA, Field, ListOf, OptionalSection

VEHICLES = ["manchester_vehicle1", "single_wheelset", "uz_highspeed_2axle", "uz_locomotive_3axle"]
TRACKS = ["curve_R350_h150", "curve_R350_h150_erri_low", "curve_R600_h150_1435",
          "curve_R650_h150", "straight", "straight_1435_uic60", "straight_erri_low",
          "straight_erri_low_elastic"]
COACH = "uz_highspeed_2axle"


def _edited(tmp_path: Path, kind: str, name: str, old: str, new: str,
            filename: str | None = None) -> Path:
    """Copy of a shipped set with ``old`` replaced by ``new`` (``old`` must occur once)."""
    text = (P.DATA_DIR / kind / f"{name}.yaml").read_text(encoding="utf-8")
    assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times in {name}.yaml"
    path = tmp_path / (filename or f"{name}.yaml")
    path.write_text(text.replace(old, new), encoding="utf-8")
    return path


def _error(loader, target, **kwargs) -> ParameterError:
    with pytest.raises(ParameterError) as info:
        loader(target, **kwargs)
    message = str(info.value)
    assert "\n" not in message, message
    return info.value


# --------------------------------------------------------------------------------------------
# shipped sets


def test_available_sets_lists_the_shipped_files():
    assert available_sets("vehicles") == VEHICLES
    assert available_sets("tracks") == TRACKS
    with pytest.raises(ParameterError, match="kind must be"):
        available_sets("wagons")


@pytest.mark.parametrize("name", VEHICLES)
def test_every_shipped_vehicle_loads(name):
    v = load_vehicle(name)
    assert v["name"] == name  # shipped sets are named after their file stem
    assert Path(v["file"]) == (P.DATA_DIR / "vehicles" / f"{name}.yaml").resolve()
    assert v["source"].strip() and v["assumptions"], "provenance and assumptions are required"
    json.dumps(v)  # plain, JSON-serialisable
    ws = v["wheelset"]
    assert all(isinstance(x, float) for x in ws["inertia"]) and len(ws["inertia"]) == 3
    assert isinstance(ws["rolling_radius"], float)
    if v["layout"] == "vehicle":
        assert v["single_wheelset"] is None
        assert type(v["bogies"]["count"]) is int
        assert type(v["bogies"]["wheelsets_per_bogie"]) is int
    else:
        assert v["car_body"] is None and v["secondary_suspension"] is None


@pytest.mark.parametrize("name", TRACKS)
def test_every_shipped_track_loads(name):
    t = load_track(name)
    assert t["name"] == name
    # 1520 mm tracks: 2S = 1.6 m; the standard-gauge ones (name ..._1435...): 1.5 m with
    # their gauge and UIC60 rails inclined 1:40
    if "1435" in name:
        assert t["rail_centre_distance"] == 1.5 and t["track_gauge"] == 1.435
        assert t["rail"]["profile"] == "UIC60" and t["rail"]["inclination"] == 0.025
    else:
        assert t["rail_centre_distance"] == 1.6 and t["rail"]["profile"] == "none"
    assert t["alignment"] and all("type" in seg for seg in t["alignment"])
    if "_erri_low" in name:  # seeded random irregularities on both rails
        assert {i["type"] for i in t["irregularities"]} == {"random"}
        assert len({i["seed"] for i in t["irregularities"]}) == len(t["irregularities"])
    else:
        assert t["irregularities"] == []
    json.dumps(t)


def _number_lines(node) -> set[int]:
    """0-based line numbers of the scalars of a composed YAML node that read as numbers."""
    if isinstance(node, yaml.ScalarNode):
        try:
            float(node.value)
        except ValueError:
            return set()
        return {node.start_mark.line}
    if isinstance(node, yaml.SequenceNode):
        return set().union(*(_number_lines(n) for n in node.value))
    if isinstance(node, yaml.MappingNode):
        return set().union(*(_number_lines(v) for _, v in node.value))
    return set()


@pytest.mark.parametrize("name", VEHICLES + TRACKS)
def test_every_number_of_a_shipped_file_has_a_unit_comment(name):
    kind = "vehicles" if name in VEHICLES else "tracks"
    text = (P.DATA_DIR / kind / f"{name}.yaml").read_text(encoding="utf-8")
    lines = text.splitlines()
    numbers = _number_lines(yaml.compose(text))
    assert len(numbers) >= 4
    for i in sorted(numbers):
        assert re.search(r"# \[[^\]]+\]", lines[i]), f"{name}.yaml: no unit comment: {lines[i]!r}"


def test_manchester_values_match_the_reference():
    """Hand-checked against the published table
    (S. Iwnicki, The Manchester Benchmarks for Rail Vehicle Simulation, VSD 30 (1998) 295-313,
    vehicle 1), converted to SI."""
    v = load_vehicle("manchester_vehicle1")
    assert v["car_body"]["mass"] == 32000.0
    assert v["car_body"]["inertia"] == [56800.0, 1.97e6, 1.97e6]
    assert v["bogie_frame"]["mass"] == 2615.0
    assert v["bogie_frame"]["inertia"] == [1722.0, 1476.0, 3067.0]
    assert v["wheelset"]["mass"] == 1813.0
    assert v["wheelset"]["inertia"] == [1120.0, 112.0, 1120.0]
    assert v["primary_suspension"]["stiffness"] == pytest.approx([31.391e6, 3.884e6, 1.22e6])
    assert v["primary_suspension"]["damping"] == pytest.approx([15e3, 2e3, 4e3])
    sec = v["secondary_suspension"]
    assert sec["stiffness"] == pytest.approx([160e3, 160e3, 430e3])
    assert sec["damping"][1:] == pytest.approx([32e3, 20e3])
    assert sec["yaw_stiffness"] == pytest.approx(10.5e3)
    assert sec["anti_roll_stiffness"] == pytest.approx(940e3)
    stop = sec["lateral_bump_stop"]
    assert stop["clearance"] == pytest.approx(0.025)
    mm = [30, 35, 40, 45, 50, 55, 60, 65]
    kn = [0.6, 1.76, 3.73, 6.87, 11.58, 17.17, 29.2, 230]
    assert [x for x, _ in stop["characteristic"]] == pytest.approx([m / 1000 for m in mm])
    assert [y for _, y in stop["characteristic"]] == pytest.approx([k * 1000 for k in kn])
    assert v["wheelset"]["rolling_radius"] == 0.46
    assert v["bogies"]["semi_wheelbase"] == 1.28
    assert v["bogies"]["semi_distance"] == 9.5
    assert v["primary_suspension"]["lateral_semi_spacing"] == 1.0
    assert sec["lateral_semi_spacing"] == 1.0
    assert (v["car_body"]["cg_height"], sec["height"], v["bogie_frame"]["cg_height"]) == (
        1.8, 0.8275, 0.6)
    assert v["wheelset"]["rail_centre_distance"] == 1.5
    assert v["wheelset"]["flange_angle"] == pytest.approx(math.radians(70.0), abs=1e-4)


def test_uz_sets_are_built_for_1520_mm_track_and_locomotive_is_22_5_t_per_axle():
    for name in ("uz_highspeed_2axle", "uz_locomotive_3axle", "single_wheelset"):
        assert load_vehicle(name)["wheelset"]["rail_centre_distance"] == 1.6
    loco = load_vehicle("uz_locomotive_3axle")
    n = loco["bogies"]["count"] * loco["bogies"]["wheelsets_per_bogie"]
    total = (loco["car_body"]["mass"] + loco["bogies"]["count"] * loco["bogie_frame"]["mass"]
             + n * loco["wheelset"]["mass"])
    assert n == 6
    assert total == pytest.approx(135e3, rel=0.01)
    assert total / n == pytest.approx(22.5e3, rel=0.01)
    assert loco["wheelset"]["rolling_radius"] == 0.525
    assert loco["secondary_suspension"]["lateral_preload"] > 0.0
    assert loco["secondary_suspension"]["lateral_friction_force"] > 0.0
    assert loco["primary_suspension"]["lateral_stop"]["clearance"] > 0.0


def test_curve_tracks_have_the_specified_layout():
    for radius in (350.0, 650.0):
        t = load_track(f"curve_R{int(radius)}_h150")
        assert [(s["type"], s["length"]) for s in t["alignment"]] == [
            ("straight", 50.0), ("transition", 80.0), ("curve", 350.0), ("transition", 80.0),
            ("straight", 100.0)]
        curve = t["alignment"][2]
        assert (curve["radius"], curve["direction"], curve["cant"]) == (radius, "left", 0.15)
    assert load_track("straight")["alignment"] == [{"type": "straight", "length": 3000.0}]


def test_single_wheelset_is_free_by_default():
    v = load_vehicle("single_wheelset")
    assert v["layout"] == "single_wheelset"
    assert v["single_wheelset"] == {"axle_load": 16000.0, "lateral_stiffness": 0.0,
                                    "yaw_stiffness": 0.0}


# --------------------------------------------------------------------------------------------
# defaults and conversions


def test_defaults_are_filled(tmp_path):
    v = load_vehicle("manchester_vehicle1")
    sec = v["secondary_suspension"]
    assert sec["lateral_preload"] == 0.0 and sec["lateral_friction_force"] == 0.0
    assert sec["friction_regularisation_speed"] == 1.0e-3
    assert v["primary_suspension"]["lateral_stop"] is None
    # absent layout -> 'vehicle', absent assumptions -> [], absent optional key -> default
    text = (P.DATA_DIR / "vehicles" / f"{COACH}.yaml").read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    del data["layout"], data["assumptions"], data["secondary_suspension"]["yaw_damping"]
    path = tmp_path / "minimal.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    m = load_vehicle(path)
    assert m["layout"] == "vehicle" and m["assumptions"] == []
    assert m["secondary_suspension"]["yaw_damping"] == 0.0
    # a curve without cant gets cant 0; a track without irregularities gets []
    t = yaml.safe_load((P.DATA_DIR / "tracks" / "curve_R350_h150.yaml").read_text())
    del t["alignment"][2]["cant"], t["irregularities"]
    tpath = tmp_path / "nocant.yaml"
    tpath.write_text(yaml.safe_dump(t), encoding="utf-8")
    tt = load_track(tpath)
    assert tt["alignment"][2]["cant"] == 0.0 and tt["irregularities"] == []


def test_list_item_defaults_are_filled_and_type_kept():
    t = load_track("straight", overrides={"irregularities": [
        {"type": "periodic_dip", "period": 25, "length": "1", "depth": 0.002}]})
    assert t["irregularities"] == [{"type": "periodic_dip", "rail": "both", "period": 25.0,
                                    "start": 0.0, "length": 1.0, "depth": 0.002}]


def test_numbers_written_as_strings_are_accepted(tmp_path):
    # PyYAML reads 4.2e4 (no dot-sign) as the string '4.2e4'
    path = _edited(tmp_path, "vehicles", COACH, "  mass: 42000.0 ", "  mass: 4.2e4 ")
    assert yaml.safe_load(path.read_text())["car_body"]["mass"] == "4.2e4"
    v = load_vehicle(path)
    assert v["car_body"]["mass"] == 42000.0 and isinstance(v["car_body"]["mass"], float)
    path = _edited(tmp_path, "vehicles", COACH, "[3.0e+7, 5.0e+6, 1.0e+6]", "[3e7, 5e6, 1e6]")
    assert load_vehicle(path)["primary_suspension"]["stiffness"] == [3e7, 5e6, 1e6]


def test_resolved_set_written_back_loads_again(tmp_path):
    for name in VEHICLES:
        v = load_vehicle(name)
        path = tmp_path / f"{name}.yaml"
        path.write_text(yaml.safe_dump(v), encoding="utf-8")
        again = load_vehicle(path)
        assert {k: x for k, x in again.items() if k != "file"} == {
            k: x for k, x in v.items() if k != "file"}


# --------------------------------------------------------------------------------------------
# error cases: one line naming the file and the key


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


def test_error_names_the_file_of_a_shipped_set_by_its_file_name():
    err = _error(load_vehicle, COACH, overrides={"wheelset.conicity": "abc"})
    assert str(err) == (f"{COACH}.yaml: wheelset.conicity: expected a number in [0, 0.5] [-], "
                        "got 'abc'")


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


def test_missing_set_lists_the_known_sets(tmp_path):
    err = _error(load_vehicle, "foo")
    message = str(err)
    assert message.startswith("vehicle set 'foo' not found: no file ")
    assert str(P.DATA_DIR / "vehicles" / "foo.yaml") in message and "no such path" in message
    assert "(known: " + ", ".join(VEHICLES) + ")" in message
    assert "track set" in str(_error(load_track, tmp_path / "absent.yaml"))


def test_bad_yaml_names_file_and_line(tmp_path):
    path = _edited(tmp_path, "vehicles", COACH, "  conicity: 0.05", "  conicity: [0.05")
    line = next(i for i, t in enumerate(path.read_text().splitlines(), 1)
                if t.startswith("  conicity: "))
    message = str(_error(load_vehicle, path))
    assert message.startswith(f"{path}: YAML syntax error at line ")
    assert f"line {line}," in message or f"line {line + 1}," in message, message
    path = _edited(tmp_path, "vehicles", COACH, "  conicity: 0.05",
                   "  conicity: 0.05\n  conicity: 0.1")
    assert f"line {line + 1}, column 3: duplicate key 'conicity'" in str(_error(load_vehicle, path))
    empty = tmp_path / "empty.yaml"
    empty.write_text("", encoding="utf-8")
    assert "got an empty file" in str(_error(load_vehicle, empty))


# --------------------------------------------------------------------------------------------
# overrides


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


# --------------------------------------------------------------------------------------------
# schema documentation


def _leaf_count(schema) -> int:
    n = 0
    for node in schema.values():
        if isinstance(node, Field):
            n += 1
        elif isinstance(node, OptionalSection):
            n += 1 + _leaf_count(node.fields)
        elif isinstance(node, ListOf):
            n += 2 + sum(_leaf_count(f) for f in node.variants.values())
        else:
            n += _leaf_count(node)
    return n


def test_resolve_schema_doc_covers_every_key():
    rows = resolve_schema_doc()
    assert len(rows) == _leaf_count(VEHICLE_SCHEMA) + _leaf_count(TRACK_SCHEMA)
    table = {(key, unit): doc for key, unit, doc in rows}
    assert "[0, 0.5]" in table[("vehicle.wheelset.conicity", "-")]
    assert ("track.alignment.<i>.radius", "m") in table
    assert all(isinstance(x, str) and x for row in rows for x in row)
    assert [r[0] for r in resolve_schema_doc(kind="tracks")] == [
        r[0] for r in rows if r[0].startswith("track.")]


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


# --- issue 24: quoted numbers in files, schema ranges the later checks need ------------------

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
