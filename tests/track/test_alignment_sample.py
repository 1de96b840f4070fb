"""Tests of track.alignment_sample: the vectorised path equals the scalar methods of
track.alignment.Alignment."""

from __future__ import annotations

import numpy as np

from tests.track.alignment_tracks import TWO_S, reverse_curve_track
from track import Alignment


# ---------------------------------------------------------------------------------------
def test_sample_matches_scalar_methods():
    """The vectorised sample() equals the scalar methods at stations including joints,
    grid nodes and both extensions, and keeps the input shape."""
    a = Alignment(reverse_curve_track(), TWO_S)
    table = a.segments_table()
    s = np.array([-4.0, 0.0, 0.25, 7.7] + [r["start"] for r in table] + [a.length, a.length + 3])
    smp = a.sample(s)
    for key, fn in (("heading", a.heading), ("curvature", a.curvature), ("cant", a.cant),
                    ("track_roll", a.track_roll)):
        np.testing.assert_allclose(smp[key], [fn(float(v)) for v in s], rtol=0, atol=1e-15)
    pos = np.array([a.position(float(v)) for v in s])
    np.testing.assert_allclose(smp["x"], pos[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(smp["y"], pos[:, 1], rtol=0, atol=1e-12)
    grid = a.sample(np.linspace(0, 10, 6).reshape(2, 3))
    assert grid["x"].shape == (2, 3) and grid["s"].shape == (2, 3)
