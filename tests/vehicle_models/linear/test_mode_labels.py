"""Mode labels (vehicle_models.linear.mode_labels) name the largest eigenvector components."""

import pytest

from vehicle_models.linear.mode_labels import describe_mode, dominant_coordinate


def _energy(shape, mass):
    e = {k: mass[k] * abs(v) ** 2 for k, v in shape.items()}
    total = sum(e.values())
    return {k: v / total for k, v in e.items()}


MASS = {"body.y": 42000.0, "body.roll": 6.3e4, "body.yaw": 2.0e6, "bogie1.y": 3000.0,
        "bogie1.yaw": 3460.0, "bogie2.y": 3000.0, "bogie2.yaw": 3460.0, "ws1.y": 2100.0,
        "ws1.yaw": 1476.0, "ws2.y": 2100.0, "ws2.yaw": 1476.0}


@pytest.mark.parametrize("y, roll, label", [(0.1, -0.05, "body lower sway"),
                                            (0.1, 0.05, "body upper sway")])
def test_body_sway_centre_below_or_above(y, roll, label):
    """Reference: geometry of a small roll about +x: a point at height h moves by -h*roll, so
    the roll centre is at h = y/roll; below the centre of mass (h < 0) is lower sway."""
    shape = {k: 0.0 for k in MASS}
    shape.update({"body.y": y, "body.roll": roll})
    assert describe_mode(shape, _energy(shape, MASS)) == label


def test_body_yaw():
    """The body's yaw holding most of the energy gives 'body yaw'."""
    shape = {k: 0.0 for k in MASS}
    shape.update({"body.yaw": 0.01, "body.y": 0.01})
    energy = _energy(shape, MASS)
    assert dominant_coordinate(energy) == "body.yaw"
    assert describe_mode(shape, energy) == "body yaw"


def test_bogie_hunting_and_frame_modes():
    """Wheelset yaw and lateral motion together name the hunting bogie; a frame's own lateral
    motion names that frame (the largest component's body)."""
    shape = {k: 0.0 for k in MASS}
    shape.update({"ws1.y": 0.01, "ws1.yaw": 0.012, "ws2.y": 0.01, "ws2.yaw": 0.012,
                  "bogie1.y": 0.002})
    assert describe_mode(shape, _energy(shape, MASS)) == "bogie1 hunting"
    shape = {k: 0.0 for k in MASS}
    shape.update({"bogie2.y": 0.01, "bogie2.yaw": 0.001})
    energy = _energy(shape, MASS)
    assert dominant_coordinate(energy) == "bogie2.y"
    assert describe_mode(shape, energy) == "bogie2 lateral"


def test_body_hunting():
    """Wheelset kinematic motion (yaw and lateral) with most energy in the car body is the
    low-conicity body hunting."""
    shape = {k: 0.0 for k in MASS}
    shape.update({"body.y": 0.01, "body.yaw": 0.0005, "ws1.y": 0.01, "ws1.yaw": 0.012,
                  "ws2.y": 0.01, "ws2.yaw": 0.012})
    assert describe_mode(shape, _energy(shape, MASS)) == "body hunting"


def test_overdamped_mode_is_labelled_as_such():
    """Reference: m q'' + c q' + k q = 0 with m = 1, c = 30, k = 100 has the real roots
    -15 +- sqrt(125) (c^2 > 4 k m): two non-oscillating modes, damping ratio 1, whose shape
    would otherwise read as a wheelset mode; they are 'overdamped', never 'hunting'."""
    import numpy as np

    from vehicle_models.linear.linearization import damped_modes

    modes = damped_modes(np.eye(1), np.array([[100.0]]), np.array([[30.0]]), ["ws1.y"])
    assert len(modes) == 2
    for mode, root in zip(modes, sorted([15.0 - 125.0 ** 0.5, 15.0 + 125.0 ** 0.5])):
        assert mode.frequency_hz == pytest.approx(root / (2.0 * np.pi), rel=1e-9)
        assert mode.damping_ratio == pytest.approx(1.0, abs=1e-12)
        assert mode.label == "overdamped ws1 lateral"
