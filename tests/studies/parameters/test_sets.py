"""Tests of studies/parameters/sets.py (finding and loading the sets) and the shipped data
sets.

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
from studies.parameters import ParameterError, available_sets, load_track, load_vehicle
from tests.studies.parameters.helpers import COACH, TRACKS, VEHICLES, _error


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


def test_resolved_set_written_back_loads_again(tmp_path):
    for name in VEHICLES:
        v = load_vehicle(name)
        path = tmp_path / f"{name}.yaml"
        path.write_text(yaml.safe_dump(v), encoding="utf-8")
        again = load_vehicle(path)
        assert {k: x for k, x in again.items() if k != "file"} == {
            k: x for k, x in v.items() if k != "file"}


def test_error_names_the_file_of_a_shipped_set_by_its_file_name():
    err = _error(load_vehicle, COACH, overrides={"wheelset.conicity": "abc"})
    assert str(err) == (f"{COACH}.yaml: wheelset.conicity: expected a number in [0, 0.5] [-], "
                        "got 'abc'")


def test_missing_set_lists_the_known_sets(tmp_path):
    err = _error(load_vehicle, "foo")
    message = str(err)
    assert message.startswith("vehicle set 'foo' not found: no file ")
    assert str(P.DATA_DIR / "vehicles" / "foo.yaml") in message and "no such path" in message
    assert "(known: " + ", ".join(VEHICLES) + ")" in message
    assert "track set" in str(_error(load_track, tmp_path / "absent.yaml"))
