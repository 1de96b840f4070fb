"""Command-line overrides: ``--set PREFIX.KEY=VALUE`` items parsed (:func:`parse_overrides`)
and applied to a file's raw data before validation (:func:`_apply_overrides`)."""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from typing import Any

from studies.parameters.messages import (ParameterError, _expect, _show, _suggest,
                                         _variant_hint)
from studies.parameters.yaml_files import MAX_FILE_BYTES, _parse_yaml
from studies.schema import Field, ListOf, OptionalSection

#: Prefixes of a ``--set`` item and the schema each one addresses.
OVERRIDE_PREFIXES: tuple[str, ...] = ("vehicle", "track")
_EXAMPLE_KEYS = {"vehicle": "wheelset.conicity", "track": "contact.friction_coefficient"}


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
