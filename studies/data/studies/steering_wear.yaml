# Study 'steering_wear': seed 000 Fig. 5 - relative flange wear of the leading wheelset's outer
# wheel against speed for the standard, self-steering (RSASW) and forced-steering (SFIWS)
# vehicle on R = 350 m with 0.15 m cant, and the speed limits of safety, wear and comfort.
name: steering_wear
source: seed 000 section 5.2 and Fig. 5; limits as stated below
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
  # the seed's statistical average rim wear, 1 mm per 10 000 km (relative wear 1.0): RIWS raise
  # the speed "without exceeding the average amount of wear" (seed 000 section 6)
  wear_relative: 1.0
  comfort_mps2: 0.8          # seed 000 eq. 12-13
seed_results:                # what seed 000 reports (Fig. 5, section 6)
  speed_limit_kmh: {standard: 70, self_steering: 100, forced: 136}
  wear_reduction: {self_steering: 0.24, forced: 0.50}
# Numerical settings of every run (vehicle_models.SolverSettings fields, not physics): those of
# the curving study. Measured against the defaults (2 ms, Newton 1e-4): every speed limit
# identical (wear 70 / 81.25 / 85 km/h, comfort 83.75, safety 141.25), the runs that stay on
# the rails within 0.13 % in every tabulated value (max Y/Q 0.11 %, wear 0.01 %), 66 s instead
# of 157 s on 2 cores. Not for tilt_comfort: its controller acts once per step, and at 5 ms
# the largest tilt angle moved by 6 %.
solver:
  step_s: 0.005                          # [s] time step
  newton_relative_tolerance: 1.0e-3      # [-]
