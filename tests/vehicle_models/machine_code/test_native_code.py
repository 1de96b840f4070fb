"""Machine code for the traced contact connectors (vehicle_models.machine_code.native_code).

Reference: the traced Python function itself (a second evaluation of the same float
operations): numba compiles the same IEEE operations without fast-math, so the connector
values agree to rounding (the math library's last bits may differ); and the switch-off and
fallback paths return the Python function unchanged.
"""

from __future__ import annotations

import numpy as np
import pytest

from studies.simulation import resolve_case
from tests.vehicle_models.machine_code.test_compiled_contact import _state
from vehicle_models import SolverSettings, VehicleModel
from vehicle_models.machine_code import native_code
from vehicle_models.machine_code.native_code import NATIVE_ENV, native

numba = pytest.importorskip("numba")

SPEED = 100.0 / 3.6


def _connector_values(monkeypatch, tmp_path, native_on: bool) -> tuple[np.ndarray, object]:
    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1" if native_on else "0")
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    model = VehicleModel(veh, trk, speed=SPEED,
                         solver=SolverSettings(contact_coupling="connectors"))
    law = next(v for k, v in native_code.law_cache(model.contact).items()
               if k[0] == "connector")
    values = []
    for lateral, yaw, lateral_speed in ((0.0, 0.0, 0.0), (0.004, 0.003, 0.02),
                                        (-0.0095, -0.004, -0.05)):  # the last one flanging
        args = _state(model, 150.0, lateral, 5.0e-4, yaw, 0.0005, lateral_speed, 0.002)
        values.append(model.contact_kind.connector(0)(model.mbs, 0.0, 0, *args, None, None,
                                                       None, None, None))
    return np.array(values, dtype=float), law


def test_machine_code_connector_matches_the_python_function(monkeypatch, tmp_path):
    """The conical connector at three states (centred, displaced, flanging): machine code
    against the traced Python function, to 1e-12 of the largest value."""
    reference, python_law = _connector_values(monkeypatch, tmp_path, native_on=False)
    values, native_law = _connector_values(monkeypatch, tmp_path, native_on=True)
    assert isinstance(native_law, numba.core.registry.CPUDispatcher)
    assert not isinstance(python_law, numba.core.registry.CPUDispatcher)
    assert np.abs(reference).max() > 1.0e4
    assert np.abs(values - reference).max() <= 1.0e-12 * np.abs(reference).max()
    assert list((tmp_path / "native").glob("packed_*.py"))  # the source is cached on disk


def test_switched_off_or_without_source_the_python_function_is_kept(monkeypatch):
    def traced(x):
        return [x + 1.0]

    traced.source = "def traced(x):\n    return [x + 1.0]\n"
    monkeypatch.setenv(NATIVE_ENV, "0")
    assert native(traced) is traced
    assert native_code.code_of(traced) == f"python: {NATIVE_ENV}=0"

    def plain(x):
        return [x]

    monkeypatch.setenv(NATIVE_ENV, "1")
    assert native(plain) is plain  # no traced source: nothing to compile


def test_switched_off_the_model_keeps_one_connector_per_wheelset(monkeypatch):
    """Without machine code there is no generic contact object
    (:func:`vehicle_models.machine_code.native_code.native_generalised` gives None)."""
    monkeypatch.setenv(NATIVE_ENV, "0")
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    model = VehicleModel(veh, trk, speed=SPEED, solver=SolverSettings())
    assert model.contact_coupling == "connectors"


def test_machine_code_returns_the_traced_values(monkeypatch, tmp_path):
    """A small traced source with a branch and math functions, compiled: same values as the
    Python function (a tuple instead of a list), a division by zero gives inf, not an error."""
    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1")
    source = ("def traced(a, b):\n"
              "    if a > 0.0:\n"
              "        c = _m.sqrt(a) / b\n"
              "    else:\n"
              "        c = _m.atan2(a, 1.0)\n"
              "    return [c, a * b]\n")
    namespace = {"_m": __import__("math")}
    exec(source, namespace)
    python = namespace["traced"]
    python.source = source
    compiled = native(python)
    assert compiled is not python
    assert native_code.code_of(compiled) == "numba"
    for a, b in ((4.0, 2.0), (-1.0, 3.0)):
        assert tuple(compiled(a, b)) == tuple(python(a, b))
    assert compiled(1.0, 0.0)[0] == float("inf")


def test_cached_optimise_is_the_optimiser_remembered_on_disk(monkeypatch, tmp_path):
    """Reference: contact.compiled.optimise_source itself. The cached result is its output,
    written once under the cache folder and read back (a planted different text there is
    what a later call returns: the cache is used, not recomputed)."""
    from contact.compiled import optimise_source

    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    source = ("def traced(a, b):\n"
              "    _t0 = a * b\n"
              "    _t1 = _t0\n"
              "    _t2 = a * b + 1.0\n"
              "    return [_t1, _t2]\n")
    first = native_code.cached_optimise(source)
    assert first == optimise_source(source)
    files = list((tmp_path / "native").glob("optimised_*.py"))
    assert len(files) == 1
    files[0].write_text(first + "# planted\n", encoding="utf-8")
    assert native_code.cached_optimise(source).endswith("# planted\n")


def test_native_module_switched_off_keeps_the_python_functions(monkeypatch):
    """With the machine code switched off the module's own functions come back, and the
    reason is recorded."""
    from track import alignment_tables

    monkeypatch.setenv(NATIVE_ENV, "0")
    kept = native_code.native_module(alignment_tables, ("state",))
    assert kept.state is alignment_tables.state
    assert native_code.code_of(kept) == f"python: {NATIVE_ENV}=0"


def test_packed_arguments_give_the_floats_of_the_flat_call(monkeypatch, tmp_path):
    """``native(fn, packed=...)``: arguments 1-3 and 4-5 as two arrays, the last one a float;
    the same floats as the traced Python function called with all of them flat, with machine
    code and without (``packed_arguments``, lists or arrays)."""
    from contact.compiled import compile_law

    def law(a, b, c, d, e, f, g, ops):
        return (ops.sqrt(a * a + b) - c / d, ops.select(e > f, lambda: e * g, lambda: -f), a)

    fn = compile_law(law, tuple("abcdefg"), returns_list=True)
    flat = (0.3, 1.7, -2.5, 4.0, 0.9, 0.2, 3.5)
    reference = tuple(fn(*flat))
    arrays = (np.array(flat[1:4]), np.array(flat[4:6]))
    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1")
    compiled = native(fn, packed=(1, (3, 2)))
    assert native_code.code_of(compiled) == "numba"
    assert tuple(compiled(flat[0], *arrays, flat[6])) == reference
    assert list((tmp_path / "native").glob("packed_*.py"))
    python = native_code.packed_arguments(fn, 1, (3, 2))
    assert tuple(python(flat[0], *arrays, flat[6])) == reference
    assert tuple(python(flat[0], list(flat[1:4]), list(flat[4:6]), flat[6])) == reference
    monkeypatch.setenv(NATIVE_ENV, "0")
    kept = native(fn, packed=(1, (3, 2)))
    assert native_code.code_of(kept) == f"python: {NATIVE_ENV}=0"
    assert tuple(kept(flat[0], *arrays, flat[6])) == reference


def test_a_module_linked_to_python_functions_stays_python(monkeypatch):
    """``native_module`` with a linked function that has no machine code returns the module's
    own functions and says why (the PreStep then runs its Python path)."""
    pytest.importorskip("numba")
    from track import alignment_tables
    from vehicle_models.machine_code import pre_step_kernels
    from vehicle_models.machine_code.native_code import code_of, native_module
    from vehicle_models.machine_code.step_feed import KERNELS

    monkeypatch.setenv(NATIVE_ENV, "1")
    module = native_module(pre_step_kernels, KERNELS,
                           linked={"predicted_frames": alignment_tables.predicted_frames})
    assert not getattr(module, "machine_code", False)
    assert code_of(module) == "python: a linked function has no machine code"
    assert module.conical_step is pre_step_kernels.conical_step


def test_law_cache_is_shared_by_equal_parameter_sets_only(monkeypatch):
    """Two models of the same vehicle and track (a sweep's speeds) share their traced laws;
    another conicity, or machine code switched off, gets its own; at most LAW_CACHE_SIZE sets
    are kept."""
    import dataclasses

    monkeypatch.setenv(NATIVE_ENV, "1")
    veh, trk = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    first = VehicleModel(veh, trk, speed=SPEED, solver=SolverSettings()).contact
    second = VehicleModel(veh, trk, speed=2.0 * SPEED, solver=SolverSettings()).contact
    assert first is not second and first == second
    assert native_code.law_cache(first) is native_code.law_cache(second)
    assert native_code.law_cache(first)  # the model's laws are in it
    other = dataclasses.replace(first, conicity=first.conicity + 0.01)
    assert native_code.law_cache(other) is not native_code.law_cache(first)
    shared = native_code.law_cache(first)
    monkeypatch.setenv(NATIVE_ENV, "0")
    assert native_code.law_cache(first) is not shared
    monkeypatch.setenv(NATIVE_ENV, "1")
    for k in range(native_code.LAW_CACHE_SIZE):
        native_code.law_cache(dataclasses.replace(first, conicity=0.3 + 0.01 * k))
    assert native_code.law_cache(first) is not shared  # pushed out by newer sets
