"""Profiles as data: the analytic S1002 against the benchmark file, point checks, conventions."""

from __future__ import annotations

import numpy as np
import pytest

from contact.profiles import (ProfileError, check_profile_points, incline_profile,
                              profile_from_points, s1002_analytic_profile, s1002_analytic_z)
from studies.parameters import ParameterError
from studies.profile_files import PROFILE_DIR, load_profile, read_points


def test_analytic_s1002_matches_the_manchester_benchmark_file():
    """Reference: the S1002 points of the Manchester contact benchmark (Shackleton and Iwnicki
    2008, CONTACT's MBench_S1002_v3.prw): within 0.01 mm at all 399 points."""
    y, z, header = read_points(PROFILE_DIR / "MBench_S1002_v3.prw")
    assert header == {"mirror": True, "units": "mm"} and len(y) == 399
    dev = s1002_analytic_z(-y * 1e-3) - z * 1e-3     # mirror.y = 1: y -> -y
    assert np.max(np.abs(dev)) < 1.0e-5
    # and the shipped name gives the same points in profile axes
    wheel = load_profile("S1002", kind="wheel")
    wy, wz = wheel.arrays()
    assert np.max(np.abs(s1002_analytic_z(wy) - wz)) < 1.0e-5
    assert wheel.flange_back_y == -0.070


def test_analytic_s1002_landmarks():
    """Reference: EN 13715 S1002: tape circle at the origin, flange height 28 mm (G: 16 + 12
    at y = -55 mm), sections continuous at their bounds."""
    assert s1002_analytic_z(0.0)[0] == 0.0
    assert s1002_analytic_z(-0.055)[0] == pytest.approx(0.028, abs=1e-9)
    bounds = np.array([-62.764705882, -49.662510381, -39.764473993, -38.426669071, -35.0,
                       -26.0, 32.15796]) * 1e-3
    jump = s1002_analytic_z(bounds + 1e-9) - s1002_analytic_z(bounds - 1e-9)
    assert np.max(np.abs(jump)) < 2.0e-7
    p = s1002_analytic_profile()
    assert p.kind == "wheel" and len(p.y) == 650


def test_non_monotonic_points_are_refused():
    y = np.array([0.0, 1.0, 0.5, 2.0, 3.0]) * 1e-3
    with pytest.raises(ProfileError, match="not monotonic.*point 3"):
        check_profile_points(y, np.zeros(5), label="w", kind="wheel")


def test_self_intersecting_rail_is_refused():
    """A vertical head side that runs down and back up overlaps itself; a loop that turns
    back in y is refused as not monotonic."""
    y = np.array([0.0, 1.0, 1.0, 1.0, 2.0]) * 1e-3
    check_profile_points(y, np.array([0.0, 0.0, 3.0, 4.0, 4.0]) * 1e-3, kind="rail")
    with pytest.raises(ProfileError, match="self-intersecting.*point 3"):
        check_profile_points(y, np.array([0.0, 0.0, 3.0, 1.0, 1.0]) * 1e-3, kind="rail")
    loop_y = np.array([0.0, 2.0, 2.0, 1.0, 1.0, 3.0]) * 1e-3
    loop_z = np.array([0.0, 0.0, 2.0, 2.0, -1.0, -1.0]) * 1e-3
    with pytest.raises(ProfileError, match="not monotonic"):
        check_profile_points(loop_y, loop_z, kind="rail")


def test_conventions_undo_a_file_written_for_the_right_side_in_metres_z_up():
    """Reference: the inverse transformation applied by hand gives back the benchmark wheel."""
    wheel = load_profile("S1002", kind="wheel")
    wy, wz = wheel.arrays()
    raw_y = -(wy + 0.010)          # right-side axes, origin shifted by 10 mm
    raw_z = -wz + 0.002            # z up, origin 2 mm
    p = profile_from_points(raw_y, raw_z, kind="wheel", units="m", side="right", z_axis="up",
                            origin_y=-0.010, origin_z=0.002)
    py, pz = p.arrays()
    assert np.allclose(py, wy, atol=1e-12) and np.allclose(pz, wz, atol=1e-12)


def test_csv_profile_file_and_errors(tmp_path):
    wheel = load_profile("S1002", kind="wheel")
    wy, wz = wheel.arrays()
    path = tmp_path / "w.csv"
    path.write_text("y_mm,z_mm\n" + "".join(f"{a * 1e3},{b * 1e3}\n" for a, b in zip(wy, wz)))
    p = load_profile(str(path), kind="wheel", label="v.yaml", key="wheelset.profile")
    assert np.allclose(p.arrays()[1], wz)
    bad = tmp_path / "bad.csv"
    bad.write_text("0 0\n1 0\n0.5 1\n2 0\n3 0\n")
    with pytest.raises(ParameterError, match=r"^v.yaml: wheelset.profile: bad.csv: not "
                                             "monotonic"):
        load_profile(str(bad), kind="wheel", label="v.yaml", key="wheelset.profile")
    with pytest.raises(ParameterError, match="expected a wheel profile name"):
        load_profile("S1003", kind="wheel")
    with pytest.raises(ParameterError, match="is a rail profile"):
        load_profile("UIC60", kind="wheel")


def test_inclining_the_upright_benchmark_rail_back():
    """The benchmark UIC60 is inclined 1:40: turned back by -1/40 its crown is symmetric
    (R300 crown: equal depth 10 mm either side of its highest point within 0.02 mm)."""
    rail = load_profile("UIC60", kind="rail")
    y, z = incline_profile(*rail.arrays(), -rail.inclination)
    top = int(np.argmin(z))
    yt, zt = y[top], z[top]
    left = np.interp(yt - 0.010, y, z) - zt
    right = np.interp(yt + 0.010, y, z) - zt
    assert left == pytest.approx(right, abs=2e-5)
    assert left == pytest.approx(0.010 ** 2 / (2 * 0.3), abs=3e-5)


# --- hostile geometry (issue 24): check_profile_shape ---------------------------------------

def _shipped(name, kind):
    return load_profile(name, kind=kind).arrays()


def test_shape_check_passes_the_shipped_profiles():
    from contact.profiles import check_profile_shape

    for name, kind in (("S1002", "wheel"), ("UIC60", "rail"), ("UIC60_testbank_upright", "rail")):
        check_profile_shape(*_shipped(name, kind), kind=kind, units="mm",
                            flange_back_y=-0.070 if kind == "wheel" else None)
    check_profile_shape(*s1002_analytic_profile().arrays(), kind="wheel", flange_back_y=-0.070)


@pytest.mark.parametrize("factor, words", [(1e3, "width 129.6 m .*1000 times too large"),
                                           (1e-3, "width 0.1296 mm .*1000 times too small")])
def test_shape_check_refuses_a_wheel_in_the_wrong_units(factor, words):
    """S1002 times 1000 (130 m wide: the table's 5e-5 m grid would have 2.6 million points)
    and divided by 1000 (0.13 mm wide, conicity 1.5e-6 before)."""
    from contact.profiles import check_profile_shape

    y, z = _shipped("S1002", "wheel")
    with pytest.raises(ProfileError, match=rf"^w: wheel profile {words}"):
        check_profile_shape(y * factor, z * factor, kind="wheel", label="w", units="mm")
    with pytest.raises(ProfileError, match=r"expected 0\.05-0\.3 m"):
        check_profile_shape(y * factor, z * factor, kind="wheel", label="w", units="mm")


@pytest.mark.parametrize("kind, name, shift", [("wheel", "S1002", 0.020),
                                               ("rail", "UIC60", 0.020),
                                               ("rail", "UIC60", -0.020)])
@pytest.mark.parametrize("where", [0.3, 0.5, 0.7])
def test_shape_check_refuses_a_spike(kind, name, shift, where):
    """One point 20 mm off (a rail point deeper or higher: 'min() arg is an empty sequence'
    after 47 s, '`x` must contain at least 2 elements' before)."""
    from contact.profiles import check_profile_shape

    y, z = _shipped(name, kind)
    k = int(where * len(y))
    z = z.copy()
    z[k] += shift
    with pytest.raises(ProfileError, match=rf"^p: a spike at y = {y[k] * 1e3:.4g} mm"):
        check_profile_shape(y, z, kind=kind, label="p")


def test_shape_check_refuses_a_two_point_spike_and_keeps_a_coarse_flange():
    from contact.profiles import check_profile_shape

    y, z = _shipped("S1002", "wheel")
    raised = z.copy()
    raised[200:202] += 0.005
    with pytest.raises(ProfileError, match="a spike"):
        check_profile_shape(y, raised, kind="wheel")
    coarse = slice(None, None, 12)       # points 4 mm apart: the flange crest is no spike
    check_profile_shape(y[coarse], z[coarse], kind="wheel")


def test_shape_check_refuses_a_mirrored_wheel_and_a_misplaced_origin():
    """The S1002 points as written (mirror.y = 1) without the mirror: flange on the field
    side (conicity null before)."""
    from contact.profiles import check_profile_shape

    y, z = _shipped("S1002", "wheel")
    with pytest.raises(ProfileError, match="flange .* on the field side.*mirrored"):
        check_profile_shape(-y[::-1], z[::-1], kind="wheel")
    with pytest.raises(ProfileError, match="tape circle .* is outside the points"):
        check_profile_shape(y + 0.080, z, kind="wheel")
    with pytest.raises(ProfileError, match="flange_back_y -40 mm is not on the gauge side"):
        check_profile_shape(y, z, kind="wheel", flange_back_y=-0.040)


def test_shape_check_refuses_an_impossible_height():
    from contact.profiles import check_profile_shape

    y, z = _shipped("UIC60", "rail")
    with pytest.raises(ProfileError, match=r"rail profile height 385.1 mm .* at most 0.25 m"):
        check_profile_shape(y, z * 10.0, kind="rail")
