"""The schema in rows ``(dotted key, unit, doc)``, for the parameter reference page (docs/hooks.py)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from studies.parameters.messages import _expect, _join, _show
from studies.parameters.sets import _KINDS, _canonical_kind
from studies.schema import Field, ListOf, OptionalSection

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
    """Rows ``(dotted key, unit, doc)`` of the schema, for the parameter reference page (docs/hooks.py).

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
