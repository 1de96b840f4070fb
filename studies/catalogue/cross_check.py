"""Study ``cross_check``: Exudyn model against the hand-derived Lagrange model (issue 5).

1. Damped modes on straight track at several speeds, matched mode by mode (modal assurance
   criterion on the 17 (21) shared lateral coordinates, optimal assignment); natural
   frequencies ``|lambda| / 2 pi`` and damping ratios ``-Re(lambda) / |lambda|`` of both.
2. Linear critical speeds of both.
3. Steady curving on R = 350 m, cant 0.15 m: wheelset shifts, yaw angles, flange forces.
4. Transient response to a lateral cosine kink: time histories of both on one plot.

The Lagrange model is linearised with the tangent of the saturated creep law
(``linearisation="tangent"``), which is what differencing the Exudyn model's connectors gives.
Outputs: ``modes.csv``, ``curving.csv``, ``kink.png``, ``kink.csv``, ``summary.json``
(``max_relative_frequency_difference``, ``max_damping_ratio_difference``,
``linear_critical_speed_kmh`` as ``{"lagrange": ..., "exudyn": ...}``, ``curving``), ``report.md``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.optimize import linear_sum_assignment

from studies.parameters import load_track, load_vehicle
from studies.plotting import plot_time_histories
from studies.registry import load_study_config
from studies.results import json_text, table_csv, write_atomic
from studies.simulation import simulate
from vehicle_models.lagrange import LagrangeModel
from vehicle_models.linear.linearization import exudyn_modes
from vehicle_models.linear.stability import first_instability

KMH = 1.0 / 3.6


def _mac(a: np.ndarray, b: np.ndarray) -> float:
    return float(abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real))


def matched_modes(vehicle: dict, track: dict, *, speed_kmh: float, number_of_modes: int,
                  max_damping_ratio: float) -> list[dict]:
    """The lowest oscillatory Exudyn modes paired with Lagrange modes by MAC (see module)."""
    speed = speed_kmh * KMH
    lag = LagrangeModel(vehicle, track, speed=speed, linearisation="tangent")
    names = lag.dof_names
    ex = [m for m in exudyn_modes(vehicle, track, speed=speed)
          if m.damping_ratio < max_damping_ratio][:number_of_modes]
    lm = [m for m in lag.eigen() if m.damping_ratio < max_damping_ratio
          and m.natural_frequency_hz > 0.05]
    ex_vec = [np.array([m.shape.get(n, 0.0) for n in names]) for m in ex]
    lag_vec = [np.asarray(m.vector)[:len(names)] for m in lm]
    cost = np.array([[1.0 - _mac(a, b) + abs(np.log(m2.natural_frequency_hz / m1.frequency_hz))
                      for b, m2 in zip(lag_vec, lm)] for a, m1 in zip(ex_vec, ex)])
    rows, cols = linear_sum_assignment(cost)
    pairs = []
    for i, j in zip(rows, cols):
        e, g = ex[i], lm[j]
        pairs.append({"speed_kmh": speed_kmh, "mode": int(i) + 1, "label": e.label,
                      "exudyn_frequency_hz": e.frequency_hz,
                      "lagrange_frequency_hz": float(g.natural_frequency_hz),
                      "exudyn_damping_ratio": e.damping_ratio,
                      "lagrange_damping_ratio": float(g.damping_ratio),
                      "mac": _mac(ex_vec[i], lag_vec[j]),
                      "relative_frequency_difference": abs(g.natural_frequency_hz
                                                           - e.frequency_hz) / e.frequency_hz,
                      "damping_ratio_difference": abs(g.damping_ratio - e.damping_ratio)})
    return sorted(pairs, key=lambda p: p["mode"])


def curving_comparison(vehicle: dict, cfg: dict) -> list[dict]:
    """Steady curving of both models: per wheelset lateral shift, yaw and outer flange force."""
    track = load_track(cfg["track"])
    result = simulate(vehicle, track, speed_kmh=cfg["speed_kmh"], duration_s=cfg["duration_s"],
                      initial_station_m=cfg["initial_station_m"])
    steady = result.summary["steady_curving"]
    lag = LagrangeModel(vehicle, track, speed=cfg["speed_kmh"] * KMH)
    eq = lag.equilibrium_curving(steady["curvature_1pm"], steady["cant_m"])
    outer = steady["outer_rail"]
    by_name = {w["name"]: w for w in eq["wheelsets"]}
    rows = []
    for ws, ex in steady["wheelsets"].items():
        lw = by_name[ws]
        rows.append({"wheelset": ws,
                     "exudyn_lateral_m": ex["lateral_displacement_m"], "lagrange_lateral_m": lw["y"],
                     "exudyn_yaw_rad": ex["angle_of_attack_rad"], "lagrange_yaw_rad": lw["yaw"],
                     "exudyn_flange_force_N": ex["outer_flange_force_N"],
                     "lagrange_flange_force_N": lw[outer]["flange_force"]})
    return rows


def kink_comparison(vehicle: dict, cfg: dict, straight: str) -> dict:
    """Time histories of the leading wheelset's lateral shift through a cosine kink."""
    track = load_track(straight)
    track["irregularities"] = [{"type": "lateral_cosine_kink", "rail": "both",
                                "start": cfg["start_m"], "length": cfg["length_m"],
                                "amplitude": cfg["amplitude_m"]}]
    ex = simulate(vehicle, track, speed_kmh=cfg["speed_kmh"], duration_s=cfg["duration_s"])
    lag = LagrangeModel(vehicle, track, speed=cfg["speed_kmh"] * KMH)
    t, q = lag.simulate(cfg["duration_s"], t_eval=ex["t"])
    i = lag.dof_names.index("ws1.y")
    return {"t": ex["t"], "exudyn.ws1.y": ex["ws1.y"], "lagrange.ws1.y": q[:, i],
            "exudyn.body.y": ex["body.y"], "lagrange.body.y": q[:, lag.dof_names.index("body.y")]}


def run(out_dir: Path, *, jobs: int | None = None, progress: bool = True,
        config: dict | None = None) -> dict:
    """Run the study design ``cross_check.yaml`` (or ``config``) into ``out_dir``."""
    cfg = config or load_study_config("cross_check")
    vehicle, straight = load_vehicle(cfg["vehicle"]), load_track(cfg["straight_track"])
    out_dir.mkdir(parents=True, exist_ok=True)
    pairs = [p for v in cfg["speeds_kmh"] for p in matched_modes(
        vehicle, straight, speed_kmh=float(v), number_of_modes=cfg["number_of_modes"],
        max_damping_ratio=cfg["max_damping_ratio"])]
    write_atomic(out_dir / "modes.csv", table_csv({k: [p[k] for p in pairs] for k in pairs[0]},
                                                 list(pairs[0])))
    grid = [float(v) for v in cfg["critical_speed_grid_kmh"]]

    def lag_damping(v):
        return min(m.damping_ratio for m in LagrangeModel(vehicle, straight, speed=v * KMH,
                                                          linearisation="tangent").eigen()
                   if m.natural_frequency_hz > 0.05)

    def ex_damping(v):
        return min(m.damping_ratio for m in exudyn_modes(vehicle, straight, speed=v * KMH))

    critical = {"lagrange": first_instability(lag_damping, grid, tolerance=0.5),
                "exudyn": first_instability(ex_damping, grid, tolerance=0.5)}
    if progress:
        print(f"  modes matched at {cfg['speeds_kmh']} km/h; critical speeds {critical}",
              flush=True)
    curving = curving_comparison(vehicle, cfg["curving"])
    write_atomic(out_dir / "curving.csv", table_csv({k: [r[k] for r in curving]
                                                     for k in curving[0]}, list(curving[0])))
    kink = kink_comparison(vehicle, cfg["kink"], cfg["straight_track"])
    write_atomic(out_dir / "kink.csv", table_csv(kink))
    plot_time_histories(kink, pairs=[("exudyn.ws1.y", "lagrange.ws1.y"),
                                     ("exudyn.body.y", "lagrange.body.y")],
                        path=out_dir / "kink.png",
                        title=f"{cfg['vehicle']}: lateral cosine kink "
                              f"{cfg['kink']['amplitude_m'] * 1e3:.0f} mm at "
                              f"{cfg['kink']['speed_kmh']} km/h - Exudyn and Lagrange")
    summary = {
        "study": "cross_check", "vehicle": cfg["vehicle"],
        "max_relative_frequency_difference": max(p["relative_frequency_difference"]
                                                 for p in pairs),
        "max_damping_ratio_difference": max(p["damping_ratio_difference"] for p in pairs),
        "min_mac": min(p["mac"] for p in pairs),
        "linear_critical_speed_kmh": critical,
        "curving": curving,
        "kink_max_difference_ws1_y_m": float(np.max(np.abs(kink["exudyn.ws1.y"]
                                                           - kink["lagrange.ws1.y"]))),
        "kink_peak_ws1_y_m": float(np.max(np.abs(kink["exudyn.ws1.y"]))),
        "modes": pairs, "cases": len(pairs), "failed": [],
    }
    write_atomic(out_dir / "summary.json", json_text(summary))
    write_atomic(out_dir / "report.md", _report(summary))
    return summary


def _report(s: dict) -> str:
    lines = [f"# Study `cross_check`: {s['vehicle']}", "",
             f"- largest relative difference of natural frequency (lowest modes, 3 speeds): "
             f"{s['max_relative_frequency_difference']:.2%}",
             f"- largest absolute difference of damping ratio: "
             f"{s['max_damping_ratio_difference']:.4f}; smallest MAC {s['min_mac']:.3f}",
             f"- linear critical speed: Lagrange {s['linear_critical_speed_kmh']['lagrange']} "
             f"km/h, Exudyn {s['linear_critical_speed_kmh']['exudyn']} km/h",
             f"- cosine kink: largest difference of ws1.y {s['kink_max_difference_ws1_y_m']*1e3:.3f}"
             f" mm for a peak of {s['kink_peak_ws1_y_m'] * 1e3:.3f} mm", "",
             "| V [km/h] | mode | label | f Exudyn [Hz] | f Lagrange [Hz] | zeta Exudyn | "
             "zeta Lagrange | MAC |", "|---|---|---|---|---|---|---|---|"]
    for p in s["modes"]:
        lines.append(f"| {p['speed_kmh']:.0f} | {p['mode']} | {p['label']} | "
                     f"{p['exudyn_frequency_hz']:.3f} | {p['lagrange_frequency_hz']:.3f} | "
                     f"{p['exudyn_damping_ratio']:.3f} | {p['lagrange_damping_ratio']:.3f} | "
                     f"{p['mac']:.3f} |")
    lines += ["", "Steady curving (R = 350 m, cant 0.15 m):", "",
              "| wheelset | y Exudyn [mm] | y Lagrange [mm] | yaw Exudyn [mrad] | "
              "yaw Lagrange [mrad] | flange Exudyn [kN] | flange Lagrange [kN] |",
              "|---|---|---|---|---|---|---|"]
    for r in s["curving"]:
        lines.append(f"| {r['wheelset']} | {r['exudyn_lateral_m'] * 1e3:.3f} | "
                     f"{r['lagrange_lateral_m'] * 1e3:.3f} | {r['exudyn_yaw_rad'] * 1e3:.3f} | "
                     f"{r['lagrange_yaw_rad'] * 1e3:.3f} | "
                     f"{r['exudyn_flange_force_N'] / 1e3:.2f} | "
                     f"{r['lagrange_flange_force_N'] / 1e3:.2f} |")
    return "\n".join(lines) + "\n"
