"""The track frame and the rates of the moving track in the wheelset's kinematics
(contact.wheelset.kinematics): frame_ahead against an exact arc, the rails' own rates reaching
the contact dampers."""

import pytest

from contact.wheelset import TrackFrame, frame_ahead, wheelset_rail_forces
from tests.contact.wheelset.test_contact_patch import FRAME, PARAMS, V, _pressed_state


def test_frame_ahead_carries_the_frame_to_first_order():
    """frame_ahead against the exact frame of a circular arc R = 350 m with cant (track.
    Alignment, itself checked against analytic circles): 0.05 mm ahead the origin agrees to
    1e-10 m (the remainder kappa xi^2 / 2 is 4e-12 m; the tabulated centreline's own
    interpolation is at 1e-12 m) and the unit vectors to 1e-11 ((kappa xi)^2 / 2), 10 cm ahead
    to the remainder's size 1.5e-5 m and 5e-8; at xi = 0 it is the frame itself."""
    from track import Alignment

    alignment = Alignment([{"type": "curve", "length": 400.0, "radius": 350.0,
                            "direction": "left", "cant": 0.15}], 1.6)
    s0 = 200.0
    frame = TrackFrame(*alignment.frame(s0), 0.001, -0.002, 0.0005, 0.0)
    rates = TrackFrame(frame.tangent, *alignment.frame_rates(s0), 0.01, 0.02, -0.03, 0.0)
    assert frame_ahead(frame, rates, 0.0) == frame
    for xi, origin_tol, axis_tol in ((5.0e-5, 1e-10, 1e-11), (0.1, 1.5e-5, 5e-8)):
        ahead = frame_ahead(frame, rates, xi)
        exact = alignment.frame(s0 + xi)
        for got, want, tol in zip((ahead.origin, ahead.tangent, ahead.lateral, ahead.normal),
                                  exact, (origin_tol, axis_tol, axis_tol, axis_tol)):
            assert got == pytest.approx(want, abs=tol)
        assert ahead.left_lateral_irregularity == pytest.approx(0.001 + 0.01 * xi, abs=1e-15)


def test_rail_rates_reach_the_dampers():
    """A damper on a moving rail sees the rail's own rate: a wheelset rolling level at V over
    a rail whose top rises with slope 2e-3 approaches it at ``V 2e-3`` = 0.06 m/s, so the
    vertical damper adds ``c V slope`` to the wheel load (exactly, in the linear range); a
    rail moving laterally at ``V slope`` adds ``c_r V slope`` to the flange reaction."""
    damped = PARAMS.__class__(**{**{f: getattr(PARAMS, f) for f in PARAMS.__dataclass_fields__},
                                 "vertical_damping": 1.0e5, "rail_lateral_damping": 1.0e5})
    state = _pressed_state(0.0, -1.0)
    still = wheelset_rail_forces(*state, FRAME, damped, details=True)[2]["right"]
    rising = TrackFrame(FRAME.origin, FRAME.tangent, FRAME.lateral, FRAME.normal,
                        right_vertical_slope=2.0e-3, right_lateral_slope=-1.0e-3)
    moving = wheelset_rail_forces(*state, rising, damped, details=True)[2]["right"]
    assert moving["normal_force"] - still["normal_force"] == pytest.approx(1.0e5 * V * 2.0e-3,
                                                                           rel=1e-9)
    # the right rail moving right (away from the flange) at V 1e-3 relieves the reaction
    assert still["flange_force"] - moving["flange_force"] == pytest.approx(1.0e5 * V * 1.0e-3,
                                                                           rel=1e-9)
