"""The one validating loader of the vehicle and track parameter sets.

A parameter set is a YAML file in ``studies/data/vehicles/`` or ``studies/data/tracks/``
(or any other path). :func:`load_vehicle` and :func:`load_track` read one, apply command-line
style overrides, validate every key against :mod:`studies.schema` and return a plain,
JSON-serialisable nested ``dict`` with every default filled in. Every problem is reported as a
:class:`ParameterError` whose message is one line naming the file, the dotted key and what was
expected, e.g.::

    uz_highspeed_2axle.yaml: wheelset.conicity: expected a number in [0, 0.5] [-], got 'abc'

This module is physics-free: it knows types, units and ranges, not what the numbers do.

Resolved values
---------------
- ``number``: Python ``float`` (in a file ``1.0e7`` and ``1e7``, which YAML 1.1 reads as strings
  without an exponent sign or a dot, are read as numbers, and a quoted ``'1.0'`` is a string and
  refused; override values, e.g. ``--set`` text, may be numbers as text; booleans are not numbers;
  ``inf`` and ``nan`` are rejected); ``integer``: Python ``int``.
- ``vector3``: list of 3 floats; ``table``: list of ``[x, y]`` float pairs; ``strings``: list.
- An absent :class:`~studies.schema.OptionalSection` (or one set to ``null``) is ``None``.
- An absent :class:`~studies.schema.ListOf` is ``[]``; each item keeps its ``type`` and gets
  its variant's defaults.
- The sections of the *other* vehicle layout (``LAYOUT_SECTIONS``) are ``None``.
- The top-level key ``file`` holds the resolved path of the file read. A ``file`` key found in
  an input file is ignored, so that a resolved set written back to YAML loads again.
"""

from __future__ import annotations

import copy
import difflib
import math
import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from studies.schema import (LAYOUT_SECTIONS, RUN_OPTIONS, TRACK_RULES, TRACK_SCHEMA,
                            VEHICLE_RULES, VEHICLE_SCHEMA, Field, ListOf, OptionalSection)

__all__ = [
    "DATA_DIR",
    "ParameterError",
    "available_sets",
    "check_run_options",
    "load_track",
    "load_vehicle",
    "parse_overrides",
    "resolve_schema_doc",
]

#: Directory of the shipped parameter sets (``vehicles/`` and ``tracks/``).
DATA_DIR: Path = Path(__file__).resolve().parent / "data"

#: Prefixes of a ``--set`` item and the schema each one addresses.
OVERRIDE_PREFIXES: tuple[str, ...] = ("vehicle", "track")
_EXAMPLE_KEYS = {"vehicle": "wheelset.conicity", "track": "contact.friction_coefficient"}

_KINDS = {
    "vehicles": ("vehicle", VEHICLE_SCHEMA),
    "tracks": ("track", TRACK_SCHEMA),
}
_KIND_ALIASES = {"vehicles": "vehicles", "vehicle": "vehicles", "tracks": "tracks",
                 "track": "tracks"}
_YAML_SUFFIXES = (".yaml", ".yml")
_MIN_TABLE_POINTS = 2


class ParameterError(ValueError):
    """A parameter file, key or override is invalid.

    The message is always a single line that names the file (when there is one), the dotted
    key and the expected type, unit or range.

    Parameters
    ----------
    message : str
        The one-line message (any line breaks are replaced by spaces).
    file : str, optional
        Label of the file concerned (its name for a shipped set, the path given otherwise).
    key : str, optional
        Dotted path of the key concerned, e.g. ``"wheelset.conicity"`` or
        ``"alignment.2.radius"``.
    """

    def __init__(self, message: str, *, file: str | None = None, key: str | None = None) -> None:
        message = " ".join(str(message).split())
        super().__init__(message)
        self.file = file
        self.key = key


# --------------------------------------------------------------------------------------------
# formatting helpers


def _fmt_num(x: float) -> str:
    """Compact, exact-enough rendering of a bound: 0, 0.5, 1e6, 1e-06 -> 1e-6."""
    x = float(x)
    if x == int(x) and abs(x) < 1.0e5:
        return str(int(x))
    text = f"{x:g}"
    if "e" in text:
        mant, exp = text.split("e")
        text = f"{mant}e{int(exp)}"
    return text


_SHOW_LIMIT = 60


def _render(value: Any, budget: int) -> str:
    """Render ``value`` in about ``budget`` characters or less, never building the whole repr.

    Containers stop after the items that fit (``...``): a value made of shared references
    (a YAML alias bomb) costs no more than its first ``budget`` characters, and an integer of
    thousands of digits is described by its size (its repr would be slow, or refused).
    """
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        if value.bit_length() > 200:
            return f"an integer of about {int(value.bit_length() * 0.30103) + 1} digits"
        return repr(value)
    if isinstance(value, str):
        return repr(value[:budget + 3])
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, Mapping):
        opened, closed = "{", "}"
        items: Any = iter(value.items())
    elif isinstance(value, (list, tuple, set, frozenset)):
        opened, closed = ("[", "]") if isinstance(value, list) else ("(", ")")
        items = iter(value)
    else:
        return f"<{type(value).__name__}>"
    parts: list[str] = []
    used = 2
    for item in items:
        if used > budget:
            parts.append("...")
            break
        if isinstance(value, Mapping):
            key, val = item
            text = _render(key, budget - used) + ": " + _render(val, budget - used)
        else:
            text = _render(item, budget - used)
        parts.append(text)
        used += len(text) + 2
    return opened + ", ".join(parts) + closed


def _show(value: Any) -> str:
    """Render an offending value for a message: YAML-like, one line, at most 60 characters."""
    text = " ".join(_render(value, _SHOW_LIMIT).split())
    return text if len(text) <= _SHOW_LIMIT else text[:_SHOW_LIMIT - 3] + "..."


def _range_text(f: Field) -> str:
    low, high = f.low, f.high
    if f.positive and low is None:
        low = 0.0
    if low is not None and high is not None:
        return f" in {'(' if f.positive else '['}{_fmt_num(low)}, {_fmt_num(high)}]"
    if low is not None:
        return f" {'>' if f.positive else '>='} {_fmt_num(low)}"
    if high is not None:
        return f" <= {_fmt_num(high)}"
    return ""


def _expect(node: Any, *, unit: bool = True) -> str:
    """What a schema node expects, in words (used in error messages and the README doc)."""
    if isinstance(node, Field):
        u = f" [{node.unit}]" if unit else ""
        rng = _range_text(node)
        kind = node.kind
        if kind == "number":
            return f"a number{rng}{u}"
        if kind == "integer":
            return f"an integer{rng}{u}"
        if kind == "vector3":
            return f"a list of 3 numbers, each{rng}{u}"
        if kind == "table":
            return (f"a list of at least {_MIN_TABLE_POINTS} [x, y] number pairs with increasing x"
                    f"{', y' + rng if rng else ''}{u}")
        if kind == "string":
            return "a non-empty string"
        if kind == "strings":
            return "a list of strings"
        if kind == "bool":
            return "true or false"
        if kind == "choice":
            return "one of " + ", ".join(repr(c) for c in node.choices)
        raise AssertionError(f"unknown schema kind {kind!r}")
    if isinstance(node, OptionalSection):
        return "an optional section with keys " + ", ".join(node.fields)
    if isinstance(node, ListOf):
        return "a list of items of type " + ", ".join(repr(t) for t in node.variants)
    if isinstance(node, dict):
        return "a section with keys " + ", ".join(node)
    raise AssertionError(f"unknown schema node {node!r}")


def _join(path: str, key: Any) -> str:
    return f"{path}.{key}" if path else str(key)


def _leaf_paths(schema: Mapping[str, Any], prefix: str = "") -> list[str]:
    """Every dotted key of a schema (list items as ``name.<i>.key``), for suggestions."""
    out: list[str] = []
    for key, node in schema.items():
        path = _join(prefix, key)
        out.append(path)
        if isinstance(node, dict):
            out += _leaf_paths(node, path)
        elif isinstance(node, OptionalSection):
            out += _leaf_paths(node.fields, path)
        elif isinstance(node, ListOf):
            for fields in node.variants.values():
                out += _leaf_paths({"type": None, **fields}, path + ".<i>")
    return out


def _suggest(word: str, candidates: Sequence[str], schema: Mapping[str, Any] | None = None,
             prefix: str = "") -> str:
    """`` (did you mean 'x'?)`` or `` (known: a, b)``, for an unknown key ``word``."""
    # a truncated key first: 'friction' -> 'friction_coefficient' (not 'falling_friction')
    close = [c for c in candidates if c.startswith(word)][:1] if len(word) >= 3 else []
    if not close:
        close = difflib.get_close_matches(word, list(candidates), n=1, cutoff=0.6)
    if not close and len(word) >= 3:
        close = [c for c in candidates if word.startswith(c)][:1]
    if close:
        return f" (did you mean {close[0]!r}?)"
    if schema is not None:
        # maybe the key exists elsewhere in the schema: suggest its full dotted path
        here = _join(prefix, word)
        paths = [p for p in _leaf_paths(schema) if p != here]
        elsewhere = [p for p in paths if p.rsplit(".", 1)[-1] == word]
        if not elsewhere:
            last: dict[str, str] = {}
            for p in paths:
                last.setdefault(p.rsplit(".", 1)[-1], p)
            near = difflib.get_close_matches(word, list(last), n=1, cutoff=0.75)
            elsewhere = [last[near[0]]] if near else []
        if elsewhere:
            return f" (did you mean {elsewhere[0]!r}?)"
    return " (known: " + ", ".join(candidates) + ")"


def _variant_hint(word: str, variants: Mapping[str, Mapping[str, Any]], kind: str) -> str | None:
    """For a key of another variant of a list item: `` (a 'straight' item has keys ...)``."""
    if any(word in fields for other, fields in variants.items() if other != kind):
        keys = ", ".join(["type", *variants[kind]])
        return f" (an item of type {kind!r} has keys {keys})"
    return None


# --------------------------------------------------------------------------------------------
# validation of values


class _Validator:
    """Validate raw data of one file against a schema; raise the first problem found."""

    def __init__(self, label: str, schema: Mapping[str, Any], *, layouts: bool,
                 text_keys: Sequence[str] | None = None) -> None:
        self.label = label
        self.schema = schema
        self.layouts = layouts
        # dotted keys under which a number may be given as text (overrides); None: everywhere
        self.text_keys = None if text_keys is None else tuple(text_keys)

    def text_allowed(self, key: str) -> bool:
        """Whether a number may be written as text at ``key`` (a value from an override)."""
        if self.text_keys is None:
            return True
        return any(key == k or key.startswith(k + ".") for k in self.text_keys)

    def refuse_text(self, value: Any, key: str, node: Field) -> None:
        """Number text from a file where a number belongs: ``got the string '1.0'`` (other
        text is refused as any wrong value)."""
        if (isinstance(value, str) and self._as_float(value) is not None
                and not self.text_allowed(key)):
            raise self.error(key, f"{key}: expected {_expect(node)}, got the string "
                                  f"{_show(value)} (a quoted value in YAML is text)")

    def error(self, key: str, text: str) -> ParameterError:
        return ParameterError(f"{self.label}: {text}", file=self.label, key=key or None)

    def bad(self, key: str, node: Any, value: Any) -> ParameterError:
        return self.error(key, f"{key}: expected {_expect(node)}, got {_show(value)}")

    # scalars ----------------------------------------------------------------------------

    @staticmethod
    def _as_float(value: Any) -> float | None:
        if isinstance(value, bool):
            return None
        if isinstance(value, (int, float)):
            try:
                v = float(value)
            except OverflowError:  # an integer literal beyond 1.8e308
                return None
        elif isinstance(value, str):
            try:
                v = float(value.strip())
            except (ValueError, OverflowError):
                return None
        else:
            return None
        return v if math.isfinite(v) else None

    def number(self, value: Any, f: Field, key: str, *, show_as: Field | None = None) -> float:
        shown = show_as or f
        self.refuse_text(value, key, shown)
        v = self._as_float(value)
        if v is None:
            raise self.bad(key, shown, value)
        low = f.low if f.low is not None else (0.0 if f.positive else None)
        if low is not None and (v < low or (f.positive and v <= low)):
            raise self.bad(key, shown, value)
        if f.high is not None and v > f.high:
            raise self.bad(key, shown, value)
        return v

    def integer(self, value: Any, f: Field, key: str) -> int:
        self.refuse_text(value, key, f)
        v = self._as_float(value)
        if v is None or v != int(v):
            raise self.bad(key, f, value)
        number = Field("number", f.unit, f.low, f.high, positive=f.positive)
        self.number(v, number, key, show_as=f)
        return int(v)

    def field(self, value: Any, f: Field, key: str) -> Any:
        kind = f.kind
        if kind == "number":
            return self.number(value, f, key)
        if kind == "integer":
            return self.integer(value, f, key)
        if kind == "string":
            if not isinstance(value, str) or not value.strip():
                raise self.bad(key, f, value)
            return value
        if kind == "bool":
            if not isinstance(value, bool):
                raise self.bad(key, f, value)
            return value
        if kind == "choice":
            if not isinstance(value, str) or value not in f.choices:
                hint = ""
                if isinstance(value, str):
                    close = difflib.get_close_matches(value, list(f.choices), n=1, cutoff=0.6)
                    hint = f" (did you mean {close[0]!r}?)" if close else ""
                elif isinstance(value, bool):
                    hint = (" (YAML reads off/no/false as a boolean"
                            + ("; use 'none'" if "none" in f.choices else "") + ")")
                raise self.error(key, f"{key}: expected {_expect(f)}, got {_show(value)}{hint}")
            return value
        if kind == "strings":
            if not isinstance(value, list) or not all(isinstance(s, str) for s in value):
                raise self.bad(key, f, value)
            return list(value)
        if kind == "vector3":
            if not isinstance(value, (list, tuple)) or len(value) != 3:
                raise self.bad(key, f, value)
            component = Field("number", f.unit, f.low, f.high, positive=f.positive)
            return [self.number(v, component, _join(key, i)) for i, v in enumerate(value)]
        if kind == "table":
            return self.table(value, f, key)
        raise AssertionError(f"unknown schema kind {kind!r} at {key}")

    def table(self, value: Any, f: Field, key: str) -> list[list[float]]:
        if not isinstance(value, (list, tuple)) or len(value) < _MIN_TABLE_POINTS:
            raise self.bad(key, f, value)
        y_field = Field("number", f.unit, f.low, f.high, positive=f.positive)
        out: list[list[float]] = []
        for i, pair in enumerate(value):
            pkey = _join(key, i)
            if not isinstance(pair, (list, tuple)) or len(pair) != 2:
                raise self.error(pkey, f"{pkey}: expected an [x, y] pair of numbers "
                                       f"[{f.unit}], got {_show(pair)}")
            self.refuse_text(pair[0], _join(pkey, 0), Field("number", f.unit))
            x = self._as_float(pair[0])
            if x is None:
                raise self.error(pkey, f"{pkey}: expected an [x, y] pair of numbers "
                                       f"[{f.unit}], got {_show(pair)}")
            y = self.number(pair[1], y_field, _join(pkey, 1))
            if out and not x > out[-1][0]:
                raise self.error(pkey, f"{pkey}: x must increase along the table "
                                       f"({_fmt_num(x)} after {_fmt_num(out[-1][0])})")
            out.append([x, y])
        return out

    # containers -------------------------------------------------------------------------

    def node(self, node: Any, present: bool, value: Any, key: str) -> Any:
        """Resolve one schema node; ``present`` tells whether the key was given."""
        if isinstance(node, Field):
            if not present or (value is None and not node.required):
                if node.required:
                    raise self.error(key, f"missing key {key!r} ({_expect(node)})")
                return copy.deepcopy(list(node.default) if isinstance(node.default, tuple)
                                     else node.default)
            return self.field(value, node, key)
        if isinstance(node, OptionalSection):
            if not present or value is None:
                return None
            return self.section(node.fields, value, key)
        if isinstance(node, ListOf):
            if not present or value is None:
                if node.required:
                    raise self.error(key, f"missing key {key!r} ({_expect(node)})")
                return [copy.deepcopy(item) for item in node.default]
            return self.list_of(node, value, key)
        if isinstance(node, dict):
            if not present:
                raise self.error(key, f"missing key {key!r} ({_expect(node)})")
            return self.section(node, value, key)
        raise AssertionError(f"unknown schema node at {key}")

    def check_unknown(self, fields: Mapping[str, Any], value: Mapping[Any, Any],
                      path: str, *, extra: Sequence[str] = (),
                      variant: tuple[ListOf, str] | None = None) -> None:
        for k in value:
            if k not in fields and k not in extra:
                name = str(k)
                if len(name) > _SHOW_LIMIT:  # a key of a megabyte is not repeated in full
                    name = name[:_SHOW_LIMIT - 3] + "..."
                hint = _variant_hint(name, variant[0].variants, variant[1]) if variant else None
                raise self.error(_join(path, name), f"unknown key {_join(path, name)!r}"
                                 + (hint or _suggest(name, [*extra, *fields], self.schema,
                                                     path)))

    def section(self, fields: Mapping[str, Any], value: Any, path: str,
                *, extra: Sequence[str] = (),
                variant: tuple[ListOf, str] | None = None) -> dict[str, Any]:
        if not isinstance(value, Mapping):
            where = f"{path}: " if path else ""
            raise self.error(path, f"{where}expected {_expect(dict(fields))}, got {_show(value)}")
        self.check_unknown(fields, value, path, extra=extra, variant=variant)
        out = {k: self.node(n, k in value, value.get(k), _join(path, k))
               for k, n in fields.items()}
        self.cross_check(fields, out, path)
        return out

    def list_of(self, node: ListOf, value: Any, key: str) -> list[dict[str, Any]]:
        if not isinstance(value, (list, tuple)):
            raise self.bad(key, node, value)
        type_field = Field("choice", choices=tuple(node.variants))
        out = []
        for i, item in enumerate(value):
            ikey = _join(key, i)
            if not isinstance(item, Mapping):
                raise self.error(ikey, f"{ikey}: expected a mapping with a 'type' key ("
                                 + _expect(type_field) + f"), got {_show(item)}")
            if "type" not in item:
                raise self.error(_join(ikey, "type"), f"missing key {_join(ikey, 'type')!r} "
                                 f"({_expect(type_field)})")
            kind = self.field(item["type"], type_field, _join(ikey, "type"))
            resolved = self.section(node.variants[kind], item, ikey, extra=("type",),
                                    variant=(node, kind))
            out.append({"type": kind, **resolved})
        return out

    def cross_check(self, fields: Mapping[str, Any], out: dict[str, Any], path: str) -> None:
        """Checks across the keys of one section: a stop's table begins beyond its clearance."""
        clearance = out.get("clearance") if "clearance" in fields else None
        if clearance is None:
            return
        for k, f in fields.items():
            if isinstance(f, Field) and f.kind == "table" and out.get(k):
                x0 = out[k][0][0]
                if not x0 > clearance:
                    tkey = _join(_join(path, k), 0)
                    raise self.error(tkey, f"{tkey}: deflection {_fmt_num(x0)} m must exceed "
                                     f"the clearance {_join(path, 'clearance')} = "
                                     f"{_fmt_num(clearance)} m")

    # top level --------------------------------------------------------------------------

    def top(self, data: Any) -> dict[str, Any]:
        if not isinstance(data, Mapping):
            raise self.error("", f"expected a mapping of keys at the top level, got "
                                 f"{'an empty file' if data is None else _show(data)}")
        data = {k: v for k, v in data.items() if k != "file"}
        if not self.layouts:
            return self.section(self.schema, data, "")
        self.check_unknown(self.schema, data, "")
        layout = self.node(self.schema["layout"], "layout" in data, data.get("layout"), "layout")
        wanted = LAYOUT_SECTIONS[layout]
        controlled = {s for names in LAYOUT_SECTIONS.values() for s in names}
        for name in self.schema:
            if name in controlled and name not in wanted and data.get(name) is not None:
                raise self.error(name, f"key {name!r} is not allowed with layout {layout!r} "
                                 f"(that layout uses {', '.join(wanted)})")
        out: dict[str, Any] = {}
        for name, node in self.schema.items():
            if name == "layout":
                out[name] = layout
            elif name in controlled and name not in wanted:
                out[name] = None
            else:
                out[name] = self.node(node, name in data, data.get(name), name)
        return out


# --------------------------------------------------------------------------------------------
# overrides


def _item_fields(node: ListOf, item: Any) -> dict[str, Any]:
    """Schema keys of one list item: its variant's (or all variants' if its type is unknown)."""
    type_field = Field("choice", choices=tuple(node.variants))
    kind = item.get("type") if isinstance(item, Mapping) else None
    if isinstance(kind, str) and kind in node.variants:
        return {"type": type_field, **node.variants[kind]}
    merged: dict[str, Any] = {"type": type_field}
    for fields in node.variants.values():
        merged.update(fields)
    return merged


def _apply_overrides(data: dict[str, Any], overrides: Mapping[str, Any], *, label: str,
                     prefix: str, schema: Mapping[str, Any]) -> dict[str, Any]:
    """Return a copy of raw ``data`` with the dotted-key ``overrides`` applied."""
    data = copy.deepcopy(data)
    for dotted, value in overrides.items():
        if not isinstance(dotted, str) or not dotted.strip():
            raise ParameterError(f"{label}: --set {prefix}.{dotted}: expected a dotted key",
                                 file=label, key=str(dotted))
        dotted = dotted.strip()
        where = f"{label}: --set {prefix}.{dotted}"
        parts = dotted.split(".")

        def fail(text: str, _key: str = dotted, _where: str = where) -> ParameterError:
            return ParameterError(f"{_where}: {text}", file=label, key=_key)

        node: Any = dict(schema)
        cur: Any = data
        done: list[str] = []
        variant: tuple[ListOf, str] | None = None  # set while inside a list item
        for i, part in enumerate(parts):
            last = i == len(parts) - 1
            path = ".".join(done + [part])
            if isinstance(node, (dict, OptionalSection)):
                fields = node.fields if isinstance(node, OptionalSection) else node
                if part not in fields:
                    hint = _variant_hint(part, variant[0].variants, variant[1]) if variant else None
                    raise fail(f"unknown key {path!r}"
                               + (hint or _suggest(part, list(fields), schema, ".".join(done))),
                               path)
                variant = None
                child = fields[part]
                if not isinstance(cur, dict):
                    raise fail(f"{'.'.join(done)!r} is not a mapping in the file, got "
                               f"{_show(cur)}", path)
                if last:
                    cur[part] = copy.deepcopy(value)
                    break
                if cur.get(part) is None:
                    if isinstance(child, (dict, OptionalSection)):
                        cur[part] = {}
                    elif isinstance(child, ListOf):
                        raise fail(f"list {path!r} is empty or absent, so item "
                                   f"{parts[i + 1]!r} does not exist", path)
                    else:
                        raise fail(f"{path!r} is {_expect(child)}; it has no key "
                                   f"{parts[i + 1]!r}", path)
                node, cur = child, cur[part]
            elif isinstance(node, (ListOf, Field)):
                if isinstance(node, Field) and node.kind not in ("vector3", "table", "strings"):
                    raise fail(f"{'.'.join(done)!r} is {_expect(node)}; it has no key "
                               f"{part!r}", path)
                try:
                    index = int(part)
                except ValueError:
                    raise fail(f"{'.'.join(done)!r} is a list: expected an integer index, got "
                               f"{part!r}", path) from None
                if not isinstance(cur, list) or not 0 <= index < len(cur):
                    n = len(cur) if isinstance(cur, list) else 0
                    raise fail(f"index {index} out of range: {'.'.join(done)!r} has {n} "
                               f"item{'s' if n != 1 else ''}", path)
                if last:
                    cur[index] = copy.deepcopy(value)
                    break
                if isinstance(node, ListOf):
                    item = cur[index]
                    kind = item.get("type") if isinstance(item, Mapping) else None
                    variant = ((node, kind) if isinstance(kind, str) and kind in node.variants
                               else None)
                    node = _item_fields(node, item)
                cur = cur[index]
            else:  # pragma: no cover - schema nodes are exhausted above
                raise AssertionError(node)
            done.append(part)
    return data


def parse_overrides(items: Sequence[str]) -> dict[str, dict[str, Any]]:
    """Turn ``--set`` items into override mappings for :func:`load_vehicle` / :func:`load_track`.

    Parameters
    ----------
    items : sequence of str
        Items ``PREFIX.KEY=VALUE`` with ``PREFIX`` ``vehicle`` or ``track``, ``KEY`` a dotted
        key of the schema (list items by integer index, e.g. ``alignment.2.radius``) and
        ``VALUE`` parsed with :func:`yaml.safe_load` (``0.1``, ``1e7``, ``[1, 2, 3]``, ``null``).

    Returns
    -------
    dict
        ``{"vehicle": {dotted_key: value, ...}, "track": {...}}``; both keys are always present.
        A key given twice keeps the last value.

    Raises
    ------
    ParameterError
        An item without ``=``, with another prefix, without a key, or with a value that is not
        valid YAML.

    Examples
    --------
    >>> parse_overrides(["vehicle.wheelset.conicity=0.1", "track.alignment.2.radius=650"])
    {'vehicle': {'wheelset.conicity': 0.1}, 'track': {'alignment.2.radius': 650}}
    """
    out: dict[str, dict[str, Any]] = {p: {} for p in OVERRIDE_PREFIXES}
    allowed = " or ".join(repr(p) for p in OVERRIDE_PREFIXES)
    if isinstance(items, str):
        items = [items]
    for item in items:
        if not isinstance(item, str):
            raise ParameterError(f"--set {_show(item)}: expected a string PREFIX.KEY=VALUE "
                                 f"with PREFIX {allowed}")
        if "=" not in item:
            raise ParameterError(f"--set {_show(item)}: missing '=' (expected PREFIX.KEY=VALUE "
                                 f"with PREFIX {allowed})", key=item.strip())
        key, _, text = item.partition("=")
        key = key.strip()
        prefix, _, rest = key.partition(".")
        if prefix not in OVERRIDE_PREFIXES:
            raise ParameterError(f"--set {_show(item)}: prefix must be {allowed}, got "
                                 f"{prefix!r}", key=key)
        if not rest or any(not p.strip() for p in rest.split(".")):
            example = _EXAMPLE_KEYS[prefix]
            raise ParameterError(f"--set {_show(item)}: expected a dotted key after "
                                 f"{prefix!r}, e.g. {prefix}.{example}=...", key=key)
        if len(text) > MAX_FILE_BYTES:
            raise ParameterError(f"--set {key}=...: the value is longer than {MAX_FILE_BYTES} "
                                 "characters", key=key)
        try:
            value = _parse_yaml(text, "") if text.strip() else None
        except ParameterError as exc:
            raise ParameterError(f"--set {_show(item)}: the value is not valid YAML ({exc})",
                                 key=key) from None
        out[prefix][rest] = value
    return out


# --------------------------------------------------------------------------------------------
# files


class _UniqueKeyLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # libyaml: 10x faster
    """SafeLoader that refuses duplicate keys in a mapping (PyYAML silently keeps the last)."""


def _construct_unique_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode,
                              deep: bool = False) -> dict[Any, Any]:
    seen: set[Any] = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            duplicate = key in seen
        except TypeError:
            continue
        if duplicate:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}", key_node.start_mark)
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG,
                                 _construct_unique_mapping)


class _FileLoader(_UniqueKeyLoader):
    """The loader of parameter files: YAML 1.1 reads 1e7 and 1.0e7 (an exponent without a
    sign, or no dot) as strings; YAML 1.2 and every user read them as numbers, and so does
    this loader, so that a string where a number belongs is a quoted value (refused). The
    ``--set`` values keep PyYAML's reading (their text is accepted as a number)."""


_FileLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."))


#: Largest parameter file read [bytes] (the shipped sets are below 20 kB).
MAX_FILE_BYTES = 1_000_000
#: Largest number of values a document may expand to, aliases counted at every use (the
#: shipped sets have a few hundred): a YAML alias bomb is refused before it is built.
MAX_DOCUMENT_NODES = 100_000


def _expanded_size(node: yaml.Node, memo: dict[int, int]) -> int:
    """Number of nodes of ``node`` with every alias expanded, computed without expanding."""
    key = id(node)
    if key in memo:
        return memo[key]
    memo[key] = MAX_DOCUMENT_NODES + 1  # a node that contains itself expands without end
    total = 1
    if isinstance(node, yaml.SequenceNode):
        for child in node.value:
            total += _expanded_size(child, memo)
            if total > MAX_DOCUMENT_NODES:
                break
    elif isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            total += _expanded_size(key_node, memo) + _expanded_size(value_node, memo)
            if total > MAX_DOCUMENT_NODES:
                break
    memo[key] = total
    return total


def _parse_yaml(text: str, label: str, loader_class: type = _UniqueKeyLoader) -> Any:
    """Parse one YAML document with bounded size; any problem is a one-line ParameterError."""
    where_file = f"{label}: " if label else ""
    loader = None
    try:
        loader = loader_class(text)
        node = loader.get_single_node()
        if node is None:
            return None
        if _expanded_size(node, {}) > MAX_DOCUMENT_NODES:
            raise ParameterError(f"{where_file}the document expands to more than "
                                 f"{MAX_DOCUMENT_NODES} values (nested aliases?); a parameter "
                                 "set has a few hundred", file=label or None)
        return loader.construct_document(node)
    except ParameterError:
        raise
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        problem = getattr(exc, "problem", None) or getattr(exc, "context", None) or str(exc)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ParameterError(f"{where_file}YAML syntax error{where}: {problem}",
                             file=label or None) from None
    except RecursionError:
        raise ParameterError(f"{where_file}the document is nested too deeply",
                             file=label or None) from None
    except ValueError as exc:  # an integer literal of more than 4300 digits (Python's limit)
        text = " ".join(str(exc).split())
        if "digits" in text:
            text = "an integer literal with more than 4300 digits"
        raise ParameterError(f"{where_file}invalid value: {text[:120]}",
                             file=label or None) from None
    finally:
        if loader is not None:
            loader.dispose()


def read_yaml_file(path: Path, label: str, *, what: str = "a parameter set") -> Any:
    """The YAML data of a file (``what`` it should hold, for the messages); a file that
    cannot be read, is larger than :data:`MAX_FILE_BYTES`, is not UTF-8 text or not YAML is
    a one-line :class:`ParameterError` naming it (``label``)."""
    try:
        with open(path, "rb") as handle:
            raw = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise ParameterError(f"{label}: cannot read the file ({exc.strerror or exc})",
                             file=label) from None
    if len(raw) > MAX_FILE_BYTES:
        raise ParameterError(f"{label}: the file is larger than {MAX_FILE_BYTES} bytes; "
                             f"{what} has a few kB", file=label)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ParameterError(f"{label}: not a UTF-8 text file ({exc.reason} at byte "
                             f"{exc.start}); {what} is YAML text", file=label) from None
    return _parse_yaml(text, label, _FileLoader)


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


# --------------------------------------------------------------------------------------------
# documentation


def _doc_rows(schema: Mapping[str, Any], prefix: str,
              label: str = "") -> list[tuple[str, str, str]]:
    rows: list[tuple[str, str, str]] = []
    for key, node in schema.items():
        path = _join(prefix, key)
        tag = f"({label}) " if label else ""
        if isinstance(node, Field):
            extra = _expect(node, unit=False)
            if not node.required:
                default = list(node.default) if isinstance(node.default, tuple) else node.default
                extra += f"; optional, default {_show(default)}"
            doc = f"{tag}{node.doc}; {extra}" if node.doc else f"{tag}{extra}"
            rows.append((path, node.unit, doc))
        elif isinstance(node, OptionalSection):
            rows.append((path, "-", f"{tag}{node.doc}; optional section (absent: none)"))
            rows += _doc_rows(node.fields, path, label)
        elif isinstance(node, ListOf):
            kinds = ", ".join(repr(t) for t in node.variants)
            rows.append((path, "-", f"{tag}{node.doc}; list of items with 'type' one of {kinds}"
                         + ("" if node.required else "; optional, default []")))
            rows.append((f"{path}.<i>.type", "-", f"{tag}kind of the item; one of {kinds}"))
            for kind, fields in node.variants.items():
                rows += _doc_rows(fields, f"{path}.<i>", kind)
        elif isinstance(node, dict):
            rows += _doc_rows(node, path, label)
    return rows


def resolve_schema_doc(*, kind: str | None = None) -> list[tuple[str, str, str]]:
    """Rows ``(dotted key, unit, doc)`` of the schema, for the README's tables.

    Parameters
    ----------
    kind : str, optional
        ``"vehicles"`` or ``"tracks"`` for one schema; both when omitted.

    Returns
    -------
    list of tuple of str
        Keys carry the ``--set`` prefix (``vehicle.wheelset.conicity``); items of a list are
        written ``track.alignment.<i>.radius`` and their doc starts with ``(curve)``. The doc
        ends with the admissible range, and for optional keys their default.
    """
    kinds = ["vehicles", "tracks"] if kind is None else [_canonical_kind(kind)]
    rows: list[tuple[str, str, str]] = []
    for k in kinds:
        prefix, schema = _KINDS[k]
        rows += _doc_rows(schema, prefix)
    return rows
