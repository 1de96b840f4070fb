"""A speed sweep through the R = 350 m curve: one sweep case per speed, run on all cores and
written atomically case by case (a re-run resumes), gathered to speed_sweep.csv and drawn.

    python examples/speed_sweep.py [--out results/examples/speed_sweep] [--quick] [--jobs N]
"""
import argparse
import csv
import os
import sys
from pathlib import Path

import studies
from studies.plotting import plot_against_speed
from studies.sweep import Case, run_cases

COLUMNS = ["speed_kmh", "status", "steady_flange_force_leading_kN", "steady_flange_force_ws3_kN",
           "max_flange_force_kN",
           "max_Y_over_Q", "steady_body_lateral_acceleration_mps2"]


def row(case, s):
    """One table row of a case summary (NaN where a failed case has no value)."""
    steady = (s.get("steady_curving") or {}).get("wheelsets", {})   # means in the curve
    nan = float("nan")
    return {"speed_kmh": case.speed_kmh, "status": s["status"],
            "steady_flange_force_leading_kN": steady.get("ws1", {}).get("outer_flange_force_N", nan) / 1e3,
            "steady_flange_force_ws3_kN": steady.get("ws3", {}).get("outer_flange_force_N", nan) / 1e3,
            "max_flange_force_kN": s.get("max_flange_force_N", nan) / 1e3,
            "max_Y_over_Q": s.get("max_Y_over_Q", nan),
            "steady_body_lateral_acceleration_mps2": s.get("steady_body_lateral_acceleration_mps2", nan)}


def main():
    parser = argparse.ArgumentParser(description="Speed sweep of a vehicle on a curve.")
    parser.add_argument("--out", default="results/examples/speed_sweep", help="output folder")
    parser.add_argument("--quick", action="store_true", default=bool(os.environ.get("EXAMPLES_QUICK")),
                        help="three speeds, short runs (or set EXAMPLES_QUICK=1)")
    parser.add_argument("--jobs", type=int, default=None, help="worker processes (default: all cores)")
    args = parser.parse_args()
    out = Path(args.out)

    speeds_kmh = [70, 90, 110] if args.quick else list(range(60, 131, 10))
    # each case starts inside the circular curve (250 m) from its quasi-static state
    cases = [Case(case_id=f"v{v:03d}", vehicle="uz_highspeed_2axle", track="curve_R350_h150",
                  speed_kmh=v, duration_s=3.0 if args.quick else 8.0,
                  options={"initial_station_m": 250.0}) for v in speeds_kmh]
    try:
        summaries = run_cases(cases, out, jobs=args.jobs)   # out/cases/<case_id>.json, one each
    except (studies.ParameterError, ValueError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)

    # gather: summaries come sorted by case_id, which here sorts by speed as well
    by_id = {c.case_id: c for c in cases}
    rows = [row(by_id[s["case_id"]], s) for s in summaries]
    with open(out / "speed_sweep.csv", "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)      # pandas.read_csv reads it as it is
        writer.writeheader()
        writer.writerows(rows)

    speeds = [r["speed_kmh"] for r in rows]
    plot_against_speed({"leading wheelset (ws1)": (speeds, [r["steady_flange_force_leading_kN"] for r in rows]),
                        "rear bogie, leading wheelset (ws3)":
                            (speeds, [r["steady_flange_force_ws3_kN"] for r in rows])},
                       ylabel="outer wheel flange force, steady in the curve [kN]",
                       path=out / "flange_force.png",
                       title="uz_highspeed_2axle on curve_R350_h150 (R = 350 m, cant 150 mm)")
    for r in rows:
        print(f"{r['speed_kmh']:5.0f} km/h  {r['status']:8s}  steady flange force "
              f"{r['steady_flange_force_leading_kN']:6.1f} kN  max Y/Q {r['max_Y_over_Q']:.3f}")
    print(f"written to {out}: speed_sweep.csv, flange_force.png, cases/")
    return 0 if all(r["status"] == "ok" for r in rows) else 1


if __name__ == "__main__":     # needed: the sweep's worker processes import this file
    sys.exit(main())
