"""Tests of track.alignment.Alignment against independent references (analytic circles,
Fresnel integrals, adaptive quadrature of an independently written heading)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import fresnel

from track import Alignment

TWO_S = 1.5
R = 350.0
CANT = 0.15


def seed_like_track():
    """Straight - transition - left curve R=350, cant 0.15 - transition - straight."""
    return [
        {"type": "straight", "length": 100.0},
        {"type": "transition", "length": 60.0},
        {"type": "curve", "length": 300.0, "radius": R, "direction": "left", "cant": CANT},
        {"type": "transition", "length": 60.0},
        {"type": "straight", "length": 100.0},
    ]


def reverse_curve_track():
    """Left curve R=500 - transition straight into a right curve R=300 - transition -
    straight, with short transitions and a segment shorter than the grid step."""
    return [
        {"type": "straight", "length": 20.3},
        {"type": "curve", "length": 150.7, "radius": 500.0, "direction": "left", "cant": 0.1},
        {"type": "transition", "length": 43.1},
        {"type": "curve", "length": 0.2, "radius": 300.0, "direction": "right", "cant": 0.12},
        {"type": "curve", "length": 120.0, "radius": 300.0, "direction": "right", "cant": 0.12},
        {"type": "transition", "length": 17.9},
        {"type": "straight", "length": 33.3},
    ]


def reference_heading(segments):
    """Independent piecewise heading H(s): built from the segment list by hand, integrating
    the linear curvature of each piece analytically (k0*u + (k1-k0)*u^2/(2L))."""
    # end curvature of each non-transition segment
    def k_of(seg):
        if seg["type"] != "curve" or seg["radius"] >= 1.0e4:
            return 0.0
        return (1.0 if seg["direction"] == "left" else -1.0) / seg["radius"]

    pieces = []
    s = 0.0
    h = 0.0
    for i, seg in enumerate(segments):
        L = seg["length"]
        if seg["type"] == "transition":
            ka = k_of(segments[i - 1]) if i > 0 else 0.0
            kb = k_of(segments[i + 1]) if i + 1 < len(segments) else 0.0
        else:
            ka = kb = k_of(seg)
        pieces.append((s, L, h, ka, kb))
        h += ka * L + 0.5 * (kb - ka) * L
        s += L

    def heading(x):
        if x <= 0.0:
            return 0.0
        for s0, L, h0, ka, kb in pieces:
            if x <= s0 + L:
                u = x - s0
                return h0 + ka * u + (kb - ka) * u * u / (2.0 * L)
        return h

    joints = [p[0] for p in pieces] + [s]
    return heading, joints


def reference_positions(segments, stations):
    """Centreline points by adaptive quadrature (scipy.integrate.quad, 1e-13) of cos/sin of
    the independent reference heading, accumulated over sorted stations split at joints."""
    heading, joints = reference_heading(segments)
    order = np.argsort(stations)
    xs = np.empty(len(stations))
    ys = np.empty(len(stations))
    x = y = 0.0
    prev = 0.0
    for idx in order:
        s = stations[idx]
        cuts = [prev] + [j for j in joints if prev < j < s] + [s]
        for a, b in zip(cuts[:-1], cuts[1:]):
            x += quad(lambda t: math.cos(heading(t)), a, b, epsabs=1e-13, epsrel=1e-13)[0]
            y += quad(lambda t: math.sin(heading(t)), a, b, epsabs=1e-13, epsrel=1e-13)[0]
        prev = s
        xs[idx] = x
        ys[idx] = y
    return xs, ys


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


@pytest.mark.parametrize("segments", [seed_like_track(), reverse_curve_track()])
def test_continuity_at_joints(segments):
    """Heading, position, curvature and cant are continuous at joints between a transition
    and its neighbours, and heading and position at every joint (one-sided limits
    1e-9 m apart agree up to the slope times the gap)."""
    a = Alignment(segments, TWO_S)
    table = a.segments_table()
    eps = 1e-9
    for left, right in zip(table[:-1], table[1:]):
        sj = right["start"]
        assert left["end"] == pytest.approx(sj)
        xa, ya = a.position(sj - eps)
        xb, yb = a.position(sj + eps)
        assert math.hypot(xb - xa, yb - ya) < 3 * eps
        assert abs(a.heading(sj + eps) - a.heading(sj - eps)) < 1e-10
        if "transition" in (left["type"], right["type"]):
            assert abs(a.curvature(sj + eps) - a.curvature(sj - eps)) < 1e-10
            assert abs(a.cant(sj + eps) - a.cant(sj - eps)) < 1e-10
            assert left["curvature_end"] == pytest.approx(right["curvature_start"], abs=1e-15)


def test_transition_ramps_linearly():
    """Mid-transition curvature and cant are the means of the neighbouring values (curve 1/R,
    cant +0.15 for a left curve; straight 0), also for a reverse-curve transition."""
    a = Alignment(seed_like_track(), TWO_S)
    assert a.curvature(130.0) == pytest.approx(0.5 / R, rel=1e-12)
    assert a.cant(130.0) == pytest.approx(0.5 * CANT, rel=1e-12)
    assert a.curvature(115.0) == pytest.approx(0.25 / R, rel=1e-12)
    assert a.cant(505.0) == pytest.approx(0.25 * CANT, rel=1e-12)
    b = Alignment(reverse_curve_track(), TWO_S)
    s_mid = 20.3 + 150.7 + 43.1 / 2
    assert b.curvature(s_mid) == pytest.approx(0.5 * (1 / 500.0 - 1 / 300.0), rel=1e-12)
    assert b.cant(s_mid) == pytest.approx(0.5 * (0.1 - 0.12), rel=1e-12)


def test_consecutive_transitions_form_one_ramp():
    """Two transitions in a row between a straight and a curve ramp linearly over their
    combined length (curvature at the inner joint = fraction of length times 1/R)."""
    a = Alignment([
        {"type": "straight", "length": 10.0},
        {"type": "transition", "length": 30.0},
        {"type": "transition", "length": 10.0},
        {"type": "curve", "length": 50.0, "radius": 400.0, "direction": "right", "cant": 0.08},
    ], TWO_S)
    assert a.curvature(40.0) == pytest.approx(-0.75 / 400.0, rel=1e-12)
    assert a.cant(40.0) == pytest.approx(-0.75 * 0.08, rel=1e-12)
    assert a.curvature(25.0) == pytest.approx(-0.375 / 400.0, rel=1e-12)


def test_straight_extension_before_start_and_after_end():
    """Before s=0 the track is the -x half of the x axis; after the end it continues along
    the end tangent (end point + d*(cos H_end, sin H_end)) with zero curvature and cant."""
    a = Alignment(seed_like_track(), TWO_S)
    assert a.position(-12.5) == pytest.approx((-12.5, 0.0), abs=1e-15)
    assert a.heading(-3.0) == 0.0 and a.curvature(-3.0) == 0.0 and a.cant(-3.0) == 0.0
    xe, ye = a.position(a.length)
    he = a.heading(a.length)
    assert he == pytest.approx(300.0 / R + 60.0 / R, abs=1e-12)  # 2 * L_t/(2R) + L_c/R
    d = 37.0
    x, y = a.position(a.length + d)
    assert x == pytest.approx(xe + d * math.cos(he), abs=1e-9)
    assert y == pytest.approx(ye + d * math.sin(he), abs=1e-9)
    assert a.heading(a.length + d) == pytest.approx(he, abs=1e-15)
    assert a.curvature(a.length + d) == 0.0 and a.cant(a.length + d) == 0.0
    # a track ending in a curve: extension leaves tangentially
    b = Alignment([{"type": "curve", "length": 100.0, "radius": 200.0, "direction": "left"}],
                  TWO_S)
    x, y = b.position(110.0)
    assert x == pytest.approx(200 * math.sin(0.5) + 10 * math.cos(0.5), abs=1e-9)
    assert y == pytest.approx(200 * (1 - math.cos(0.5)) + 10 * math.sin(0.5), abs=1e-9)
    smp = b.sample(np.array([-5.0, 110.0]))
    np.testing.assert_allclose(smp["x"], [-5.0, x], atol=1e-12)
    np.testing.assert_allclose(smp["y"], [0.0, y], atol=1e-12)


def test_large_radius_counts_as_straight():
    """Seed paper 000: a radius of 10 km or more is straight (curvature 0, position on the
    x axis); 9 999 m is still a curve."""
    a = Alignment([{"type": "curve", "length": 500.0, "radius": 10_000.0, "direction": "left",
                    "cant": 0.0}], TWO_S)
    assert a.curvature(250.0) == 0.0
    assert a.heading(500.0) == 0.0
    assert a.position(400.0) == pytest.approx((400.0, 0.0), abs=1e-12)
    b = Alignment([{"type": "curve", "length": 500.0, "radius": 9_999.0, "direction": "left"}],
                  TWO_S)
    assert b.curvature(250.0) == pytest.approx(1 / 9_999.0)
    assert b.position(400.0)[1] > 1.0


@pytest.mark.parametrize("direction", ["left", "right"])
def test_cant_sign_conventions(direction):
    """Outer rail is raised by h: left curve -> right rail higher -> cant > 0 -> track_roll
    < 0 -> lateral vector has negative z. Rail centres at origin +- S*lateral differ in
    height by exactly h (outer one higher), and track_roll = -asin(cant/2S)."""
    a = Alignment([{"type": "curve", "length": 200.0, "radius": R, "direction": direction,
                    "cant": CANT}], TWO_S)
    s = 80.0
    sign = 1.0 if direction == "left" else -1.0
    assert math.copysign(1.0, a.curvature(s)) == sign
    assert a.cant(s) == pytest.approx(sign * CANT)
    roll = a.track_roll(s)
    assert roll == pytest.approx(-sign * math.asin(CANT / TWO_S), rel=1e-14)
    origin, tangent, lateral, normal = a.frame(s)
    assert math.copysign(1.0, lateral[2]) == -sign
    z_left = origin[2] + 0.5 * TWO_S * lateral[2]
    z_right = origin[2] - 0.5 * TWO_S * lateral[2]
    assert z_right - z_left == pytest.approx(sign * CANT, abs=1e-15)
    assert origin[2] == 0.0
    # horizontal projection of lateral points to the centre of curvature for a left curve
    H = a.heading(s)
    lat_h = lateral[0] * -math.sin(H) + lateral[1] * math.cos(H)
    assert lat_h == pytest.approx(math.cos(roll), rel=1e-14)


def test_frame_orthonormal_right_handed():
    """tangent, lateral, normal are orthonormal with tangent x lateral = normal, the tangent
    is the direction of the numerical derivative of the position, and the normal points up;
    checked at canted transition, curve, joints and extensions."""
    a = Alignment(reverse_curve_track(), TWO_S)
    for s in (-3.0, 0.0, 10.0, 100.0, 190.0, 214.0, 300.0, 330.0, a.length, a.length + 5):
        origin, t, l, n = (np.array(v) for v in a.frame(s))
        m = np.vstack([t, l, n])
        np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-14)
        np.testing.assert_allclose(np.cross(t, l), n, atol=1e-14)
        assert n[2] > 0.99
        h = 1e-4
        p1 = np.array(a.position(s + h))
        p0 = np.array(a.position(s - h))
        np.testing.assert_allclose((p1 - p0) / (2 * h), t[:2], atol=1e-7)
        np.testing.assert_allclose(origin[:2], a.position(s), atol=0)


def test_project_round_trip():
    """A point 0.3 m left of the centreline at s=123.4 on a curve (and -0.45 m, right, on a
    transition, and on the extensions) is projected back to its s to 1e-8 m from guesses up to
    +-4 m off, and lateral_offset returns the offset."""
    a = Alignment([{"type": "curve", "length": 300.0, "radius": R, "direction": "left",
                    "cant": CANT}], TWO_S)
    s_true = 123.4
    x0, y0 = a.position(s_true)
    H = a.heading(s_true)
    px, py = x0 - 0.3 * math.sin(H), y0 + 0.3 * math.cos(H)
    # independent check: left of a left curve is towards the centre (0, R)
    assert math.hypot(px, py - R) == pytest.approx(R - 0.3, abs=1e-8)
    for guess in (s_true - 4.0, s_true - 0.5, s_true, s_true + 2.0, s_true + 4.0):
        s = a.project(px, py, guess)
        assert s == pytest.approx(s_true, abs=1e-8)
        assert a.lateral_offset(px, py, s) == pytest.approx(0.3, abs=1e-9)
    b = Alignment(seed_like_track(), TWO_S)
    for s_true, off in ((130.7, -0.45), (481.0, 0.2), (-7.0, 0.1), (b.length + 9.0, -0.3)):
        x0, y0 = b.position(s_true)
        H = b.heading(s_true)
        px, py = x0 - off * math.sin(H), y0 + off * math.cos(H)
        s = b.project(px, py, s_true + 3.0)
        assert s == pytest.approx(s_true, abs=1e-8)
        assert b.lateral_offset(px, py, s) == pytest.approx(off, abs=1e-9)


def test_sample_matches_scalar_methods():
    """The vectorised sample() equals the scalar methods at stations including joints,
    grid nodes and both extensions, and keeps the input shape."""
    a = Alignment(reverse_curve_track(), TWO_S)
    table = a.segments_table()
    s = np.array([-4.0, 0.0, 0.25, 7.7] + [r["start"] for r in table] + [a.length, a.length + 3])
    smp = a.sample(s)
    for key, fn in (("heading", a.heading), ("curvature", a.curvature), ("cant", a.cant),
                    ("track_roll", a.track_roll)):
        np.testing.assert_allclose(smp[key], [fn(float(v)) for v in s], rtol=0, atol=1e-15)
    pos = np.array([a.position(float(v)) for v in s])
    np.testing.assert_allclose(smp["x"], pos[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(smp["y"], pos[:, 1], rtol=0, atol=1e-12)
    grid = a.sample(np.linspace(0, 10, 6).reshape(2, 3))
    assert grid["x"].shape == (2, 3) and grid["s"].shape == (2, 3)


def test_scalar_methods_return_python_floats():
    """The scalar path returns plain floats (no numpy scalars) for use in user functions."""
    a = Alignment(seed_like_track(), TWO_S)
    values = [a.curvature(200.0), a.cant(200.0), a.heading(200.0), a.track_roll(200.0),
              *a.position(200.0), *sum(a.frame(200.0), ()), a.project(*a.position(200.0), 201.0),
              a.lateral_offset(0.0, 1.0, 0.0)]
    assert all(type(v) is float for v in values)


def test_heading_range_and_table():
    """heading_range() equals the min/max of a dense sampling of the heading (S-curve
    dips below 0), and segments_table() reports starts, ends and the ramp end values."""
    a = Alignment(reverse_curve_track(), TWO_S)
    h = a.sample(np.linspace(0, a.length, 20001))["heading"]
    lo, hi = a.heading_range()
    assert lo == pytest.approx(h.min(), abs=1e-8) and hi == pytest.approx(h.max(), abs=1e-8)
    assert lo < 0 < hi
    table = a.segments_table()
    assert [r["type"] for r in table] == [s["type"] for s in reverse_curve_track()]
    assert table[-1]["end"] == pytest.approx(a.length)
    assert a.length == pytest.approx(sum(s["length"] for s in reverse_curve_track()))
    assert table[2]["curvature_start"] == pytest.approx(1 / 500.0)
    assert table[2]["curvature_end"] == pytest.approx(-1 / 300.0)
    assert table[2]["cant_start"] == pytest.approx(0.1)
    assert table[2]["cant_end"] == pytest.approx(-0.12)


def test_empty_alignment_is_endless_straight():
    """No segments: the x axis, heading 0, level."""
    a = Alignment([], TWO_S)
    assert a.length == 0.0
    assert a.position(12.0) == (12.0, 0.0) and a.position(-2.0) == (-2.0, 0.0)
    assert a.position(0.0) == (0.0, 0.0)
    assert a.heading_range() == (0.0, 0.0) and a.segments_table() == []
    assert a.frame(3.0)[3] == (0.0, 0.0, 1.0)


@pytest.mark.parametrize("bad, word", [
    ({"type": "spiral", "length": 10.0}, "spiral"),
    ({"type": "straight", "length": -1.0}, "length"),
    ({"type": "curve", "length": 10.0, "radius": 300.0, "direction": "up"}, "direction"),
    ({"type": "curve", "length": 10.0, "radius": 300.0, "direction": "left", "cant": -0.1},
     "cant"),
    ({"type": "curve", "length": 10.0, "direction": "left"}, "radius"),
    ({"type": "straight", "length": 10.0, "radius": 5.0}, "radius"),
])
def test_invalid_segments_raise(bad, word):
    """Invalid segment dicts raise ValueError naming the offending item."""
    with pytest.raises(ValueError, match=word):
        Alignment([bad], TWO_S)


@pytest.mark.parametrize("s", [-5.0, 50.0, 130.0, 155.0, 250.0, 470.0, 500.0, 700.0])
def test_frame_rates_are_the_derivatives_of_the_frame(s):
    """frame_rates against central differences of frame (+-1 mm, truncation ~1e-12 per m) on
    the straight, in the transitions (curvature and cant ramps), on the curve and beyond the
    ends; and the tangent's rate is curvature times the horizontal normal."""
    a = Alignment(seed_like_track(), TWO_S)
    h = 1.0e-3
    ahead, behind = a.frame(s + h), a.frame(s - h)
    rates = a.frame_rates(s)
    for k, rate in enumerate(rates, start=1):
        numeric = [(p - m) / (2.0 * h) for p, m in zip(ahead[k], behind[k])]
        assert rate == pytest.approx(numeric, abs=1e-9)
        assert all(type(v) is float for v in rate)
    _, (c, sn, _), _, _ = a.frame(s)
    kappa = a.curvature(s)
    assert rates[0] == pytest.approx((-kappa * sn, kappa * c, 0.0), abs=1e-15)
