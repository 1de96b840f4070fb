"""Your own vehicle: copy a shipped parameter set, change a parameter, load it with the
validating loader and run it through the R = 350 m curve.

    python examples/own_vehicle.py [--out results/examples/own_vehicle] [--quick]
"""
import argparse
import os
import sys
from pathlib import Path

import yaml

import studies
from studies.parameters import DATA_DIR

parser = argparse.ArgumentParser(description="Your own vehicle from a YAML file.")
parser.add_argument("--out", default="results/examples/own_vehicle", help="output folder")
parser.add_argument("--quick", action="store_true", default=bool(os.environ.get("EXAMPLES_QUICK")),
                    help="a short run (or set EXAMPLES_QUICK=1)")
args = parser.parse_args()
out = Path(args.out)

try:
    # 1. Start from a shipped set (studies/data/vehicles/; every number has its unit in a
    #    comment there). yaml.safe_dump drops the comments: keep the original beside your copy.
    data = yaml.safe_load((DATA_DIR / "vehicles" / "uz_highspeed_2axle.yaml").read_text())
    data["name"] = "my_vehicle"
    data["primary_suspension"]["stiffness"][1] = 8.0e6   # lateral primary stiffness [N/m] per axlebox
    out.mkdir(parents=True, exist_ok=True)
    my_file = out / "my_vehicle.yaml"
    my_file.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")

    # 2. The validating loader: every key's type, unit and range (studies/schema.py), defaults
    #    filled in. A typo or a negative mass ends here with one line naming file and key.
    vehicle = studies.load_vehicle(my_file)
    print(f"loaded {vehicle['name']}: primary lateral stiffness "
          f"{vehicle['primary_suspension']['stiffness'][1] / 1e6:.1f} MN/m per axlebox")

    # 3. Simulate on a shipped track (a file path works as well as a set name), starting inside
    #    the circular curve (250 m) from its quasi-static state.
    result = studies.simulate(my_file, "curve_R350_h150", speed_kmh=100,
                              duration_s=3.0 if args.quick else 10.0, initial_station_m=250.0)
    result.write(out)                          # summary.json, timeseries.csv
    result.plot(out / "timeseries.png")        # time histories, curve sections shaded
except (studies.ParameterError, ValueError, OSError) as err:   # OutputError is an OSError
    print(f"error: {err}", file=sys.stderr)
    sys.exit(2)

# 4. The key values of summary.json (README, Results)
s = result.summary
ws1 = s["steady_curving"]["wheelsets"]["ws1"]
print(f"status                      {result.status}")
print(f"vehicle mass                {s['vehicle_mass_kg']:.0f} kg")
print(f"max flange force            {s['max_flange_force_N'] / 1e3:.1f} kN")
print(f"max Y/Q                     {s['max_Y_over_Q']:.3f}")
print(f"steady body lateral acc.    {s['steady_body_lateral_acceleration_mps2']:.3f} m/s^2")
print(f"leading wheelset, steady:   angle of attack {ws1['angle_of_attack_rad'] * 1e3:.2f} mrad, "
      f"outer flange force {ws1['outer_flange_force_N'] / 1e3:.1f} kN")
print(f"written to {out}")
sys.exit(0 if result.status == "ok" else 1)
