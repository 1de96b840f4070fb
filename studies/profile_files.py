"""Wheel and rail profiles from files and by name (the file half of :mod:`contact.profiles`).

Named profiles are shipped under ``contact/data/profiles/`` (Apache-2.0, see its README):
``S1002`` (Manchester benchmark S1002), ``S1002_analytic`` (EN 13715 sections, generated),
``UIC60`` (the benchmark's UIC60, whose points are already inclined 1:40: a track with
``rail.inclination`` 1/40 uses them as they are) and ``UIC60_testbank_upright`` (CONTACT's
upright UIC60 test profile; its head is 80.7 mm wide 14 mm below the top, against 71.9 mm for
the benchmark rail and 72 mm for 60E1, so the shipped tracks do not use it). Any other
profile is a file with two columns ``y z``:

* SIMPACK ``.prw`` / ``.prr``: the points between ``point.begin`` and ``point.end``; the
  header's ``mirror.y`` is applied first and its ``units.len.f`` gives the unit; after that
  the YAML conventions apply (defaults: ``y`` positive towards the field side, ``z``
  downwards, as in the Manchester benchmark files);
* anything else (``.csv``, ``.txt``, ``.dat``): two numbers per line separated by commas,
  semicolons or blanks; lines that do not start with a number (headers, ``#`` comments) are
  skipped, but ``nan``/``inf`` and text between the points are refused with the line.

A profile read is then checked against what a real wheel or rail can be
(:func:`contact.profiles.check_profile_shape`: width, height, spikes, a wheel's flange on the
gauge side), before any contact table is built.

The conventions of a file (``units``, ``mirror``, ``side``, ``z_axis``, ``origin_y``,
``origin_z``, ``flange_back_y``, ``inclination``) come from the YAML section
``wheelset.profile_format`` or ``rail.profile_format`` (:data:`FORMAT_DEFAULTS`).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from contact.profiles import (Profile, ProfileError, check_profile_shape,
                              profile_from_points, s1002_analytic_profile)
from studies.parameters import ParameterError

__all__ = ["PROFILE_DIR", "NAMED_PROFILES", "FORMAT_DEFAULTS", "load_profile", "read_points",
           "profile_conventions"]

#: Folder of the shipped profile files.
PROFILE_DIR: Path = Path(__file__).resolve().parent.parent / "contact" / "data" / "profiles"

#: name -> (kind, file or None for generated, conventions)
NAMED_PROFILES: dict[str, tuple[str, str | None, dict]] = {
    "S1002": ("wheel", "MBench_S1002_v3.prw", {"flange_back_y": -0.070}),
    "S1002_analytic": ("wheel", None, {}),
    "UIC60": ("rail", "MBench_UIC60_v3.prr", {"inclination": 0.025}),
    "UIC60_testbank_upright": ("rail", "uic60_true.prr", {"inclination": 0.0}),
}

#: Conventions of a profile file when the YAML does not state them.
FORMAT_DEFAULTS = {"units": "mm", "mirror": False, "side": "left", "z_axis": "down",
                   "origin_y": 0.0, "origin_z": 0.0, "flange_back_y": None, "inclination": 0.0}

_NUMBER = re.compile(r"^[\s]*[-+]?(\d|\.\d)")
_KEY_VALUE = re.compile(r"^\s*([A-Za-z_.]+)\s*=\s*([-+0-9.eE]+)")


def _is_float(token: str) -> bool:
    """Whether a token reads as a number, ``nan`` and ``inf`` included."""
    try:
        float(token)
    except ValueError:
        return False
    return True


def read_points(path: str | Path) -> tuple[np.ndarray, np.ndarray, dict]:
    """Read the two columns ``y z`` of a profile file.

    Returns
    -------
    y, z : ndarray
        Raw coordinates as in the file (file units); SIMPACK header processing is returned,
        not applied.
    header : dict
        SIMPACK files: ``mirror`` (bool) and ``units`` (``"mm"`` or ``"m"``) from the header;
        empty for other files.

    Raises
    ------
    ProfileError
        No or malformed points, a non-finite coordinate (``nan``, ``inf``) or text between
        the points (the message names the line).
    """
    path = Path(path)
    text = path.read_text(encoding="utf-8", errors="replace").splitlines()
    simpack = path.suffix.lower() in (".prw", ".prr")
    header: dict = {}
    rows: list[tuple[float, float]] = []
    text_line: tuple[int, str] | None = None   # a text line after the first point
    inside = not simpack
    for number, raw in enumerate(text, start=1):
        line = raw.split("!", 1)[0] if simpack else raw.split("#", 1)[0]
        if simpack:
            if "point.begin" in line:
                inside = True
                continue
            if "point.end" in line:
                inside = False
                continue
            kv = _KEY_VALUE.match(line)
            if kv and not inside:
                key, value = kv.group(1), float(kv.group(2))
                if key == "mirror.y":
                    header["mirror"] = value == 1.0
                elif key == "units.len.f":
                    if value == 1000.0:
                        header["units"] = "mm"
                    elif value == 1.0:
                        header["units"] = "m"
                    else:
                        raise ProfileError(f"{path.name}: line {number}: units.len.f = "
                                           f"{value:g} (only 1000 (mm) or 1 (m) are read)")
                continue
        if not inside:
            continue
        parts = [p for p in re.split(r"[,;\s]+", line.strip()) if p]
        if not parts:
            continue
        if not (_NUMBER.match(line) or _is_float(parts[0])):
            # a header or comment line (a column title); text between points is refused
            if rows and text_line is None:
                text_line = (number, raw)
            continue
        if text_line is not None:
            bad_number, bad_raw = text_line
            raise ProfileError(f"{path.name}: line {bad_number}: expected two numbers y z "
                               f"between the points, got {bad_raw.strip()[:40]!r}")
        try:
            y, z = float(parts[0]), float(parts[1])
        except (IndexError, ValueError):
            raise ProfileError(f"{path.name}: line {number}: expected two numbers y z, got "
                               f"{raw.strip()[:40]!r}") from None
        if not (math.isfinite(y) and math.isfinite(z)):
            raise ProfileError(f"{path.name}: line {number}: expected two finite numbers y z, "
                               f"got {raw.strip()[:40]!r}")
        rows.append((y, z))
    if not rows:
        raise ProfileError(f"{path.name}: no profile points found (expected lines 'y z')")
    data = np.array(rows, dtype=float)
    return data[:, 0], data[:, 1], header


def load_profile(spec: str, *, kind: str, conventions: dict | None = None,
                 base_dir: str | Path | None = None, label: str = "",
                 key: str = "profile") -> Profile:
    """A wheel or rail profile by shipped name or file path.

    Parameters
    ----------
    spec : str
        A name of :data:`NAMED_PROFILES` or a path (relative paths: to ``base_dir``, then to
        the working directory).
    kind : str
        ``"wheel"`` or ``"rail"``: what the parameter set expects.
    conventions : dict, optional
        File conventions (keys of :data:`FORMAT_DEFAULTS`); ignored for named profiles.
    base_dir : path, optional
        Folder of the parameter file that names the profile.
    label, key : str
        Parameter file and dotted key, for the one-line error.

    Raises
    ------
    ParameterError
        ``<label>: <key>: ...`` for an unknown name, a missing file or bad points.
    """
    where = f"{label}: {key}" if label else key
    try:
        if spec in NAMED_PROFILES:
            named_kind, filename, conv = NAMED_PROFILES[spec]
            if named_kind != kind:
                raise ParameterError(f"{where}: {spec!r} is a {named_kind} profile, expected a "
                                     f"{kind} profile", file=label or None, key=key)
            if filename is None:
                return s1002_analytic_profile(name=spec)
            y, z, header = read_points(PROFILE_DIR / filename)
            options = {**FORMAT_DEFAULTS, **conv, **header}
            return _checked(profile_from_points(y, z, kind=kind, name=spec, **options),
                            options["units"])
        path = Path(spec).expanduser()
        if not path.is_absolute() and base_dir is not None and (Path(base_dir) / path).is_file():
            path = Path(base_dir) / path
        if not path.is_file():
            known = ", ".join(n for n, v in NAMED_PROFILES.items() if v[0] == kind)
            raise ParameterError(f"{where}: expected a {kind} profile name ({known}) or an "
                                 f"existing file, got {spec!r}", file=label or None, key=key)
        y, z, header = read_points(path)
        options = {**FORMAT_DEFAULTS, **{k: v for k, v in (conventions or {}).items()
                                         if v is not None}}
        if header.get("mirror"):
            y = -y   # the SIMPACK header's mirror first; profile_format.mirror on top of it
        if "units" in header:
            options["units"] = header["units"]   # the header's unit factor is authoritative
        if kind == "rail":
            options.pop("flange_back_y", None)
        else:
            options.pop("inclination", None)
        return _checked(profile_from_points(y, z, kind=kind, name=path.name, **options),
                        options["units"])
    except ProfileError as err:
        raise ParameterError(f"{where}: {err}", file=label or None, key=key) from None
    except OSError as err:
        raise ParameterError(f"{where}: cannot read {spec!r}: {err.strerror or err}",
                             file=label or None, key=key) from None


def _checked(profile: Profile, units: str) -> Profile:
    """The profile, once :func:`contact.profiles.check_profile_shape` passes."""
    y, z = profile.arrays()
    check_profile_shape(y, z, kind=profile.kind, label=profile.name, units=units,
                        flange_back_y=profile.flange_back_y if profile.kind == "wheel" else None)
    return profile


def profile_conventions(section: dict | None) -> dict:
    """The ``profile_format`` section of a resolved set as keyword options (``None``: none)."""
    if not section:
        return {}
    out = {k: section.get(k) for k in FORMAT_DEFAULTS if section.get(k) is not None}
    for k in ("origin_y", "origin_z"):
        if k in out and not math.isfinite(out[k]):
            out.pop(k)
    return out
