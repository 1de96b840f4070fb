# Straight 1520 mm track, 3000 m, ERRI B176 low random irregularities, on the seed 001
# inertial elastic supports (a reduced track mass under each wheelset, Winkler supports with
# dry friction, stiffness varying along the rail by seed 001 eq. 13, neighbouring wheels
# interacting through the rail as a beam).
# Units: SI throughout (m, kg, N, s, rad); every number carries its unit in a comment.
# Before its first segment and beyond its last one the track continues as a level straight, by
# construction of the geometry code (track/alignment.py): a run may start before s = 0 or end
# past the last segment.
name: straight_erri_low_elastic
source: >-
  Alignment: a single straight of 3000 m, chosen for stability and kinematic-oscillation runs.
  Rail and contact values are estimates for 1520 mm track with R65 rails on concrete sleepers
  (the seeds give no numbers): R65 head width 75 mm and crown radius 300 mm (Russian/Ukrainian
  R65 rail profile); vertical stiffness per wheel = linearised Hertz contact (1.3e9-1.5e9 N/m
  at 70-110 kN wheel load, wheels of r0 0.475-0.525 m on a 0.3 m crown, E 2.1e11 Pa, nu 0.28)
  in series with an assumed track stiffness of 1.5e8 N/m per wheel, giving 1.34e8-1.36e8 N/m,
  rounded to 1.3e8; the lateral rail-head stiffness under a flange (seed 000 eq. 9-10 push-out)
  and the dampings are order-of-magnitude estimates. Supports (seed 001): R65 rail
  (64.7 kg/m, I_y 3548 cm^4, I_z 569 cm^4: Russian/Ukrainian GOST R 51685 R65 data) on
  concrete sleepers at 0.543 m (1840 per km, 270 kg each), foundation moduli and dampings are
  estimates for ballasted track chosen so that the vertical point stiffness 2kL = 1.48e8 N/m
  matches the 1.5e8 N/m assumed above.
assumptions:
  - "gauge_corner_radius 15 mm: the R65 rail head's gauge-corner radius as commonly quoted for the GOST R 51685 profile (unverified); it sets the flange patch's Hertz ellipse against a straight flange flank (contact/wheelset/, vehicle_models/vehicle/wheel_rail.py flange_ellipse)."
  - "supports: vertical foundation modulus 1.0e8 N/m^2 per rail (estimate for concrete sleepers on ballast, range 5e7-1.5e8); lateral 3.0e7 N/m^2 (estimate); foundation dampings chosen for point dampings 1.5cL of about 1e5 and 5e4 N s/m."
  - "supports: mass per metre of one rail 324 kg/m = rail 64.7 + half a sleeper 135 kg per 0.543 m (249) + fastenings about 10 kg/m; reduced mass 1.5 m' L = 359 kg per wheel (track.supports)."
  - "supports: dry friction of the supports 2 kN vertical and 1 kN lateral per wheel: estimates (seed 001 prints no values)."
  - "supports: contact stiffness 1.4e9 N/m = linearised Hertz contact (see source); contact damping 2e4 N s/m estimate."
  - "supports: stiffness variation along the rail (seed 001 eq. 13) A = 2e7 N/m, B = 1e7 N/m, rail length 25 m, up to 20 % random change between sleeper bays: estimates shaped after seed 001 Pic. 4."
  - "wheel wear: the USFD T-gamma/A wear function of R8T wheel steel on UIC60 900A rail (Braghin, Lewis, Dwyer-Joyce, Bruni, Wear 261, 2006, wear model section; twin-disc data of Lewis and Dwyer-Joyce, Proc. IMechE Part J 218, 2004), applied per time sample to the flange and the tread contact, mass spread over the patch width 2b; published coefficients, not fitted to any result of this project (contact/wear/usfd.py)."
  - "rail_centre_distance 1.6 m: 1520 mm gauge plus one R65 head width (75 mm), rounded."
  - "rail lateral stiffness 2.5e7 N/m per wheel: estimate of the order (20-40 MN/m) of the lateral rail-head stiffness of ballasted concrete-sleeper track; lateral damping 1e5 N s/m: estimate."
  - "vertical damping 1e5 N s/m per wheel: estimate for ballasted track."
  - "dry rail: friction coefficient 0.3; steel E = 2.1e11 Pa, nu = 0.28."
  - "random irregularities from the ERRI B176 low-level spectra (track/spectra.py; the low-level coefficients are unverified against ORE B176 RP1 (1989), see track/spectra.py), wavelengths 1-150 m; alignment common to both rails, vertical profile independent per rail; seeds 1-3."
rail_centre_distance: 1.6                # [m] 2S, 1520 mm track
alignment:                               # segments in running order
  - type: straight
    length: 3000.0                       # [m]
rail:
  lateral_stiffness: 2.5e+7              # [N/m] per rail, against the flange
  lateral_damping: 1.0e+5                # [N s/m]
  vertical_stiffness: 1.3e+8             # [N/m] per wheel, contact and track in series
  vertical_damping: 1.0e+5               # [N s/m] per wheel
  head_transverse_radius: 0.3            # [m] R65 crown radius
  head_half_width: 0.0375                # [m] R65 head 75 mm wide
  gauge_corner_radius: 0.015            # [m] R65 gauge corner (see assumptions)
contact:
  friction_coefficient: 0.3              # [-] dry rail
  young_modulus: 2.1e+11                 # [Pa]
  poisson_ratio: 0.28                    # [-]
  wear_law: usfd                         # USFD T-gamma/A function (see assumptions)
  wheel_hardness: 2.9e+9                 # [Pa] wheel steel (estimate)
irregularities:                          # random, ERRI B176 low level (seed-reproducible)
  - type: random
    rail: both                           # [-] alignment: both rails shift together
    direction: lateral
    spectrum: ERRI-B176-low-alignment
    seed: 1                              # [-]
    start: 0.0                           # [m]
    length: 3000.0                     # [m]
  - type: random
    rail: left                           # [-] vertical profile of each rail, independent
    direction: vertical
    spectrum: ERRI-B176-low-vertical
    seed: 2                              # [-]
    start: 0.0                           # [m]
    length: 3000.0                     # [m]
  - type: random
    rail: right
    direction: vertical
    spectrum: ERRI-B176-low-vertical
    seed: 3                              # [-]
    start: 0.0                           # [m]
    length: 3000.0                     # [m]
supports:                                # seed 001 inertial elastic track (track.supports)
  contact_stiffness: 1.4e+9              # [N/m] linearised Hertz, wheel on its track mass
  contact_damping: 2.0e+4                # [N s/m]
  mass_per_length: 324.0                 # [kg/m] rail + sleeper share + fastenings, one rail
  vertical:
    friction_force: 2.0e+3               # [N] dry friction damper of the support
    beam:
      bending_stiffness: 7.45e+6         # [N m^2] R65 E*I_y = 2.1e11 * 3.548e-5
      foundation_modulus: 1.0e+8         # [N/m^2] per rail
      foundation_damping: 9.0e+4         # [N s/m^2]
  lateral:
    friction_force: 1.0e+3               # [N]
    beam:
      bending_stiffness: 1.195e+6        # [N m^2] R65 E*I_z = 2.1e11 * 5.69e-6
      foundation_modulus: 3.0e+7         # [N/m^2]
      foundation_damping: 5.3e+4         # [N s/m^2]
  friction_regularisation_speed: 1.0e-2  # [m/s]
  stiffness_variation:                   # seed 001 eq. 13
    first_amplitude: 2.0e+7              # [N/m] A
    second_amplitude: 1.0e+7             # [N/m] B
    rail_length: 25.0                    # [m] L
    sleeper_spacing: 0.543               # [m] a
    variation: 0.2                       # [-] Delta_n
    seed: 1                              # [-]
  neighbour_interaction: true            # wheels of a bogie interact through the rail
