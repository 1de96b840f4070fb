# Study 'rail_deflection': seed 000 Fig. 4 - lateral deflection of the outer rail under the
# leading wheelset of the first bogie against speed, R = 350 m and R = 650 m, cant 0.15 m.
name: rail_deflection
source: >-
  seed 000 section 5.1 and Fig. 4 (the seed compares it with track tests of a TEP150-like
  locomotive; its measured values are not printed)
vehicle: uz_highspeed_2axle
tracks: [curve_R350_h150, curve_R650_h150]
speeds_kmh: [40, 60, 80, 100, 120, 140]
end_at_curve_share: 0.75
# Numerical settings of every run (vehicle_models.SolverSettings fields, not physics): those of
# the curving study (same vehicle, same curves, quasi-static; validated in
# tests/studies/catalogue/test_curving_settings.py).
solver:
  step_s: 0.005                          # [s] time step
  newton_relative_tolerance: 1.0e-3      # [-]
