"""The profile contact's table feed as functions of its tables (contact.profile_feed).

References: the table's own sampled rigid geometry (tests/contact/test_profile_wheelset.py
checks the fed rail height and slopes against it through ``ProfileContact.wheel_feed``, which
runs these functions), linear interpolation between two grid shifts (the feed of a matched
point is linear in the shift between them), and the same functions compiled with numba on the
numpy tables (a second evaluation of the same float operations).
"""

from __future__ import annotations

import numpy as np
import pytest

from contact import profile_feed
from contact.profile_wheelset import PATCH_FEED, PATCHES, WHEEL_FEED_SIZE, ProfileContact
from tests.contact.test_profile_wheelset import cone_table

SIZE = len(PATCH_FEED)


@pytest.fixture(scope="module")
def cone():
    """The 1:20 cone on knife-edge rails of tests/contact/test_profile_wheelset.py."""
    return cone_table()


def _feed(profile: ProfileContact, side: int, shift: float) -> list:
    out = [0.0] * WHEEL_FEED_SIZE
    profile_feed.wheel_feed(profile.feed_tables(), side, shift, out, 0, PATCHES, SIZE)
    return out


def test_matched_point_is_linear_between_grid_shifts(cone):
    """Between two grid shifts the tread point's rail height, axle position and radius are
    the straight line through their values at the two shifts, whichever neighbour is the
    nearer (both expansions meet at the midpoint)."""
    table, params = cone
    profile = ProfileContact(table, params)
    k = 7
    y0, y1 = table.shifts[k], table.shifts[k + 1]
    at0, at1 = _feed(profile, 0, y0 + 1e-12), _feed(profile, 0, y1 - 1e-12)
    for share in (0.2, 0.49, 0.51, 0.8):
        mid = _feed(profile, 0, y0 + share * (y1 - y0))
        for field in (0, 2, 4):  # rail height, axle position, radius of patch 0
            expected = at0[2 + field] + share * (at1[2 + field] - at0[2 + field])
            assert mid[2 + field] == pytest.approx(expected, abs=2e-9)


def test_wheelset_feeds_are_both_wheels_feeds(cone):
    """One row per wheelset: the left wheel's feed at its shift, then the right wheel's."""
    table, params = cone
    profile = ProfileContact(table, params)
    shifts = [[0.0011, -0.0007], [-0.0031, 0.0024]]
    out = [[0.0] * (2 * WHEEL_FEED_SIZE) for _ in shifts]
    assert profile_feed.wheelset_feeds(profile.feed_tables(), shifts, out, PATCHES, SIZE) == 2
    for row, (left, right) in zip(out, shifts):
        assert row == _feed(profile, 0, left) + _feed(profile, 1, right)
        assert row == profile.feed(left, right)


def test_compiled_feed_gives_the_python_values(cone, monkeypatch, tmp_path):
    """numba (vehicle_models.machine_code.native_code.native_module) on the padded numpy tables against
    Python on the lists, over and beyond the grid: equal to 1e-12."""
    pytest.importorskip("numba")
    from vehicle_models.machine_code.step_feed import FEED_KERNELS
    from vehicle_models.machine_code.native_code import NATIVE_ENV, native_module

    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1")
    compiled = native_module(profile_feed, FEED_KERNELS)
    assert getattr(compiled, "machine_code", False)
    table, params = cone
    profile = ProfileContact(table, params)
    shifts = np.random.default_rng(5).uniform(-0.005, 0.005, (40, 2))
    python = [[0.0] * (2 * WHEEL_FEED_SIZE) for _ in shifts]
    profile_feed.wheelset_feeds(profile.feed_tables(), shifts.tolist(), python, PATCHES, SIZE)
    out = np.empty((len(shifts), 2 * WHEEL_FEED_SIZE))
    compiled.wheelset_feeds(profile.feed_tables(arrays=True), shifts, out, PATCHES, SIZE)
    assert np.abs(out - np.array(python)).max() <= 1e-12 * np.abs(out).max()
