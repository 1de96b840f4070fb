"""Tests of studies/parameters/schema_doc.py: the rows of the README's schema tables."""

from __future__ import annotations

from studies.parameters import resolve_schema_doc
from studies.schema import TRACK_SCHEMA, VEHICLE_SCHEMA, Field, ListOf, OptionalSection


def _leaf_count(schema) -> int:
    n = 0
    for node in schema.values():
        if isinstance(node, Field):
            n += 1
        elif isinstance(node, OptionalSection):
            n += 1 + _leaf_count(node.fields)
        elif isinstance(node, ListOf):
            n += 2 + sum(_leaf_count(f) for f in node.variants.values())
        else:
            n += _leaf_count(node)
    return n


def test_resolve_schema_doc_covers_every_key():
    rows = resolve_schema_doc()
    assert len(rows) == _leaf_count(VEHICLE_SCHEMA) + _leaf_count(TRACK_SCHEMA)
    table = {(key, unit): doc for key, unit, doc in rows}
    assert "[0, 0.5]" in table[("vehicle.wheelset.conicity", "-")]
    assert ("track.alignment.<i>.radius", "m") in table
    assert all(isinstance(x, str) and x for row in rows for x in row)
    assert [r[0] for r in resolve_schema_doc(kind="tracks")] == [
        r[0] for r in rows if r[0].startswith("track.")]
