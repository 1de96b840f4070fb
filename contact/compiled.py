"""A law written with :mod:`contact.ops`, traced once into a flat float function.

Calling a law through ``ops`` costs a Python call for every elementary operation. For the hot
path the law is therefore run once with :data:`TRACE`, a backend whose values record the
operations as Python source (one assignment per operation, in the order the law performs them;
every branch of ``ops.select`` / ``ops.if_loaded`` becomes an ``if``/``else`` block, so only
the branch taken is evaluated), and that source is compiled into one function of plain floats.
It is the same formulation, evaluated in the same order: results agree with the ``FLOAT``
backend up to rounding (the trace leaves out additions of literal zeros and multiplications by
literal ones, and unloaded patches give exact zeros in both).

Before it is compiled the source is optimised (:func:`optimise_source`: copies propagated,
repeated expressions computed once, unused temporaries dropped, single-use temporaries
substituted into their use), which keeps every float operation and its operands, so the
results are bit for bit those of the recorded trace, at about 60 % of its cost (measured on
the conical connector: 16.4 instead of 28.2 us a call).

The caller caches the compiled function (e.g. per parameter set: they are frozen into it).
"""

from __future__ import annotations

import ast
import copy
import math
from collections.abc import Callable

from contact.ops import sparse_matvec

_ACTIVE: list = []  # the current tracer (a stack of one)


class _Node:
    """A traced float: the name of the local variable holding it."""

    __slots__ = ("name",)

    def __init__(self, name: str) -> None:
        self.name = name

    def __repr__(self) -> str:
        return self.name

    # arithmetic (adding a literal 0.0 or multiplying by a literal 1.0 is left out)
    def __add__(self, o):
        return self if _is_literal(o, 0.0) else _emit(f"{_s(self)} + {_s(o)}")

    def __radd__(self, o):
        return self if _is_literal(o, 0.0) else _emit(f"{_s(o)} + {_s(self)}")

    def __sub__(self, o):
        return self if _is_literal(o, 0.0) else _emit(f"{_s(self)} - {_s(o)}")

    def __rsub__(self, o):
        return _emit(f"{_s(o)} - {_s(self)}")

    def __mul__(self, o):
        return self if _is_literal(o, 1.0) else _emit(f"{_s(self)} * {_s(o)}")

    def __rmul__(self, o):
        return self if _is_literal(o, 1.0) else _emit(f"{_s(o)} * {_s(self)}")

    def __truediv__(self, o):
        return _emit(f"{_s(self)} / {_s(o)}")

    def __rtruediv__(self, o):
        return _emit(f"{_s(o)} / {_s(self)}")

    def __pow__(self, o):
        return _emit(f"{_s(self)} ** {_s(o)}")

    def __neg__(self):
        return _emit(f"-{_s(self)}")

    def __abs__(self):
        return _emit(f"abs({_s(self)})")

    # comparisons give traced booleans
    def __lt__(self, o):
        return _emit(f"{_s(self)} < {_s(o)}")

    def __le__(self, o):
        return _emit(f"{_s(self)} <= {_s(o)}")

    def __gt__(self, o):
        return _emit(f"{_s(self)} > {_s(o)}")

    def __ge__(self, o):
        return _emit(f"{_s(self)} >= {_s(o)}")

    def __bool__(self):
        raise TypeError("a traced value has no truth value: use ops.select")


def _is_literal(x, value: float) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and x == value


def _s(x) -> str:
    if isinstance(x, _Node):
        return x.name
    if isinstance(x, bool):
        return repr(x)
    return f"({float(x)!r})"


def _emit(expr: str) -> _Node:
    return _ACTIVE[-1].assign(expr)


def _is_node(x) -> bool:
    return isinstance(x, _Node)


class _Tracer:
    def __init__(self) -> None:
        self.count = 0
        self.blocks: list[list[str]] = [[]]

    def assign(self, expr: str) -> _Node:
        self.count += 1
        node = _Node(f"t{self.count}")
        self.blocks[-1].append(f"{node.name} = {expr}")
        return node

    def branch(self, fn):
        self.blocks.append([])
        value = fn()
        return value, self.blocks.pop()

    def emit_lines(self, lines) -> None:
        self.blocks[-1].extend(lines)


def _unary(name: str, float_fn):
    def op(x):
        return float_fn(x) if not _is_node(x) else _emit(f"_m.{name}({_s(x)})")
    return staticmethod(op)


def _flatten(value):
    return value if isinstance(value, tuple) else (value,)


class TraceOps:
    """:mod:`contact.ops` backend that records the law as Python source (see module doc)."""

    symbolic = True  # values are not floats: a law must branch through select
    sqrt = _unary("sqrt", math.sqrt)
    atan = _unary("atan", math.atan)
    exp = _unary("exp", math.exp)
    cos = _unary("cos", math.cos)
    sin = _unary("sin", math.sin)
    tanh = _unary("tanh", math.tanh)

    @staticmethod
    def abs(x):
        return abs(x) if not _is_node(x) else _emit(f"abs({_s(x)})")

    @staticmethod
    def min(a, b):
        if not (_is_node(a) or _is_node(b)):
            return min(a, b)
        return _emit(f"{_s(b)} if {_s(b)} < {_s(a)} else {_s(a)}")

    @staticmethod
    def max(a, b):
        if not (_is_node(a) or _is_node(b)):
            return max(a, b)
        return _emit(f"{_s(b)} if {_s(b)} > {_s(a)} else {_s(a)}")

    @staticmethod
    def hypot(x, y):
        if not (_is_node(x) or _is_node(y)):
            return math.hypot(x, y)
        return _emit(f"_m.hypot({_s(x)}, {_s(y)})")

    @staticmethod
    def power(x, p):
        return x ** p

    @staticmethod
    def select(cond, if_true, if_false):
        if not _is_node(cond):
            return if_true() if cond else if_false()
        tracer = _ACTIVE[-1]
        a, lines_a = tracer.branch(if_true)
        b, lines_b = tracer.branch(if_false)
        flat_a, flat_b = _flatten(a), _flatten(b)
        names = []
        for _ in flat_a:
            tracer.count += 1
            names.append(f"t{tracer.count}")
        block = [f"if {_s(cond)}:"]
        block += ["    " + line for line in lines_a]
        block += [f"    {n} = {_s(v)}" for n, v in zip(names, flat_a)]
        block += ["else:"]
        block += ["    " + line for line in lines_b]
        block += [f"    {n} = {_s(v)}" for n, v in zip(names, flat_b)]
        tracer.emit_lines(block)
        nodes = tuple(_Node(n) for n in names)
        return nodes if isinstance(a, tuple) else nodes[0]

    @staticmethod
    def if_loaded(load, compute, unloaded):
        if not _is_node(load):
            return compute() if load > 0.0 else unloaded
        first = []

        def loaded():
            value = compute()
            first.append(value)
            return value

        def zeros():
            return tuple(0.0 for _ in first[0]) if isinstance(first[0], tuple) else 0.0

        return TraceOps.select(load > 0.0, loaded, zeros)

    @staticmethod
    def vector(*components):
        return components

    @staticmethod
    def scale(s, v):
        return (s * v[0], s * v[1], s * v[2])

    @staticmethod
    def axpy(a, x, y):
        return (a * x[0] + y[0], a * x[1] + y[1], a * x[2] + y[2])

    @staticmethod
    def add(v, w):
        return tuple(a + b for a, b in zip(v, w))

    @staticmethod
    def sum(vectors):
        total = vectors[0]
        for v in vectors[1:]:
            total = tuple(a + b for a, b in zip(total, v))
        return total

    @staticmethod
    def norm(v):
        return TraceOps.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])

    matvec = staticmethod(sparse_matvec)


#: The tracing backend.
TRACE = TraceOps()


# ---------------------------------------------------------------- source optimisation
#: Largest number of operations an inlined expression may hold (keeps lines and the parser's
#: recursion shallow).
_INLINE_LIMIT = 24
_COMMUTATIVE = (ast.Add, ast.Mult)


def _loads(node) -> list:
    return [n for n in ast.walk(node) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)]


def _size(node) -> int:
    return sum(1 for n in ast.walk(node) if isinstance(n, (ast.BinOp, ast.UnaryOp, ast.Call,
                                                           ast.Compare, ast.IfExp)))


class _Rename(ast.NodeTransformer):
    """Replace loaded names by expressions (``mapping``: name -> ast expression)."""

    def __init__(self, mapping: dict) -> None:
        self.mapping = mapping

    def visit_Name(self, node):
        if isinstance(node.ctx, ast.Load) and node.id in self.mapping:
            return copy.deepcopy(self.mapping[node.id])
        return node


def _key(expr) -> str:
    """Structural key of an expression; operands of ``+`` and ``*`` in a fixed order (both
    are commutative in IEEE arithmetic, so ``a * b`` and ``b * a`` are the same value)."""
    if isinstance(expr, ast.BinOp) and isinstance(expr.op, _COMMUTATIVE):
        left, right = sorted((ast.dump(expr.left), ast.dump(expr.right)))
        return f"{type(expr.op).__name__}({left},{right})"
    return ast.dump(expr)


def _fold(expr):
    """``(-1.0) * x`` and ``x * (-1.0)`` as ``-x`` (the same IEEE value, signed zeros too)."""
    if isinstance(expr, ast.BinOp) and isinstance(expr.op, ast.Mult):
        for lit, other in ((expr.left, expr.right), (expr.right, expr.left)):
            if (isinstance(lit, ast.UnaryOp) and isinstance(lit.op, ast.USub)
                    and isinstance(lit.operand, ast.Constant)
                    and type(lit.operand.value) is float and lit.operand.value == 1.0):
                return ast.UnaryOp(op=ast.USub(), operand=other)
    return expr


def _simplify_block(body: list, known: list, alias: dict, defs: dict) -> list:
    """Copy propagation and common subexpressions over one block (recursing into ``if``
    blocks); ``known`` is the stack of expression tables of the enclosing blocks."""
    table: dict = {}
    known = known + [table]
    out = []
    for stmt in body:
        if isinstance(stmt, ast.If):
            stmt.test = _Rename(alias).visit(stmt.test)
            stmt.body = _simplify_block(stmt.body, known, alias, defs)
            stmt.orelse = _simplify_block(stmt.orelse, known, alias, defs)
            out.append(stmt)
            continue
        if isinstance(stmt, ast.Return):
            stmt.value = _Rename(alias).visit(stmt.value)
            out.append(stmt)
            continue
        name = stmt.targets[0].id
        value = _fold(_Rename(alias).visit(stmt.value))
        stmt.value = value
        if defs[name] == 1:
            if isinstance(value, (ast.Name, ast.Constant)):
                alias[name] = value  # a copy: every use reads the original
                continue
            key = _key(value)
            existing = next((t[key] for t in reversed(known) if key in t), None)
            if existing is not None:
                alias[name] = ast.Name(id=existing, ctx=ast.Load())
                continue
            table[key] = name
        out.append(stmt)
    return out


def _drop_dead(body: list, used) -> list:
    out = []
    for stmt in body:
        if isinstance(stmt, ast.If):
            stmt.body = _drop_dead(stmt.body, used) or [ast.Pass()]
            stmt.orelse = _drop_dead(stmt.orelse, used) or [ast.Pass()]
            if all(isinstance(s, ast.Pass) for s in stmt.body + stmt.orelse):
                continue
        elif isinstance(stmt, ast.Assign) and stmt.targets[0].id not in used:
            continue
        out.append(stmt)
    return out


def _inline_block(body: list, uses, defs) -> list:
    """Substitute every single-use, single-definition temporary into its use when that use
    is in a later statement of the same block (an operand, or an ``if`` test)."""
    pending: dict = {}  # name -> (statement index in out, expression)
    out = []
    for stmt in body:
        if isinstance(stmt, ast.If):
            stmt.body = _inline_block(stmt.body, uses, defs)
            stmt.orelse = _inline_block(stmt.orelse, uses, defs)
            targets = [stmt.test]
        elif isinstance(stmt, ast.Return):
            targets = [stmt.value]
        else:
            targets = [stmt.value]
        for node in targets:
            names = {n.id for n in _loads(node)} & set(pending)
            if not names:
                continue
            mapping = {}
            for n in names:
                index, expr = pending.pop(n)
                if _size(expr) + _size(node) <= _INLINE_LIMIT:
                    mapping[n] = expr
                    out[index] = None
            if mapping:
                new = _Rename(mapping).visit(node)
                if isinstance(stmt, ast.If):
                    stmt.test = new
                else:
                    stmt.value = new
        if isinstance(stmt, ast.Assign):
            name = stmt.targets[0].id
            if defs[name] == 1 and uses[name] == 1:
                pending[name] = (len(out), stmt.value)
        out.append(stmt)
    return [s for s in out if s is not None]


def optimise_source(source: str) -> str:
    """The traced function's source with the same operations, fewer statements.

    Copies are propagated, repeated expressions computed once (common subexpressions, within
    the block where they are available), ``(-1.0) * x`` written ``-x``, unused temporaries
    dropped, and a temporary used once substituted into the expression that uses it (up to
    :data:`_INLINE_LIMIT` operations per expression). Every float operation that remains is
    the one the trace recorded, on the same operands: the optimised function returns the
    same values bit for bit, and only saves the interpreter's statements.
    """
    tree = ast.parse(source)
    fn = tree.body[0]
    defs: dict = {}
    for node in ast.walk(fn):
        if isinstance(node, ast.Assign):
            name = node.targets[0].id
            defs[name] = defs.get(name, 0) + 1
    fn.body = _simplify_block(fn.body, [], {}, defs)
    while True:  # unused temporaries, until none is left
        used = {n.id for n in _loads(fn)}
        before = ast.dump(fn)
        fn.body = _drop_dead(fn.body, used)
        if ast.dump(fn) == before:
            break
    uses: dict = {}
    for n in _loads(fn):
        uses[n.id] = uses.get(n.id, 0) + 1
    fn.body = _inline_block(fn.body, uses, defs)
    return ast.unparse(ast.fix_missing_locations(tree)) + "\n"


def compile_law(law, argument_names: tuple[str, ...], *, returns_list: bool = False,
                optimise: bool | Callable[[str], str] = True):
    """The float function of ``law`` traced with :data:`TRACE` and compiled.

    ``law(*inputs, ops)`` receives one traced input per name and returns a flat tuple of
    floats or traced values; the compiled function takes the same positional floats and
    returns that tuple evaluated (a list with ``returns_list``; its source is its ``source``
    attribute). Everything else ``law`` depends on is frozen into the function: the caller
    caches it accordingly. ``optimise`` (default): the source passes through
    :func:`optimise_source` (same floats, fewer statements); False keeps the trace as
    recorded; a callable replaces :func:`optimise_source` (e.g. one that remembers its
    results, ``vehicle_models.machine_code.native_code.cached_optimise``).
    """
    tracer = _Tracer()
    _ACTIVE.append(tracer)
    try:
        outputs = law(*[_Node(name) for name in argument_names], TRACE)
    finally:
        _ACTIVE.pop()
    source = (f"def traced({', '.join(argument_names)}):\n"
              + "".join(f"    {line}\n" for line in tracer.blocks[0])
              + (f"    return [{', '.join(_s(v) for v in outputs)}]\n" if returns_list else
                 f"    return ({', '.join(_s(v) for v in outputs)},)\n"))
    if callable(optimise):
        source = optimise(source)
    elif optimise:
        source = optimise_source(source)
    namespace = {"_m": math}
    exec(compile(source, f"<traced {getattr(law, '__name__', 'law')}>", "exec"), namespace)
    fn = namespace["traced"]
    fn.source = source
    return fn
