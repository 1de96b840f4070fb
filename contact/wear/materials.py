"""Wheel steel properties used by the wear laws: hardness (Archard) and density (mass to
depth)."""

WHEEL_STEEL_HARDNESS_PA = 2.9e9
"""Hardness of wheel steel for Archard's law [Pa]: about 300 HB (300 kgf/mm^2 = 2.94 GPa), the
upper range of R7/R8T-type wheel steels (engineering estimate, unverified)."""

WHEEL_STEEL_DENSITY = 7850.0
"""Density of wheel steel [kg/m^3] (usual value for carbon steel)."""
