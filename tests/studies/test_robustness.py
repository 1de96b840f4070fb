"""Reproducers of issue 14: hostile inputs end in a result or a clean error.

Each test is one item of the issue, run as a user would (``python -m studies simulate`` in
this process through :func:`studies.cli.main`, or :func:`studies.simulate`): exit 0 (a
result), 1 (``derailed`` / ``diverged`` with a cause) or 2 (one ``error:`` line naming the
file, key and expected range), never a traceback, a hang or a crash. Item 11 (sweeps) is in
``tests/studies/sweep/`` (test_run.py, test_records.py, test_backends.py); the property-based
test of the loader and ``--set`` in ``tests/studies/parameters/test_fuzz.py``.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import studies
from studies import results as R
from studies.cli import main
from studies.parameters import ParameterError, load_vehicle

ROOT = Path(__file__).resolve().parents[2]
COACH, LOCO = "uz_highspeed_2axle", "uz_locomotive_3axle"


def run_cli(capsys, tmp_path, *args, vehicle=COACH, track="straight", speed="80",
            duration="0.02", out=None, sets=()):
    """``python -m studies simulate`` in this process: (exit code, stderr, None).

    The third item was the wall time; tests assert causes (counters), never wall time, so
    that they hold on a busy machine (issue 24)."""
    argv = ["simulate", "--quiet", "--vehicle", vehicle, "--track", track, "--speed-kmh",
            speed, "--duration-s", duration, "--out", str(out or tmp_path / "out"), *args]
    for item in sets:
        argv += ["--set", item]
    try:
        code = main(argv)
    except SystemExit as stop:  # argparse
        code = stop.code
    except SimulationStarted:  # the no_simulation fixture's stand-in was called
        code = None
    err = capsys.readouterr().err
    return code, err, None


class SimulationStarted(Exception):
    """Raised by the stand-in of the ``no_simulation`` fixture."""


@pytest.fixture
def no_simulation(monkeypatch):
    """Count the simulations started (``studies.simulation.simulate``) and run none: a
    problem found before the simulation leaves the count at 0."""
    import studies.simulation

    calls = []

    def counted(*args, **kwargs):
        calls.append(args)
        raise SimulationStarted

    monkeypatch.setattr(studies.simulation, "simulate", counted)
    return calls


def assert_clean_error(code, err, *fragments):
    lines = [line for line in err.splitlines() if line.strip()]
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    return lines[0]


# ---------------------------------------------------------------------- 1: huge integers


@pytest.mark.parametrize("digits", [400, 5000])
def test_item1_integer_literal_beyond_float_range(capsys, tmp_path, digits):
    """An integer literal above 1.8e308 (and one of more digits than Python converts) is a
    value outside the range, not an OverflowError."""
    big = "1" + "0" * digits
    code, err, _ = run_cli(capsys, tmp_path, sets=[f"vehicle.wheelset.conicity={big}"])
    assert_clean_error(code, err, "conicity" if digits < 4300 else "4300 digits")
    text = (studies.parameters.DATA_DIR / "vehicles" / f"{COACH}.yaml").read_text()
    path = tmp_path / "big.yaml"
    path.write_text(text.replace("conicity: 0.05", f"conicity: {big}"), encoding="utf-8")
    code, err, _ = run_cli(capsys, tmp_path, vehicle=str(path))
    assert_clean_error(code, err, str(path))


# ---------------------------------------------------------------------- 2: alias bomb


def _bomb_text(depth: int = 9) -> str:
    lines = ["name: bomb", "source: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, depth):
        lines.append(f"assumptions{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    lines.append(f"layout: [*a{depth - 1}, *a{depth - 1}]")
    return "\n".join(lines) + "\n"


def test_item2_alias_bomb_is_refused_quickly(capsys, tmp_path, monkeypatch):
    """A YAML alias bomb (anchors nested 9 deep) is refused before it is expanded (no Python
    object is constructed from the document), and an offending value is never rendered in
    full (the renderer visits a bounded number of items)."""
    import studies.parameters.messages as messages
    import studies.parameters.yaml_files as yaml_files

    constructed = []
    real_construct = yaml_files._UniqueKeyLoader.construct_document

    def construct_document(self, node):
        constructed.append(node)
        return real_construct(self, node)

    monkeypatch.setattr(yaml_files._UniqueKeyLoader, "construct_document", construct_document)
    path = tmp_path / "bomb.yaml"
    path.write_text(_bomb_text(), encoding="utf-8")
    code, err, _ = run_cli(capsys, tmp_path, vehicle=str(path))
    assert_clean_error(code, err, str(path), "expands to more than")
    assert constructed == []  # refused before it was expanded
    code, err, _ = run_cli(capsys, tmp_path, sets=[
        "vehicle.source=[&a [1,1,1,1,1,1,1,1,1], [*a,*a,*a,*a,*a,*a,*a,*a,*a]]"])
    line = assert_clean_error(code, err, "source")  # small: a mapping where a string belongs
    assert len(line) < 300
    # a shared value of 9**9 leaves, built in Python, rendered in a message within bounds
    value = ["x"] * 9
    for _ in range(9):
        value = [value] * 9
    rendered = []
    real_render = messages._render

    def render(item, budget):
        rendered.append(budget)
        return real_render(item, budget)

    # the module where _show looks it up (also its recursive calls: a module global)
    monkeypatch.setattr(messages, "_render", render)
    with pytest.raises(ParameterError) as info:
        load_vehicle(COACH, overrides={"source": value})
    assert len(str(info.value)) < 300
    assert 0 < len(rendered) < 1000  # of 9**9 = 387 420 489 leaves


def test_item2_file_size_and_devices_are_bounded(capsys, tmp_path):
    path = tmp_path / "huge.yaml"
    path.write_text("name: x\n" + "#" * 2_000_000 + "\n", encoding="utf-8")
    code, err, _ = run_cli(capsys, tmp_path, vehicle=str(path))
    assert_clean_error(code, err, str(path), "larger than")


# ---------------------------------------------------------------------- 3: no friction


def test_item3_no_friction_is_a_parameter_error_and_low_friction_runs(capsys, tmp_path):
    """friction_coefficient 0 passed the schema, failed in the solver and then in the
    recording: a real rail has some friction (leaves 0.02-0.05), so 0 is outside the range;
    the lowest admitted value runs through flange contact (started on the curve)."""
    code, err, _ = run_cli(capsys, tmp_path, sets=["track.contact.friction_coefficient=0"])
    assert_clean_error(code, err, "straight.yaml", "contact.friction_coefficient: expected a "
                                                   "number in [0.01, 1]")
    result = studies.simulate(COACH, "curve_R350_h150", speed_kmh=80.0, duration_s=0.3,
                              initial_station_m=200.0,
                              overrides=["track.contact.friction_coefficient=0.01"])
    assert result.status == "ok", result.summary["cause"]
    assert result.summary["max_flange_force_N"] > 1.0e3


def test_item3_a_run_that_fails_before_its_first_sample_records_an_empty_table():
    from studies.simulation import resolve_case
    from vehicle_models import SolverSettings, VehicleModel, timeseries

    vehicle, track = resolve_case(COACH, "straight")
    model = VehicleModel(vehicle, track, speed=20.0, solver=SolverSettings())  # never solved
    table = timeseries(model)
    assert len(table["t"]) == 0 and all(len(v) == 0 for v in table.values())


# ---------------------------------------------------------------------- 4: many wheelsets


_GRID_SCRIPT = """
import json, sys
import studies
from studies.parameters import ParameterError
out = {}
for count in range(1, 7):
    for per in range(1, 4):
        for vehicle in sys.argv[1:]:
            key = f"{vehicle}/{count}x{per}"
            try:
                r = studies.simulate(vehicle, "straight", speed_kmh=60.0, duration_s=0.02,
                                     overrides=[f"vehicle.bogies.count={count}",
                                                f"vehicle.bogies.wheelsets_per_bogie={per}",
                                                "vehicle.bogies.semi_distance=9.5"])
                out[key] = [r.status, len([c for c in r.columns if c.endswith(".left.Q")])]
            except ParameterError as err:
                out[key] = ["error", str(err)]
print(json.dumps(out))
"""


def test_item4_one_to_six_bogies_of_one_to_three_wheelsets():
    """Vehicles with 1-6 bogies of 1-3 wheelsets: within the schema (1-4 bogies of 2-3
    wheelsets) a result with one set of columns per wheelset, outside it a clean error; never
    the heap corruption (exit 134) of Exudyn's GetODE2CoordinatesTotal above 99 coordinates.
    In a subprocess, so that a crash fails this test only."""
    proc = subprocess.run([sys.executable, "-c", _GRID_SCRIPT, COACH, LOCO], cwd=ROOT,
                          capture_output=True, text=True, timeout=1800,  # a hang: safety net
                          env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert proc.returncode == 0, proc.stderr[-2000:]
    grid = json.loads(proc.stdout.strip().splitlines()[-1])
    for key, (status, detail) in grid.items():
        count, per = (int(n) for n in key.split("/")[1].split("x"))
        if 1 <= count <= 4 and 2 <= per <= 3:
            assert status == "ok" and detail == count * per, (key, status, detail)
        else:
            assert status == "error" and "bogies." in detail, (key, detail)
    assert grid[f"{LOCO}/4x3"] == ["ok", 12] and grid[f"{COACH}/4x3"] == ["ok", 12]


def test_item4_overlapping_bogies_are_a_parameter_error(capsys, tmp_path):
    """The issue's literal reproducer: the locomotive's 5.75 m pivot semi-distance with 4
    bogies puts axles of neighbouring bogies 3 cm apart, physically impossible: a clean
    error that says the semi-distance needed (the same 12 wheelsets run at 9.5 m above)."""
    code, err, _ = run_cli(capsys, tmp_path, vehicle=LOCO, sets=["vehicle.bogies.count=4"])
    assert_clean_error(code, err, f"{LOCO}.yaml", "bogies.semi_distance", ">= 7.27 m")


# ---------------------------------------------------------------------- 5: unhashable choices


@pytest.mark.parametrize("items", [
    ["track.irregularities.0.type=[]", "track.irregularities.0.seed=3"],
    ["track.irregularities.0.type={a: 1}", "track.irregularities.0.seed=3"],
    ["track.irregularities.0.type=[]"], ["vehicle.steering.mode={a: 1}"], ["vehicle.layout=[]"]])
def test_item5_lists_and_mappings_as_choices(capsys, tmp_path, items):
    """A list or mapping as a choice value (the item's type, followed by a key of that
    item: 'TypeError: unhashable type' before)."""
    code, err, _ = run_cli(capsys, tmp_path, track="straight_erri_low", sets=items)
    assert_clean_error(code, err, ".yaml: ", "expected one of")


# ---------------------------------------------------------------------- 6: forced steering


@pytest.mark.parametrize("sets, key", [
    (["vehicle.bogies.count=1"], "steering.mode"),
    (["vehicle.bogies.count=3"], "steering.mode"),
    (["vehicle.bogies.semi_distance=0"], "bogies.semi_distance: expected a number in [1, 15]"),
])
def test_item6_forced_steering_needs_bogies_off_the_centre(capsys, tmp_path, sets, key):
    code, err, _ = run_cli(capsys, tmp_path, track="curve_R350_h150",
                           sets=["vehicle.steering.mode=forced", *sets])
    assert_clean_error(code, err, f"{COACH}.yaml", key)


# ---------------------------------------------------------------------- 7, 8: ranges


@pytest.mark.parametrize("item, expected", [
    ("track.contact.poisson_ratio=0.5", "contact.poisson_ratio: expected a number in [0.2, 0.35]"),
    ("vehicle.tilt.limit_mps2=0", "tilt.limit_mps2: expected a number in [0.1, 2] [m/s2]"),
    ("vehicle.tilt.max_angle_rad=0", "tilt.max_angle_rad: expected a number in [0.01, 0.2]"),
    ("vehicle.tilt.rate_limit_rad_s=0", "tilt.rate_limit_rad_s: expected a number in [0.005"),
    ("track.rail.vertical_stiffness=1e-300", "rail.vertical_stiffness: expected a number in "
                                             "[1e7, 1e10] [N/m]"),
    ("vehicle.car_body.mass=1e-300", "car_body.mass: expected a number in [1000, 250000] [kg]"),
    ("vehicle.primary_suspension.stiffness=[0, 0, 1e6]",
     "primary_suspension.stiffness.0: expected a number in [10000, 1e9] [N/m]"),
])
def test_items7_8_values_outside_a_real_vehicle_are_parameter_errors(capsys, tmp_path, item,
                                                                     expected):
    code, err, _ = run_cli(capsys, tmp_path, track="curve_R350_h150",
                           sets=["vehicle.tilt.mode=continuous", item])
    assert_clean_error(code, err, ".yaml: ", expected)


def test_item7_beam_foundation_and_speed(capsys, tmp_path):
    code, err, _ = run_cli(capsys, tmp_path, track="straight_erri_low_elastic", sets=[
        "track.supports.vertical.beam.foundation_modulus=1e-300"])
    assert_clean_error(code, err, "straight_erri_low_elastic.yaml",
                       "supports.vertical.beam.foundation_modulus: expected a number in [1e6")
    code, err, _ = run_cli(capsys, tmp_path, speed="1e-300")
    assert_clean_error(code, err, "speed_kmh: expected a number in [1, 600] [km/h]")


def test_item7_the_model_accepts_the_schema_bounds():
    """One source of truth: the lowest and highest values the schema admits for the keys the
    model checks itself (tilt, Poisson's ratio, speed) build and run (regression of the
    disagreement: 0 passed the schema and then failed in the model)."""
    for item in (["vehicle.tilt.limit_mps2=0.1", "vehicle.tilt.max_angle_rad=0.01",
                  "vehicle.tilt.rate_limit_rad_s=0.005", "track.contact.poisson_ratio=0.2"],
                 ["vehicle.tilt.limit_mps2=2", "vehicle.tilt.max_angle_rad=0.2",
                  "vehicle.tilt.rate_limit_rad_s=0.5", "track.contact.poisson_ratio=0.35",
                  "vehicle.tilt.time_constant_s=0"]):
        result = studies.simulate(COACH, "curve_R350_h150", speed_kmh=1.0, duration_s=0.02,
                                  overrides=["vehicle.tilt.mode=continuous", *item])
        assert result.status == "ok", result.summary["cause"]
    result = studies.simulate(COACH, "straight_erri_low_elastic", speed_kmh=600.0,
                              duration_s=0.01,
                              overrides=["track.supports.vertical.beam.foundation_modulus=1e6"])
    assert result.status in ("ok", "derailed", "diverged")


def test_item7_8_every_shipped_study_resolves_its_cases():
    """The narrower ranges keep every shipped parameter file and every study's vehicle,
    track and overrides loadable."""
    import yaml

    from studies.catalogue import DESIGN_DIR, STUDIES
    from studies.parameters import available_sets, load_track
    from studies.simulation import resolve_case

    for name in available_sets("vehicles"):
        load_vehicle(name)
    for name in available_sets("tracks"):
        load_track(name)
    designs = sorted(DESIGN_DIR.glob("*.yaml"))
    assert sorted(p.stem for p in designs) == sorted(STUDIES)
    for path in designs:
        config = yaml.safe_load(path.read_text(encoding="utf-8"))
        text = json.dumps(config)
        vehicles = [v for v in available_sets("vehicles") if v in text] or [COACH]
        tracks = [t for t in available_sets("tracks") if t in text] or ["straight"]
        for vehicle in vehicles:
            for track in tracks:
                resolve_case(vehicle, track)


# ---------------------------------------------------------------------- 9: cylinders


@pytest.mark.parametrize("vehicle, conicity", [(LOCO, "0"), (LOCO, "1e-6"), (COACH, "0")])
def test_item9_cylindrical_wheels_run_on_straight_track(vehicle, conicity):
    """Conicity 0 is a cylinder: on straight track the vehicle stays at rest laterally
    (reference: a symmetric vehicle in equilibrium stays there). It 'diverged' at 0.09 s:
    Newton's residual started at 2e-8, below its round-off floor of 3.5e-8 and far below the
    relative test, so the step size collapsed."""
    result = studies.simulate(vehicle, "straight", speed_kmh=50.0, duration_s=0.5,
                              overrides=[f"vehicle.wheelset.conicity={conicity}"])
    assert result.status == "ok", result.summary["cause"]
    assert result.summary["simulated_time_s"] == pytest.approx(0.5)  # ran to the end
    assert np.max(np.abs(result["ws1.y"])) < 1.0e-6


# ---------------------------------------------------------------------- 10: output


def test_item10_output_problems_are_found_before_the_simulation(capsys, tmp_path,
                                                                monkeypatch, no_simulation):
    afile = tmp_path / "afile"
    afile.write_text("x", encoding="utf-8")
    for out, fragment in ((afile, "exists and is not a folder"),
                          (afile / "sub", "cannot create it")):
        code, err, _ = run_cli(capsys, tmp_path, out=out, duration="60")
        line = assert_clean_error(code, err, str(out), fragment)
        assert ".write-probe" not in line
    real = shutil.disk_usage
    monkeypatch.setattr(R.shutil, "disk_usage",
                        lambda path: real(path)._replace(free=1000))
    code, err, _ = run_cli(capsys, tmp_path, out=tmp_path / "full", duration="60")
    assert_clean_error(code, err, str(tmp_path / "full"), "MB free")
    assert no_simulation == []  # refused before the simulation started


def test_item10_read_only_folder(capsys, tmp_path, no_simulation):
    folder = tmp_path / "read_only"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        if os.access(folder, os.W_OK):  # root writes anyway: use a folder of the kernel
            folder = Path("/sys")
            if not folder.is_dir() or os.access(folder, os.W_OK) and os.geteuid() != 0:
                pytest.skip("no read-only folder available")
        code, err, _ = run_cli(capsys, tmp_path, out=folder, duration="60")
        if code != 2 and folder == Path("/sys"):
            pytest.skip("/sys is writable here")
        line = assert_clean_error(code, err, str(folder), "cannot write into it")
        assert ".write-probe" not in line
        assert no_simulation == []  # refused before the simulation started
    finally:
        (tmp_path / "read_only").chmod(0o755)


def test_item10_api_raises_output_error(tmp_path, monkeypatch):
    """The Python API raises one documented type, studies.OutputError (an OSError), naming
    the folder and no temporary file, also for a disk that fills during the write."""
    result = studies.simulate(COACH, "straight", speed_kmh=80.0, duration_s=0.02)
    afile = tmp_path / "afile"
    afile.write_text("x", encoding="utf-8")
    with pytest.raises(studies.OutputError, match="exists and is not a folder"):
        result.write(afile)

    def full(path, text):
        raise OSError(28, "No space left on device", str(Path(path).parent / ".tmp.abc123"))

    monkeypatch.setattr(R, "write_atomic", full)
    with pytest.raises(studies.OutputError) as info:
        result.write(tmp_path / "out")
    assert str(tmp_path / "out") in str(info.value) and ".tmp.abc123" not in str(info.value)
    assert info.value.errno == 28 and isinstance(info.value, OSError)


# ---------------------------------------------------------------------- 12: CLI


@pytest.mark.parametrize("value", ["-20", "-2e1", "-20.0", "-1e-3"])
def test_item12_negative_numbers_on_the_command_line(capsys, tmp_path, value):
    code, err, _ = run_cli(capsys, tmp_path, "--initial-station-m", value)
    assert code == 0, err


@pytest.mark.parametrize("path, fragment", [("/dev/null", "not a regular file"),
                                            (".", "is a folder")])
def test_item12_existing_paths_that_are_not_files(capsys, tmp_path, path, fragment):
    code, err, _ = run_cli(capsys, tmp_path, vehicle=path)
    line = assert_clean_error(code, err, repr(path), fragment)
    assert "not found" not in line
