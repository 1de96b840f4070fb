"""Study ``tolerances``: Monte Carlo of vehicles in service, which deviate from the drawing.

Each case is the nominal vehicle and track with drawn ``--set`` overrides: suspension
stiffnesses, rolling radius and conicity within the tolerances stated in
``tolerances.yaml`` (beside this module), and new seeds for the track's random irregularities.
Case k draws from ``numpy.random.default_rng([seed, k])`` with the study seed of the YAML, so
the case list is reproducible and case k does not depend on how many cases are run.

Outputs in the study folder: ``tolerances.csv`` (one row per case, sorted by case),
``percentiles.csv`` (percentiles over the cases that ran to the end, ``status ok``),
``summary.json``, ``tolerances_histograms.png``, ``report.md``, ``cases/<case>.json`` and
``cases/<case>.npz`` (compact time series), ``sweep_info.json`` (bytes per case).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from studies.catalogue.curving import first_curve
from studies.parameters import load_track, load_vehicle
from studies.plotting import plot_histograms
from studies.registry import load_study_config, study_solver_options
from studies.results import json_text, table_csv, write_atomic
from studies.sweep import Case, run_cases

KMH = 1.0 / 3.6

DISTRIBUTIONS = ("normal", "uniform_offset", "uniform")

#: reported quantities: column -> (label with unit, where it comes from)
QUANTITIES = {
    "max_flange_force_N": "max flange force over the run [N]",
    "max_Y_over_Q": "max Y/Q over the run [-]",
    "ws1_outer_wear_index_N": "wear index, leading outer wheel, steady mean [N]",
    "flange_wear_depth_per_10000km_m": "flange wear, leading outer wheel [m per 10 000 km]",
}


def nominal_value(sets: dict, key: str) -> float:
    """Value of a dotted override key (``vehicle.wheelset.conicity``, list items by index) in
    the resolved sets ``{"vehicle": ..., "track": ...}``."""
    node = sets
    for part in key.split("."):
        node = node[int(part)] if isinstance(node, list) else node[part]
    return float(node)


def bounds(tolerance: dict, nominal: float) -> tuple[float, float]:
    """The interval a tolerance allows around ``nominal``."""
    kind = tolerance["distribution"]
    if kind == "normal":
        limit = tolerance["relative_limit"]
        low, high = nominal * (1.0 - limit), nominal * (1.0 + limit)
        return min(low, high), max(low, high)
    if kind == "uniform_offset":
        return nominal - tolerance["limit"], nominal + tolerance["limit"]
    if kind == "uniform":
        return float(tolerance["low"]), float(tolerance["high"])
    raise ValueError(f"tolerances.yaml: {tolerance.get('name')}: distribution: expected one of "
                     f"{', '.join(DISTRIBUTIONS)}, got {kind!r}")


def draw(tolerance: dict, nominal: float, rng: np.random.Generator) -> float:
    """One value within the tolerance, rounded to 6 significant digits (kept in bounds)."""
    low, high = bounds(tolerance, nominal)
    kind = tolerance["distribution"]
    if kind == "normal":
        limit = tolerance["relative_limit"]
        while True:  # truncated normal by rejection
            share = rng.normal(0.0, tolerance["relative_sd"])
            if abs(share) <= limit:
                break
        value = nominal * (1.0 + share)
    else:
        value = rng.uniform(low, high)
    value = float(f"{value:.6g}")
    return min(max(value, low), high)


def _yaml_number(value: float) -> str:
    """Text of a float that YAML reads back as that float (YAML 1.1 needs a dot in 1.0e-5)."""
    text = repr(float(value))
    mantissa, e, exponent = text.partition("e")
    if e and "." not in mantissa:
        text = f"{mantissa}.0e{exponent}"
    return text


def study_cases(config: dict, *, n_cases: int | None = None,
                duration_s: float | None = None) -> list[Case]:
    """The Monte Carlo cases of the study design ``config``.

    Parameters
    ----------
    config : dict
        The study design (``tolerances.yaml``).
    n_cases : int, optional
        Number of cases (default ``config["cases"]``).
    duration_s : float, optional
        Simulated time of each case (default: until ``end_at_curve_share`` of the curve).
    """
    vehicle, track = load_vehicle(config["vehicle"]), load_track(config["track"])
    sets = {"vehicle": vehicle, "track": track}
    speed = float(config["speed_kmh"])
    if duration_s is None:
        curve = first_curve(track)
        end = curve["start"] + config["end_at_curve_share"] * (curve["end"] - curve["start"])
        duration_s = end / (speed * KMH)
    random_items = [i for i, item in enumerate(track.get("irregularities") or [])
                    if item.get("type") == "random"]
    seed_low, seed_high = (int(x) for x in config["irregularity_seed_range"])
    n = int(config["cases"] if n_cases is None else n_cases)
    options = study_solver_options(config, "tolerances")
    cases = []
    for k in range(n):
        rng = np.random.default_rng([int(config["seed"]), k])
        overrides, labels = [], {}
        for tol in config["tolerances"]:
            value = draw(tol, nominal_value(sets, tol["key"]), rng)
            overrides.append(f"{tol['key']}={_yaml_number(value)}")
            labels[tol["name"]] = value
        for i in random_items:
            seed = int(rng.integers(seed_low, seed_high))
            overrides.append(f"track.irregularities.{i}.seed={seed}")
            labels[f"irregularity_{i}_seed"] = seed
        cases.append(Case(case_id=f"mc{k:03d}", vehicle=config["vehicle"], track=config["track"],
                          speed_kmh=speed, duration_s=float(duration_s),
                          overrides=tuple(overrides), labels=labels, options=dict(options),
                          series_step_s=config.get("series_step_s")))
    return cases


def _row(summary: dict, label_names: list[str]) -> dict:
    labels = summary.get("labels") or {}
    wear = (summary.get("steady_outer_wear_index_N") or {}).get("ws1")
    row = {"case_id": summary["case_id"], "status": summary["status"]}
    row.update({name: labels.get(name) for name in label_names})
    row.update({"max_flange_force_N": summary.get("max_flange_force_N"),
                "max_Y_over_Q": summary.get("max_Y_over_Q"),
                "ws1_outer_wear_index_N": wear,
                "flange_wear_depth_per_10000km_m": summary.get("flange_wear_depth_per_10000km_m")})
    return row


def percentile_table(rows: list[dict], percentiles: list[float]) -> list[dict]:
    """Percentiles of each reported quantity over the rows with status ``ok``."""
    out = []
    for key, label in QUANTITIES.items():
        values = np.asarray([r[key] for r in rows if r["status"] == "ok" and r[key] is not None
                             and math.isfinite(r[key])], dtype=float)
        entry = {"quantity": key, "label": label, "cases": int(values.size)}
        qs = np.percentile(values, percentiles) if values.size else [None] * len(percentiles)
        for p, q in zip(percentiles, qs):
            entry[f"p{p:g}"] = None if q is None else float(q)
        entry["min"] = float(values.min()) if values.size else None
        entry["max"] = float(values.max()) if values.size else None
        out.append(entry)
    return out


def run(out_dir: Path, *, jobs: int | None = None, progress: bool = True,
        n_cases: int | None = None, duration_s: float | None = None) -> dict:
    """Run the study into ``out_dir`` and return its summary.

    ``n_cases`` and ``duration_s`` reduce the design (tests, quick looks); by default the
    YAML's number of cases, each until ``end_at_curve_share`` of the curve.
    """
    out_dir = Path(out_dir)
    config = load_study_config("tolerances")
    percentiles = [float(p) for p in config["percentiles"]]
    cases = study_cases(config, n_cases=n_cases, duration_s=duration_s)
    summaries = run_cases(cases, out_dir, jobs=jobs, progress=progress)
    label_names = [t["name"] for t in config["tolerances"]]
    label_names += sorted({k for c in cases for k in c.labels if k.startswith("irregularity_")})
    rows = [_row(s, label_names) for s in summaries]
    columns = ["case_id", "status", *label_names, *QUANTITIES]
    table = {c: [r[c] if r[c] is not None else float("nan") for r in rows] for c in columns}
    write_atomic(out_dir / "tolerances.csv", table_csv(table, columns))
    pct = percentile_table(rows, percentiles)
    pct_columns = ["quantity", "cases", *[f"p{p:g}" for p in percentiles], "min", "max"]
    write_atomic(out_dir / "percentiles.csv", table_csv(
        {c: [e[c] if e[c] is not None else float("nan") for e in pct] for c in pct_columns},
        pct_columns))
    ok = [r for r in rows if r["status"] == "ok"]
    plot_histograms({QUANTITIES[k]: [r[k] for r in ok] for k in QUANTITIES},
                    percentiles=percentiles, path=out_dir / "tolerances_histograms.png",
                    title=f"{config['vehicle']} on {config['track']}, {config['speed_kmh']} km/h: "
                          f"{len(ok)} of {len(rows)} cases")
    statuses = summaries.info["status_counts"]
    summary = {
        "study": "tolerances", "vehicle": config["vehicle"], "track": config["track"],
        "speed_kmh": float(config["speed_kmh"]), "seed": config["seed"], "cases": len(rows),
        "duration_s": cases[0].duration_s if cases else None,
        "status_counts": statuses,
        "failed": [r["case_id"] for r in rows if r["status"] != "ok"],
        "percentiles": {e["quantity"]: {k: v for k, v in e.items() if k != "quantity"}
                        for e in pct},
        "bytes_per_case": summaries.info["bytes"],
        "tolerances": config["tolerances"],
    }
    write_atomic(out_dir / "summary.json", json_text(summary))
    write_atomic(out_dir / "report.md", _report(summary, config, pct, percentiles))
    return summary


def _fmt(x, fmt="{:.4g}") -> str:
    return "-" if x is None else fmt.format(x)


def _report(summary: dict, config: dict, pct: list[dict], percentiles: list[float]) -> str:
    lines = [f"# Study `tolerances`: {config['vehicle']} on {config['track']}, "
             f"{config['speed_kmh']} km/h", "",
             f"Source: {' '.join(config['source'].split())}", "",
             f"{summary['cases']} Monte Carlo cases (study seed {config['seed']}, case k from "
             f"`numpy.random.default_rng([seed, k])`), each {summary['duration_s']:.2f} s "
             f"simulated; status counts: "
             + ", ".join(f"{k} {v}" for k, v in summary["status_counts"].items()) + ".", "",
             "## Tolerances", "",
             "| parameter | override key | distribution | band | rationale |",
             "|---|---|---|---|---|"]
    rationales: list[str] = []
    for t in config["tolerances"]:
        if t["distribution"] == "normal":
            band = (f"sd {t['relative_sd'] * 100:g} %, truncated at "
                    f"+-{t['relative_limit'] * 100:g} %")
        elif t["distribution"] == "uniform_offset":
            band = f"nominal +-{t['limit']:g}"
        else:
            band = f"{t['low']:g} to {t['high']:g}"
        text = " ".join(t["rationale"].split())
        if text not in rationales:
            rationales.append(text)
        lines.append(f"| {t['name']} | `{t['key']}` | {t['distribution']} | {band} | "
                     f"[{rationales.index(text) + 1}] |")
    lines += [""] + [f"[{i}] {text}" + "  " for i, text in enumerate(rationales, 1)]
    lines += ["", "Irregularities: every item of type `random` of the track gets a new seed per "
              "case (same spectra and level).", "",
              "## Percentiles (cases with status ok)", "",
              "| quantity | cases | " + " | ".join(f"P{p:g}" for p in percentiles)
              + " | min | max |",
              "|---|---|" + "---|" * (len(percentiles) + 2)]
    for e in pct:
        lines.append(f"| {e['label']} | {e['cases']} | "
                     + " | ".join(_fmt(e[f'p{p:g}']) for p in percentiles)
                     + f" | {_fmt(e['min'])} | {_fmt(e['max'])} |")
    b = summary["bytes_per_case"]
    lines += ["", "Maxima are over the whole run at the full output rate; the wear index is the "
              "T-gamma index of the leading wheelset's wheel on the outer rail, averaged over the "
              "second half of the car body's stay on the curve; the flange wear depth is the "
              "summary's `flange_wear_depth_per_10000km_m` (the track set's published wear law, "
              "USFD T-gamma/A, applied per sample to the flange contact of that wheel over the "
              "same window, studies/metrics.py).", "",
              f"Storage: {b['per_case_mean'] / 1024:.1f} KiB per case on disk (summary JSON "
              f"{b['case_json_per_case_mean'] / 1024:.1f} KiB, compact time series "
              f"{b['series_npz_per_case_mean'] / 1024:.1f} KiB at "
              f"{config.get('series_step_s')} s, float32).", "",
              "![histograms](tolerances_histograms.png)", ""]
    return "\n".join(lines)
