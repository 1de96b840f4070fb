"""A traced float function of :mod:`contact.compiled` evaluated on whole arrays of inputs.

The post-processing of a run evaluates a contact law with its details at every sample
(``vehicle_models.run.recording``): thousands of rows of the same straight-line float function.
Called row by row in Python that costs 50-90 us a row; compiled to machine code it costs a
compile of several seconds per parameter set. Here the traced source is rewritten once into
the same statements on numpy arrays, one array element per row, and run over blocks of
:data:`BLOCK_ROWS` rows: a few microseconds per statement and block, no compiler.

The rewriting (:func:`vectorise_source`) keeps every statement and its operands and changes
only what does not carry over from floats to arrays:

- a conditional expression ``a if c else b`` (the traced ``min`` / ``max``) becomes
  ``where(c, a, b)``;
- an ``if c: ... else: ...`` block (the traced ``select`` / ``if_loaded``) runs both branches on
  every row and keeps, per row and per name assigned in both, the value of the branch ``c``
  chooses (every assignment gets a name of its own first, so the branches cannot overwrite
  each other). The branch not chosen may compute a NaN or an infinity on a row (a square root
  of a negative number, a division by zero); floating-point warnings are off while the block
  runs, and the value is discarded;
- ``_m.<f>`` (:mod:`math`) becomes the numpy function of the same name (``atan``:
  ``arctan``).

Values: the arithmetic (``+ - * /``, ``sqrt``, comparisons) is IEEE-exact in both, so most
columns are the row-by-row floats bit for bit; numpy's ``sin``, ``cos``, ``exp`` and ``hypot``
may round the last bit differently from :mod:`math` (measured on a 12 s run of the reference
case: 117 of its 138 columns bit for bit, the others within 1.5e-15 of the column's largest
value; ``tests/contact/test_vectorised.py``, ``tests/vehicle_models/test_recording.py``). The
result depends on the inputs only, not on the block size (each row is computed alone) nor on
what ran before.
"""

from __future__ import annotations

import ast
import functools
from typing import Callable

import numpy as np

#: Rows per block of :func:`row_function` (bounds the memory of the temporaries: one array of
#: this many floats per statement of the function, 32 kB each).
BLOCK_ROWS = 4096

#: :mod:`math` functions of traced sources and their numpy equivalents.
_NUMPY_NAMES = {"sqrt": "sqrt", "atan": "arctan", "exp": "exp", "cos": "cos", "sin": "sin",
                "tanh": "tanh", "hypot": "hypot", "log": "log", "atan2": "arctan2"}


class _Expressions(ast.NodeTransformer):
    """Rewrites one expression: names through ``names``, ``a if c else b`` to ``where``,
    ``_m.f`` to numpy's ``f``."""

    def __init__(self, names: dict) -> None:
        self.names = names

    def visit_Name(self, node: ast.Name) -> ast.AST:  # noqa: N802 (ast visitor name)
        return ast.Name(id=self.names.get(node.id, node.id), ctx=ast.Load())

    def visit_IfExp(self, node: ast.IfExp) -> ast.AST:  # noqa: N802
        return _call("where", [self.visit(node.test), self.visit(node.body),
                               self.visit(node.orelse)])

    def visit_Attribute(self, node: ast.Attribute) -> ast.AST:  # noqa: N802
        if isinstance(node.value, ast.Name) and node.value.id == "_m":
            if node.attr not in _NUMPY_NAMES:
                raise ValueError(f"vectorise_source: no numpy equivalent of math.{node.attr}")
            return ast.Attribute(value=ast.Name(id="_np", ctx=ast.Load()),
                                 attr=_NUMPY_NAMES[node.attr], ctx=ast.Load())
        return self.generic_visit(node)

    def visit_Compare(self, node: ast.Compare) -> ast.AST:  # noqa: N802
        if len(node.ops) != 1:
            raise ValueError("vectorise_source: a chained comparison does not carry over to "
                             "arrays")
        return self.generic_visit(node)

    def visit_BoolOp(self, node: ast.BoolOp) -> ast.AST:  # noqa: N802
        raise ValueError("vectorise_source: 'and' / 'or' do not carry over to arrays")


def _call(name: str, args: list) -> ast.Call:
    return ast.Call(func=ast.Attribute(value=ast.Name(id="_np", ctx=ast.Load()), attr=name,
                                       ctx=ast.Load()), args=args, keywords=[])


class _Rewriter:
    """Single assignment form of a traced body (see the module docstring)."""

    def __init__(self) -> None:
        self.count = 0

    def fresh(self) -> str:
        self.count += 1
        return f"_v{self.count}"

    def block(self, statements: list, names: dict) -> list:
        """The rewritten ``statements``; ``names`` (source name -> current name) is updated
        in place."""
        out = []
        for stmt in statements:
            if isinstance(stmt, ast.Assign) and len(stmt.targets) == 1 \
                    and isinstance(stmt.targets[0], ast.Name):
                value = _Expressions(names).visit(stmt.value)
                target = names[stmt.targets[0].id] = self.fresh()
                out.append(ast.Assign(targets=[ast.Name(id=target, ctx=ast.Store())],
                                      value=value))
            elif isinstance(stmt, ast.If):
                condition = self.fresh()
                out.append(ast.Assign(targets=[ast.Name(id=condition, ctx=ast.Store())],
                                      value=_Expressions(names).visit(stmt.test)))
                chosen, other = dict(names), dict(names)
                out += self.block(stmt.body, chosen)
                out += self.block(stmt.orelse, other)
                for name in chosen.keys() & other.keys():
                    if chosen[name] != other[name]:  # assigned in a branch: per row
                        merged = names[name] = self.fresh()
                        out.append(ast.Assign(
                            targets=[ast.Name(id=merged, ctx=ast.Store())],
                            value=_call("where", [ast.Name(id=condition, ctx=ast.Load()),
                                                  ast.Name(id=chosen[name], ctx=ast.Load()),
                                                  ast.Name(id=other[name], ctx=ast.Load())])))
            elif isinstance(stmt, ast.Return):
                value = stmt.value
                if not isinstance(value, (ast.Tuple, ast.List)):
                    value = ast.Tuple(elts=[value], ctx=ast.Load())
                out.append(ast.Return(value=ast.Tuple(
                    elts=[_Expressions(names).visit(e) for e in value.elts], ctx=ast.Load())))
            else:
                raise ValueError(f"vectorise_source: statement {ast.unparse(stmt)[:60]!r} is "
                                 f"not of a traced function")
        return out


def vectorise_source(source: str) -> str:
    """The source of a traced function (``contact.compiled.compile_law``'s ``source``)
    rewritten for numpy arrays (see the module docstring): a function of the same name and
    arguments, each argument an array (or a float), returning a tuple of arrays (or floats)
    of the same values row by row.

    Raises
    ------
    ValueError
        If the source holds a statement or expression a traced function does not have.
    """
    tree = ast.parse(source)
    if len(tree.body) != 1 or not isinstance(tree.body[0], ast.FunctionDef):
        raise ValueError("vectorise_source: expected the source of one function")
    fn = tree.body[0]
    names = {a.arg: a.arg for a in fn.args.args}
    body = _Rewriter().block(fn.body, names)
    fn = ast.FunctionDef(name=fn.name, args=fn.args, body=body, decorator_list=[],
                         returns=None, type_comment=None)
    module = ast.fix_missing_locations(ast.Module(body=[fn], type_ignores=[]))
    return ast.unparse(module) + "\n"


def row_function(fn: Callable) -> Callable[[np.ndarray], np.ndarray]:
    """``fn`` (a traced function with its ``source``) over the rows of an array.

    Returns ``rows(inputs)``: ``inputs`` of shape (n, arguments of ``fn``), the result of
    shape (n, values ``fn`` returns), row ``k`` the values of ``fn(*inputs[k])`` (see the
    module docstring on the last bit), evaluated by :func:`vectorise_source`'s function over
    blocks of :data:`BLOCK_ROWS` rows. ``rows.function`` is ``fn``.
    """
    source = getattr(fn, "source", None)
    if source is None:
        raise ValueError("row_function: fn has no traced source")
    vectorised = _vectorised(source, fn.__name__)
    count = fn.__code__.co_argcount

    def rows(inputs) -> np.ndarray:
        inputs = np.asarray(inputs, dtype=float).reshape(-1, count)
        blocks = []
        with np.errstate(all="ignore"):  # the branches not chosen (module docstring)
            # no rows: one empty block, (0, values) from the function itself
            for start in range(0, max(len(inputs), 1), BLOCK_ROWS):
                columns = np.ascontiguousarray(inputs[start:start + BLOCK_ROWS].T)
                values = vectorised(*columns)
                blocks.append(np.column_stack(
                    [np.broadcast_to(np.asarray(v, dtype=float), (columns.shape[1],))
                     for v in values]))
        return np.concatenate(blocks)

    rows.function = fn
    return rows


@functools.lru_cache(maxsize=32)
def _vectorised(source: str, name: str) -> Callable:
    """The function of :func:`vectorise_source` (kept per source: the cases of a sweep with
    the same parameters rewrite it once per process)."""
    namespace = {"_np": np}
    exec(compile(vectorise_source(source), f"<vectorised {name}>", "exec"), namespace)
    return namespace[name]


__all__ = ["BLOCK_ROWS", "row_function", "vectorise_source"]
