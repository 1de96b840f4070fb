"""Property-based tests of the loader, of ``--set`` and of ``simulate`` (issue 14).

Every shipped parameter file is mutated at random (a value replaced by another type, a huge,
tiny, negative or non-finite number, a key deleted or added, a list or mapping where a scalar
belongs, aliases) and loaded; ``--set`` items are built from the schema's keys and random YAML
values. The property: the outcome is a resolved set or a one-line :class:`ParameterError`
that names the file, never another exception. The
simulation part runs a few mutated cases for 20 ms: a result (``ok``, ``derailed``,
``diverged``) or a clean error.

The counts by outcome are printed at the end of the module (``pytest -s``). Examples are
bounded (loader: 300 + 300, simulation: 25) so that the module runs in well under a minute;
the environment variable ``RAILWAY_FUZZ_SCALE`` multiplies them for a longer campaign.
"""

from __future__ import annotations

import copy
import os
from collections import Counter
from pathlib import Path

import pytest
import yaml

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, assume, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from studies import parameters as P  # noqa: E402
from studies.parameters import (ParameterError, _leaf_paths, available_sets,  # noqa: E402
                                load_track, load_vehicle, parse_overrides)
from studies.schema import TRACK_SCHEMA, VEHICLE_SCHEMA  # noqa: E402

#: Factor on the number of examples of every test (1 in the normal test run).
SCALE = max(1, int(os.environ.get("RAILWAY_FUZZ_SCALE", "1")))
#: Outcomes of all examples of this module, by test: {"clean error": n, "result": n}.
OUTCOMES: dict[str, Counter] = {}

SETS = [("vehicles", n) for n in available_sets("vehicles")] + \
       [("tracks", n) for n in available_sets("tracks")]
LOADERS = {"vehicles": load_vehicle, "tracks": load_track}


def _raw(kind: str, name: str):
    return yaml.safe_load((P.DATA_DIR / kind / f"{name}.yaml").read_text(encoding="utf-8"))


RAW = {(kind, name): _raw(kind, name) for kind, name in SETS}


def _paths(data, prefix=()) -> list[tuple]:
    """Every key path of a raw document (mappings and lists), the document itself first."""
    out = [prefix]
    if isinstance(data, dict):
        for k, v in data.items():
            out += _paths(v, prefix + (k,))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out += _paths(v, prefix + (i,))
    return out


PATHS = {key: _paths(data) for key, data in RAW.items()}

_numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-10**400, max_value=10**400),
    st.sampled_from([0, -1, 1e-300, -1e-300, 1e300, 2**63, 10**309, 0.5, 1.0, 2, 3, 4, 5, 6,
                     1e6, 1e12]),
)
_scalars = st.one_of(_numbers, st.booleans(), st.none(), st.text(max_size=20),
                     st.sampled_from(["1e7", "inf", "nan", "-", "none", "forced", "vehicle",
                                      "random", "left", "both", "standard", "1e400"]))
_values = st.recursive(_scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=8), inner, max_size=3)),
    max_leaves=8)


def _bomb(depth: int) -> list:
    """A value made of shared references, 9 ** depth leaves when expanded."""
    value: list = ["x"] * 9
    for _ in range(depth):
        value = [value] * 9
    return value


@st.composite
def _mutation(draw):
    kind, name = draw(st.sampled_from(SETS))
    data = copy.deepcopy(RAW[(kind, name)])
    path = draw(st.sampled_from(PATHS[(kind, name)][1:]))
    parent = data
    for part in path[:-1]:
        parent = parent[part]
    key = path[-1]
    action = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add", "bomb"]))
    if action == "delete":
        del parent[key]
    elif action == "add" and isinstance(parent, dict):
        parent[draw(st.text(min_size=1, max_size=10))] = draw(_values)
    elif action == "bomb":
        parent[key] = _bomb(draw(st.integers(min_value=1, max_value=9)))
    else:
        parent[key] = draw(_values)
    return kind, name, data


def _record(test: str, outcome: str) -> None:
    OUTCOMES.setdefault(test, Counter())[outcome] += 1


def _check_error(err: ParameterError, label: str | None) -> None:
    message = str(err)
    assert "\n" not in message and len(message) < 600, message
    if label is not None:
        assert message.startswith(f"{label}: ") or message.startswith("--set "), message


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


@settings(max_examples=300 * SCALE, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(case=_mutation())
def test_mutated_shipped_files_load_or_fail_cleanly(folder, case):
    """Requirement (issue 14): a mutated shipped file loads or gives one ParameterError line
    naming the file (aliases included: the dump of a value made of shared references is a
    YAML alias bomb, which the loader refuses before expanding it: counted in
    tests/studies/test_robustness.py, not timed here)."""
    kind, name, data = case
    path = folder / f"{name}.yaml"
    try:
        text = yaml.safe_dump(data, allow_unicode=True)
    except (yaml.YAMLError, OverflowError, ValueError):  # e.g. an integer PyYAML cannot dump
        assume(False)  # a value not representable in YAML
    path.write_text(text, encoding="utf-8")
    try:
        resolved = LOADERS[kind](path)
        assert isinstance(resolved, dict)
        outcome = "result"
    except ParameterError as err:
        _check_error(err, str(path))
        outcome = "clean error"
    _record("loader", outcome)


_SET_KEYS = {prefix: [p.replace("<i>", "0") for p in _leaf_paths(schema)]
             for prefix, schema in (("vehicle", VEHICLE_SCHEMA), ("track", TRACK_SCHEMA))}


@st.composite
def _set_item(draw):
    prefix = draw(st.sampled_from(["vehicle", "track"]))
    key = draw(st.one_of(st.sampled_from(_SET_KEYS[prefix]),
                         st.text(alphabet="abcdefghijklmnopqrstuvwxyz_.0123456789", max_size=30)))
    value = draw(st.one_of(
        st.text(max_size=30),
        _values.map(lambda v: yaml.safe_dump(v, default_flow_style=True).strip()
                    if not isinstance(v, int) or abs(v) < 10**300 else str(v)),
        st.sampled_from(["[]", "{}", "{a: 1}", "&a [*a]", "1" + "0" * 400, "-20", "-2e1",
                         "[&a [1,2], *a, *a]", "!!python/object:os.system", "1e400"])))
    return f"{prefix}.{key}={value}"


@settings(max_examples=300 * SCALE, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(items=st.lists(_set_item(), min_size=1, max_size=3),
       target=st.sampled_from(SETS))
def test_set_items_apply_or_fail_cleanly(items, target):
    """Requirement (issue 14): ``--set`` items of random keys and YAML values apply or give
    one ParameterError line, never another exception."""
    kind, name = target
    try:
        overrides = parse_overrides(items)
        resolved = LOADERS[kind](name, overrides=overrides["vehicle" if kind == "vehicles"
                                                           else "track"])
        assert isinstance(resolved, dict)
        outcome = "result"
    except ParameterError as err:
        _check_error(err, None)
        outcome = "clean error"
    _record("--set", outcome)


#: Numeric keys mutated in the simulation examples (each a real input of the model).
_SIM_KEYS = ["vehicle.car_body.mass", "vehicle.bogies.count", "vehicle.bogies.semi_distance",
             "vehicle.bogies.wheelsets_per_bogie", "vehicle.wheelset.conicity",
             "vehicle.wheelset.mass", "vehicle.primary_suspension.stiffness.1",
             "vehicle.secondary_suspension.stiffness.2", "vehicle.wheelset.flange_clearance",
             "track.rail.vertical_stiffness", "track.contact.friction_coefficient",
             "track.contact.poisson_ratio", "track.rail.lateral_stiffness"]


@settings(max_examples=25 * SCALE, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(vehicle=st.sampled_from(["uz_highspeed_2axle", "uz_locomotive_3axle"]),
       key=st.sampled_from(_SIM_KEYS),
       factor=st.sampled_from([0.0, 1e-3, 0.1, 0.5, 2.0, 10.0, 1e3, -1.0]))
def test_mutated_simulations_end_in_a_result_or_a_clean_error(vehicle, key, factor):
    """Requirement (issue 14): a vehicle with one parameter scaled (in or out of its range)
    simulates 20 ms to a result (ok, derailed, diverged with its cause) or stops with a
    ParameterError (a hang would stop the test run: no clock is asserted, which would test the
    machine's load)."""
    import studies

    base = load_vehicle(vehicle) if key.startswith("vehicle.") else load_track("straight")
    node = base
    parts = key.split(".")[1:]
    for part in parts:
        node = node[int(part)] if isinstance(node, list) else node[part]
    value = node * factor
    if isinstance(node, int):
        value = int(round(value))
    try:
        result = studies.simulate(vehicle, "straight", speed_kmh=80.0, duration_s=0.02,
                                  overrides=[f"{key}={value!r}"])
        assert result.status in ("ok", "derailed", "diverged")
        assert result.status == "ok" or result.summary["cause"]
        outcome = "result"
    except ParameterError as err:
        _check_error(err, None)
        outcome = "clean error"
    _record("simulate", outcome)


def teardown_module(module) -> None:
    for test, counts in OUTCOMES.items():
        print(f"\nfuzz {test}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
              + ", other 0")
