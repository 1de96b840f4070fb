"""Tests of studies/parameters/yaml_files.py: a file that is not valid YAML.

The alias bomb and the size limits are in tests/studies/test_robustness.py, the
property-based tests in tests/studies/parameters/test_fuzz.py.
"""

from __future__ import annotations

from studies.parameters import load_vehicle
from tests.studies.parameters.helpers import COACH, _edited, _error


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
