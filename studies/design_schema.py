"""Schema of the study designs (``studies/catalogue/<name>.yaml``): every key a study reads,
its type, unit and admissible range, and the one function that validates a design.

A study accepts the keys of its shipped design (the file beside its module) plus the optional
keys declared for it in :data:`DESIGN_SCHEMAS`, and ``study`` (the study a design file
configures, read by :func:`studies.registry.run_study`). The type and range of every key are
declared here, once; a key of a shipped design without a declaration is accepted as it is
(``tests/studies/test_registry.py`` checks that there is none). :func:`validate_design` is
called by :func:`studies.registry.load_study_config` for every design a study reads, shipped or
given on the command line; a problem is a one-line :class:`studies.parameters.ParameterError`
naming the design file and the dotted key, as the parameter loader does.

The validated design is returned unchanged (no defaults filled in, no numbers converted): a
valid design runs exactly as before.

Longer than the project's 500-line guide for the reason :mod:`studies.schema` is: most of it is
the table of every study's keys, one declaration each, beside the one validator that reads it.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Callable

from studies.catalogue import DESIGN_DIR, STUDIES
from studies.parameters import ParameterError, _show, _suggest, read_yaml_file
from studies.parameters.messages import range_words
from studies.schema import RUN_OPTIONS, VEHICLE_SCHEMA, Field, OptionalSection


# --------------------------------------------------------------------------------------------
# node types besides studies.schema.Field (number, integer, string, bool, choice, strings, and
# here also 'any': free data such as a seed's statements, 'solver': a solver section) and
# OptionalSection / dict (a mapping with known keys)


@dataclass(frozen=True)
class Numbers:
    """A non-empty list of numbers, each in ``[low, high]`` (``(low, high]`` when
    ``positive``); ``integer``: whole numbers; ``length``: exactly that many."""

    unit: str = "-"
    low: float | None = None
    high: float | None = None
    positive: bool = False
    integer: bool = False
    length: int | None = None
    required: bool = True
    doc: str = ""


@dataclass(frozen=True)
class Items:
    """A non-empty list of mappings with the keys ``fields``; with ``variant_key`` (a choice
    among ``variants``) each item also has the keys of its variant."""

    fields: dict[str, Any]
    variant_key: str | None = None
    variants: dict[str, dict[str, Any]] = field(default_factory=dict)
    required: bool = True
    doc: str = ""


@dataclass(frozen=True)
class MappingOf:
    """A non-empty mapping of names (strings) to values of one node."""

    value: Any
    required: bool = True
    doc: str = ""


@dataclass(frozen=True)
class PartialDesign:
    """Top-level keys of another study's design that replace its shipped ones
    (``paper_reproduction``); ``study`` None: a mapping of study names to such keys."""

    study: str | None = None
    required: bool = False
    doc: str = ""


# --------------------------------------------------------------------------------------------
# declarations

_SPEED = replace(RUN_OPTIONS["speed_kmh"], doc="running speed")
_DURATION = replace(RUN_OPTIONS["duration_s"], doc="simulated time")
_SPEEDS = Numbers("km/h", RUN_OPTIONS["speed_kmh"].low, RUN_OPTIONS["speed_kmh"].high,
                  doc="running speeds")
_NAME = Field("string", doc="a vehicle or track set name, or a YAML file")
_NAMES = Field("strings", doc="vehicle or track set names")
_OVERRIDES = Field("strings", doc="--set items KEY=VALUE")
_SHARE = Field("number", "-", 0.0, 1.0, positive=True,
               doc="share of the first circular curve covered by the car body when a run ends")
_TOLERANCE = Field("number", "km/h", 0.0, 100.0, positive=True,
                   doc="bisection tolerance of a speed limit")
_MODES = Field("integer", "-", 1, 100, doc="number of modes")
_SOLVER = Field("solver", required=False, doc="vehicle_models.SolverSettings fields")
_FREE = Field("any", required=False, doc="statements of the seeds (report text only)")
_CONFIGURATIONS = MappingOf(_OVERRIDES, doc="configuration name -> its --set items")
_STUDY_NAMES = tuple(n for n in STUDIES if n != "paper_reproduction")

#: Keys every design may have.
COMMON: dict[str, Any] = {
    "study": Field("choice", choices=tuple(STUDIES), required=False,
                   doc="the study the design file configures (default: the file name)"),
    "name": Field("string", required=False, doc="name of the design"),
    "source": Field("string", doc="where the design comes from"),
}

#: study -> {key: node}: the type, unit and range of each key of its design.
DESIGN_SCHEMAS: dict[str, dict[str, Any]] = {
    "curving": {
        "vehicle": _NAME, "tracks": _NAMES, "speeds_kmh": _SPEEDS,
        "profile_cases": Items({"vehicle": _NAME, "tracks": _NAMES, "speeds_kmh": _SPEEDS,
                                "solver": _SOLVER}, required=False),
        "end_at_curve_share": _SHARE, "solver": _SOLVER,
    },
    "critical_speed": {
        "vehicle": _NAME, "track": _NAME, "linear_speeds_kmh": _SPEEDS,
        "root_locus_modes": _MODES,
        "disturbance_m": Field("number", "m", 0.0, 0.05, positive=True,
                               doc="initial lateral displacement of the wheelsets"),
        "run_duration_s": _DURATION,
        "hunting_threshold_m": Field("number", "m", 0.0, 0.05, positive=True,
                                     doc="lateral amplitude that counts as hunting"),
        "nonlinear_low_share": Field("number", "-", 0.0, 1.0, positive=True,
                                     doc="search from this share of the linear critical speed"),
        "nonlinear_high_share": Field("number", "-", 0.0, 2.0, positive=True,
                                      doc="search up to this share"),
        "speed_tolerance_kmh": _TOLERANCE,
        "profile_cases": Items({
            "vehicle": _NAME, "track": _NAME,
            "equivalent_conicity_amplitude_m": Field("number", "m", 0.0, 0.02, positive=True,
                                                     doc="wheelset amplitude")},
            required=False),
    },
    "steering_wear": {
        "vehicle": _NAME, "track": _NAME, "configurations": _CONFIGURATIONS,
        "speeds_kmh": _SPEEDS, "end_at_curve_share": _SHARE, "speed_tolerance_kmh": _TOLERANCE,
        "limits": {
            "wear_reference": {"configuration": Field("string", doc="a configuration"),
                               "speed_kmh": _SPEED},
            "wear_fixed_mm_per_10000km": Field("number", "mm per 10 000 km", 0.0, 100.0,
                                               positive=True, doc="fixed wear level"),
            "comfort_mps2": Field("number", "m/s2", 0.0, 10.0, positive=True,
                                  doc="comfort limit of the body's lateral acceleration"),
        },
        "seed_results": _FREE,
        "sensitivity": OptionalSection({
            "conicity": Numbers("-", VEHICLE_SCHEMA["wheelset"]["conicity"].low,
                                VEHICLE_SCHEMA["wheelset"]["conicity"].high),
            "flange_clearance_m": Numbers("m", VEHICLE_SCHEMA["wheelset"]["flange_clearance"].low,
                                          VEHICLE_SCHEMA["wheelset"]["flange_clearance"].high),
            "speeds_kmh": _SPEEDS, "speed_tolerance_kmh": _TOLERANCE}),
        "solver": _SOLVER,
    },
    "cross_check": {
        "vehicle": _NAME, "straight_track": _NAME, "speeds_kmh": _SPEEDS,
        "number_of_modes": _MODES,
        "max_damping_ratio": Field("number", "-", 0.0, 1.0, positive=True,
                                   doc="modes more damped than this are not matched"),
        "critical_speed_grid_kmh": _SPEEDS,
        "curving": {"track": _NAME, "speed_kmh": _SPEED,
                    "initial_station_m": RUN_OPTIONS["initial_station_m"],
                    "duration_s": _DURATION},
        "kink": {"start_m": Field("number", "m", -1.0e5, 1.0e5),
                 "length_m": Field("number", "m", 0.0, 1.0e3, positive=True),
                 "amplitude_m": Field("number", "m", -0.05, 0.05),
                 "speed_kmh": _SPEED, "duration_s": _DURATION},
    },
    "tilt_comfort": {
        "vehicle": _NAME, "track": _NAME, "configurations": _CONFIGURATIONS,
        "speeds_kmh": _SPEEDS, "end_at_curve_share": _SHARE, "speed_tolerance_kmh": _TOLERANCE,
        "limits": {
            "comfort_mps2": Field("number", "m/s2", 0.0, 10.0, positive=True,
                                  doc="comfort limit of the body's lateral acceleration"),
            "wear_relative": Field("number", "-", 0.0, 100.0, positive=True, required=False,
                                   doc="relative flange wear limit"),
        },
        "seed_results": _FREE, "solver": _SOLVER,
    },
    "rail_deflection": {
        "vehicle": _NAME, "tracks": _NAMES, "speeds_kmh": _SPEEDS,
        "end_at_curve_share": _SHARE, "solver": _SOLVER,
    },
    "travel_time": {
        "route_length_km": Field("number", "km", 0.0, 1.0e5, positive=True),
        "curve_shares": Numbers("-", 0.0, 1.0, positive=True, doc="shares of the route in curves"),
        "straight_speed_kmh": _SPEED,
        "seed_curve_speeds_kmh": {"modern": _SPEED, "equipped": _SPEED},
        "limits_from": MappingOf(Items({
            "study": Field("choice", choices=_STUDY_NAMES),
            "configuration": Field("string"),
            "criteria": Field("strings")})),
    },
    "modes": {
        "vehicle": _NAME, "track": _NAME, "speed_kmh": _SPEED, "number_of_modes": _MODES,
        "image_size_px": Numbers("px", 100, 10000, integer=True, length=2),
    },
    "tolerances": {
        "vehicle": _NAME, "track": _NAME, "speed_kmh": _SPEED,
        "cases": Field("integer", "-", 1, 100000, doc="default number of Monte Carlo cases"),
        "seed": Field("integer", "-", 0, 2**63 - 1, doc="study seed"),
        "end_at_curve_share": _SHARE,
        "series_step_s": Field("number", "s", 0.0, 10.0, positive=True, required=False),
        "percentiles": Numbers("%", 0.0, 100.0),
        "irregularity_seed_range": Numbers("-", 0, 2**31 - 1, integer=True, length=2),
        "tolerances": Items(
            {"name": Field("string"), "key": Field("string", doc="a --set key"),
             "distribution": Field("choice", choices=("normal", "uniform_offset", "uniform")),
             "rationale": Field("string", required=False)},
            variant_key="distribution",
            variants={
                "normal": {"relative_sd": Field("number", "-", 0.0, 1.0, positive=True),
                           "relative_limit": Field("number", "-", 0.0, 1.0, positive=True)},
                "uniform_offset": {"limit": Field("number", "unit of the key", 0.0, None)},
                "uniform": {"low": Field("number", "unit of the key"),
                            "high": Field("number", "unit of the key")}}),
        "solver": _SOLVER,
    },
    "wheelset_dynamics": {
        "vehicle": _NAME, "track": _NAME, "speeds_kmh": _SPEEDS, "duration_s": _DURATION,
        "settle_s": Field("number", "s", 0.0, 3600.0,
                          doc="start-up transient left out of max and RMS"),
        "output_step_s": Field("number", "s", 0.0, 1.0, positive=True),
        "imbalance": dict(VEHICLE_SCHEMA["wheelset"]["imbalance"].fields),
        "configurations": _CONFIGURATIONS,
    },
    "paper_reproduction": {
        "studies": Field("strings", choices=_STUDY_NAMES, doc="the studies of the report"),
        "study_designs": PartialDesign(doc="study -> keys of its design replaced"),
        "cross_check_3axle": PartialDesign("cross_check", doc="keys of the cross_check design "
                                           "replaced for the 21-DOF cross-check"),
        "seed": _FREE,
    },
    "contact_geometry": {
        "cases": Items({"name": Field("string"), "vehicle": _NAME, "track": _NAME,
                        "set": replace(_OVERRIDES, required=False)}),
    },
}


def _ordered(a: float, b: float) -> bool:
    return a < b


#: Checks across keys of a valid design: study -> ((key reported, check -> problem or None)).
DESIGN_RULES: dict[str, tuple[tuple[str, Callable[[Mapping], str | None]], ...]] = {
    "critical_speed": (("nonlinear_high_share", lambda d: None if _ordered(
        d["nonlinear_low_share"], d["nonlinear_high_share"]) else
        f"expected more than nonlinear_low_share ({d['nonlinear_low_share']}), "
        f"got {d['nonlinear_high_share']}"),),
    "tolerances": (("irregularity_seed_range", lambda d: None if _ordered(
        *d["irregularity_seed_range"]) else
        f"expected [low, high] with low < high, got {_show(d['irregularity_seed_range'])}"),),
    "wheelset_dynamics": (("settle_s", lambda d: None if d["settle_s"] < d["duration_s"] else
                           f"expected less than duration_s ({d['duration_s']} s), "
                           f"got {d['settle_s']} s"),),
    "steering_wear": (("limits.wear_reference.configuration", lambda d: None if d["limits"][
        "wear_reference"]["configuration"] in d["configurations"] else
        f"expected one of the configurations ({', '.join(map(str, d['configurations']))}), "
        f"got {_show(d['limits']['wear_reference']['configuration'])}"),),
}


# --------------------------------------------------------------------------------------------
# reading


def read_design(path: Path, label: str | None = None) -> Any:
    """The YAML data of a design file; any problem (missing, a folder, unreadable, not UTF-8
    text, YAML syntax) is a one-line :class:`ParameterError` naming the file."""
    label = label or str(path)
    path = Path(path)
    if path.is_dir():
        raise ParameterError(f"{label}: is a folder, not a study design file", file=label)
    if not path.exists():
        raise ParameterError(f"{label}: no such study design file", file=label)
    return read_yaml_file(path, label, what="a study design")


@functools.lru_cache(maxsize=None)
def _shipped_keys(name: str) -> tuple[str, ...]:
    data = read_design(DESIGN_DIR / f"{name}.yaml", f"{name}.yaml")
    return tuple(data) if isinstance(data, dict) else ()


def study_schema(name: str) -> dict[str, Any]:
    """Every key a design of study ``name`` accepts, and its node: the keys of the shipped
    design and of :data:`DESIGN_SCHEMAS`, and :data:`COMMON`."""
    declared = DESIGN_SCHEMAS.get(name, {})
    out = dict(COMMON)
    for key in _shipped_keys(name):
        out[key] = declared.get(key, COMMON.get(key, Field("any")))
    for key, node in declared.items():
        out.setdefault(key, node)
    return out


# --------------------------------------------------------------------------------------------
# validation


def _expect(node: Any) -> str:
    """What a node expects, in words."""
    if isinstance(node, Field):
        unit = f" [{node.unit}]" if node.unit != "-" else " [-]"
        if node.kind == "number":
            return f"a number{range_words(node.low, node.high, node.positive)}{unit}"
        if node.kind == "integer":
            return f"an integer{range_words(node.low, node.high, node.positive)}"
        if node.kind == "string":
            return "a non-empty string"
        if node.kind == "bool":
            return "true or false"
        if node.kind == "choice":
            return "one of " + ", ".join(repr(c) for c in node.choices)
        if node.kind == "strings":
            if node.choices:
                return "a list of names among " + ", ".join(node.choices)
            return "a list of strings"
        if node.kind == "solver":
            return "a mapping of solver settings"
        return "any value"
    if isinstance(node, Numbers):
        size = f"a list of {node.length} " if node.length else "a non-empty list of "
        what = "integers" if node.integer else "numbers"
        return (f"{size}{what}, each{range_words(node.low, node.high, node.positive)} "
                f"[{node.unit}]")
    if isinstance(node, Items):
        return "a non-empty list of mappings with keys " + ", ".join(node.fields)
    if isinstance(node, MappingOf):
        return f"a non-empty mapping of names to {_expect(node.value)}"
    if isinstance(node, PartialDesign):
        return ("a mapping of study names to keys of their designs" if node.study is None
                else f"a mapping of keys of the {node.study} design")
    if isinstance(node, OptionalSection):
        return "a mapping with keys " + ", ".join(node.fields) + " (or null)"
    if isinstance(node, dict):
        return "a mapping with keys " + ", ".join(node)
    raise AssertionError(f"unknown design schema node {node!r}")


def _required(node: Any) -> bool:
    if isinstance(node, OptionalSection):
        return False
    if isinstance(node, dict):
        return True
    return bool(getattr(node, "required", True))


def _join(path: str, key: Any) -> str:
    return f"{path}.{key}" if path else str(key)


class _Design:
    """Validate one design's data against its schema; raise the first problem found."""

    def __init__(self, label: str) -> None:
        self.label = label

    def error(self, key: str, text: str) -> ParameterError:
        where = f"{key}: " if key else ""
        return ParameterError(f"{self.label}: {where}{text}", file=self.label, key=key or None)

    def bad(self, key: str, node: Any, value: Any, hint: str = "") -> ParameterError:
        return self.error(key, f"expected {_expect(node)}, got {_show(value)}{hint}")

    @staticmethod
    def _number(value: Any) -> float | None:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return None
        try:
            v = float(value)
        except OverflowError:
            return None
        return v if math.isfinite(v) else None

    def _in_range(self, v: float, low, high, positive) -> bool:
        low = 0.0 if positive and low is None else low
        return not ((low is not None and (v < low or (positive and v <= low)))
                    or (high is not None and v > high))

    def field(self, f: Field, value: Any, key: str) -> None:
        kind = f.kind
        if kind in ("number", "integer"):
            v = self._number(value)
            if (v is None or (kind == "integer" and (not isinstance(value, int)))
                    or not self._in_range(v, f.low, f.high, f.positive)):
                raise self.bad(key, f, value)
        elif kind == "string":
            if not isinstance(value, str) or not value.strip():
                raise self.bad(key, f, value)
        elif kind == "bool":
            if not isinstance(value, bool):
                raise self.bad(key, f, value)
        elif kind == "choice":
            if not isinstance(value, str) or value not in f.choices:
                raise self.bad(key, f, value, _suggest(value, f.choices)
                               if isinstance(value, str) else "")
        elif kind == "strings":
            if not isinstance(value, list) or not all(isinstance(s, str) for s in value):
                raise self.bad(key, f, value)
            for i, item in enumerate(value):
                if f.choices and item not in f.choices:
                    raise self.bad(_join(key, i), Field("choice", choices=f.choices), item,
                                   _suggest(item, f.choices))
        elif kind == "solver":
            self.solver(value, key)
        elif kind != "any":
            raise AssertionError(f"unknown design field kind {kind!r} at {key}")

    def solver(self, value: Any, key: str) -> None:
        from vehicle_models.settings.solver import SolverSettings

        if not isinstance(value, Mapping):
            raise self.bad(key, Field("solver"), value)
        known = SolverSettings.option_names()
        for name in value:
            if name not in known:
                raise self.error(_join(key, name), f"unknown solver setting"
                                 f"{_suggest(str(name), known)}")
        try:
            SolverSettings(**value)
        except (TypeError, ValueError) as err:
            text = " ".join(str(err).split())
            if text.startswith("solver "):  # "solver step_s: expected ..."
                raise self.error(_join(key, text.removeprefix("solver ").split(":")[0]),
                                 text.split(":", 1)[1].strip()) from None
            raise self.error(key, text) from None

    def numbers(self, node: Numbers, value: Any, key: str) -> None:
        if (not isinstance(value, list) or not value
                or (node.length is not None and len(value) != node.length)):
            raise self.bad(key, node, value)
        one = Field("integer" if node.integer else "number", node.unit, node.low, node.high,
                    positive=node.positive)
        for i, item in enumerate(value):
            self.field(one, item, _join(key, i))

    def section(self, fields: Mapping[str, Any], value: Any, key: str,
                node: Any = None) -> None:
        if not isinstance(value, Mapping):
            raise self.bad(key, node if node is not None else dict(fields), value)
        for k in value:
            if k not in fields:
                name = str(k)[:60]
                raise self.error(_join(key, name), "unknown key"
                                 + _suggest(name, list(fields)))
        for k, child in fields.items():
            self.node(child, k in value, value.get(k), _join(key, k))

    def node(self, node: Any, present: bool, value: Any, key: str) -> None:
        if not present or value is None:
            if _required(node):
                raise self.error(key, f"missing key (expected {_expect(node)})")
            return
        if isinstance(node, Field):
            self.field(node, value, key)
        elif isinstance(node, Numbers):
            self.numbers(node, value, key)
        elif isinstance(node, OptionalSection):
            self.section(node.fields, value, key, node)
        elif isinstance(node, dict):
            self.section(node, value, key)
        elif isinstance(node, Items):
            if not isinstance(value, list) or not value:
                raise self.bad(key, node, value)
            for i, item in enumerate(value):
                fields = dict(node.fields)
                if (node.variant_key and isinstance(item, Mapping)
                        and item.get(node.variant_key) in node.variants):
                    fields.update(node.variants[item[node.variant_key]])
                self.section(fields, item, _join(key, i), node)
        elif isinstance(node, MappingOf):
            if not isinstance(value, Mapping) or not value:
                raise self.bad(key, node, value)
            for name, item in value.items():
                if not isinstance(name, str):
                    raise self.error(key, f"expected names (strings) as keys, got {_show(name)}")
                if item is None:
                    raise self.bad(_join(key, name), node.value, item)
                self.node(node.value, True, item, _join(key, name))
        elif isinstance(node, PartialDesign):
            self.partial(node, value, key)
        else:
            raise AssertionError(f"unknown design schema node at {key}")

    def partial(self, node: PartialDesign, value: Any, key: str) -> None:
        if not isinstance(value, Mapping):
            raise self.bad(key, node, value)
        if node.study is None:
            for study, changes in value.items():
                if study not in _STUDY_NAMES:
                    raise self.error(_join(key, study), "unknown study"
                                     + _suggest(str(study), _STUDY_NAMES))
                if changes is not None:
                    self.partial(PartialDesign(study), changes, _join(key, study))
            return
        schema = study_schema(node.study)
        for k in value:
            if k not in schema:
                raise self.error(_join(key, k), f"unknown key of the {node.study} design"
                                 + _suggest(str(k), list(schema)))
        shipped = read_design(DESIGN_DIR / f"{node.study}.yaml", f"{node.study}.yaml")
        merged = {**shipped, **value}
        self.design(node.study, merged, key)

    def design(self, name: str, data: Any, key: str = "") -> None:
        schema = study_schema(name)
        if not isinstance(data, Mapping):
            raise self.error(key, f"expected a mapping of the {name} design's keys "
                                  f"({', '.join(schema)}), got {_show(data)}")
        self.section(schema, data, key)
        for rule_key, rule in DESIGN_RULES.get(name, ()):
            problem = rule(data)
            if problem:
                raise self.error(_join(key, rule_key), problem)


def validate_design(name: str, data: Any, *, file: str) -> dict:
    """Check the design ``data`` of study ``name`` (read from ``file``, the label used in
    messages) against :func:`study_schema` and :data:`DESIGN_RULES`.

    Returns
    -------
    dict
        ``data``, unchanged.

    Raises
    ------
    ParameterError
        The first problem: ``<file>: <key>: expected <type, range and unit>, got <value>``,
        an unknown key (with a suggestion) or a missing one.
    """
    if name not in STUDIES:
        raise ParameterError(f"unknown study {name!r} (known: {', '.join(sorted(STUDIES))})")
    _Design(file).design(name, data)
    return data
