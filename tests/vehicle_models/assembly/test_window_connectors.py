"""Tests of vehicle_models.assembly.window_connectors: the window's local track frame (the
connectors themselves run in the models of test_track_windows.py)."""

from __future__ import annotations

from vehicle_models.assembly import track_windows, window_connectors


def test_local_frame_is_the_window_axes_below_the_marker():
    """Origin ``depth`` below the contact marker, the window's own axes, zero frame rates,
    the irregularities and their slopes in the order of contact.wheelset.TrackFrame; the
    same function is importable from track_windows."""
    frame = window_connectors.local_frame((1e-3, 2e-3, 3e-3, 4e-3), 0.46,
                                          (1e-4, 2e-4, 3e-4, 4e-4))
    assert frame.origin == (0.0, 0.0, -0.46)
    assert (frame.tangent, frame.lateral, frame.normal) == ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0),
                                                            (0.0, 0.0, 1.0))
    assert frame.d_lateral == frame.d_normal == (0.0, 0.0, 0.0)
    assert (frame.left_lateral_irregularity, frame.left_vertical_irregularity,
            frame.right_lateral_irregularity, frame.right_vertical_irregularity) == \
        (1e-3, 2e-3, 3e-3, 4e-3)
    assert (frame.left_lateral_slope, frame.left_vertical_slope, frame.right_lateral_slope,
            frame.right_vertical_slope) == (1e-4, 2e-4, 3e-4, 4e-4)
    assert track_windows.local_frame is window_connectors.local_frame
