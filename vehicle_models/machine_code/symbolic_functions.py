"""Exudyn's symbolic (C++) user functions: the :mod:`contact.ops` backend that records them.

A law written on :mod:`contact.ops` runs on floats (:data:`contact.ops.FLOAT`), traced into a
flat float function (:mod:`contact.compiled`), or, here, recorded once as an Exudyn symbolic
expression and then evaluated in C++ with no Python call (:func:`record_connector`). Exudyn's
pitfalls (measured on Exudyn 1.13.6 when this was written): a Python ``if`` on a symbolic value is frozen
at recording, hence branches only through ``ops.select``; ``math`` functions on a symbolic value
return a frozen float, hence the functions below.
"""

from __future__ import annotations

import functools
import math

import exudyn as exu

esym = getattr(exu, "symbolic", None)

#: Exudyn item type of the recorded connectors.
ITEM_TYPE = "ObjectConnectorRigidBodySpringDamper"

#: Argument names of its ``springForceTorqueUserFunction``.
ARGUMENTS = ("mbs", "t", "itemNumber", "displacement", "rotation", "velocity",
              "angularVelocity", "stiffness", "damping", "rotJ0", "rotJ1", "offset")


def _is_symbolic(x) -> bool:
    return esym is not None and isinstance(x, (esym.Real, esym.Vector))


def _real(x):
    return x if isinstance(x, esym.Real) else esym.Real(float(x))


def _vec(v):
    """A symbolic vector from a tuple (the laws write plain tuples)."""
    return esym.Vector(list(v)) if isinstance(v, tuple) else v


def _two(fn_symbolic, fn_float):
    def op(a, b):
        if _is_symbolic(a) or _is_symbolic(b):
            return fn_symbolic(_real(a), _real(b))
        return fn_float(a, b)
    return staticmethod(op)


class EsymOps:
    """:mod:`contact.ops` backend recording Exudyn symbolic expressions.

    Branches become ``IfThenElse`` (evaluated lazily in C++), vectors symbolic ``Vector``
    expressions (each operand evaluated once per vector operation).
    """

    symbolic = True
    sqrt = staticmethod(lambda x: esym.sqrt(x) if _is_symbolic(x) else math.sqrt(x))
    atan = staticmethod(lambda x: esym.atan(x) if _is_symbolic(x) else math.atan(x))
    exp = staticmethod(lambda x: esym.exp(x) if _is_symbolic(x) else math.exp(x))
    cos = staticmethod(lambda x: esym.cos(x) if _is_symbolic(x) else math.cos(x))
    sin = staticmethod(lambda x: esym.sin(x) if _is_symbolic(x) else math.sin(x))
    tanh = staticmethod(lambda x: esym.tanh(x) if _is_symbolic(x) else math.tanh(x))
    abs = staticmethod(lambda x: esym.abs(x) if _is_symbolic(x) else abs(x))
    min = _two(esym.min if esym else None, min)
    max = _two(esym.max if esym else None, max)
    hypot = staticmethod(lambda x, y: (esym.sqrt(x ** 2 + y ** 2)
                                       if _is_symbolic(x) or _is_symbolic(y) else math.hypot(x, y)))

    @staticmethod
    def power(x, p):
        return x ** p

    @staticmethod
    def select(cond, if_true, if_false):
        if not _is_symbolic(cond):
            return if_true() if cond else if_false()
        a, b = if_true(), if_false()
        if isinstance(a, tuple):
            return tuple(esym.IfThenElse(cond, _real(x), _real(y)) for x, y in zip(a, b))
        return esym.IfThenElse(cond, _real(a), _real(b))

    @staticmethod
    def if_loaded(load, compute, unloaded):
        return compute() if _is_symbolic(load) else (compute() if load > 0.0 else unloaded)

    @staticmethod
    def vector(*components):
        return esym.Vector(list(components))

    @staticmethod
    def scale(s, v):
        return s * _vec(v)

    @staticmethod
    def axpy(a, x, y):
        return a * _vec(x) + _vec(y)

    @staticmethod
    def add(v, w):
        return _vec(v) + _vec(w)

    @staticmethod
    def sum(vectors):
        return functools.reduce(lambda v, w: v + w, [_vec(v) for v in vectors])

    @staticmethod
    def norm(v):
        return _vec(v).NormL2()

    @staticmethod
    def matvec(rows, v):
        return esym.Matrix([list(row) for row in rows]) * _vec(v)


#: The symbolic backend (None without ``exudyn.symbolic``).
ESYM_OPS = EsymOps() if esym is not None else None


#: Largest length of a named symbolic vector used here.
PACK = 6


class PackedValues:
    """Named symbolic scalars, packed in named symbolic vectors of at most :data:`PACK`
    entries (Exudyn 1.13.6 corrupts memory when a named symbolic vector of more than 7
    entries is evaluated); index them like a list, set them all with ``SetVector``."""

    def __init__(self, prefix: str, count: int) -> None:
        self.count = count
        self.parts = [esym.Vector(f"{prefix}{i}", [0.0] * min(PACK, count - i))
                      for i in range(0, count, PACK)]

    def __getitem__(self, index: int):
        return self.parts[index // PACK][index % PACK]

    def SetVector(self, values) -> None:  # noqa: N802 (the esym.Vector name)
        for i, part in enumerate(self.parts):
            part.SetVector(list(values[i * PACK:(i + 1) * PACK]))


def record_connector(mbs, law):
    """Record ``law`` (a ``springForceTorqueUserFunction`` of an
    ``ObjectConnectorRigidBodySpringDamper`` that computes with :data:`ESYM_OPS`) as a symbolic
    user function of ``mbs``.

    Returns
    -------
    function : exudyn.symbolic.UserFunction
        To pass as the connector's user function; the caller keeps it (and ``law``) alive.
    recorded : dict
        Exudyn's recording (argument list and return expression), e.g. to evaluate it.
    """
    from exudyn.advancedUtilities import ConvertFunctionToSymbolic

    recorded = ConvertFunctionToSymbolic(mbs, law, "springForceTorqueUserFunction",
                                         itemTypeName=ITEM_TYPE)
    function = esym.UserFunction()
    function.SetUserFunctionFromDict(mbs, recorded, "springForceTorqueUserFunction", None,
                                     ITEM_TYPE)
    return function, recorded


def evaluate_recorded(recorded: dict, t: float, displacement, rotation, velocity,
                      angular_velocity) -> list[float]:
    """A recorded connector function (:func:`record_connector`'s ``recorded``) evaluated from
    Python at time ``t`` [s] and a joint state (for tests and error estimates; named symbolic
    inputs keep their last fed values)."""
    values = {"t": t, "displacement": displacement, "rotation": rotation,
              "velocity": velocity, "angularVelocity": angular_velocity}
    for arg, name in zip(recorded["argList"], ARGUMENTS):
        if name == "t":
            arg.SetValue(float(t))
        elif name in values:
            arg.SetVector([float(c) for c in values[name]])
    return list(recorded["returnValue"].Evaluate())
