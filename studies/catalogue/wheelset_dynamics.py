"""Study ``wheelset_dynamics`` (seed 001 Pic. 7): wheelset accelerations against speed without
and with the gyroscopic moment (seed 001 eq. 17) and the wheel imbalance (eq. 18), on the seed
001 inertial elastic track (a reduced track mass on Winkler supports under each wheelset).

Outputs: ``wheelset_dynamics.csv`` (one row per configuration and speed: largest and RMS
lateral and vertical acceleration of any wheelset after the start-up transient),
``wheelset_vertical_acceleration.png``, ``wheelset_lateral_acceleration.png`` and their
``*_change.png`` (relative change against the configuration without either term),
``summary.json`` and ``report.md`` (what each term changes, by how much).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from contact.wheelset_dynamics import imbalance_force, wheel_rotation_frequency
from studies.parameters import load_vehicle
from studies.plotting import plot_against_speed
from studies.registry import load_study_config
from studies.results import json_text, table_csv, write_atomic
from studies.sweep import Case, run_cases

#: Indicators of a case summary (studies.evaluation.metrics.wheelset_acceleration_indicators).
QUANTITIES = {
    "lateral_max_mps2": "wheelset_lateral_acceleration_max_mps2",
    "lateral_rms_mps2": "wheelset_lateral_acceleration_rms_mps2",
    "vertical_max_mps2": "wheelset_vertical_acceleration_max_mps2",
    "vertical_rms_mps2": "wheelset_vertical_acceleration_rms_mps2",
}


def _overrides(items, imbalance: Mapping) -> tuple[str, ...]:
    out = []
    for item in items:
        if item == "+imbalance":
            out += [f"vehicle.wheelset.imbalance.{k}={v}" for k, v in imbalance.items()]
        else:
            out.append(item)
    return tuple(out)


def cases(cfg: Mapping) -> list[Case]:
    """The sweep cases of a study design (configurations x speeds)."""
    out = []
    for name, items in cfg["configurations"].items():
        overrides = _overrides(items, cfg["imbalance"])
        for v in cfg["speeds_kmh"]:
            out.append(Case(case_id=f"{name}_v{float(v):07.2f}", vehicle=cfg["vehicle"],
                            track=cfg["track"], speed_kmh=float(v),
                            duration_s=float(cfg["duration_s"]), overrides=overrides,
                            options={"output_step_s": float(cfg["output_step_s"]),
                                     "acceleration_settle_s": float(cfg["settle_s"])},
                            labels={"configuration": name, "speed_kmh": float(v)}))
    return out


def _rows(summaries, cfg) -> list[dict]:
    rows = []
    for s in summaries:
        row = {"configuration": s["labels"]["configuration"],
               "speed_kmh": s["labels"]["speed_kmh"], "status": s.get("status")}
        for column, key in QUANTITIES.items():
            row[column] = s.get(key)
        rows.append(row)
    order = {name: i for i, name in enumerate(cfg["configurations"])}
    rows.sort(key=lambda r: (order[r["configuration"]], r["speed_kmh"]))
    return rows


def _relative_changes(rows: list[dict], reference: str) -> dict:
    """``{configuration: {quantity: [(speed_kmh, change)]}}``, the relative change [-] of each
    quantity against ``reference`` at the same speed (where both runs are ok)."""
    ref = {r["speed_kmh"]: r for r in rows if r["configuration"] == reference
           and r["status"] == "ok"}
    out: dict = {}
    for r in rows:
        base = ref.get(r["speed_kmh"])
        if r["configuration"] == reference or base is None or r["status"] != "ok":
            continue
        for q in QUANTITIES:
            if r[q] is None or not base[q]:
                continue
            out.setdefault(r["configuration"], {}).setdefault(q, []).append(
                (r["speed_kmh"], r[q] / base[q] - 1.0))
    return out


def _changes(per_speed: dict) -> dict:
    """Mean and largest of the relative changes of :func:`_relative_changes` [-]."""
    return {name: {q: {"mean": float(np.mean([c for _, c in vals])),
                       "largest": max(vals, key=lambda p: abs(p[1]))}
                   for q, vals in per.items()} for name, per in per_speed.items()}


def run(out_dir: Path, *, jobs: int | None = None, progress: bool = True,
        config: dict | None = None) -> dict:
    """Run the study design ``wheelset_dynamics.yaml`` (or ``config``) into ``out_dir``."""
    cfg = config or load_study_config("wheelset_dynamics")
    summaries = run_cases(cases(cfg), out_dir, jobs=jobs, progress=progress)
    rows = _rows(summaries, cfg)
    columns = list(rows[0])
    write_atomic(out_dir / "wheelset_dynamics.csv",
                 table_csv({c: [r[c] for r in rows] for c in columns}, columns))
    for direction in ("vertical", "lateral"):
        lines = {}
        for stat in ("max", "rms"):
            for r in rows:
                if r["status"] == "ok" and r[f"{direction}_{stat}_mps2"] is not None:
                    v, y = lines.setdefault(f"{r['configuration']} {stat}", ([], []))
                    v.append(r["speed_kmh"])
                    y.append(r[f"{direction}_{stat}_mps2"])
        plot_against_speed(lines, ylabel=f"wheelset {direction} acceleration [m/s2]",
                           title=f"{cfg['vehicle']} on {cfg['track']} (seed 001 Pic. 7)",
                           path=out_dir / f"wheelset_{direction}_acceleration.png")
    reference = next(iter(cfg["configurations"]))
    per_speed = _relative_changes(rows, reference)
    changes = _changes(per_speed)
    for direction in ("vertical", "lateral"):
        lines = {}
        for stat in ("max", "rms"):
            for name, per in per_speed.items():
                points = per.get(f"{direction}_{stat}_mps2", [])
                if points:
                    lines[f"{name} {stat}"] = ([v for v, _ in points],
                                               [100.0 * c for _, c in points])
        plot_against_speed(lines, ylabel=f"change of wheelset {direction} acceleration [%]",
                           title=f"against '{reference}' (seed 001 Pic. 7)",
                           path=out_dir / f"wheelset_{direction}_acceleration_change.png",
                           limit=(0.0, reference))
    summary = {"study": "wheelset_dynamics", "vehicle": cfg["vehicle"], "track": cfg["track"],
               "imbalance": cfg["imbalance"], "reference_configuration": reference,
               "relative_change": changes, "cases": len(rows),
               "failed": [f"{r['configuration']}@{r['speed_kmh']}" for r in rows
                          if r["status"] != "ok"], "rows": rows}
    write_atomic(out_dir / "summary.json", json_text(summary))
    radius = load_vehicle(cfg["vehicle"])["wheelset"]["rolling_radius"]
    load = next((x.get("static_wheel_load_N") for x in summaries if x.get("status") == "ok"),
                None)
    write_atomic(out_dir / "report.md", _report(cfg, rows, changes, reference,
                                                rolling_radius=radius, wheel_load=load))
    return summary


def _report(cfg, rows, changes, reference, *, rolling_radius: float,
            wheel_load: float | None) -> str:
    imb = cfg["imbalance"]
    top = max(cfg["speeds_kmh"]) / 3.6
    force, _ = imbalance_force(imb["mass"], imb["radius"], top / rolling_radius, 0.0)
    lines = [f"# Study `wheelset_dynamics`: {cfg['vehicle']} on {cfg['track']}", "",
             f"Wheelset accelerations (largest and RMS over any wheelset, after "
             f"{cfg['settle_s']} s) against speed, as seed 001 Pic. 7. Imbalance: "
             f"{imb['mass']} kg at {imb['radius']} m on the {imb['wheel']} wheel of every "
             f"wheelset (an assumption). Reference configuration: `{reference}`.", "",
             f"At {max(cfg['speeds_kmh']):.0f} km/h the imbalance force m Omega^2 r is "
             f"{force:.0f} N at {wheel_rotation_frequency(top, rolling_radius):.1f} Hz"
             + (f", {100 * force / wheel_load:.1f} % of the static wheel load" if wheel_load
                else "") + "; the gyroscopic moments of seed 001 eq. 17 scale with the yaw and "
             "roll rates the irregularities excite.", "",
             "## Change against the reference (mean over the speeds; largest, at speed)", "",
             "| configuration | quantity | mean change | largest change |", "|---|---|---|---|"]
    for name, per in changes.items():
        for q, c in per.items():
            speed, largest = c["largest"]
            lines.append(f"| {name} | {q} | {100 * c['mean']:+.1f} % | "
                         f"{100 * largest:+.1f} % at {speed:.0f} km/h |")
    lines += ["", "## Values", "", "| configuration | speed [km/h] | status | lateral max | "
              "lateral RMS | vertical max | vertical RMS |", "|---|---|---|---|---|---|---|"]

    def fmt(x):
        return "-" if x is None else f"{x:.3f}"

    for r in rows:
        lines.append(f"| {r['configuration']} | {r['speed_kmh']:.0f} | {r['status']} | "
                     f"{fmt(r['lateral_max_mps2'])} | {fmt(r['lateral_rms_mps2'])} | "
                     f"{fmt(r['vertical_max_mps2'])} | {fmt(r['vertical_rms_mps2'])} |")
    lines += ["", "Accelerations in m/s2, of the wheelset centres along the track's lateral "
              "and normal axes, sampled at the time step.", ""]
    return "\n".join(lines)
