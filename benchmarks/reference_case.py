"""Benchmark: wall time per simulated second of the reference case, per model variant (not a
test).

Runs ``uz_highspeed_2axle`` on ``curve_R350_h150`` at 100 km/h for 20 s (all contact
nonlinearities on) with

- the Exudyn model with its default settings: compiled contact functions
  (``contact_functions="compiled"``), symbolic element functions, Tait-Bryan wheelsets, 2 ms
  step, Newton tolerance 1e-4,
- the same with every user function in plain Python (``contact_functions="python"``,
  ``element_functions="python"``, the reference formulation),
- the same with symbolic (C++) contact functions (``contact_functions="symbolic"``),
- the default model with the ``solver`` settings of the ``curving`` study (its YAML: 5 ms step,
  Newton tolerance 1e-3 for quasi-static curving, validated in
  ``tests/studies/test_curving_settings.py``),
- the hand-derived Lagrange model (``vehicle_models.lagrange.LagrangeModel.simulate``, scipy's
  implicit Radau, the same vehicle, track, speed and duration),

each in a fresh subprocess (so the peak resident memory is that variant's), and prints the
wall-clock ratios, their ratios to each other, the peak memory, and each Exudyn variant's
largest difference to the default one. Usage::

    python benchmarks/reference_case.py [--duration-s 20] [--only VARIANT]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time

VEHICLE, TRACK = "uz_highspeed_2axle", "curve_R350_h150"
#: Columns compared between the Exudyn variants.
COMPARED = ("ws1.y", "ws1.yaw", "ws1.right.Q", "ws1.right.Y", "ws1.right.flange", "body.y")
#: Exudyn variants: label, solver options (None: the ``curving`` study's).
EXUDYN = {
    "default": ("Exudyn, default settings (compiled contacts)", {}),
    "python": ("Exudyn, all user functions in Python",
               {"contact_functions": "python", "element_functions": "python"}),
    "symbolic": ("Exudyn, symbolic (C++) contact functions", {"contact_functions": "symbolic"}),
    "curving": ("Exudyn, default, the curving study's settings", None),
}
VARIANTS = {**{k: v[0] for k, v in EXUDYN.items()}, "lagrange": "Lagrange model (scipy Radau)"}


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_variant(variant: str, duration: float, speed_kmh: float, series: str | None = None
                ) -> dict:
    """Run one variant in this process; wall times [s] and peak memory [MB] (and the
    :data:`COMPARED` columns saved to ``series``, an ``.npz`` path)."""
    import studies

    start = time.perf_counter()
    if variant == "lagrange":
        from studies.simulation import resolve_case
        from vehicle_models.lagrange import LagrangeModel

        veh, trk = resolve_case(VEHICLE, TRACK)
        model = LagrangeModel(veh, trk, speed=speed_kmh / 3.6)
        t, _ = model.simulate(duration)
        solve = time.perf_counter() - start
        return {"status": "ok", "simulated_s": float(t[-1]), "solve_s": solve,
                "total_s": solve, "peak_mb": _peak_mb()}
    options = EXUDYN[variant][1]
    if options is None:
        from studies.registry import load_study_config, study_solver_options

        options = study_solver_options(load_study_config("curving"), "curving")
    result = studies.simulate(VEHICLE, TRACK, speed_kmh=speed_kmh, duration_s=duration,
                              **options)
    s = result.summary
    if series:
        import numpy as np

        np.savez(series, **{k: result[k] for k in COMPARED})
    return {"status": s["status"], "simulated_s": s["simulated_time_s"],
            "solve_s": s["wall_time_s"], "total_s": time.perf_counter() - start,
            "peak_mb": _peak_mb(),
            "max_flange_force_N": s["max_flange_force_N"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration-s", type=float, default=20.0)
    parser.add_argument("--speed-kmh", type=float, default=100.0)
    parser.add_argument("--only", choices=sorted(VARIANTS), default=None,
                        help="run one variant in this process and print it as JSON")
    parser.add_argument("--series", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.only:
        print(json.dumps(run_variant(args.only, args.duration_s, args.speed_kmh, args.series)))
        return
    tmp = tempfile.mkdtemp(prefix="reference_case_")
    print(f"platform: {platform.platform()}, {platform.machine()}, Python "
          f"{platform.python_version()}, one core per run")
    print(f"case: {VEHICLE} on {TRACK}, {args.speed_kmh:g} km/h, {args.duration_s:g} s")
    results = {}
    for variant, label in VARIANTS.items():
        out = subprocess.run([sys.executable, __file__, "--only", variant, "--duration-s",
                              str(args.duration_s), "--speed-kmh", str(args.speed_kmh),
                              "--series", os.path.join(tmp, f"{variant}.npz")],
                             capture_output=True, text=True, check=True)
        r = results[variant] = json.loads(out.stdout.strip().splitlines()[-1])
        extra = (f", max flange force {r['max_flange_force_N'] / 1e3:.2f} kN"
                 if "max_flange_force_N" in r else "")
        print(f"{label:44s} {r['status']}, simulated {r['simulated_s']:.1f} s: "
              f"solve {r['solve_s']:6.2f} s -> wall/simulated {r['solve_s'] / r['simulated_s']:.3f}"
              f" (with post-processing {r['total_s'] / r['simulated_s']:.3f}); peak memory "
              f"{r['peak_mb']:.0f} MB{extra}")
    ratio = {k: r["solve_s"] / r["simulated_s"] for k, r in results.items()}
    print("ratios: " + ", ".join(f"{k} / lagrange = {ratio[k] / ratio['lagrange']:.2f}"
                                 for k in EXUDYN)
          + f", python / default = {ratio['python'] / ratio['default']:.2f}"
          + f", symbolic / default = {ratio['symbolic'] / ratio['default']:.2f}"
          + f", curving / default = {ratio['curving'] / ratio['default']:.2f}")
    import numpy as np

    ref = np.load(os.path.join(tmp, "default.npz"))
    for variant in EXUDYN:
        if variant == "default":
            continue
        other = np.load(os.path.join(tmp, f"{variant}.npz"))
        n = min(len(ref["ws1.y"]), len(other["ws1.y"]))
        diffs = ", ".join(f"{k} {np.abs(ref[k][:n] - other[k][:n]).max():.2g}"
                          f" (of {np.abs(ref[k]).max():.3g})" for k in COMPARED)
        print(f"{variant} vs default, largest difference over the run: {diffs}")


if __name__ == "__main__":
    main()
