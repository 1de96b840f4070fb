"""A measured wheel profile: write a CSV profile (here the shipped S1002 points with 0.2 mm of
hollow wear on the tread, standing in for a measurement), then compute its contact geometry
and equivalent conicity (EN 15302) on UIC60 rails inclined 1:40.

    python examples/measured_wheel_profile.py [--out results/examples/measured_wheel_profile] [--quick]
"""
import argparse
import os
import sys
from pathlib import Path

import numpy as np

import studies
from studies.contact_geometry import contact_geometry
from studies.profile_files import NAMED_PROFILES, PROFILE_DIR, read_points

parser = argparse.ArgumentParser(description="Contact geometry of a measured wheel profile.")
parser.add_argument("--out", default="results/examples/measured_wheel_profile", help="output folder")
parser.add_argument("--quick", action="store_true", default=bool(os.environ.get("EXAMPLES_QUICK")),
                    help="accepted for symmetry with the other examples (the table takes ~10 s)")
parser.add_argument("--wear-mm", type=float, default=0.2,
                    help="depth of the hollow wear at the tape circle [mm] (default 0.2; 0: new S1002)")
args = parser.parse_args()
out = Path(args.out)
out.mkdir(parents=True, exist_ok=True)

# 1. The "measurement": S1002 points [mm]. The benchmark file says mirror.y = 1; after
#    mirroring, y points to the field side (flange at negative y) and z downwards.
y, z, header = read_points(PROFILE_DIR / NAMED_PROFILES["S1002"][1])
y = -y if header.get("mirror") else y
wear_depth_mm = args.wear_mm   # hollow wear at the tape circle [mm], a user's choice
wear_half_width_mm = 25.0      # half width of the worn band on the tread [mm]
band = np.abs(y) < wear_half_width_mm
z = z - band * wear_depth_mm * np.cos(0.5 * np.pi * y / wear_half_width_mm) ** 2  # worn: z up
profile_file = out / "worn_S1002.csv"
np.savetxt(profile_file, np.column_stack([y, z]), fmt="%.6f", delimiter=",",
           header="y_mm,z_mm  (y to the field side, z downwards, tape circle at y = 0)")

# 2. Point the vehicle at the file; its conventions go in wheelset.profile_format (README,
#    Parameter sets): units mm, flange back 70 mm from the tape circle (S1002) [m].
overrides = [f"vehicle.wheelset.profile={profile_file.resolve()}",
             "vehicle.wheelset.profile_format.units=mm",
             "vehicle.wheelset.profile_format.flange_back_y=-0.070"]
try:
    # the `contact-geometry` CLI's work: contact_table.csv, equivalent_conicity.csv,
    # summary.json and four pictures (cached in $RAILWAY_EXUDYN_CACHE)
    summary = contact_geometry("manchester_vehicle1", "straight_1435_uic60",
                               overrides=overrides, out_dir=out)
except (studies.ParameterError, ValueError, OSError) as err:
    print(f"error: {err}", file=sys.stderr)      # one line: file, key, what was expected
    sys.exit(2)

print(f"wheel profile          {profile_file.name} ({wear_depth_mm} mm hollow wear)")
print(f"rail profile           {summary['rail_profile']}")
print(f"equivalent conicity    {summary['equivalent_conicity_at_3mm']:.3f} at 3 mm (EN 15302; "
      "new S1002 on this track: 0.184)")
print(f"flange contact from    {summary['flange_contact_shift_m'] * 1e3:.2f} mm lateral shift")
print(f"written to {out}: contact_table.csv, equivalent_conicity.csv, summary.json, *.png")
