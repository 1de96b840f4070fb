"""The contact table of real profiles (contact.contact_geometry.table).

Independent references: symmetry of a symmetric wheelset, the conical model as a table, and a
brute-force search written here separately (raw points interpolated linearly, dense
exhaustive minimum of the vertical gap, roll by bisection) for S1002 on UIC60 1:40.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.conicity import equivalent_conicity
from contact.contact_geometry import FLANGE_ANGLE_RAD, conical_table, contact_table
from studies.profile_files import load_profile
from tests.contact.contact_geometry.test_pair import E, NU, STANDARD, s1002_pair  # noqa: F401


@pytest.fixture(scope="module")
def s1002_table(s1002_pair):
    """Regression-free: the table of the shipped pair over +-8 mm (every 0.05 mm)."""
    return contact_table(s1002_pair, young_modulus=E, poisson_ratio=NU, max_shift_m=0.008)


class BruteForce:
    """Exhaustive vertical-gap search on linearly interpolated raw points (1e-5 m spacing)."""

    def __init__(self, wheel, rail, *, track_gauge, gauge_height, rail_inclination,
                 flange_back_spacing, nominal_radius):
        wy, wz = wheel.arrays()
        self.u = np.arange(wy[0], wy[-1], 1.0e-5)
        self.zw = np.interp(self.u, wy, wz)
        ry, rz = rail.arrays()
        th = math.atan(rail_inclination - rail.inclination)
        h = -rz
        ry, h = math.cos(th) * ry - math.sin(th) * h, math.sin(th) * ry + math.cos(th) * h
        top = int(np.argmax(h))
        ry, h = ry - ry[top], h - h[top]
        keep = np.concatenate([[True], ry[1:] > np.maximum.accumulate(ry)[:-1]])
        self.ry, self.rh = ry[keep], h[keep]
        # gauge point: innermost point at most gauge_height below the top (dense)
        dense = np.arange(self.ry[0], 0.0, 1.0e-6)
        depth = -np.interp(dense, self.ry, self.rh)
        ug = dense[np.argmax(depth <= gauge_height)]
        self.er = 0.5 * track_gauge - ug
        self.ew = 0.5 * flange_back_spacing - wheel.flange_back_y
        self.r0 = nominal_radius

    def gaps(self, side, shift, roll):
        c, s = math.cos(roll), math.sin(roll)
        yw = side * (self.ew + self.u)
        zw = -(self.r0 + self.zw)
        big_y = shift + c * yw - s * zw
        big_z = s * yw + c * zw
        ur = side * big_y - self.er
        rail = np.interp(ur, self.ry, self.rh, left=-1.0, right=-1.0)
        return big_z - rail, ur

    def solve(self, shift):
        lo, hi = -0.04, 0.04
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            f = self.gaps(1, shift, mid)[0].min() - self.gaps(-1, shift, mid)[0].min()
            lo, hi = (lo, mid) if f > 0.0 else (mid, hi)   # the left gap grows with the roll
        roll = 0.5 * (lo + hi)
        out = {"roll": roll}
        for side, name in ((1, "left"), (-1, "right")):
            g, ur = self.gaps(side, shift, roll)
            k = int(np.argmin(g))
            slope = (np.interp(ur[k] + 1e-5, self.ry, self.rh)
                     - np.interp(ur[k] - 1e-5, self.ry, self.rh)) / 2e-5
            out[name] = {"radius": self.r0 + self.zw[k], "wheel_lateral": self.u[k],
                         "angle": math.atan(slope)}
        out["dr"] = out["left"]["radius"] - out["right"]["radius"]
        return out


@pytest.fixture(scope="module")
def brute():
    return BruteForce(load_profile("S1002", kind="wheel"), load_profile("UIC60", kind="rail"),
                      **STANDARD)


def test_rolling_radius_difference_against_brute_force(s1002_table, brute):
    """Delta r of S1002 / UIC60 1:40 at 1-4 mm within 0.02 mm of the brute-force search
    (the issue asks 0.1 mm), and the roll within 2 %."""
    for y in (0.001, 0.002, 0.003, 0.004):
        ref = brute.solve(y)
        k = int(round((y - s1002_table.y0) / s1002_table.step))
        assert s1002_table.column("rolling_radius_difference_m")[k] == pytest.approx(
            ref["dr"], abs=2e-5)
        assert s1002_table.column("roll_rad")[k] == pytest.approx(ref["roll"], rel=0.02)


def test_tread_jump_and_flange_contact_against_brute_force(s1002_table, brute):
    """The contact point jump on the tread before 5 mm and the flange contact onset agree with
    the brute-force search within one table step (0.05 mm)."""
    jumps = s1002_table.contact_jumps(1)
    flange = s1002_table.flange_contact_shift(1)
    tread = [j for j in jumps if j["shift_after_m"] < flange and j["shift_after_m"] > 0.003]
    assert tread and tread[0]["shift_after_m"] < 0.005
    before, after = tread[0]["shift_before_m"], tread[0]["shift_after_m"]
    on_tread = brute.solve(before)["left"]["wheel_lateral"]
    jumped = brute.solve(after)["left"]["wheel_lateral"]
    assert jumped - on_tread < -0.005   # the brute force jumps in the same step

    def steep(y):
        return brute.solve(y)["left"]["angle"] > FLANGE_ANGLE_RAD
    lo, hi = 0.005, 0.008
    assert not steep(lo) and steep(hi)
    for _ in range(8):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if steep(mid) else (mid, hi)
    assert abs(flange - hi) <= s1002_table.step + 1e-9
    assert 0.005 < flange < 0.008   # sanity: flange contact around 6-7 mm for this pair


def test_equivalent_conicity_at_3mm_against_brute_force(s1002_table, brute):
    """EN 15302 conicity at 3 mm from the brute-force Delta r on the same 0.05 mm grid."""
    y = np.arange(0, 81) * 5e-5
    dr = np.array([brute.solve(v)["dr"] for v in y])
    ys = np.concatenate([-y[:0:-1], y])
    drs = np.concatenate([-dr[:0:-1], dr])
    ref = equivalent_conicity(ys, drs, amplitude_m=0.003)
    got = equivalent_conicity(s1002_table.column("lateral_shift_m"),
                              s1002_table.column("rolling_radius_difference_m"),
                              amplitude_m=0.003)
    assert got == pytest.approx(ref, abs=0.005)
    assert 0.1 < got < 0.3   # sanity: commonly 0.15-0.2 for this pair


def test_symmetric_wheelset_is_antisymmetric(s1002_table):
    """Reference: symmetry of identical profiles on a symmetric track:
    Delta r(-y) = -Delta r(y), roll(-y) = -roll(y), left and right swap."""
    dr = s1002_table.column("rolling_radius_difference_m")
    roll = s1002_table.column("roll_rad")
    assert np.max(np.abs(dr + dr[::-1])) < 1e-9
    assert np.max(np.abs(roll + roll[::-1])) < 1e-10
    assert np.allclose(s1002_table.column("left.contact_angle_rad"),
                       s1002_table.column("right.contact_angle_rad")[::-1], atol=1e-8)


def test_interpolated_table_is_c1_and_hits_the_nodes(s1002_table):
    """The flat PCHIP coefficients reproduce the samples and are C1 at every interior node."""
    t = s1002_table
    y = t.column("lateral_shift_m")
    for name in ("rolling_radius_difference_m", "roll_rad", "left.contact_angle_rad"):
        v = t.column(name)
        slope_scale = np.max(np.abs(np.diff(v))) / t.step
        for k in range(1, len(y) - 1, 7):
            left_v, left_d = t.evaluate(name, y[k] - 1e-12, derivative=True)
            right_v, right_d = t.evaluate(name, y[k] + 1e-12, derivative=True)
            assert right_v == pytest.approx(v[k], abs=1e-11 * slope_scale + 1e-13)
            assert left_v == pytest.approx(v[k], abs=1e-11 * slope_scale + 1e-13)
            assert right_d == pytest.approx(left_d, abs=1e-6 * slope_scale)


def test_conical_table_is_the_conical_model():
    t = conical_table(nominal_radius=0.46, conicity=0.15, flange_clearance=0.005,
                      flange_angle=1.2217)
    y = t.column("lateral_shift_m")
    assert np.allclose(t.column("rolling_radius_difference_m"), 0.3 * y, atol=1e-15)
    assert t.flange_contact_shift(1) == pytest.approx(0.005)
    assert equivalent_conicity(y, t.column("rolling_radius_difference_m"),
                               amplitude_m=0.003) == pytest.approx(0.15, rel=1e-9)


def test_table_against_brute_force_across_the_shifts(s1002_table, brute):
    """Every 0.5 mm over +-8 mm, away from the contact jumps (0.1 mm), the table's Delta r
    and the left wheel's contact position agree with the brute-force search (0.05 mm)."""
    jumps = [j["shift_after_m"] for side in (1, -1) for j in s1002_table.contact_jumps(side)]
    y_grid = s1002_table.column("lateral_shift_m")
    dr = s1002_table.column("rolling_radius_difference_m")
    u_left = s1002_table.column("left.wheel_lateral_m")
    checked = 0
    for y in np.arange(-16, 17) * 5e-4:
        if min(abs(abs(y) - abs(j)) for j in jumps) < 1e-4:
            continue
        k = int(np.argmin(np.abs(y_grid - y)))
        ref = brute.solve(float(y_grid[k]))
        assert dr[k] == pytest.approx(ref["dr"], abs=5e-5), y
        assert u_left[k] == pytest.approx(ref["left"]["wheel_lateral"], abs=5e-4), y
        checked += 1
    assert checked >= 25
