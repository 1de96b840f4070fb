"""EN 14363 / EN 12299 style evaluation of a run: simulate on track with random irregularities,
print summary["evaluation"] with units, then evaluate a time-series table read back from
timeseries.csv with studies.evaluation directly (the same numbers).

    python examples/evaluate_run.py [--out results/examples/evaluate_run] [--quick]
"""
import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

import studies
from studies.evaluation import evaluate_run

parser = argparse.ArgumentParser(description="EN 14363 / EN 12299 evaluation of a run.")
parser.add_argument("--out", default="results/examples/evaluate_run", help="output folder")
parser.add_argument("--quick", action="store_true", default=bool(os.environ.get("EXAMPLES_QUICK")),
                    help="6 s instead of 20 s (or set EXAMPLES_QUICK=1)")
args = parser.parse_args()
out = Path(args.out)

try:
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150_erri_low", speed_kmh=100,
                              duration_s=6.0 if args.quick else 20.0, initial_station_m=250.0)
    result.write(out)                          # summary.json, timeseries.csv
    result.plot(out / "timeseries.png")
except (studies.ParameterError, ValueError, OSError) as err:
    print(f"error: {err}", file=sys.stderr)
    sys.exit(2)

ev = result.summary["evaluation"]          # EN 14363 safety values, EN 12299 comfort, Sperling
print(f"status {result.status}; sliding means over {ev['window_m']} m of distance")
print(f"Y/Q, 2 m mean, max        {ev['Y_over_Q_2m_max']:.3f} -   (Nadal limit {ev['nadal_limit']:.3f})")
print(f"sum Y, 2 m mean, max      {ev['sum_Y_2m_max_N'] / 1e3:.1f} kN  (Prud'homme limit "
      f"{ev['prudhomme_limit_N'] / 1e3:.1f} kN, margin {ev['prudhomme_margin_N'] / 1e3:.1f} kN)")
nmv = ev["comfort_NMV"]                    # None for runs shorter than one 5 s window
print(f"comfort N_MV (EN 12299)   {'n/a' if nmv is None else f'{nmv:.2f}'} -   (largest over the floor points)")
print(f"Sperling Wz lat. / vert.  {ev['sperling_Wz_lateral']:.2f} / {ev['sperling_Wz_vertical']:.2f} -")
for name, sec in ev["sections"].items():   # percentiles of the 2 m means: p50 = quasi-static
    yq = max(w["p99.85"] for w in sec["Y_over_Q_2m"].values())
    acc = sec["floor_lateral_acceleration_mps2"]
    print(f"  {name}: {sec['length_m']:.0f} m, Y/Q p99.85 {yq:.3f} -, floor lateral acc. "
          f"p50 {acc['p50']:.2f} / p99.85 {acc['p99.85']:.2f} m/s^2")

# The same evaluation of any table (columns as in timeseries.csv, SI units), e.g. a measured one:
with open(out / "timeseries.csv", encoding="utf-8") as f:
    header = f.readline().strip().split(",")
data = np.loadtxt(out / "timeseries.csv", delimiter=",", skiprows=1, ndmin=2)
table = {name: data[:, k] for k, name in enumerate(header)}
vehicle = result.summary["parameters"]["vehicle"]
track = result.summary["parameters"]["track"]
again = evaluate_run(table, static_wheel_load=result.summary["static_wheel_load_N"],  # Q0 [N]
                     flange_angle=result.summary["safety"]["flange_angle_rad"],    # [rad]
                     friction=track["contact"]["friction_coefficient"])             # [-]
print(f"from timeseries.csv: Y/Q 2 m max {again['Y_over_Q_2m_max']:.3f}, sum Y 2 m max "
      f"{again['sum_Y_2m_max_N'] / 1e3:.1f} kN")
(out / "evaluation_from_csv.json").write_text(json.dumps(again, indent=1, default=str))
print(f"written to {out}: summary.json, timeseries.csv, timeseries.png, evaluation_from_csv.json")
