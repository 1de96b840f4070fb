"""Machine code for the traced contact functions (numba), with a disk cache.

The compiled contact connectors (:mod:`vehicle_models.machine_code.compiled_contact`,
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
import inspect
import os
import sys
import types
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


#: numba's options for every function compiled here: cached on disk, no fast-math (the same
#: IEEE operations in the same order), numpy's error model (a division by zero gives inf or
#: nan, so the solver fails the step instead of an exception inside Exudyn's callback).
JIT_OPTIONS = {"cache": True, "fastmath": False, "error_model": "numpy"}


def _tuple_return(source: str) -> str:
    """A traced ``source`` with its final ``return [...]`` as a tuple (numba's fixed-size
    return), trailing blank space removed."""
    body = source.rstrip()
    if "return [" in body and body.endswith("]"):
        head, _, tail = body.rpartition("return [")
        body = head + "return (" + tail[:-1] + ")"
    return body


def _cached_module(numba, text: str, prefix: str):
    """The module of the Python source ``text``, written once to ``<prefix>_<hash>.py`` under
    the cache folder and imported from there (numba's cached machine code finds its module
    by that file and name)."""
    digest = hashlib.sha256((numba.__version__ + "\n" + text).encode()).hexdigest()[:24]
    folder = cache_root() / "native"
    path = folder / f"{prefix}_{digest}.py"
    folder.mkdir(parents=True, exist_ok=True)
    if not path.exists():
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    name = f"railway_exudyn_{prefix}_{digest}"
    module = sys.modules.get(name)
    if module is None:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return module


def native(fn, *, packed: tuple[int, tuple[int, ...]] | None = None):
    """``fn`` (a traced function with its ``source``, returning a list) as machine code.

    Returns a callable with the same arguments returning the same floats (a tuple instead of
    a list), or ``fn`` itself (with ``packed``: :func:`packed_arguments` of it) when numba is
    missing, switched off (:data:`NATIVE_ENV`) or fails.

    ``packed = (start, sizes)``: the returned callable takes the ``sum(sizes)`` arguments from
    ``start`` on as ``len(sizes)`` float64 arrays of those sizes instead (the other arguments
    stay floats, before and after them): numba checks the type of every argument of a call,
    about 30 ns each, so that the profile connector's 116 floats cost 5.1 us a call and 11
    floats with two arrays 1.8 us (measured in a loop). Without machine code the same
    calling convention is kept (:func:`packed_arguments`).
    """
    if os.environ.get(NATIVE_ENV, "1") == "0":
        return _fallback(_python_packed(fn, packed), f"{NATIVE_ENV}=0")
    source = getattr(fn, "source", None)
    if source is None:
        return _fallback(_python_packed(fn, packed), "no traced source")
    try:
        import numba
    except ImportError:
        return _fallback(_python_packed(fn, packed), "numba is not installed")
    body = _tuple_return(source)
    text = "import math as _m\n\n\n" + body + "\n"
    argument_count = fn.__code__.co_argcount
    if packed is not None:
        text = (f"import numba as _nb\n{text}\n\n_traced = _nb.njit(**{JIT_OPTIONS!r})(traced)"
                f"\n\n\n{_packed_source(argument_count, *packed)}")
    try:
        module = _cached_module(numba, text, "traced" if packed is None else "packed")
        if packed is None:
            compiled = numba.njit(**JIT_OPTIONS)(module.traced)
            compiled(*([0.0] * argument_count))  # compile (or load) now, not in the first step
        else:
            import numpy as np

            start, sizes = packed
            compiled = numba.njit(**JIT_OPTIONS)(module.packed)
            compiled(*([0.0] * start), *[np.zeros(n) for n in sizes],
                     *([0.0] * (argument_count - start - sum(sizes))))
    except Exception as err:  # noqa: BLE001 - any failure keeps the Python function
        return _fallback(_python_packed(fn, packed),
                         f"numba could not compile the traced function: {type(err).__name__}")
    compiled.source = source
    compiled.machine_code = True
    return compiled


def native_generalised(fn, *, packed: tuple[int, tuple[int, ...]]):
    """A traced contact connector function ``fn`` (with its ``source``) as machine code that
    evaluates the contacts of several wheelsets from their nodes' coordinates in one call.

    ``fn`` takes the 11 joint quantities of a wheelset's contact connector and its feeds
    (``packed = (11, sizes)``, as :func:`native`). The returned
    ``generalised(q, qt, refs, g, *feeds)`` takes the ODE2 coordinates ``q`` and their rates
    ``qt`` of wheelsets on Tait-Bryan nodes (6 each, in order; float64 arrays), their
    reference coordinates ``refs``, the joint rotation ``g`` of the ground marker (9, row-major)
    and per feed a float64 array of ``(wheelsets, size)`` (one row per wheelset, the rows the
    PreStep updates in place), and returns the generalised forces on ``q`` (float64 array):
    per wheelset the joint quantities of
    :func:`vehicle_models.machine_code.joint_frames.node_joint_inputs`, ``fn`` on them, and its
    return vector mapped by :func:`vehicle_models.machine_code.joint_frames.node_generalised_load`
    (both compiled with it). None when there is no machine code (numba missing or switched off, no
    traced source, a compile failure): the caller then keeps one connector per wheelset.
    """
    if os.environ.get(NATIVE_ENV, "1") == "0" or getattr(fn, "source", None) is None:
        return None
    try:
        import numba
        import numpy as np
    except ImportError:
        return None
    from vehicle_models.machine_code import joint_frames

    start, sizes = packed
    kernels = "\n\n".join(inspect.getsource(f) for f in (joint_frames.node_joint_inputs,
                                                         joint_frames.node_generalised_load))
    text = (f"import math\nimport math as _m\n\nimport numba as _nb\nimport numpy as _np\n\n\n"
            f"{_tuple_return(fn.source)}\n\n\n_traced = _nb.njit(**{JIT_OPTIONS!r})(traced)\n\n\n"
            f"{kernels}\n\n_inputs = _nb.njit(**{JIT_OPTIONS!r})(node_joint_inputs)\n"
            f"_load = _nb.njit(**{JIT_OPTIONS!r})(node_generalised_load)\n\n\n"
            f"{_generalised_source(fn.__code__.co_argcount, start, sizes)}\n\n"
            f"{_jacobian_source(fn.__code__.co_argcount, start, sizes)}")
    try:
        module = _cached_module(numba, text, "generalised")
        compiled = numba.njit(**JIT_OPTIONS)(module.generalised)
        jacobian = numba.njit(**JIT_OPTIONS)(module.jacobian)
        arrays = [np.zeros((1, n)) for n in sizes]
        compiled(np.zeros(6), np.zeros(6), np.zeros(6), np.zeros(9), *arrays)  # compile now
        jacobian(np.zeros(6), np.zeros(6), np.zeros(6), np.zeros(9), 1.0, 1.0, 1e-7, 1e-2,
                 *arrays)
    except Exception:  # noqa: BLE001 - any failure keeps the connectors
        return None
    compiled.source = fn.source
    compiled.machine_code = True
    compiled.jacobian = jacobian
    return compiled


def _generalised_source(count: int, start: int, sizes: tuple[int, ...]) -> str:
    """Source of ``generalised(q, qt, refs, g, a0, ...)`` (see :func:`native_generalised`):
    ``traced``'s ``count`` arguments are the ``start`` joint quantities, then row ``i`` of each
    feed array."""
    arrays, inner = _law_arguments(count, start, sizes)
    return (f"def generalised(q, qt, refs, g, {', '.join(arrays)}):\n"
            f"    out = _np.empty(q.shape[0])\n"
            f"    for i in range(q.shape[0] // 6):\n"
            f"        k = 6 * i\n"
            f"        j = _inputs(g, q, qt, refs, k)\n"
            f"        _load(g, q, refs, k, _traced({', '.join(inner)}), out)\n"
            f"    return out\n")


def _law_arguments(count: int, start: int, sizes: tuple[int, ...]) -> tuple[list, list]:
    """The feed arrays' names and ``traced``'s arguments in :func:`_generalised_source` and
    :func:`_jacobian_source`: the joint quantities ``j[...]``, then row ``i`` of each feed."""
    if start != 11 or count != start + sum(sizes):
        raise ValueError("a generalised contact function takes the 11 joint quantities and "
                         "its feeds, nothing else")
    arrays = [f"a{j}" for j in range(len(sizes))]
    inner = [f"j[{i}]" for i in range(start)]
    for array, size in zip(arrays, sizes):
        inner += [f"{array}[i, {m}]" for m in range(size)]
    return arrays, inner


def _jacobian_source(count: int, start: int, sizes: tuple[int, ...]) -> str:
    """Source of ``jacobian(q, qt, refs, g, f, f_t, rel, minimum, a0, ...)``: the Jacobian an
    ``ObjectGenericODE2``'s ``jacobianUserFunction`` returns for the forces of
    ``generalised`` (``f``, ``f_t``: Exudyn's factors on the coordinates and on their rates;
    ``rel``, ``minimum``: its numerical differentiation's ``relativeEpsilon`` and
    ``minimumCoordinateSize``).

    The same floats as Exudyn's numerical differentiation of the object (its
    ``CSystem::JacobianODE2RHS`` on an object without a Jacobian function, as read in the
    source of Exudyn 1.11; with 1.13.6 the runs are the same bit for bit, which
    ``tests/vehicle_models/machine_code/test_compiled_contact.py`` checks against Exudyn's own):
    of the left-hand side ``0 - F``, one-sided, column by column, the coordinate raised by
    ``rel max(minimum, |q_c|)`` (no reference coordinates in the step), the column
    ``((1 / eps) (-f)) (lhs0 - lhs1)``, then the rates' columns added likewise with ``f_t``
    (Exudyn passes the user function minus its system factors). A wheelset's forces depend
    on its own node only, so only its 6 x 6 blocks are evaluated (the others are zero in
    Exudyn's too): 13 law evaluations per wheelset and Jacobian instead of Exudyn's 48 calls
    of the whole function."""
    arrays, inner = _law_arguments(count, start, sizes)
    law = f"_traced({', '.join(inner)})"
    return (f"def jacobian(q, qt, refs, g, f, f_t, rel, minimum, {', '.join(arrays)}):\n"
            f"    n = q.shape[0]\n"
            f"    out = _np.zeros((n, n))\n"
            f"    f0 = _np.empty(n)\n"
            f"    f1 = _np.empty(n)\n"
            f"    qp = q.copy()\n"
            f"    vp = qt.copy()\n"
            f"    for i in range(n // 6):\n"
            f"        k = 6 * i\n"
            f"        j = _inputs(g, q, qt, refs, k)\n"
            f"        _load(g, q, refs, k, {law}, f0)\n"
            f"        if f != 0.0:\n"
            f"            for c in range(6):\n"
            f"                x = q[k + c]\n"
            f"                a = abs(x)\n"
            f"                eps = rel * (minimum if minimum > a else a)\n"
            f"                qp[k + c] = x + eps\n"
            f"                j = _inputs(g, qp, qt, refs, k)\n"
            f"                _load(g, qp, refs, k, {law}, f1)\n"
            f"                qp[k + c] = x\n"
            f"                scale = (1.0 / eps) * (-f)\n"
            f"                for r in range(6):\n"
            f"                    out[k + r, k + c] = scale * ((0.0 - f0[k + r])"
            f" - (0.0 - f1[k + r]))\n"
            f"        if f_t != 0.0:\n"
            f"            for c in range(6):\n"
            f"                v = qt[k + c]\n"
            f"                a = abs(v)\n"
            f"                eps = rel * (minimum if minimum > a else a)\n"
            f"                vp[k + c] = v + eps\n"
            f"                j = _inputs(g, q, vp, refs, k)\n"
            f"                _load(g, q, refs, k, {law}, f1)\n"
            f"                vp[k + c] = v\n"
            f"                scale = (1.0 / eps) * (-f_t)\n"
            f"                for r in range(6):\n"
            f"                    out[k + r, k + c] += scale * ((0.0 - f0[k + r])"
            f" - (0.0 - f1[k + r]))\n"
            f"    return out\n")


def _packed_source(count: int, start: int, sizes: tuple[int, ...]) -> str:
    """Source of ``packed(...)``: ``traced``'s ``count`` arguments with those from ``start``
    on taken from arrays of ``sizes`` (see :func:`native`)."""
    names = [f"x{i}" for i in range(count)]
    arrays = [f"a{j}" for j in range(len(sizes))]
    inner, k = list(names[:start]), start
    for array, size in zip(arrays, sizes):
        inner += [f"{array}[{i}]" for i in range(size)]
        k += size
    outer = names[:start] + arrays + names[k:]
    inner += names[k:]
    return (f"def packed({', '.join(outer)}):\n"
            f"    return _traced({', '.join(inner)})\n")


def packed_arguments(fn, start: int, sizes: tuple[int, ...]):
    """``fn`` called with the calling convention of :func:`native`'s ``packed``, in Python:
    the arrays (or lists) from argument ``start`` on are expanded into floats."""
    count = len(sizes)

    def call(*args):
        flat = list(args[:start])
        for group in args[start:start + count]:
            flat += group.tolist() if hasattr(group, "tolist") else group
        flat += args[start + count:]
        return fn(*flat)

    call.source = getattr(fn, "source", None)
    call.function = fn
    return call


def _python_packed(fn, packed):
    return fn if packed is None else packed_arguments(fn, *packed)


def native_module(module, functions: tuple[str, ...], *, linked: dict | None = None):
    """The pure-Python ``module``'s ``functions`` compiled together to machine code.

    ``module`` (e.g. :mod:`track.alignment_tables`) holds plain functions of floats, tuples
    and sequences that call each other; a copy of its source is loaded from the cache folder
    (:func:`_cached_module`) and each of ``functions`` is compiled there with numba (no
    fast-math, numpy's error model, cached on disk), so that they call each other's machine
    code. Compiling happens at the first call of a function (seconds, once per machine; then
    loaded from disk in milliseconds).

    ``linked``: names the module imports from other modules, each with the machine code of
    that function (a function of another :func:`native_module`), which the copy calls
    instead (:mod:`vehicle_models.machine_code.pre_step_kernels`). Their modules' names, which carry
    the hash of their source, are part of the copy's source, so that a changed callee gives a
    new copy (numba's disk cache does not follow the functions a function calls). Without
    machine code for every linked function the module itself is returned, as without numba.

    Returns
    -------
    module
        The namespace with the compiled functions (attribute ``machine_code = True``), or
        ``module`` itself when numba is missing, switched off (:data:`NATIVE_ENV`) or the copy
        cannot be prepared; ``machine_code_fallback`` on the returned value then says why
        (:func:`code_of`).
    """
    if os.environ.get(NATIVE_ENV, "1") == "0":
        return _fallback_module(module, f"{NATIVE_ENV}=0")
    try:
        import numba
    except ImportError:
        return _fallback_module(module, "numba is not installed")
    linked = dict(linked or {})
    if not all(getattr(fn, "py_func", None) is not None for fn in linked.values()):
        return _fallback_module(module, "a linked function has no machine code")
    try:
        text = inspect.getsource(module)
        if linked:
            text += "\n# linked: " + ", ".join(
                f"{name}={fn.py_func.__module__}" for name, fn in sorted(linked.items())) + "\n"
        prefix = module.__name__.rpartition(".")[2]
        copy = _cached_module(numba, text, prefix)
        if not getattr(copy, "machine_code", False):
            for name, fn in linked.items():
                setattr(copy, name, fn)
            for name in functions:
                setattr(copy, name, numba.njit(**JIT_OPTIONS)(getattr(copy, name)))
            copy.machine_code = True
    except Exception as err:  # noqa: BLE001 - any failure keeps the Python module
        return _fallback_module(module, f"numba could not prepare {module.__name__}: "
                                        f"{type(err).__name__}")
    return copy


def _fallback_module(module, reason: str):
    """A namespace with ``module``'s functions and ``machine_code_fallback = reason``."""
    namespace = types.SimpleNamespace(**{k: v for k, v in vars(module).items()
                                         if not k.startswith("__")})
    namespace.machine_code_fallback = reason
    return namespace

#: Parameter sets whose laws :func:`law_cache` keeps in a process, the most recent first out
#: last (a sweep's worker runs many cases of a few parameter sets; each set's laws hold their
#: traced sources, up to a few MB).
LAW_CACHE_SIZE = 8
_LAW_CACHES: dict = {}


def law_cache(params) -> dict:
    """The traced and compiled contact laws of the parameter set ``params`` (a frozen
    dataclass, e.g. ``contact.WheelsetContactParameters``), as a dict the callers fill by
    their own keys: one per process for all equal parameter sets (the cases of a sweep at
    several speeds build equal ones; tracing the post-processing's law alone took about 0.1 s
    per case), per machine-code switch (:data:`NATIVE_ENV`) and cache folder; at most
    :data:`LAW_CACHE_SIZE` sets are kept. A parameter set that cannot be hashed keeps its
    laws on itself."""
    key = (params, os.environ.get(NATIVE_ENV, "1"), str(cache_root()))
    try:
        cache = _LAW_CACHES.pop(key, None)
    except TypeError:  # an unhashable field
        return params.__dict__.setdefault("_traced_laws", {})
    if cache is None:
        cache = {}
    _LAW_CACHES[key] = cache  # the most recent last
    while len(_LAW_CACHES) > LAW_CACHE_SIZE:
        del _LAW_CACHES[next(iter(_LAW_CACHES))]
    return cache


_OPTIMISER_SALT: list = []


def cached_optimise(source: str) -> str:
    """:func:`contact.compiled.optimise_source` of a traced ``source``, remembered on disk.

    Optimising the conical connector's trace takes about 0.8 s (of a model build of about
    0.9 s on the development machine); its result is written once to
    ``optimised_<hash of the trace>.py`` under the cache folder (:func:`cache_root`) and read
    from there by later builds of the same parameter set. Without a writable cache folder
    the source is optimised every time.
    """
    import contact.compiled
    from contact.compiled import optimise_source

    if not _OPTIMISER_SALT:  # the optimiser's own source: a changed optimiser misses the cache
        _OPTIMISER_SALT.append(inspect.getsource(contact.compiled))
    digest = hashlib.sha256((_OPTIMISER_SALT[0] + "\n" + source).encode()).hexdigest()[:24]
    path = cache_root() / "native" / f"optimised_{digest}.py"
    try:
        return path.read_text(encoding="utf-8")
    except OSError:
        pass
    optimised = optimise_source(source)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(optimised, encoding="utf-8")
        os.replace(tmp, path)
    except OSError:
        pass
    return optimised


__all__ = ["LAW_CACHE_SIZE", "NATIVE_ENV", "cache_root", "cached_optimise", "code_of",
           "law_cache", "native", "native_module", "packed_arguments"]
