"""Study designs are validated when loaded (issue 24): ``python -m studies run FILE.yaml`` with a
bad design ends in one line ``error: <file>: <key>: expected ...`` and exit code 2, before any
case runs, never a traceback; the shipped designs load unchanged."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from studies.catalogue import DESIGN_DIR, STUDIES
from studies.cli import main
from studies.design_schema import COMMON, DESIGN_SCHEMAS, study_schema, validate_design
from studies.parameters import ParameterError
from studies.registry import load_study_config, run_study

ROOT = Path(__file__).resolve().parents[2]


def shipped(name: str) -> dict:
    return yaml.safe_load((DESIGN_DIR / f"{name}.yaml").read_text(encoding="utf-8"))


def write_design(folder: Path, name: str, change=None, *, file_name: str | None = None) -> Path:
    """The shipped design of ``name`` with ``change(data)`` applied, as ``<folder>/<name>.yaml``."""
    data = shipped(name)
    if change is not None:
        change(data)
    path = folder / (file_name or f"{name}.yaml")
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def run_main(capsys, *argv) -> tuple[int, str]:
    try:
        code = main(["run", *map(str, argv), "--quiet"])
    except SystemExit as stop:  # argparse
        code = stop.code
    return code, capsys.readouterr().err


def assert_one_line_error(code, err, *fragments) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert code == 2, err
    assert "Traceback" not in err, err
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    return lines[0]


def _set(key, value):
    def change(data):
        data[key] = value
    return change


def _drop(key):
    def change(data):
        data.pop(key)
    return change


# ------------------------------------------------------------------ the shipped designs


@pytest.mark.parametrize("name", sorted(STUDIES))
def test_every_shipped_design_loads_unchanged(name):
    """Validation changes nothing: the study reads what the file says (same results)."""
    assert load_study_config(name) == shipped(name)


def test_every_shipped_key_has_a_declared_type():
    """The accepted keys are those of the shipped designs; each has its type and range in
    studies/design_schema.py (none is accepted unchecked)."""
    for name in STUDIES:
        undeclared = set(shipped(name)) - set(DESIGN_SCHEMAS[name]) - set(COMMON)
        assert not undeclared, (name, undeclared)
        assert set(shipped(name)) <= set(study_schema(name))


# ------------------------------------------------------------------ the reviewer's cases


BAD_DESIGNS = [
    # (study, change, fragments of the message besides the file name)
    ("rail_deflection", _set("speeds_kmh", ["abc"]), ["speeds_kmh.0", "[1, 600] [km/h]", "'abc'"]),
    ("rail_deflection", _set("speeds_kmh", [{"a": 1}]), ["speeds_kmh.0", "[km/h]"]),
    ("rail_deflection", _set("speeds_kmh", 100), ["speeds_kmh:", "list of numbers", "got 100"]),
    ("rail_deflection", _set("speeds_kmh", []), ["speeds_kmh:", "non-empty list"]),
    ("rail_deflection", _set("speeds_kmh", [-50]), ["speeds_kmh.0", "[1, 600]", "got -50"]),
    ("rail_deflection", _set("speeds_kmh", [100, 700]), ["speeds_kmh.1", "got 700"]),
    ("rail_deflection", _set("speeds_kmh", [True]), ["speeds_kmh.0", "got true"]),
    ("rail_deflection", _drop("end_at_curve_share"), ["end_at_curve_share", "missing key",
                                                      "(0, 1]"]),
    ("rail_deflection", _set("end_at_curve_share", -1), ["end_at_curve_share", "(0, 1]",
                                                         "got -1"]),
    ("rail_deflection", _set("end_at_curve_share", 0), ["end_at_curve_share", "(0, 1]"]),
    ("rail_deflection", _set("end_at_curve_share", 1.5), ["end_at_curve_share", "got 1.5"]),
    ("rail_deflection", _set("speed_kmh", [60]), ["speed_kmh", "unknown key",
                                                  "did you mean 'speeds_kmh'?"]),
    ("rail_deflection", _set("tracks", "curve_R350_h150"), ["tracks", "list of strings"]),
    ("rail_deflection", _set("solver", {"step": 0.005}), ["solver.step", "did you mean 'step_s'"]),
    ("critical_speed", _set("profile_cases", 5), ["profile_cases", "list of mappings", "got 5"]),
    ("critical_speed", _set("root_locus_modes", 2.5), ["root_locus_modes", "an integer"]),
    ("critical_speed", _set("nonlinear_high_share", 0.2), ["nonlinear_high_share",
                                                           "nonlinear_low_share"]),
    ("curving", lambda d: d["profile_cases"][0].update(speeds_kmh=[80, "fast"]),
     ["profile_cases.0.speeds_kmh.1", "[km/h]", "'fast'"]),
    ("curving", lambda d: d["profile_cases"][0].update(track="x"),
     ["profile_cases.0.track", "did you mean 'tracks'?"]),
    ("steering_wear", lambda d: d["sensitivity"].update(conicity=[0.05, 2]),
     ["sensitivity.conicity.1", "[0, 0.5]"]),
    ("steering_wear", lambda d: d["limits"]["wear_reference"].update(configuration="std"),
     ["limits.wear_reference.configuration", "standard"]),
    ("tilt_comfort", _set("speed_tolerance_kmh", 0), ["speed_tolerance_kmh", "(0, 100] [km/h]"]),
    ("tilt_comfort", _set("configurations", {"tilt": "vehicle.tilt.mode=continuous"}),
     ["configurations.tilt", "list of strings"]),
    ("modes", _set("image_size_px", [1200]), ["image_size_px", "list of 2 integers"]),
    ("tolerances", lambda d: d["tolerances"][0].update(relative_sdd=0.05),
     ["tolerances.0.relative_sdd", "did you mean 'relative_sd'?"]),
    ("tolerances", _set("cases", 0), ["cases", "an integer in [1, 100000]"]),
    ("wheelset_dynamics", lambda d: d["imbalance"].update(wheel="middle"),
     ["imbalance.wheel", "'left'"]),
    ("travel_time", _set("curve_shares", [0.1, 1.3]), ["curve_shares.1", "(0, 1]"]),
    ("cross_check", lambda d: d["kink"].pop("speed_kmh"), ["kink.speed_kmh", "missing key"]),
    ("paper_reproduction", _set("study_designs", {"steering_wear": {"sensitivty": None}}),
     ["study_designs.steering_wear.sensitivty", "did you mean 'sensitivity'?"]),
    ("paper_reproduction", lambda d: d["cross_check_3axle"].update(speeds_kmh=[100, -150]),
     ["cross_check_3axle.speeds_kmh.1", "[km/h]"]),
    ("paper_reproduction", _set("studies", ["curvng"]), ["studies.0", "did you mean 'curving'?"]),
    ("contact_geometry", lambda d: d["cases"][0].pop("track"), ["cases.0.track", "missing key"]),
]


@pytest.mark.parametrize("name, change, fragments", BAD_DESIGNS,
                         ids=[f"{n}-{'-'.join(f[:1])}" for n, _, f in BAD_DESIGNS])
def test_a_bad_design_is_one_line_naming_file_and_key(capsys, tmp_path, name, change,
                                                      fragments):
    path = write_design(tmp_path, name, change)
    out = tmp_path / "out"
    code, err = run_main(capsys, path, "--out", out)
    assert_one_line_error(code, err, f"{path}: ", *fragments)
    assert not out.exists()  # refused before anything ran


def test_a_bad_design_through_the_command_line(tmp_path):
    """As the user runs it: exit 2, one stderr line naming the file and the key."""
    path = write_design(tmp_path, "rail_deflection", _set("speeds_kmh", [-50]),
                        file_name="my_design.yaml")
    text = path.read_text(encoding="utf-8")
    path.write_text("study: rail_deflection\n" + text, encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "studies", "run", str(path), "--out",
                           str(tmp_path / "out")], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)
    assert_one_line_error(proc.returncode, proc.stderr, str(path), "speeds_kmh.0", "[km/h]",
                          "got -50")
    assert proc.stdout == ""


def test_a_missing_key_through_the_python_api(tmp_path):
    path = write_design(tmp_path, "curving", _drop("end_at_curve_share"))
    with pytest.raises(ParameterError, match="end_at_curve_share: missing key") as info:
        run_study(str(path), tmp_path / "out", progress=False)
    assert info.value.file == str(path) and info.value.key == "end_at_curve_share"


def test_validate_design_names_key_and_file():
    data = shipped("tilt_comfort")
    data["end_at_curve_share"] = "0.75"
    with pytest.raises(ParameterError) as info:
        validate_design("tilt_comfort", data, file="mine.yaml")
    assert str(info.value) == ("mine.yaml: end_at_curve_share: expected a number in (0, 1] "
                               "[-], got '0.75'")
    assert (info.value.file, info.value.key) == ("mine.yaml", "end_at_curve_share")


# ------------------------------------------------------------------ the file itself


def test_binary_design_file(capsys, tmp_path):
    path = tmp_path / "curving.yaml"
    path.write_bytes(b"\x00\x01\xdc\xff\xfe binary \x89PNG\r\n")
    code, err = run_main(capsys, path, "--out", tmp_path / "out")
    assert_one_line_error(code, err, str(path), "not a UTF-8 text file")


@pytest.mark.parametrize("text, fragment", [
    ("speeds_kmh: [\n", "YAML syntax error at line 2"),
    ("- just\n- a list\n", "expected a mapping with a 'source' key"),
    ("study: curvng\nsource: x\n", "did you mean 'curving'?"),
    ("study: 5\nsource: x\n", "study: expected one of"),
])
def test_unusable_design_files(capsys, tmp_path, text, fragment):
    path = tmp_path / "curving.yaml"
    path.write_text(text, encoding="utf-8")
    code, err = run_main(capsys, path, "--out", tmp_path / "out")
    assert_one_line_error(code, err, str(path), fragment)


def test_missing_design_file_and_folder(capsys, tmp_path):
    code, err = run_main(capsys, tmp_path / "nowhere.yaml")
    assert_one_line_error(code, err, "nowhere.yaml", "no such study design file")
    folder = tmp_path / "curving.yaml"
    folder.mkdir()
    code, err = run_main(capsys, folder)
    assert_one_line_error(code, err, str(folder), "is a folder")


# ------------------------------------------------------------------ --jobs


@pytest.mark.parametrize("jobs", ["0", "-3", "abc", "1.5"])
def test_jobs_must_be_a_positive_integer(capsys, tmp_path, jobs):
    code, err = run_main(capsys, "travel_time", "--jobs", jobs, "--out", tmp_path / "out")
    assert_one_line_error(code, err, "--jobs", "positive integer", repr(jobs))
    assert not (tmp_path / "out").exists()
