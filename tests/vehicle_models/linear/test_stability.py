"""Critical-speed search helpers (vehicle_models.linear.stability)."""

import numpy as np
import pytest

from vehicle_models.linear.stability import first_instability, keeps_hunting, lowest_hunting_speed


def test_first_instability_finds_the_root():
    """Reference: a damping ratio linear in speed, 0.1*(1 - v/237), crosses zero at 237."""
    found = first_instability(lambda v: 0.1 * (1 - v / 237.0), np.arange(50, 400, 50),
                              tolerance=0.01)
    assert found == pytest.approx(237.0, abs=0.01)
    assert first_instability(lambda v: 0.05, [100, 200]) is None


def test_keeps_hunting_separates_limit_cycle_from_decay():
    """Reference: analytic signals - a constant-amplitude sine (limit cycle) hunts, an
    exponentially decaying one does not, a sub-threshold one does not."""
    t = np.linspace(0, 10, 2001)
    assert keeps_hunting(t, 0.006 * np.sin(2 * np.pi * 2 * t))
    assert not keeps_hunting(t, 0.006 * np.exp(-0.5 * t) * np.sin(2 * np.pi * 2 * t))
    assert not keeps_hunting(t, 0.0005 * np.sin(2 * np.pi * 2 * t))


def test_lowest_hunting_speed_bisects():
    """A step at 183 is bracketed to within the tolerance, from above."""
    found = lowest_hunting_speed(lambda v: v >= 183.0, low=100.0, high=300.0, tolerance=1.0)
    assert 183.0 <= found <= 184.0
    assert lowest_hunting_speed(lambda v: False, low=100.0, high=300.0) is None
