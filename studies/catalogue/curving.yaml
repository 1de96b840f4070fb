# Study 'curving': the standard vehicle through the seed 000 curves at a range of speeds.
# Study design only (which sets, which speeds); the physics is in the vehicle and track sets.
name: curving
source: seed 000, sections 5.1-5.2 (R = 350 m and 650 m, cant 0.15 m, Fig. 4)
vehicle: uz_highspeed_2axle
tracks: [curve_R350_h150, curve_R650_h150]
speeds_kmh: [40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140]
# real wheel and rail profiles (issue 12): the standard-gauge vehicle with S1002 wheels on the
# UIC60 curve, through the profile contact (vehicle_models/contact_kinds/profile.py)
profile_cases:
  - vehicle: manchester_vehicle1
    tracks: [curve_R600_h150_1435]
    speeds_kmh: [80, 100, 120]
    # the profile contact is not quasi-static at 5 ms (at 120 km/h the 5 ms step below moved
    # the steady flange force by 0.14 % and its peak by 2.9 % against a 1 ms / 1e-6 run): these
    # cases take the step policy's (vehicle_models.solver_settings.case_step_policy)
    solver: {}
# each run ends when the car-body centre has covered this share of the first circular curve;
# the steady values are means over the second half of its stay on the curve
end_at_curve_share: 0.75
# Numerical settings of every run (vehicle_models.SolverSettings fields, not physics): the
# quasi-static curving of this study is resolved by a 5 ms step with Newton's relative
# tolerance 1e-3. Measured on the reference case (100 km/h on curve_R350_h150, 20 s) against
# the defaults (2 ms, 1e-4): steady lateral displacement, yaw and flange force within 0.01 %,
# peak flange force within 0.01 %, peak Y/Q within 1.5 % (the 2 ms and 1 ms runs differ by
# 0.4 %); 3 times faster (tests/studies/test_curving_settings.py, benchmarks/reference_case.py).
solver:
  step_s: 0.005                          # [s] time step
  newton_relative_tolerance: 1.0e-3      # [-]
