"""Tests of track.irregularities against closed-form values, numerical quadrature and the
defining symmetries of the shapes."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from track import RailIrregularities, lateral_cosine_kink, periodic_dip

KINK = dict(start=100.0, length=20.0, amplitude=0.004)
DIP = dict(period=25.0, start=3.0, length=2.0, depth=0.001)


def test_kink_peak_ends_and_zero_outside():
    """Cosine bump: peak = amplitude at start + length/2, half amplitude at the quarter
    points (1 - cos(pi/2))/2 = 1/2, zero at and outside the ends."""
    assert lateral_cosine_kink(110.0, **KINK) == pytest.approx(0.004, rel=1e-15)
    assert lateral_cosine_kink(105.0, **KINK) == pytest.approx(0.002, rel=1e-12)
    assert lateral_cosine_kink(100.0, **KINK) == 0.0
    assert abs(lateral_cosine_kink(120.0, **KINK)) < 1e-18
    for s in (-5.0, 99.999, 120.001, 1e4):
        assert lateral_cosine_kink(s, **KINK) == 0.0
    s = np.linspace(0.0, 200.0, 4001)
    v = lateral_cosine_kink(s, **KINK)
    assert v.shape == s.shape
    assert np.all(v[(s < 100.0) | (s > 120.0)] == 0.0)
    assert v.max() == pytest.approx(0.004) and v.min() >= 0.0


def test_kink_integral_and_symmetry():
    """Integral of the bump = amplitude * length / 2 (scipy quad), symmetric about its
    middle; scalar and array evaluation agree."""
    area = quad(lambda s: lateral_cosine_kink(s, **KINK), 90.0, 130.0, points=[100.0, 120.0])[0]
    assert area == pytest.approx(0.004 * 20.0 / 2, rel=1e-10)
    u = np.linspace(0.0, 10.0, 101)
    np.testing.assert_allclose(lateral_cosine_kink(110.0 + u, **KINK),
                               lateral_cosine_kink(110.0 - u, **KINK), atol=1e-18)
    s = np.array([95.0, 101.3, 107.0, 119.9])
    np.testing.assert_allclose(lateral_cosine_kink(s, **KINK),
                               [lateral_cosine_kink(float(v), **KINK) for v in s], atol=0)
    assert isinstance(lateral_cosine_kink(101.0, **KINK), float)


def test_dip_depth_shape_and_zero_between_dips():
    """Dip: -depth at every joint start + k*period (k negative too), -depth/2 at a quarter
    of the dip length from the joint, 0 at +-length/2 and between the dips."""
    for k in (-3, -1, 0, 1, 7):
        joint = 3.0 + 25.0 * k
        assert periodic_dip(joint, **DIP) == pytest.approx(-0.001, rel=1e-15)
        assert periodic_dip(joint + 0.5, **DIP) == pytest.approx(-0.0005, rel=1e-12)
        assert periodic_dip(joint - 0.5, **DIP) == pytest.approx(-0.0005, rel=1e-12)
        assert abs(periodic_dip(joint + 1.0, **DIP)) < 1e-18
        for d in (1.001, 5.0, 12.5, -12.4, -1.001):
            assert periodic_dip(joint + d, **DIP) == 0.0
    s = np.linspace(-100.0, 100.0, 8001)
    v = periodic_dip(s, **DIP)
    assert v.shape == s.shape and v.max() <= 0.0 and v.min() == pytest.approx(-0.001)


def test_dip_periodicity_and_integral():
    """Shifting s by one period leaves the dip unchanged; each dip's area is
    -depth * length / 2 (scipy quad), one dip per period."""
    s = np.linspace(-30.0, 30.0, 1201)
    np.testing.assert_allclose(periodic_dip(s + 25.0, **DIP), periodic_dip(s, **DIP), atol=1e-15)
    area = quad(lambda x: periodic_dip(x, **DIP), 3.0 - 12.5, 3.0 + 12.5, points=[2.0, 4.0])[0]
    assert area == pytest.approx(-0.001 * 2.0 / 2, rel=1e-10)
    x = np.linspace(0.0, 250.0, 250001)
    inside = periodic_dip(x, **DIP) < 0.0
    starts = np.count_nonzero(inside[1:] & ~inside[:-1])
    assert starts == 10


def test_dip_rejects_overlap_and_bad_values():
    """length > period, non-positive period or length raise ValueError."""
    with pytest.raises(ValueError, match="period"):
        periodic_dip(0.0, period=1.0, start=0.0, length=2.0, depth=0.001)
    with pytest.raises(ValueError, match="length"):
        lateral_cosine_kink(0.0, start=0.0, length=0.0, amplitude=0.001)


def test_rail_selection_left_right_both():
    """'left' affects only the left rail, 'right' only the right rail, 'both' both; kinks
    are lateral and dips vertical; contributions on the same rail add."""
    kink = {"type": "lateral_cosine_kink", "start": 100.0, "length": 20.0, "amplitude": 0.004}
    dip = {"type": "periodic_dip", "period": 25.0, "start": 3.0, "length": 2.0, "depth": 0.001}
    s_k, s_d = 110.0, 103.0  # kink peak, dip bottom (joint 3 + 4*25)
    irr = RailIrregularities([{**kink, "rail": "left"}])
    assert irr.at(s_k) == pytest.approx((0.004, 0.0, 0.0, 0.0))
    irr = RailIrregularities([{**kink, "rail": "right"}])
    assert irr.at(s_k) == pytest.approx((0.0, 0.0, 0.004, 0.0))
    irr = RailIrregularities([{**kink, "rail": "both"}])
    assert irr.at(s_k) == pytest.approx((0.004, 0.0, 0.004, 0.0))
    irr = RailIrregularities([{**dip, "rail": "right"}])
    assert irr.at(s_d) == pytest.approx((0.0, 0.0, 0.0, -0.001))
    irr = RailIrregularities([{**dip, "rail": "left"}])
    assert irr.at(s_d) == pytest.approx((0.0, -0.001, 0.0, 0.0))
    irr = RailIrregularities([dip])  # rail defaults to both
    assert irr.at(s_d) == pytest.approx((0.0, -0.001, 0.0, -0.001))
    irr = RailIrregularities([{**kink, "rail": "both"}, {**kink, "rail": "left"},
                              {**dip, "rail": "right"}])
    assert irr.at(s_k) == pytest.approx((0.008, 0.0, 0.004, 0.0))
    assert irr.at(s_d) == pytest.approx((2 * lateral_cosine_kink(103.0, start=100.0,
                                                                   length=20.0,
                                                                   amplitude=0.004),
                                         0.0,
                                         lateral_cosine_kink(103.0, start=100.0, length=20.0,
                                                             amplitude=0.004),
                                         -0.001))


def test_sample_matches_at():
    """sample() gives the same four arrays as at() pointwise."""
    items = [
        {"type": "lateral_cosine_kink", "rail": "right", "start": 10.0, "length": 8.0,
         "amplitude": -0.003},
        {"type": "periodic_dip", "rail": "both", "period": 5.0, "length": 1.5, "depth": 0.002},
    ]
    irr = RailIrregularities(items)
    s = np.linspace(-3.0, 25.0, 2801)
    smp = irr.sample(s)
    ref = np.array([irr.at(float(v)) for v in s])
    for col, key in enumerate(("lateral_left", "vertical_left", "lateral_right",
                               "vertical_right")):
        np.testing.assert_allclose(smp[key], ref[:, col], atol=1e-18)
    assert smp["lateral_right"].min() == pytest.approx(-0.003)
    assert np.all(smp["lateral_left"] == 0.0)
    assert smp["vertical_left"].min() == pytest.approx(-0.002)  # joints at 0, 5, 10, ...


def test_empty_and_errors():
    """An empty list gives zeros (floats); an unknown type raises ValueError naming it, as
    do a bad rail and a missing parameter."""
    irr = RailIrregularities([])
    assert irr.at(12.3) == (0.0, 0.0, 0.0, 0.0) and len(irr) == 0
    assert all(np.all(v == 0.0) for v in irr.sample(np.arange(5.0)).values())
    with pytest.raises(ValueError, match="sinusoid"):
        RailIrregularities([{"type": "sinusoid", "amplitude": 0.001}])
    with pytest.raises(ValueError, match="middle"):
        RailIrregularities([{"type": "lateral_cosine_kink", "rail": "middle", "start": 0.0,
                             "length": 1.0, "amplitude": 0.001}])
    with pytest.raises(ValueError, match="amplitude"):
        RailIrregularities([{"type": "lateral_cosine_kink", "start": 0.0, "length": 1.0}])


def test_random_item_reproduces_the_generator_and_fades_in():
    """Reference: track.random_irregularity itself (the item samples it and interpolates
    linearly): equal values at the sample points inside the stretch, zero outside it and at its
    ends (taper), and the same seed gives the same rails."""
    from track import RailIrregularities, random_irregularity
    item = {"type": "random", "rail": "left", "direction": "vertical",
            "spectrum": "ERRI-B176-low-vertical", "seed": 7, "start": 20.0, "length": 200.0,
            "step": 0.25, "min_wavelength": 1.0, "max_wavelength": 150.0, "taper": 10.0}
    irr = RailIrregularities([item])
    x, z = random_irregularity("ERRI-B176-low-vertical", 200.0, 0.25, 7,
                               min_wavelength_m=1.0, max_wavelength_m=150.0)
    inside = (x > 15.0) & (x < 185.0)
    got = np.array([irr.at(20.0 + xi)[1] for xi in x[inside]])
    assert got == pytest.approx(z[inside], abs=1e-12)
    assert irr.at(19.0) == (0.0, 0.0, 0.0, 0.0) and irr.at(221.0)[1] == 0.0
    assert abs(irr.at(20.0)[1]) < 1e-12 and irr.at(100.0)[2:] == (0.0, 0.0)
    again = RailIrregularities([dict(item)])
    assert again.at(123.4) == irr.at(123.4)


def test_slopes_are_the_derivatives_of_the_irregularities():
    """RailIrregularities.slopes against the analytic derivative of the cosine kink
    a (1 - cos(2 pi (s - s0) / L)) / 2, i.e. a pi sin(2 pi (s - s0) / L) / L, on the left rail
    only; the right rail and ideal rails have zero slope."""
    start, length, amplitude = 10.0, 8.0, 0.004
    irr = RailIrregularities([{"type": "lateral_cosine_kink", "rail": "left", "start": start,
                               "length": length, "amplitude": amplitude}])
    for s in (11.0, 13.0, 15.5):
        exact = amplitude * np.pi / length * np.sin(2.0 * np.pi * (s - start) / length)
        slopes = irr.slopes(s)
        assert slopes[0] == pytest.approx(exact, rel=1e-6)
        assert slopes[1:] == (0.0, 0.0, 0.0)
    assert RailIrregularities([]).slopes(12.0) == (0.0, 0.0, 0.0, 0.0)
