"""Tests of the nonlinear suspension characteristics in vehicle_models/vehicle/suspension_laws.py.

Independent references: ``numpy.interp`` for linear interpolation; hand arithmetic for the
linear stop; the bump-stop tables of the shipped parameter sets (Manchester Benchmarks
vehicle 1, Iwnicki 1998, as copied into manchester_vehicle1.yaml; the estimated UZ coach and
locomotive tables); tanh(x) = 1 - 2 e^(-2x) + ... for the saturation of the smoothed sign
functions (tanh(10) = 1 - 4.1e-9).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vehicle_models.vehicle.suspension_laws import (PRELOAD_SMOOTHING, bump_stop_force,
                                                    dry_friction_force, linear_stop_force,
                                                    piecewise_linear, preload_force)

#: Manchester Benchmarks vehicle 1 lateral bump stop: 25 mm free play, force [N] vs total
#: deflection [m] (Iwnicki 1998; manchester_vehicle1.yaml).
MANCHESTER_CLEARANCE = 0.025
MANCHESTER_TABLE = [[0.030, 600.0], [0.035, 1760.0], [0.040, 3730.0], [0.045, 6870.0],
                    [0.050, 11580.0], [0.055, 17170.0], [0.060, 29200.0], [0.065, 230000.0]]
#: uz_locomotive_3axle.yaml lateral bump stop.
LOCO_CLEARANCE = 0.04
LOCO_TABLE = [[0.042, 20000.0], [0.045, 100000.0], [0.050, 400000.0], [0.055, 900000.0]]

STOPS = [pytest.param(MANCHESTER_CLEARANCE, MANCHESTER_TABLE, id="manchester"),
         pytest.param(LOCO_CLEARANCE, LOCO_TABLE, id="locomotive")]


# --------------------------------------------------------------------------------------------
# piecewise_linear


@pytest.mark.parametrize("table", [
    MANCHESTER_TABLE,
    [[-1.0, 3.0], [0.5, -2.0], [0.6, 10.0], [4.0, 10.0]],
    [[0.0, 0.0], [1.0, 1.0]],
], ids=["manchester", "irregular", "two-points"])
def test_piecewise_linear_matches_numpy_interp_inside(table):
    """Reference: numpy.interp inside the table (including at and between every knot)."""
    xs, ys = np.array(table).T
    probe = np.concatenate([xs, np.linspace(xs[0], xs[-1], 997),
                            0.5 * (xs[1:] + xs[:-1])])
    expected = np.interp(probe, xs, ys)
    got = np.array([piecewise_linear(float(x), table) for x in probe])
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-9 * np.abs(ys).max())


def test_piecewise_linear_extrapolates_end_slopes():
    """Reference (docstring): outside the table the end segments continue as straight lines;
    hand numbers for a 3-point table with slopes 2 (left) and -1 (right)."""
    table = [[0.0, 1.0], [1.0, 3.0], [3.0, 1.0]]
    assert piecewise_linear(-2.0, table) == pytest.approx(1.0 - 4.0)
    assert piecewise_linear(5.0, table) == pytest.approx(1.0 - 2.0)


# --------------------------------------------------------------------------------------------
# bump_stop_force


@pytest.mark.parametrize("clearance, table", STOPS)
def test_bump_stop_zero_inside_clearance(clearance, table):
    """Requirement: a bump stop exerts no force within its free play (both directions)."""
    for u in np.linspace(-clearance, clearance, 401):
        assert bump_stop_force(float(u), clearance=clearance, characteristic=table) == 0.0


@pytest.mark.parametrize("clearance, table", STOPS)
def test_bump_stop_equals_table_at_its_deflections(clearance, table):
    """Reference: the tabulated force of each total deflection (the benchmark table itself)."""
    for x, force in table:
        assert bump_stop_force(x, clearance=clearance, characteristic=table) == \
            pytest.approx(force, rel=1e-12)
        assert bump_stop_force(-x, clearance=clearance, characteristic=table) == \
            pytest.approx(-force, rel=1e-12)


@pytest.mark.parametrize("clearance, table", STOPS)
def test_bump_stop_between_points_is_linear(clearance, table):
    """Reference: numpy.interp through (clearance, 0) and the table, between clearance and the
    last table point; e.g. Manchester at 27.5 mm: halfway from 0 to 600 N = 300 N."""
    xs = np.array([clearance] + [p[0] for p in table])
    fs = np.array([0.0] + [p[1] for p in table])
    for u in np.linspace(clearance, xs[-1], 301)[1:]:
        assert bump_stop_force(float(u), clearance=clearance, characteristic=table) == \
            pytest.approx(float(np.interp(u, xs, fs)), rel=1e-9, abs=1e-6)
    if clearance == MANCHESTER_CLEARANCE:
        assert bump_stop_force(0.0275, clearance=clearance, characteristic=table) == \
            pytest.approx(300.0)


@pytest.mark.parametrize("clearance, table", STOPS)
def test_bump_stop_odd_symmetry(clearance, table):
    """Requirement: a symmetric stop: F(-u) = -F(u), also beyond the table."""
    for u in np.linspace(0.0, 1.5 * table[-1][0], 500):
        f = bump_stop_force(float(u), clearance=clearance, characteristic=table)
        assert bump_stop_force(float(-u), clearance=clearance, characteristic=table) == -f
        assert f >= 0.0


@pytest.mark.parametrize("clearance, table", STOPS)
def test_bump_stop_continuous_at_clearance(clearance, table):
    """Requirement: no jump where the stop touches: F(l + e) -> 0 linearly as e -> 0, with the
    slope of the first table segment F1 / (x1 - l)."""
    slope = table[0][1] / (table[0][0] - clearance)
    for e in (1e-4, 1e-6, 1e-9):
        f = bump_stop_force(clearance + e, clearance=clearance, characteristic=table)
        assert f == pytest.approx(slope * e, rel=1e-6)
        assert bump_stop_force(-clearance - e, clearance=clearance, characteristic=table) == \
            pytest.approx(-slope * e, rel=1e-6)


def test_bump_stop_beyond_table_extrapolates_last_slope():
    """Reference: hand extrapolation of the last Manchester segment (29.2 kN at 60 mm,
    230 kN at 65 mm, slope 4.016e7 N/m): at 70 mm, 230000 + 200800 = 430800 N."""
    f = bump_stop_force(0.070, clearance=MANCHESTER_CLEARANCE, characteristic=MANCHESTER_TABLE)
    assert f == pytest.approx(430800.0, rel=1e-9)


# --------------------------------------------------------------------------------------------
# linear_stop_force


@pytest.mark.parametrize("u, expected", [
    (0.0, 0.0), (0.003, 0.0), (0.005, 0.0), (-0.005, 0.0),
    (0.007, 2.0e7 * 0.002),     # 40 kN
    (-0.007, -2.0e7 * 0.002),
    (0.0105, 2.0e7 * 0.0055),   # 110 kN
])
def test_linear_stop_force_hand_numbers(u, expected):
    """Reference: k (|u| - l) sign(u) beyond l, by hand, for the locomotive axlebox stop
    (l = 5 mm, k = 2e7 N/m, uz_locomotive_3axle.yaml)."""
    assert linear_stop_force(u, clearance=0.005, stiffness=2.0e7) == \
        pytest.approx(expected, rel=1e-9, abs=1e-9)


# --------------------------------------------------------------------------------------------
# preload_force and dry_friction_force


def test_preload_force_saturates_and_is_odd():
    """Reference: P sign(u) (seed 000 eq. 11); smoothing over 0.1 mm, so beyond 10 smoothing
    lengths the force is +-P within tanh(10) = 1 - 4e-9; odd and zero at zero."""
    preload = 20000.0
    assert PRELOAD_SMOOTHING <= 1.0e-3  # a smoothing length much below the suspension strokes
    for u in (10 * PRELOAD_SMOOTHING, 1e-2, 0.05, 1.0):
        assert preload_force(u, preload=preload) == pytest.approx(preload, rel=1e-8)
        assert preload_force(-u, preload=preload) == pytest.approx(-preload, rel=1e-8)
    for u in np.linspace(-5e-3, 5e-3, 201):
        assert preload_force(float(-u), preload=preload) == -preload_force(float(u),
                                                                           preload=preload)
        assert abs(preload_force(float(u), preload=preload)) <= preload
    assert preload_force(0.0, preload=preload) == 0.0
    assert abs(preload_force(1e-9, preload=preload)) < 1e-3 * preload  # continuous at 0
    assert preload_force(0.3, preload=0.0) == 0.0


def test_dry_friction_force_saturates_and_is_odd():
    """Reference: Coulomb friction T sign(v) at speeds far above the regularisation speed
    (100 v_reg: tanh(100) = 1 to double precision); the force is in the sense of the relative
    velocity (the element applies it against the motion), bounded by T, odd, zero at rest."""
    t, v_reg = 10000.0, 1.0e-3
    for v in (100 * v_reg, 0.5, 3.0, 80.0):
        assert dry_friction_force(v, friction_force=t, regularisation_speed=v_reg) == \
            pytest.approx(t, rel=1e-12)
        assert dry_friction_force(-v, friction_force=t, regularisation_speed=v_reg) == \
            pytest.approx(-t, rel=1e-12)
    for v in np.linspace(-0.01, 0.01, 201):
        f = dry_friction_force(float(v), friction_force=t, regularisation_speed=v_reg)
        assert f == -dry_friction_force(float(-v), friction_force=t, regularisation_speed=v_reg)
        assert abs(f) <= t
        assert f == 0.0 or math.copysign(1.0, f) == math.copysign(1.0, v)
    assert dry_friction_force(0.0, friction_force=t, regularisation_speed=v_reg) == 0.0
    assert dry_friction_force(1.0, friction_force=0.0, regularisation_speed=v_reg) == 0.0
