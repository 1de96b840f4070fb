"""The messages of the parameter loader: :class:`ParameterError` and the helpers that word a
problem in one line (a bound as ``1e-6``, an offending value in at most 60 characters, what a
schema node expects, a "did you mean" suggestion for an unknown key)."""

from __future__ import annotations

import difflib
from collections.abc import Mapping, Sequence
from typing import Any

from studies.schema import Field, ListOf, OptionalSection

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


def range_words(low: float | None, high: float | None, positive: bool) -> str:
    """A range in words for a message: `` in (0, 1]``, `` >= 2``, `` <= 5`` or nothing
    (``positive``: the lower bound, 0 when none is given, is excluded)."""
    if positive and low is None:
        low = 0.0
    if low is not None and high is not None:
        return f" in {'(' if positive else '['}{_fmt_num(low)}, {_fmt_num(high)}]"
    if low is not None:
        return f" {'>' if positive else '>='} {_fmt_num(low)}"
    if high is not None:
        return f" <= {_fmt_num(high)}"
    return ""


def _range_text(f: Field) -> str:
    return range_words(f.low, f.high, f.positive)


def _expect(node: Any, *, unit: bool = True) -> str:
    """What a schema node expects, in words (used in error messages and the parameter reference)."""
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
