# Study 'steering_wear': seed 000 Fig. 5 - flange wear of the leading wheelset's outer wheel
# against speed for the standard, self-steering (RSASW) and forced-steering (SFIWS) vehicle on
# R = 350 m with 0.15 m cant, the speed limits of safety, wear and comfort, and a sensitivity
# of those limits to conicity and flange clearance.
name: steering_wear
source: seed 000 section 5.2, Fig. 5 and conclusion 2; wear by the published USFD law of the track set
vehicle: uz_highspeed_2axle
track: curve_R350_h150
configurations:
  standard: []
  self_steering: ["vehicle.steering.mode=self_steering"]
  forced: ["vehicle.steering.mode=forced"]
speeds_kmh: [50, 70, 90, 110, 130, 150, 170]
end_at_curve_share: 0.75
speed_tolerance_kmh: 2.0
limits:
  # The seed's wear criterion (section 5.2, line 6 of Fig. 5; section 6: "without exceeding
  # the average amount of wear"): a configuration may run as fast as it stays at the wear of
  # the standard vehicle at 70 km/h, the existing limit on this curve (set by safety against
  # flange climbing). Our wear at that point is computed, not set.
  wear_reference: {configuration: standard, speed_kmh: 70}
  # The same criterion against the seed's stated level, "1.8 mm/10 thousand km" (conclusion 2).
  wear_fixed_mm_per_10000km: 1.8
  comfort_mps2: 0.8          # seed 000 eq. 12-13
seed_results:                # what seed 000 reports (Fig. 5, section 6, conclusion 2)
  speed_limit_kmh: {standard: 70, self_steering: 100, forced: 136}
  wear_reduction: {self_steering: 0.24, forced: 0.50}
  wear_at_limit_mm_per_10000km: 1.8
# Sensitivity (issue 11 part 4): every steering mode above on each conicity x flange clearance
# (overrides vehicle.wheelset.conicity and vehicle.wheelset.flange_clearance), limits by the
# same criteria (the wear level is the one of the base standard vehicle at 70 km/h), on a
# coarser speed grid and tolerance to keep the run time down. The cell of the vehicle's own
# values reuses the runs above.
sensitivity:
  conicity: [0.05, 0.1, 0.2]             # [-]
  flange_clearance_m: [0.007, 0.010]     # [m] per side
  speeds_kmh: [50, 90, 130, 170]
  speed_tolerance_kmh: 5.0
# Numerical settings of every run (vehicle_models.SolverSettings fields, not physics): those of
# the curving study. Measured against the defaults (2 ms, Newton 1e-4), before the wear law
# changed: every speed limit identical, the runs that stay on the rails within 0.13 % in every
# tabulated value (max Y/Q 0.11 %, wear 0.01 %), 66 s instead of 157 s on 2 cores. Not for
# tilt_comfort: its controller acts once per step, and at 5 ms the largest tilt angle moved
# by 6 %.
# With 10 ms away from the alignment's kinks (coarse_step_s, vehicle_models.settings.
# step_schedule: 5 ms from 5 m before the leading wheelset reaches a kink until the trailing
# one is 60 m past it), measured against 5 ms throughout: every speed limit of the study and
# of its sensitivity identical, the runs that stay on the rails within 0.13 % in every
# tabulated value but the body's lateral acceleration at 70 km/h (0.65 %, 0.001 m/s2 of
# 0.16 m/s2), 73 s instead of 90 s on 2 cores.
solver:
  step_s: 0.005                          # [s] time step near the alignment's kinks
  coarse_step_s: 0.01                    # [s] time step elsewhere
  newton_relative_tolerance: 1.0e-3      # [-]
