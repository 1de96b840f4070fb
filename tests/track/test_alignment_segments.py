"""Tests of track.alignment_segments: checking the segment list, the transition ramps and
the segment laws, the summaries (heading range, segment table), through
track.alignment.Alignment and directly."""

from __future__ import annotations

import numpy as np
import pytest

from tests.track.alignment_tracks import CANT, TWO_S, R, reverse_curve_track, seed_like_track
from track import Alignment
from track import alignment_segments


# ---------------------------------------------------------------------------------------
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


def test_ramps_and_laws_directly():
    """A straight - transition - transition - curve list: the ramp ends are the length
    fractions of the curve's values, the laws' stations accumulate the lengths and the
    heading at each start is the integral of the ramps before it (k L + dk L^2 / 2)."""
    types, lengths, k_ends, c_ends = alignment_segments.parse([
        {"type": "straight", "length": 10.0},
        {"type": "transition", "length": 30.0},
        {"type": "transition", "length": 10.0},
        {"type": "curve", "length": 50.0, "radius": 400.0, "direction": "right", "cant": 0.08},
    ], TWO_S)
    assert types == ["straight", "transition", "transition", "curve"]
    assert k_ends == [0.0, 0.0, 0.0, -1.0 / 400.0] and c_ends == [0.0, 0.0, 0.0, -0.08]
    k0, k1, c0, c1 = alignment_segments.resolve_ramps(types, lengths, k_ends, c_ends)
    assert k0 == pytest.approx([0.0, 0.0, -0.75 / 400.0, -1.0 / 400.0], rel=1e-14)
    assert k1 == pytest.approx([0.0, -0.75 / 400.0, -1.0 / 400.0, -1.0 / 400.0], rel=1e-14)
    assert c1[1] == pytest.approx(-0.75 * 0.08, rel=1e-14) and c0[3] == c1[3] == -0.08
    s0, s1, dk, dc, h0 = alignment_segments.laws(lengths, k0, k1, c0, c1)
    assert s0 == [0.0, 10.0, 40.0, 50.0] and s1 == [10.0, 40.0, 50.0, 100.0]
    assert dk[1] == pytest.approx(-0.75 / 400.0 / 30.0, rel=1e-14) and dk[3] == 0.0
    assert h0[2] == pytest.approx(0.5 * (-0.75 / 400.0) * 30.0, rel=1e-14)
    assert h0[3] == pytest.approx(h0[2] + 0.5 * (-0.75 / 400.0 - 1.0 / 400.0) * 10.0, rel=1e-14)
    lo, hi = alignment_segments.heading_range(s0, s1, k0, dk, h0, h0[3] - 50.0 / 400.0)
    assert hi == 0.0 and lo == pytest.approx(h0[3] - 50.0 / 400.0, rel=1e-14)
    assert np.isclose(alignment_segments.STRAIGHT_RADIUS, 1.0e4)
