# 1520 mm track with a left curve of radius 650 m and 0.15 m cant.
# Layout: straight 50 m (run-in), transition 80 m (curvature and cant linear), circular curve
# R = 650 m, 350 m long, transition 80 m, straight 100 m. Item 2 of 'alignment' is the curve:
# --set track.alignment.2.radius=... changes its radius.
# Units: SI throughout (m, kg, N, s, rad); every number carries its unit in a comment.
# Before its first segment and beyond its last one the track continues as a level straight, by
# construction of the geometry code (track/alignment.py): a run may start before s = 0 or end
# past the last segment.
name: curve_R650_h150
source: >-
  Alignment: the R = 650 m curve with 0.15 m cant of seed 000 (the second curve of its Fig. 4
  rail push-off comparison). The segment lengths (50 m run-in, 80 m transitions, 350 m of
  circular curve, 100 m run-out) are chosen for the simulations, not taken from the seed. Rail
  and contact values are estimates for 1520 mm track with R65 rails on concrete sleepers (the
  seeds give no numbers): R65 head width 75 mm and crown radius 300 mm (Russian/Ukrainian R65
  rail profile); vertical stiffness per wheel = linearised Hertz contact (1.3e9-1.5e9 N/m at
  70-110 kN wheel load, wheels of r0 0.475-0.525 m on a 0.3 m crown, E 2.1e11 Pa, nu 0.28) in
  series with an assumed track stiffness of 1.5e8 N/m per wheel, giving 1.34e8-1.36e8 N/m,
  rounded to 1.3e8; the lateral rail-head stiffness under a flange (seed 000 eq. 9-10 push-out)
  and the dampings are order-of-magnitude estimates.
assumptions:
  - "gauge_corner_radius 15 mm: the R65 rail head's gauge-corner radius as commonly quoted for the GOST R 51685 profile (unverified); it sets the flange patch's Hertz ellipse against a straight flange flank (contact/wheelset/, vehicle_models/vehicle/wheel_rail.py flange_ellipse)."
  - "wheel wear: the USFD T-gamma/A wear function of R8T wheel steel on UIC60 900A rail (Braghin, Lewis, Dwyer-Joyce, Bruni, Wear 261, 2006, wear model section; twin-disc data of Lewis and Dwyer-Joyce, Proc. IMechE Part J 218, 2004), applied per time sample to the flange and the tread contact, mass spread over the patch width 2b; published coefficients, not fitted to any result of this project (contact/wear/usfd.py)."
  - "rail_centre_distance 1.6 m: 1520 mm gauge plus one R65 head width (75 mm), rounded."
  - "rail lateral stiffness 2.5e7 N/m per wheel: estimate of the order (20-40 MN/m) of the lateral rail-head stiffness of ballasted concrete-sleeper track; lateral damping 1e5 N s/m: estimate."
  - "vertical damping 1e5 N s/m per wheel: estimate for ballasted track."
  - "dry rail: friction coefficient 0.3; steel E = 2.1e11 Pa, nu = 0.28."
  - "perfect geometry: no irregularities (add items of type lateral_cosine_kink or periodic_dip under 'irregularities')."
  - "transitions of 80 m: cant ramp 0.15 m / 80 m = 1.9 mm/m (chosen, not from the seed)."
rail_centre_distance: 1.6                # [m] 2S, 1520 mm track
alignment:                               # segments in running order
  - type: straight
    length: 50.0                         # [m] run-in
  - type: transition
    length: 80.0                         # [m] curvature 0 -> 1/R, cant 0 -> 0.15 m
  - type: curve
    radius: 650.0                        # [m]
    direction: left                      # [-] in the running direction
    cant: 0.15                           # [m] outer (right) rail raised
    length: 350.0                        # [m]
  - type: transition
    length: 80.0                         # [m] back to straight, cant 0.15 -> 0 m
  - type: straight
    length: 100.0                        # [m] run-out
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
irregularities: []                       # none
