# Study 'tolerances': Monte Carlo of vehicles in service, which deviate from the drawing.
# Study design only (which sets, which speed, which tolerances); the physics is in the vehicle
# and track sets. Each case applies its drawn values as --set overrides to the nominal sets.
name: tolerances
source: >-
  Issue 6 (Monte Carlo study 'tolerances': vehicles in service deviate from the drawing; vary
  suspension stiffnesses, wheel radii and conicity within stated tolerances and the seeds of
  the random irregularities; report percentiles of flange force, Y/Q and wear at one speed).
  Vehicle uz_highspeed_2axle and track curve_R350_h150_erri_low as shipped (their own files
  state their sources). The tolerance bands below are this study's engineering assumptions,
  each with its rationale; none is taken from a standard or from measurements of a fleet.
vehicle: uz_highspeed_2axle
track: curve_R350_h150_erri_low
speed_kmh: 100                           # [km/h]
cases: 40                                # [-] default number of Monte Carlo cases
# Case k draws from numpy.random.default_rng([seed, k]): every case is reproducible on its own
# and the first cases of a larger run are those of a smaller one.
seed: 20240606                           # [-] study seed
# Each run ends when the car-body centre has covered this share of the first circular curve
# (as in study 'curving'); the steady values are means over the second half of the body's stay
# on the curve.
end_at_curve_share: 0.75                 # [-]
# Compact time series per case (cases/<case>.npz): t, s float64, other columns float32.
series_step_s: 0.05                      # [s] output step of the stored series (20 Hz)
percentiles: [5, 50, 95]                 # [%] reported percentiles (numpy linear method)
# Random irregularities: each case draws a new seed for every item of type 'random' in the
# track's irregularities (--set track.irregularities.<i>.seed=...): new realisations of the
# same spectra at the same level.
irregularity_seed_range: [1, 2147483647] # [-] seeds drawn uniformly (integers, high exclusive)
# Tolerances, drawn independently per case in this order.
#   normal:         nominal * (1 + N(0, relative_sd)), truncated (redrawn) beyond +-relative_limit
#   uniform_offset: nominal + U(-limit, +limit)
#   uniform:        U(low, high), whatever the nominal
# Values are rounded to 6 significant digits (within the bounds) before they become overrides.
tolerances:
  - name: primary_longitudinal_stiffness_Npm
    key: vehicle.primary_suspension.stiffness.0
    distribution: normal
    relative_sd: 0.05                    # [-] +-10 % taken as the +-2 sigma band
    relative_limit: 0.10                 # [-]
    rationale: &spring >-
      Spring-rate tolerance of +-10 % for the rubber/steel suspension elements, read as the
      95 % band (2 sigma) of a normal scatter and truncated there; an assumed manufacturing
      and ageing tolerance (issue 6 brief), the same for every component, drawn independently.
      The vehicle set has one value for all axleboxes (for all bogie sides in the secondary
      suspension), so a draw changes the whole vehicle, not one spring.
  - name: primary_lateral_stiffness_Npm
    key: vehicle.primary_suspension.stiffness.1
    distribution: normal
    relative_sd: 0.05                    # [-]
    relative_limit: 0.10                 # [-]
    rationale: *spring
  - name: primary_vertical_stiffness_Npm
    key: vehicle.primary_suspension.stiffness.2
    distribution: normal
    relative_sd: 0.05                    # [-]
    relative_limit: 0.10                 # [-]
    rationale: *spring
  - name: secondary_longitudinal_stiffness_Npm
    key: vehicle.secondary_suspension.stiffness.0
    distribution: normal
    relative_sd: 0.05                    # [-]
    relative_limit: 0.10                 # [-]
    rationale: *spring
  - name: secondary_lateral_stiffness_Npm
    key: vehicle.secondary_suspension.stiffness.1
    distribution: normal
    relative_sd: 0.05                    # [-]
    relative_limit: 0.10                 # [-]
    rationale: *spring
  - name: secondary_vertical_stiffness_Npm
    key: vehicle.secondary_suspension.stiffness.2
    distribution: normal
    relative_sd: 0.05                    # [-]
    relative_limit: 0.10                 # [-]
    rationale: *spring
  - name: rolling_radius_m
    key: vehicle.wheelset.rolling_radius
    distribution: uniform_offset
    limit: 0.0005                        # [m] +-0.5 mm
    rationale: >-
      Nominal rolling radius 0.475 m +-0.5 mm, uniform: an assumed tolerance band (issue 6
      brief). The model has one rolling radius for all wheels, so this is a deviation of the
      vehicle's radius, not a left-right or axle-to-axle difference.
  - name: conicity
    key: vehicle.wheelset.conicity
    distribution: uniform
    low: 0.03                            # [-]
    high: 0.08                           # [-]
    rationale: >-
      Effective conicity of the 1:20 tread (0.05 new) in service taken uniform in 0.03-0.08: an
      assumed band for moderately worn treads (issue 6 brief); strongly worn profiles with
      higher equivalent conicity are outside it.
# Numerical settings of every run (vehicle_models.SolverSettings fields, not physics): every
# case has contact parameters of its own, so machine code would be compiled for each case
# (measured on one case of this study's track, 14 s at 100 km/h with a new conicity: 16.5 s of
# CPU with machine code, of which about 5 s compiling the contact connector and 6 s the
# post-processing function, which since runs on numpy arrays and compiles nothing, against
# 8.5 s in Python). Python runs the same laws (results equal to rounding,
# tests/vehicle_models/machine_code/test_native_code.py).
solver:
  machine_code: false
