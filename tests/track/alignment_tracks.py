"""Test tracks and independent references shared by the tests of track.alignment and its
parts (tests/track/test_alignment*.py): segment lists, a heading built by hand from the
segments and centreline points by adaptive quadrature of it."""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import quad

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
