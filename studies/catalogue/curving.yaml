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
    # cases take the step policy's (vehicle_models.settings.step_policy.case_step_policy)
    solver: {}
# each run ends when the car-body centre has covered this share of the first circular curve;
# the steady values are means over the second half of its stay on the curve
end_at_curve_share: 0.75
# Numerical settings of every run (vehicle_models.SolverSettings fields, not physics): none,
# so that each case takes the step policy (vehicle_models.settings.step_policy.case_step_policy):
# for this smooth quasi-static curving a 10 ms step up to 60 km/h and 5 ms above, with
# Newton's relative tolerance 1e-3. Measured against 1 ms / Newton 1e-6 runs (the policy's
# docstring; tests/studies/catalogue/test_curving_settings.py, benchmarks/reference_case.py):
# the steady curving values within 0.012 %, the peaks within 0.27 % (Y/Q 0.91 % at 140 km/h).
# The curving-run studies steering_wear and rail_deflection give the 5 ms explicitly.
solver: {}
