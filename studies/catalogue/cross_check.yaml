# Study 'cross_check': the Exudyn multibody model against the hand-derived Lagrange model.
name: cross_check
source: issue 5; seed 000 eq. 1-11 (Lagrange model, vehicle_models/lagrange/lagrange_derivation.md)
vehicle: uz_highspeed_2axle
straight_track: straight
speeds_kmh: [100, 150, 200]
number_of_modes: 10
# modes with a damping ratio above this are overdamped creep modes and are not matched
max_damping_ratio: 0.95
critical_speed_grid_kmh: [100, 150, 200, 250, 300, 350, 400, 450, 500]
curving:
  track: curve_R350_h150
  speed_kmh: 100
  initial_station_m: 100.0
  duration_s: 9.0
kink:
  # a one-cosine lateral kink of both rails on straight track
  start_m: 40.0
  length_m: 20.0
  amplitude_m: 0.004
  speed_kmh: 120
  duration_s: 4.0
