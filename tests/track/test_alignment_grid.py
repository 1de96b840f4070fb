"""Tests of track.alignment_grid: the centreline on its grid against analytic circles,
Fresnel integrals and adaptive quadrature of an independently written heading (through
track.alignment.Alignment), and the compensated sum directly."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import fresnel

from tests.track.alignment_tracks import (CANT, TWO_S, R, reference_heading,
                                          reference_positions, reverse_curve_track,
                                          seed_like_track)
from track import Alignment
from track import alignment_grid


# ---------------------------------------------------------------------------------------
def test_circular_arc_heading_and_position():
    """Circular arc from the origin: heading change = L/R and points on the analytic circle
    (x = R sin(s/R), y = +-R (1 - cos(s/R))) for left and right curves."""
    L = 400.0
    for direction, sign in (("left", 1.0), ("right", -1.0)):
        a = Alignment([{"type": "curve", "length": L, "radius": R, "direction": direction,
                        "cant": CANT}], TWO_S)
        assert a.heading(L) == pytest.approx(sign * L / R, abs=1e-14)
        assert a.curvature(0.5 * L) == pytest.approx(sign / R, rel=1e-14)
        s = np.linspace(0.0, L, 1777)
        smp = a.sample(s)
        np.testing.assert_allclose(smp["x"], R * np.sin(s / R), rtol=0, atol=1e-9)
        np.testing.assert_allclose(smp["y"], sign * R * (1.0 - np.cos(s / R)), rtol=0, atol=1e-9)
        x, y = a.position(L)
        assert x == pytest.approx(R * math.sin(L / R), abs=1e-9)
        assert y == pytest.approx(sign * R * (1 - math.cos(L / R)), abs=1e-9)


def test_clothoid_and_following_arc_against_fresnel():
    """Straight -> transition -> curve: the transition is a clothoid, compared with the
    Fresnel integrals (scipy.special.fresnel), and the following arc with the circle through
    the clothoid end (centre = end point + R * left normal) to 1e-6 m."""
    Ls, Lt, Rc, Lc = 50.0, 80.0, 400.0, 120.0
    a = Alignment([
        {"type": "straight", "length": Ls},
        {"type": "transition", "length": Lt},
        {"type": "curve", "length": Lc, "radius": Rc, "direction": "left", "cant": 0.1},
    ], TWO_S)
    A = math.sqrt(Rc * Lt)
    scale = A * math.sqrt(math.pi)
    u = np.linspace(0.0, Lt, 3001)
    S_f, C_f = fresnel(u / scale)
    smp = a.sample(Ls + u)
    err = np.hypot(smp["x"] - (Ls + scale * C_f), smp["y"] - scale * S_f)
    assert err.max() < 1e-6
    np.testing.assert_allclose(smp["heading"], u**2 / (2 * Rc * Lt), rtol=0, atol=1e-14)
    # the arc after the clothoid
    S_e, C_e = fresnel(Lt / scale)
    xe, ye = Ls + scale * C_e, scale * S_e
    he = Lt / (2 * Rc)
    cx, cy = xe - Rc * math.sin(he), ye + Rc * math.cos(he)
    v = np.linspace(0.0, Lc, 2001)
    ang = he + v / Rc
    smp = a.sample(Ls + Lt + v)
    err = np.hypot(smp["x"] - (cx + Rc * np.sin(ang)), smp["y"] - (cy - Rc * np.cos(ang)))
    assert err.max() < 1e-6
    np.testing.assert_allclose(smp["heading"], ang, rtol=0, atol=1e-13)


@pytest.mark.parametrize("segments", [seed_like_track(), reverse_curve_track()])
def test_position_error_everywhere_below_1e_6(segments):
    """Position at random stations (mostly between grid nodes) and the scalar position()
    against adaptive quadrature of an independently written heading: error < 1e-6 m."""
    a = Alignment(segments, TWO_S)
    rng = np.random.default_rng(1)
    s = np.sort(rng.uniform(0.0, a.length, 600))
    xr, yr = reference_positions(segments, s)
    smp = a.sample(s)
    assert np.hypot(smp["x"] - xr, smp["y"] - yr).max() < 1e-6
    scalar = np.array([a.position(float(v)) for v in s])
    assert np.hypot(scalar[:, 0] - xr, scalar[:, 1] - yr).max() < 1e-6
    heading, _ = reference_heading(segments)
    np.testing.assert_allclose([a.heading(float(v)) for v in s], [heading(v) for v in s],
                               rtol=0, atol=1e-12)


def test_kahan_cumsum_and_lookup_directly():
    """The compensated running sum keeps what a plain sum loses (1e16 + 1 + 1 - 1e16 = 2),
    and the lookup table names the segment of every multiple of its step."""
    assert alignment_grid.kahan_cumsum(1.0e16, np.array([1.0, 1.0, -1.0e16]))[-1] == 2.0
    assert alignment_grid.kahan_cumsum(0.5, np.array([]))  == [0.5]
    lut, inv, last = alignment_grid.segment_lookup([1.0, 2.5, 4.0], 0.5)
    assert lut == [0, 0, 1, 1, 1, 2, 2, 2, 2, 2] and inv == 2.0 and last == 9
    assert alignment_grid.GL_W.sum() == pytest.approx(1.0, rel=1e-15)
