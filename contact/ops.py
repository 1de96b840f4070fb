"""Elementary operations of the contact laws, so that one formulation runs on two backends.

The laws of :mod:`contact.creep`, :mod:`contact.geometry` and :mod:`contact.wheelset` take
their non-arithmetic operations (square root, arc tangent, exponential, minimum, maximum,
absolute value, a branch on a value, small fixed-size vectors) from an ``ops`` argument.
:data:`FLOAT` (the default everywhere) is plain :mod:`math` on floats, with lazy branches, so
the Python path evaluates only the branch it needs. A second backend with the same attribute
names may record the same code as an expression (``vehicle_models.machine_code.
symbolic_functions`` records the element functions with Exudyn's symbolic module); ``contact``
itself imports no such package.

Vectors are tuples for :data:`FLOAT`. A recording backend may represent them as vector
expressions (and accept tuples as operands), which is why the laws scale, add and multiply
them only through ``ops`` (``scale``, ``axpy``, ``norm`` on 3-vectors; ``matvec``, ``add`` and
``sum`` of any length) and never index a result of those.

Attributes of an ops namespace
------------------------------
``symbolic`` (bool), ``sqrt``, ``atan``, ``exp``, ``cos``, ``sin``, ``tanh``, ``hypot``, ``abs``,
``min(a, b)``, ``max(a, b)``, ``power(x, p)``,
``select(cond, if_true, if_false)``: ``if_true()`` or ``if_false()`` (zero-argument callables),
``if_loaded(load, compute, unloaded)``: ``compute()`` if ``load > 0`` else ``unloaded``; only
for a ``compute`` whose value tends to zero with the load: a recording backend may evaluate
``compute()`` unconditionally (and never returns ``unloaded``),
``vector(*components)``, ``scale(s, v)``, ``add(v, w)``, ``axpy(a, x, y)`` (``a x + y``),
``sum(list of vectors)``,
``norm(v)`` (Euclidean), ``matvec(rows, v)`` (rows: a tuple of tuples).
"""

from __future__ import annotations

import math


class FloatOps:
    """Plain-float backend (:mod:`math`), lazy branches, tuples as vectors."""

    symbolic = False
    sqrt = staticmethod(math.sqrt)
    atan = staticmethod(math.atan)
    exp = staticmethod(math.exp)
    cos = staticmethod(math.cos)
    sin = staticmethod(math.sin)
    tanh = staticmethod(math.tanh)
    hypot = staticmethod(math.hypot)
    abs = staticmethod(abs)
    min = staticmethod(min)
    max = staticmethod(max)

    @staticmethod
    def power(x: float, p: float) -> float:
        return x ** p

    @staticmethod
    def select(cond, if_true, if_false):
        return if_true() if cond else if_false()

    @staticmethod
    def if_loaded(load, compute, unloaded):
        return compute() if load > 0.0 else unloaded

    @staticmethod
    def vector(*components) -> tuple:
        return components

    @staticmethod
    def scale(s: float, v: tuple) -> tuple:
        return (s * v[0], s * v[1], s * v[2])

    @staticmethod
    def axpy(a: float, x: tuple, y: tuple) -> tuple:
        return (a * x[0] + y[0], a * x[1] + y[1], a * x[2] + y[2])

    @staticmethod
    def add(v: tuple, w: tuple) -> tuple:
        return tuple([a + b for a, b in zip(v, w)])

    @staticmethod
    def sum(vectors: list) -> tuple:
        if len(vectors) == 1:
            return vectors[0]
        return tuple([sum(c) for c in zip(*vectors)])

    @staticmethod
    def norm(v: tuple) -> float:
        return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])

    @staticmethod
    def matvec(rows: tuple, v: tuple) -> tuple:
        if len(v) == 3:
            x, y, z = v
            return tuple([r[0] * x + r[1] * y + r[2] * z for r in rows])
        return tuple([sum([a * b for a, b in zip(row, v)]) for row in rows])


def sparse_matvec(rows, v) -> tuple:
    """``rows`` times ``v`` without the terms of the rows' float zeros (structural zeros of a
    rotation known when a law is built: no operation is traced or recorded for them); the
    same floats as the full sums for finite ``v``, and 0.0 for a row of zeros."""
    out = []
    for row in rows:
        acc = 0.0
        started = False
        for a, b in zip(row, v):
            if isinstance(a, float) and a == 0.0:
                continue  # a structural zero of the rows
            term = a * b
            acc = term if not started else acc + term
            started = True
        out.append(acc)
    return tuple(out)


class _Namespace:
    """The attributes of an ops class as instance attributes (faster look-up)."""

    def __init__(self, cls) -> None:
        for name in dir(cls):
            if not name.startswith("_"):
                setattr(self, name, getattr(cls, name))


#: The default backend of every law in :mod:`contact`.
FLOAT = _Namespace(FloatOps)
