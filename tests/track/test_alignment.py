"""Tests of track.alignment.Alignment against independent references (analytic circles,
Fresnel integrals, adaptive quadrature of an independently written heading): the face (track
frame and its rates, extensions, projection, scalar types). Its parts are tested in
test_alignment_segments.py, test_alignment_grid.py, test_alignment_sample.py and
test_alignment_tables.py."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.track.alignment_tracks import CANT, TWO_S, R, reverse_curve_track, seed_like_track
from track import Alignment


# ---------------------------------------------------------------------------------------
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


def test_scalar_methods_return_python_floats():
    """The scalar path returns plain floats (no numpy scalars) for use in user functions."""
    a = Alignment(seed_like_track(), TWO_S)
    values = [a.curvature(200.0), a.cant(200.0), a.heading(200.0), a.track_roll(200.0),
              *a.position(200.0), *sum(a.frame(200.0), ()), a.project(*a.position(200.0), 201.0),
              a.lateral_offset(0.0, 1.0, 0.0)]
    assert all(type(v) is float for v in values)


def test_empty_alignment_is_endless_straight():
    """No segments: the x axis, heading 0, level."""
    a = Alignment([], TWO_S)
    assert a.length == 0.0
    assert a.position(12.0) == (12.0, 0.0) and a.position(-2.0) == (-2.0, 0.0)
    assert a.position(0.0) == (0.0, 0.0)
    assert a.heading_range() == (0.0, 0.0) and a.segments_table() == []
    assert a.frame(3.0)[3] == (0.0, 0.0, 1.0)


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
