"""Tests of track.supports: reduced track mass, one-sided supports, neighbour interaction.

References: M. Hetenyi, Beams on Elastic Foundation (1946), ch. II (deflection line and
superposition of point loads); seed 001 eq. (13) for the stiffness along the track.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from track.beam_foundation import (characteristic_length, deflection_shape, flexibility_matrix,
                                   rail_point_stiffness)
from track.support_stiffness import deterministic_support_stiffness, support_stiffness
from track.supports import (REDUCED_MASS_FACTOR, StiffnessAlongTrack, neighbour_flexibility,
                            neighbour_shares, neighbour_springs, rail_stiffness_along_track,
                            reduced_mass, reduced_mass_at_stiffness, support_reaction,
                            window_reduced_mass)

EI = 7.45e6        # R65 vertical E*I [N m^2]
MODULUS = 1.0e8    # foundation modulus [N/m^2]


def test_reduced_mass_factor_is_the_integral_of_the_squared_deflection_line():
    """Independent check by quadrature: int (w/w0)^2 dx / L of Hetenyi's deflection line."""
    length = characteristic_length(EI, MODULUS)
    value, _ = quad(lambda x: deflection_shape(x, length) ** 2, -40 * length, 40 * length,
                    limit=400, points=[0.0])
    assert value / length == pytest.approx(REDUCED_MASS_FACTOR, rel=1e-6)
    assert reduced_mass(324.0, length) == pytest.approx(324.0 * value, rel=1e-6)


def test_reduced_mass_from_point_stiffness_equals_the_beam_one():
    """k_p = 8 EI / L^3 inverted: the mass from the point stiffness equals 1.5 m' L."""
    length = characteristic_length(EI, MODULUS)
    k_p = rail_point_stiffness(EI, MODULUS)
    assert reduced_mass_at_stiffness(k_p, mass_per_length=324.0, bending_stiffness=EI) == \
        pytest.approx(1.5 * 324.0 * length, rel=1e-12)
    # softer support, larger deflection per load -> more rail moves with the wheel
    assert reduced_mass_at_stiffness(0.5 * k_p, mass_per_length=324.0, bending_stiffness=EI) > \
        reduced_mass_at_stiffness(k_p, mass_per_length=324.0, bending_stiffness=EI)


@pytest.mark.parametrize("bad", [dict(mass_per_length=-1.0, characteristic_length_m=1.0),
                                 dict(mass_per_length=1.0, characteristic_length_m=0.0)])
def test_reduced_mass_rejects_bad_input(bad):
    with pytest.raises(ValueError):
        reduced_mass(**bad)


def test_support_reaction_is_one_sided_and_linear_beyond_the_onset():
    k, c, onset = 1.5e8, 1.0e5, 2.0e-5
    kw = dict(stiffness=k, damping=c, friction_force=0.0, regularisation_speed=1e-3,
              onset_length=onset)
    assert support_reaction(-1e-4, -0.1, **kw) == 0.0          # unloaded: seed 001 deloading
    assert support_reaction(1e-3, -10.0, **kw) == 0.0          # damping cannot pull
    assert support_reaction(5e-4, 0.0, **kw) == pytest.approx(k * (5e-4 - onset / 2))
    assert support_reaction(5e-4, 0.01, **kw) == pytest.approx(k * (5e-4 - onset / 2) + c * 0.01)


def test_support_friction_saturates_and_opposes_the_compression_rate():
    kw = dict(stiffness=1.5e8, damping=0.0, friction_force=2.0e3, regularisation_speed=1e-3,
              onset_length=2e-5)
    base = support_reaction(5e-4, 0.0, **kw)
    assert support_reaction(5e-4, 0.1, **kw) == pytest.approx(base + 2.0e3, rel=1e-9)
    assert support_reaction(5e-4, -0.1, **kw) == pytest.approx(base - 2.0e3, rel=1e-9)


@pytest.mark.parametrize("positions", [(0.0, 2.5), (0.0, 1.25, 2.5), (0.0, 2.5, 17.5, 20.0)])
def test_neighbour_springs_reproduce_the_beam_superposition(positions):
    """Second formulation: separate supports + couplings give w = F P of Hetenyi's beam."""
    k_p = rail_point_stiffness(EI, MODULUS)
    length = characteristic_length(EI, MODULUS)
    support, coupling = neighbour_springs(positions, point_stiffness=k_p,
                                          characteristic_length_m=length)
    n = len(positions)
    stiffness = -coupling.copy()
    np.fill_diagonal(stiffness, support + coupling.sum(axis=1))
    loads = np.linspace(60e3, 90e3, n)
    w_springs = np.linalg.solve(stiffness, loads)
    w_beam = flexibility_matrix(positions, bending_stiffness=EI,
                                foundation_modulus=MODULUS) @ loads
    np.testing.assert_allclose(w_springs, w_beam, rtol=1e-10)


def test_neighbour_coupling_sign_follows_the_uplift_of_the_beam():
    """Wheels 2.5 m apart (beta x = 3.4, between 3 pi/4 and 7 pi/4): one lifts the rail under
    the other, so the coupling spring is negative, about eta k_p (first order)."""
    k_p = rail_point_stiffness(EI, MODULUS)
    length = characteristic_length(EI, MODULUS)
    _, coupling = neighbour_springs([0.0, 2.5], point_stiffness=k_p,
                                    characteristic_length_m=length)
    eta = deflection_shape(2.5, length)
    assert eta < 0.0
    assert coupling[0, 1] == pytest.approx(eta * k_p, rel=0.01)


def test_stiffness_along_track_equals_eq13_and_stays_in_its_bounds():
    kw = dict(base_stiffness=1.48e8, first_amplitude=2e7, second_amplitude=1e7,
              rail_length=25.0, sleeper_spacing=0.543, variation=0.2)
    table = StiffnessAlongTrack(seed=3, **kw)
    x = np.linspace(-30.0, 700.0, 3001)
    values = np.array([table(v) for v in x])
    np.testing.assert_allclose(values, support_stiffness(x, seed=3, **kw), rtol=1e-12)
    bays = np.floor(x / 0.543) * 0.543
    det = deterministic_support_stiffness(bays, base_stiffness=1.48e8, first_amplitude=2e7,
                                          second_amplitude=1e7, rail_length=25.0)
    assert np.all(values >= det * 0.9 - 1e-6) and np.all(values < det * 1.1)
    # both harmonics present: the deterministic part peaks between joints, c0 at a joint
    assert det.max() > 1.48e8 + 2e7 and math.isclose(
        deterministic_support_stiffness(0.0, base_stiffness=1.48e8, first_amplitude=2e7,
                                        second_amplitude=1e7, rail_length=25.0), 1.48e8)


def test_neighbour_shares_group_the_wheelsets_of_a_bogie():
    """Two bogies of two wheelsets 2.5 m apart (17.5 m between bogies): per bogie the
    support shares and the coupling are neighbour_springs' over k_p, the static factor is
    the row sum of the flexibility times k_p, wheelsets of different bogies do not couple;
    without a lateral beam the lateral shares stay 1 and the lateral couplings 0."""
    k_p = rail_point_stiffness(EI, MODULUS)
    length = characteristic_length(EI, MODULUS)
    x = (10.0, 7.5, -7.5, -10.0)
    vertical, lateral, couplings, static = neighbour_shares(
        x, 2, vertical_stiffness=k_p, vertical_length=length, lateral_stiffness=3.0e7,
        lateral_length=None)
    support, coupling = neighbour_springs([10.0, 7.5], point_stiffness=k_p,
                                          characteristic_length_m=length)
    np.testing.assert_array_equal(vertical, np.tile(support / k_p, 2))
    np.testing.assert_array_equal(lateral, np.ones(4))
    assert couplings == [(0, 1, float(coupling[0, 1]), 0.0), (2, 3, float(coupling[0, 1]), 0.0)]
    flex = neighbour_flexibility([10.0, 7.5], point_stiffness=k_p,
                                 characteristic_length_m=length)
    np.testing.assert_array_equal(static, np.tile(flex.sum(axis=1) * k_p, 2))
    assert static[0] < 1.0  # the neighbour lifts the rail (eta < 0 at 2.5 m)
    # one wheelset per bogie: nothing interacts
    alone = neighbour_shares(x, 1, vertical_stiffness=k_p, vertical_length=length,
                             lateral_stiffness=3.0e7, lateral_length=1.0)
    assert alone[2] == [] and np.all(alone[0] == 1.0) and np.all(alone[3] == 1.0)


def test_window_reduced_mass_and_rail_stiffness_along_track():
    """The window's mass is twice the reduced mass at the mean of its rails' stiffnesses;
    the rails' stiffness tables are eq. 13 with seeds seed and seed + 1."""
    k_p = rail_point_stiffness(EI, MODULUS)
    assert window_reduced_mass(0.8 * k_p, 1.2 * k_p, mass_per_length=324.0,
                               bending_stiffness=EI) == 2.0 * reduced_mass_at_stiffness(
        0.5 * (0.8 * k_p + 1.2 * k_p), mass_per_length=324.0, bending_stiffness=EI)
    var = dict(first_amplitude=2e7, second_amplitude=1e7, rail_length=25.0,
               sleeper_spacing=0.543, variation=0.2, seed=4)
    left, right = rail_stiffness_along_track(1.48e8, var)
    x = np.linspace(0.0, 60.0, 301)
    kw = {k: v for k, v in var.items() if k != "seed"}
    np.testing.assert_array_equal([left(v) for v in x],
                                  support_stiffness(x, base_stiffness=1.48e8, seed=4, **kw))
    np.testing.assert_array_equal([right(v) for v in x],
                                  support_stiffness(x, base_stiffness=1.48e8, seed=5, **kw))
