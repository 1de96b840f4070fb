"""Rigid contact geometry from real profiles.

Independent references: a conical 'profile' (Delta r = 2 lambda y, Klingel), Hertz's circle
for circular wheel and rail sections (Johnson ch. 4), symmetry of a symmetric wheelset, and a
brute-force search written here separately (raw points interpolated linearly, dense
exhaustive minimum of the vertical gap, roll by bisection) for S1002 on UIC60 1:40.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.conicity import equivalent_conicity
from contact.contact_geometry import (FLANGE_ANGLE_RAD, conical_table, contact_pair,
                                      contact_table, wheelset_position)
from contact.profiles import profile_from_points
from studies.profile_files import load_profile

E, NU = 2.1e11, 0.28
STANDARD = dict(track_gauge=1.435, gauge_height=0.014, rail_inclination=0.025,
                flange_back_spacing=1.360, nominal_radius=0.46)


def _rail_circle(radius, *, half_width=0.030, depth=0.025, steep=10.0, step=1e-4):
    """Upright rail: circular crown over +-half_width, then sides of slope ``steep``."""
    u = np.arange(-half_width, half_width + step / 2, step)
    z = radius - np.sqrt(radius ** 2 - u ** 2)
    z_edge = z[0]
    side = np.linspace(0.0, (depth - z_edge) / steep, 50)[1:]
    y = np.concatenate([-half_width - side[::-1], u, half_width + side])
    zz = np.concatenate([z_edge + steep * side[::-1], z, z_edge + steep * side])
    return profile_from_points(y, zz, kind="rail", units="m", name="circle rail")


@pytest.fixture(scope="module")
def s1002_pair():
    return contact_pair(load_profile("S1002", kind="wheel"), load_profile("UIC60", kind="rail"),
                        **STANDARD)


@pytest.fixture(scope="module")
def s1002_table(s1002_pair):
    """Regression-free: the table of the shipped pair over +-8 mm (every 0.05 mm)."""
    return contact_table(s1002_pair, young_modulus=E, poisson_ratio=NU, max_shift_m=0.008)


def test_straight_line_profile_reproduces_the_conical_model():
    """Reference: the conical model. A cone on knife-edge rails touches at fixed rail points,
    so r = r0 - lambda u with u the contact's position along the axle, which gives exactly
    Delta r = 2 lambda y_axle, y_axle = y cos(phi) + h sin(phi) the shift measured along the
    rolled axle (h the axle height): the conical model's 2 lambda y, which has no roll
    (phi = 0). Contact angle atan(lambda) to the axle. The rail here has a 1 mm crown, which
    moves its contact point by R phi: 2 lambda R |phi| < 5e-8 m."""
    lam = 0.05
    u = np.linspace(-0.065, 0.060, 600)
    cone = profile_from_points(u, -lam * u, kind="wheel", units="m", name="cone",
                               flange_back_y=-0.070)
    pair = contact_pair(cone, _rail_circle(0.001, half_width=0.0008, step=1e-5),
                        track_gauge=1.435, gauge_height=0.014, rail_inclination=0.0, flange_back_spacing=1.36, nominal_radius=0.46)
    for y in (-0.005, -0.002, 0.0, 0.001, 0.003, 0.005):
        pos = wheelset_position(pair, y, young_modulus=E, poisson_ratio=NU)
        left, right = pos.main(1), pos.main(-1)
        y_axle = y * math.cos(pos.roll) + pos.vertical * math.sin(pos.roll)
        assert left.rolling_radius - right.rolling_radius == pytest.approx(2 * lam * y_axle,
                                                                           abs=1e-7)
        assert abs(2 * lam * 0.001 * pos.roll) < 5e-8
        # the roll's share is first order small: Delta r = 2 lambda y within lambda r0 / e
        assert left.rolling_radius - right.rolling_radius == pytest.approx(
            2 * lam * y, rel=lam * 0.46 / 0.75 * 1.2, abs=1e-12)
        assert left.wheel_contact_angle == pytest.approx(math.atan(lam), abs=1e-9)
        assert right.wheel_contact_angle == pytest.approx(math.atan(lam), abs=1e-9)
        assert len(pos.contacts[1]) == len(pos.contacts[-1]) == 1
        # track-plane angle = wheel angle + side * roll
        assert left.contact_angle == pytest.approx(left.wheel_contact_angle + pos.roll,
                                                   abs=1e-9)
        assert right.contact_angle == pytest.approx(right.wheel_contact_angle - pos.roll,
                                                    abs=1e-9)


def test_circular_wheel_on_circular_rail_reproduces_hertz():
    """Reference: Hertz (Johnson ch. 4): equal curvature sums A = B give a circle of radius
    a = (3 N R / 4 E*)^(1/3), 1/R = A + B, E* = E / (2 (1 - nu^2)). The wheel section is a
    concave circle R_w with 1/R_w = 1/R_r - 1/r0, so B = (1/R_r - 1/R_w)/2 = 1/(2 r0) = A."""
    r0, r_rail = 0.46, 0.3
    r_wheel = 1.0 / (1.0 / r_rail - 1.0 / r0)
    u = np.linspace(-0.060, 0.060, 1201)
    wheel = profile_from_points(u, r_wheel - np.sqrt(r_wheel ** 2 - u ** 2), kind="wheel",
                                units="m", name="concave circle", flange_back_y=-0.070)
    rail = _rail_circle(r_rail)
    probe = contact_pair(wheel, rail, track_gauge=1.435, gauge_height=0.014,
                         rail_inclination=0.0, flange_back_spacing=1.36, nominal_radius=r0)
    fbs = 2.0 * (probe.rail_offset - 0.070)   # tape circles above the crown tops
    pair = contact_pair(wheel, rail, track_gauge=1.435, gauge_height=0.014,
                        rail_inclination=0.0, flange_back_spacing=fbs, nominal_radius=r0)
    pos = wheelset_position(pair, 0.0, young_modulus=E, poisson_ratio=NU)
    p = pos.main(1)
    assert abs(p.wheel_lateral) < 1e-6 and abs(p.rail_lateral) < 1e-6
    assert p.wheel_transverse_curvature == pytest.approx(-1.0 / r_wheel, rel=1e-6)
    assert p.rail_transverse_curvature == pytest.approx(1.0 / r_rail, rel=1e-6)
    assert p.wheel_longitudinal_curvature == pytest.approx(1.0 / r0, rel=1e-9)
    e_star = E / (2.0 * (1.0 - NU ** 2))
    a_circle = (3.0 * 1.0 * r0 / (4.0 * e_star)) ** (1.0 / 3.0)   # 1/R = A + B = 1/r0
    assert p.a_over_b == pytest.approx(1.0, abs=1e-5)
    assert p.hertz_a == pytest.approx(a_circle, rel=1e-5)
    assert p.hertz_b == pytest.approx(a_circle, rel=1e-5)
    assert math.isfinite(p.c11) and p.c22 > 0.0


# ---------------------------------------------------------------------------------------
# brute force: a second formulation of the rigid search, on the raw points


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


def test_zone_candidates_against_the_local_minima(s1002_pair):
    """Reference: the local-minimum search. With tread and flange zones (45 deg), the zone
    holding the closed contact gives the same point as the local-minimum search; before the
    flange contact the flange zone's closest point is its edge (wheel contact angle 45 deg,
    the conformal flange root has no second minimum) with a gap; after it, the flank's
    tangency point touches and the tread zone's edge lifts."""
    zone = math.pi / 4.0
    for y, touching in ((0.0061, 0), (0.0065, 1)):
        plain = wheelset_position(s1002_pair, y, young_modulus=E, poisson_ratio=NU)
        zoned = wheelset_position(s1002_pair, y, young_modulus=E, poisson_ratio=NU,
                                  contact_tolerance_m=8e-3, zone_angle=zone)
        assert zoned.roll == plain.roll
        tread, flange = zoned.contacts[1]  # field side first
        assert tread.wheel_contact_angle < zone <= flange.wheel_contact_angle
        closed = (tread, flange)[touching]
        other = (tread, flange)[1 - touching]
        assert closed.separation == 0.0
        assert closed.wheel_lateral == pytest.approx(plain.main(1).wheel_lateral, abs=2e-5)
        assert other.separation > 2e-5
        assert abs(other.wheel_contact_angle - zone) < 0.02  # the zone's edge


# --- geometry that cannot be, or is outside service limits (issue 24) ------------------------

def test_flange_clearance_of_the_shipped_pair_and_of_wider_back_spacings():
    """S1002's flange is 30.8 mm thick 14 mm above the tape circle (EN 13715: 32.5 mm at
    10 mm, the flank at 70 deg: 32.5 - 4 / tan 70 deg = 31.0 mm): with 1360 mm on 1435 mm
    (75 - 61.7) / 2 = 6.65 mm per side; 1400 mm leaves -13.3 mm (flanges wider than the
    gauge)."""
    from contact.contact_geometry import flange_clearance, flange_thickness

    wheel = load_profile("S1002", kind="wheel")
    assert flange_thickness(wheel, 0.014) == pytest.approx(0.0310, abs=3e-4)
    rail = load_profile("UIC60", kind="rail")
    for fbs, expected in ((1.360, 6.65e-3), (1.370, 1.65e-3), (1.400, -13.35e-3)):
        pair = contact_pair(wheel, rail, **{**STANDARD, "flange_back_spacing": fbs})
        assert flange_clearance(pair) == pytest.approx(expected, abs=1e-4)
    cone = profile_from_points(np.linspace(-0.065, 0.06, 100), -0.05 * np.linspace(-0.065,
                               0.06, 100), kind="wheel", units="m", flange_back_y=-0.070)
    assert math.isnan(flange_thickness(cone, 0.014))


def test_back_spacing_limits_by_gauge():
    from contact.contact_geometry import back_spacing_limits

    assert back_spacing_limits(1.435)[:2] == (1.357, 1.363)
    assert back_spacing_limits(1.450)[:2] == (1.357, 1.363)        # gauge widened in a curve
    assert back_spacing_limits(1.520)[:2] == (1.437, 1.443)        # 1440 +- 3 mm
    low, high, basis = back_spacing_limits(1.000)
    assert (low, high) == pytest.approx((0.922, 0.928)) and "shifted" in basis


def test_wheel_off_its_rail_and_the_gauge_point_name_their_parameters():
    from contact.contact_geometry import PairError, off_rail_side

    wheel, rail = load_profile("S1002", kind="wheel"), load_profile("UIC60", kind="rail")
    assert off_rail_side(contact_pair(wheel, rail, **STANDARD)) is None
    wide = contact_pair(wheel, rail, **{**STANDARD, "track_gauge": 1.7})
    assert off_rail_side(wide) == 1
    with pytest.raises(PairError, match="does not reach 50 mm") as err:
        contact_pair(wheel, rail, **{**STANDARD, "gauge_height": 0.050})
    assert err.value.parameters == ("gauge_height", "rail")
    with pytest.raises(PairError) as err:
        contact_pair(wheel, rail, **{**STANDARD, "gauge_height": 0.0})
    assert err.value.parameters == ("gauge_height",)
