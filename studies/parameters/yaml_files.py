"""Reading a parameter file's YAML safely: a bounded size, no duplicate keys, YAML 1.2 numbers
(``1e7``), an alias bomb refused before it is expanded; every problem a one-line
:class:`~studies.parameters.messages.ParameterError`."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from studies.parameters.messages import ParameterError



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
