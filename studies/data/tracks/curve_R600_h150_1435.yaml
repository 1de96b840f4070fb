# Standard-gauge track (1435 mm), UIC60 (60E1) rails inclined 1:40, with a left curve of radius
# 600 m and 0.15 m cant. Layout: straight 50 m (run-in), transition 80 m (curvature and cant
# linear), circular curve R = 600 m, 350 m long, transition 80 m, straight 100 m, like the
# shipped 1520 mm curves. Item 2 of 'alignment' is the curve. Carries both the real rail profile (for profile contact geometry) and the values the
# conical contact model needs (rail_centre_distance, rail head radius and half width).
# Units: SI throughout (m, kg, N, s, rad); every number carries its unit in a comment.
# Before its first segment and beyond its last one the track continues as a level straight, by
# construction of the geometry code (track/alignment.py).
name: curve_R600_h150_1435
source: >-
  Rail profile: UIC60 (60E1) of the Manchester contact benchmark (Shackleton and Iwnicki,
  Vehicle System Dynamics 46, 2008, 129-149; points from the CONTACT repository, Apache-2.0,
  shipped in contact/data/profiles), its points already inclined 1:40. Gauge 1435 mm measured
  14 mm below the rail top (EN 13848-1 definition of track gauge). Rail head crown radius
  300 mm and head width 72 mm: the 60E1 section (EN 13674-1). Stiffness, damping, friction and
  wear values are the estimates of the shipped 1520 mm track sets (see their source and
  assumptions), taken over unchanged. Alignment: chosen for simulations (segment lengths as in
  the shipped 1520 mm curves), not from a publication.
assumptions:
  - "rail_centre_distance 1.5 m: 1435 mm gauge plus one 60E1 head width (72 mm), rounded (the value manchester_vehicle1 is built for)."
  - "rail lateral stiffness 2.5e7 N/m, lateral damping 1e5 N s/m, vertical stiffness 1.3e8 N/m and damping 1e5 N s/m per wheel: the estimates of the 1520 mm sets (ballasted concrete-sleeper track)."
  - "dry rail: friction coefficient 0.3; steel E = 2.1e11 Pa, nu = 0.28."
  - "wheel wear: the USFD T-gamma/A wear function of R8T wheel steel on UIC60 900A rail (Braghin, Lewis, Dwyer-Joyce, Bruni, Wear 261, 2006, wear model section; twin-disc data of Lewis and Dwyer-Joyce, Proc. IMechE Part J 218, 2004), applied per time sample to the flange and the tread contact, mass spread over the patch width 2b; published coefficients, not fitted to any result of this project (contact/wear/usfd.py)."
  - "gauge_corner_radius 13 mm: the R13 gauge-corner arc of the 60E1 head (EN 13674-1 drawing), for the conical model's flange Hertz ellipse."
  - "perfect geometry: no irregularities."
  - "transitions of 80 m: cant ramp 0.15 m / 80 m = 1.9 mm/m (chosen)."
rail_centre_distance: 1.5                # [m] 2S, conical model
track_gauge: 1.435                       # [m] between the gauge points
gauge_height: 0.014                      # [m] below the rail top
alignment:                               # segments in running order
  - type: straight
    length: 50.0                         # [m] run-in
  - type: transition
    length: 80.0                         # [m] curvature 0 -> 1/R, cant 0 -> 0.15 m
  - type: curve
    radius: 600.0                        # [m]
    direction: left                      # [-] in the running direction
    cant: 0.15                           # [m] outer (right) rail raised
    length: 350.0                        # [m]
  - type: transition
    length: 80.0                         # [m] back to straight, cant 0.15 -> 0 m
  - type: straight
    length: 100.0                        # [m] run-out
rail:
  profile: UIC60                         # [-] 60E1, Manchester benchmark points (inclined 1:40)
  inclination: 0.025                     # [-] 1:40 towards the track centre
  lateral_stiffness: 2.5e+7              # [N/m] per rail, against the flange
  lateral_damping: 1.0e+5                # [N s/m]
  vertical_stiffness: 1.3e+8             # [N/m] per wheel, contact and track in series
  vertical_damping: 1.0e+5               # [N s/m] per wheel
  head_transverse_radius: 0.3            # [m] 60E1 crown radius
  head_half_width: 0.036                 # [m] 60E1 head 72 mm wide
  gauge_corner_radius: 0.013             # [m] 60E1 gauge corner (R13)
contact:
  friction_coefficient: 0.3              # [-] dry rail
  young_modulus: 2.1e+11                 # [Pa]
  poisson_ratio: 0.28                    # [-]
  wear_law: usfd                         # USFD T-gamma/A function (see assumptions)
  wheel_hardness: 2.9e+9                 # [Pa] wheel steel (estimate)
irregularities: []                       # none
