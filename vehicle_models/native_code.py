"""Machine code for the traced contact functions (numba), with a disk cache.

The compiled contact connectors (:mod:`vehicle_models.compiled_contact`,
:mod:`vehicle_models.contact_kinds.profile`) are flat functions of floats traced from the
contact laws (:func:`contact.compiled.compile_law`). :func:`native` compiles such a function
to machine code with numba (no fast-math: the same IEEE operations in the same order; a
division by zero gives inf or nan instead of raising), which
takes the per-call cost of the conical connector from about 16-28 us to under 2 us on the
development machine (measured in the closing note of the speed issue and by
``benchmarks/reference_case.py``).

Compiling one function takes seconds, so its source is written once to a file named by its
hash under the cache folder (``$RAILWAY_EXUDYN_CACHE``, default ``~/.cache/railway-exudyn``,
sub-folder ``native``) and numba keeps the machine code beside it: a later process (a sweep's
worker, the next run) loads it in milliseconds.

Without numba, with ``RAILWAY_EXUDYN_NATIVE=0`` in the environment, or when compiling fails,
the Python function is used unchanged (same results, slower); :func:`code_of` says which.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

#: Environment variable that switches the machine code off when set to ``0``.
NATIVE_ENV = "RAILWAY_EXUDYN_NATIVE"



def cache_root() -> Path:
    """The library's cache folder: ``$RAILWAY_EXUDYN_CACHE`` or ``~/.cache/railway-exudyn``."""
    base = os.environ.get("RAILWAY_EXUDYN_CACHE")
    return Path(base) if base else Path.home() / ".cache" / "railway-exudyn"


def code_of(fn) -> str:
    """``"numba"`` for a function :func:`native` compiled, else ``"python"`` with the reason
    :func:`native` kept it (``"python: numba is not installed"``)."""
    if getattr(fn, "machine_code", False):
        return "numba"
    reason = getattr(fn, "machine_code_fallback", None)
    return f"python: {reason}" if reason else "python"


def _fallback(fn, reason: str):
    try:
        fn.machine_code_fallback = reason
    except AttributeError:  # a builtin: no attributes
        pass
    return fn


def native(fn):
    """``fn`` (a traced function with its ``source``, returning a list) as machine code.

    Returns a callable with the same arguments returning the same floats (a tuple instead of
    a list), or ``fn`` itself when numba is missing, switched off (:data:`NATIVE_ENV`) or fails.
    """
    if os.environ.get(NATIVE_ENV, "1") == "0":
        return _fallback(fn, f"{NATIVE_ENV}=0")
    source = getattr(fn, "source", None)
    if source is None:
        return _fallback(fn, "no traced source")
    try:
        import numba
    except ImportError:
        return _fallback(fn, "numba is not installed")
    body = source.rstrip()
    if "return [" in body and body.endswith("]"):  # a tuple is numba's fixed-size return
        head, _, tail = body.rpartition("return [")
        body = head + "return (" + tail[:-1] + ")"
    text = "import math as _m\n\n\n" + body + "\n"
    digest = hashlib.sha256((numba.__version__ + "\n" + text).encode()).hexdigest()[:24]
    folder = cache_root() / "native"
    path = folder / f"traced_{digest}.py"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        if not path.exists():
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(text, encoding="utf-8")
            os.replace(tmp, path)
        name = f"railway_exudyn_traced_{digest}"
        module = sys.modules.get(name)
        if module is None:  # numba's cached code finds its module by name
            spec = importlib.util.spec_from_file_location(name, path)
            module = importlib.util.module_from_spec(spec)
            sys.modules[name] = module
            spec.loader.exec_module(module)
        # numpy's error model: a division by zero gives inf/nan (the solver then fails the
        # step) instead of raising inside Exudyn's callback
        compiled = numba.njit(cache=True, fastmath=False, error_model="numpy")(module.traced)
        argument_count = module.traced.__code__.co_argcount
        compiled(*([0.0] * argument_count))  # compile (or load) now, not in the first step
    except Exception as err:  # noqa: BLE001 - any failure keeps the Python function
        return _fallback(fn, f"numba could not compile the traced function: "
                             f"{type(err).__name__}")
    compiled.source = source
    compiled.machine_code = True
    return compiled


def _output_count(source: str) -> int:
    """Number of values a traced function's source returns (its final ``return``)."""
    import ast

    returned = ast.parse(source).body[0].body[-1].value
    return len(returned.elts)


def _python_rows(fn, outputs: int, reason: str):
    """The row evaluation of :func:`native_rows` in Python: ``fn`` called on every row."""
    import numpy as np

    def rows(inputs):
        inputs = np.asarray(inputs, dtype=float)
        values = [fn(*row) for row in inputs.tolist()]
        return np.array(values, dtype=float).reshape(len(inputs), outputs)

    rows.function = fn
    return _fallback(rows, reason)


def native_rows(fn, *, machine_code: bool = True):
    """``fn`` (a traced function with its ``source``) evaluated over the rows of an array.

    Returns ``rows(inputs)``: ``inputs`` of shape (n, arguments of ``fn``), the result of shape
    (n, values ``fn`` returns), row ``k`` the floats of ``fn(*inputs[k])``. With numba (and
    ``machine_code``, and :data:`NATIVE_ENV` not ``0``) one compiled loop over the rows calls
    the compiled ``fn`` (the same options as :func:`native`: no fast-math, numpy's error
    model), cached on disk like :func:`native`'s functions (file prefix ``rows_``); otherwise a
    Python loop calls ``fn`` itself. :func:`code_of` tells which.
    """
    source = getattr(fn, "source", None)
    if source is None:
        raise ValueError("native_rows: fn has no traced source")
    outputs = _output_count(source)
    if not machine_code:
        return _python_rows(fn, outputs, "machine_code=False")
    if os.environ.get(NATIVE_ENV, "1") == "0":
        return _python_rows(fn, outputs, f"{NATIVE_ENV}=0")
    try:
        import numba
    except ImportError:
        return _python_rows(fn, outputs, "numba is not installed")
    import numpy as np

    body = source.rstrip()
    if "return [" in body and body.endswith("]"):  # a tuple is numba's fixed-size return
        head, _, tail = body.rpartition("return [")
        body = head + "return (" + tail[:-1] + ")"
    count = fn.__code__.co_argcount
    options = "cache=True, fastmath=False, error_model='numpy'"
    loop = (f"@_nb.njit({options})\n"
            "def rows(x, out):\n"
            "    for k in range(x.shape[0]):\n"
            f"        r = traced({', '.join(f'x[k, {i}]' for i in range(count))})\n"
            + "".join(f"        out[k, {i}] = r[{i}]\n" for i in range(outputs)))
    text = (f"import math as _m\n\nimport numba as _nb\n\n\n@_nb.njit({options})\n"
            + body + "\n\n\n" + loop)
    digest = hashlib.sha256((numba.__version__ + "\n" + text).encode()).hexdigest()[:24]
    folder = cache_root() / "native"
    path = folder / f"rows_{digest}.py"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        if not path.exists():
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(text, encoding="utf-8")
            os.replace(tmp, path)
        name = f"railway_exudyn_rows_{digest}"
        module = sys.modules.get(name)
        if module is None:  # numba's cached code finds its module by name
            spec = importlib.util.spec_from_file_location(name, path)
            module = importlib.util.module_from_spec(spec)
            sys.modules[name] = module
            spec.loader.exec_module(module)
        compiled = module.rows
        compiled(np.zeros((1, count)), np.empty((1, outputs)))  # compile (or load) now
    except Exception as err:  # noqa: BLE001 - any failure keeps the Python loop
        return _python_rows(fn, outputs, f"numba could not compile the traced function: "
                                         f"{type(err).__name__}")

    def rows(inputs):
        inputs = np.ascontiguousarray(inputs, dtype=float).reshape(-1, count)
        out = np.empty((len(inputs), outputs))
        compiled(inputs, out)
        return out

    rows.function = fn
    rows.machine_code = True
    return rows


__all__ = ["NATIVE_ENV", "cache_root", "code_of", "native", "native_rows"]
