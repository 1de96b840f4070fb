"""The parameter sets: the shipped ones (:func:`available_sets`), finding a set by name or path,
and :func:`load_vehicle` / :func:`load_track` (read, override, validate, check the rules);
:func:`check_run_options` checks the options of one run."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from studies.parameters.messages import ParameterError, _show
from studies.parameters.overrides import _apply_overrides
from studies.parameters.validation import _Validator
from studies.parameters.yaml_files import read_yaml_file
from studies.schema import (RUN_OPTIONS, TRACK_RULES, TRACK_SCHEMA, VEHICLE_RULES,
                            VEHICLE_SCHEMA)

#: Directory of the shipped parameter sets (``vehicles/`` and ``tracks/``).
DATA_DIR: Path = Path(__file__).resolve().parent.parent / "data"

_KINDS = {
    "vehicles": ("vehicle", VEHICLE_SCHEMA),
    "tracks": ("track", TRACK_SCHEMA),
}
_KIND_ALIASES = {"vehicles": "vehicles", "vehicle": "vehicles", "tracks": "tracks",
                 "track": "tracks"}
_YAML_SUFFIXES = (".yaml", ".yml")


def _canonical_kind(kind: str) -> str:
    if kind not in _KIND_ALIASES:
        raise ParameterError(f"kind must be 'vehicles' or 'tracks', got {kind!r}")
    return _KIND_ALIASES[kind]


def available_sets(kind: str) -> list[str]:
    """Names of the shipped parameter sets of one kind.

    Parameters
    ----------
    kind : str
        ``"vehicles"`` or ``"tracks"`` (the singular forms are accepted too).

    Returns
    -------
    list of str
        Sorted file stems of the ``*.yaml`` files in ``studies/data/<kind>/``.
    """
    folder = DATA_DIR / _canonical_kind(kind)
    return sorted(p.stem for p in folder.glob("*.yaml") if p.is_file())


def _locate(kind: str, name_or_path: str | os.PathLike[str]) -> tuple[Path, str]:
    """Find a set by name or path; return (resolved path, label for messages)."""
    singular = _KINDS[kind][0]
    known = ", ".join(available_sets(kind)) or "none"
    if isinstance(name_or_path, os.PathLike):
        text = os.fspath(name_or_path)
        looks_like_path = True
    elif isinstance(name_or_path, str):
        text = name_or_path
        looks_like_path = ("/" in text or os.sep in text
                           or text.lower().endswith(_YAML_SUFFIXES))
    else:
        raise ParameterError(f"{singular} set: expected a set name or a path, got "
                             f"{_show(name_or_path)}")
    if not text.strip():
        raise ParameterError(f"{singular} set: expected a set name or a path, got ''")
    if not looks_like_path:
        candidate = DATA_DIR / kind / f"{text}.yaml"
        if candidate.is_file():
            return candidate.resolve(), candidate.name
    path = Path(text).expanduser()
    if path.is_file():
        return path.resolve(), text
    if path.exists():
        what = "a folder" if path.is_dir() else "not a regular file (a device, pipe or socket)"
        raise ParameterError(f"{singular} set {text!r}: the path exists but is {what}; expected "
                             "a YAML file", file=text)
    tried = "no such path" if looks_like_path else f"no file {candidate} and no such path"
    raise ParameterError(f"{singular} set {text!r} not found: {tried} (known: {known})",
                         file=text)


def _load(kind: str, name_or_path: str | os.PathLike[str],
          overrides: Mapping[str, Any] | None) -> dict[str, Any]:
    prefix, schema = _KINDS[kind]
    path, label = _locate(kind, name_or_path)
    data = read_yaml_file(path, label)
    if overrides:
        if not isinstance(data, dict):
            _Validator(label, schema, layouts=schema is VEHICLE_SCHEMA, text_keys=()).top(data)
        data = _apply_overrides(data, overrides, label=label, prefix=prefix, schema=schema)
    text_keys = [k.strip() for k in (overrides or {}) if isinstance(k, str)]
    validator = _Validator(label, schema, layouts=schema is VEHICLE_SCHEMA, text_keys=text_keys)
    resolved = validator.top(data)
    for key, rule in (VEHICLE_RULES if schema is VEHICLE_SCHEMA else TRACK_RULES):
        problem = rule(resolved)
        if problem:
            raise validator.error(key, f"{key}: {problem}")
    resolved["file"] = str(path)
    return resolved


def check_run_options(**values: float) -> dict[str, float]:
    """Check the options of one run against ``studies.schema.RUN_OPTIONS``.

    Parameters
    ----------
    **values : float
        ``speed_kmh`` [km/h], ``duration_s`` [s], ``initial_lateral_m`` [m],
        ``initial_station_m`` [m] (any subset).

    Returns
    -------
    dict
        The values as floats.

    Raises
    ------
    ParameterError
        A value outside its range, e.g. ``speed_kmh: expected a number in [1, 600] [km/h],
        got 1e-300``.
    """
    validator = _Validator("", RUN_OPTIONS, layouts=False)
    out = {}
    for name, value in values.items():
        try:
            out[name] = validator.number(value, RUN_OPTIONS[name], name)
        except ParameterError as err:
            raise ParameterError(str(err).removeprefix(": "), key=name) from None
    return out


def load_vehicle(name_or_path: str | os.PathLike[str], *,
                 overrides: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Load, override and validate a vehicle parameter set.

    Parameters
    ----------
    name_or_path : str or os.PathLike
        A set name (file stem in ``studies/data/vehicles/``, see :func:`available_sets`) or a
        path to a ``.yaml`` file. A plain name that is not a shipped set is tried as a path.
    overrides : mapping of str to Any, optional
        Dotted keys without the ``vehicle.`` prefix and their values, e.g.
        ``{"wheelset.conicity": 0.1}`` (the ``"vehicle"`` entry of :func:`parse_overrides`).
        They are applied to the file's data before validation, so the result is validated as
        a whole. A key that is not in the schema is an error.

    Returns
    -------
    dict
        The fully resolved, JSON-serialisable set (see the module docstring), with the key
        ``file`` holding the path read.

    Raises
    ------
    ParameterError
        The set is not found, the file is not valid YAML, or a key or value is invalid.
    """
    return _load("vehicles", name_or_path, overrides)


def load_track(name_or_path: str | os.PathLike[str], *,
               overrides: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Load, override and validate a track parameter set.

    Parameters
    ----------
    name_or_path : str or os.PathLike
        A set name (file stem in ``studies/data/tracks/``) or a path to a ``.yaml`` file.
    overrides : mapping of str to Any, optional
        Dotted keys without the ``track.`` prefix, e.g. ``{"alignment.2.radius": 650}`` (list
        items by integer index) or ``{"contact.friction_coefficient": 0.25}``.

    Returns
    -------
    dict
        The fully resolved, JSON-serialisable set, with the key ``file``.

    Raises
    ------
    ParameterError
        The set is not found, the file is not valid YAML, or a key or value is invalid.
    """
    return _load("tracks", name_or_path, overrides)
