"""The alignment's scalar evaluations from its tables (track.alignment_tables).

References: an exact construction (a point placed at a known station and lateral offset from
the alignment's own frame, its nearest centreline point found by a brute-force distance search
over a dense sampling of the vectorised ``Alignment.sample``), central differences of the frame
for its rates, and the same functions compiled with numba (a second evaluation of the same
float operations: equal to rounding).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from track import Alignment
from track import alignment_tables as at

#: Straight, clothoid with a cant ramp, canted left curve R 350 m, clothoid, straight.
SEGMENTS = [
    {"type": "straight", "length": 50.0},
    {"type": "transition", "length": 80.0},
    {"type": "curve", "length": 150.0, "radius": 350.0, "direction": "left", "cant": 0.15},
    {"type": "transition", "length": 60.0},
    {"type": "straight", "length": 40.0},
]
TWO_S = 1.6
STEP = 0.005


def _alignment() -> Alignment:
    return Alignment(SEGMENTS, TWO_S)


def _placed(alignment: Alignment, station: float, offset: float, height: float):
    """The point ``offset`` along the lateral axis and ``height`` along the normal of the
    frame at ``station``."""
    origin, _, lateral, normal = alignment.frame(station)
    return [origin[k] + offset * lateral[k] + height * normal[k] for k in range(3)]


def _nearest_station(alignment: Alignment, x: float, y: float, around: float) -> float:
    """Brute force: the station of the sampled centreline point nearest to ``(x, y)`` on a
    1 mm grid over +-2 m, refined by a parabola through the three nearest samples."""
    s = np.arange(around - 2.0, around + 2.0, 1.0e-3)
    sample = alignment.sample(s)
    d2 = (sample["x"] - x) ** 2 + (sample["y"] - y) ** 2
    k = int(np.argmin(d2))
    a, b, c = d2[k - 1], d2[k], d2[k + 1]
    return float(s[k] + 0.5e-3 * (a - c) / (a - 2.0 * b + c))


@pytest.mark.parametrize("station", [20.0, 95.0, 131.0, 200.0, 300.0, 355.0, 400.0])
def test_predicted_frames_against_an_exact_construction(station):
    """A point 4 mm left of the centreline and 0.5 m above the track plane at ``station``,
    moving along the tangent at 30 m/s plus 0.1 m/s sideways: the predicted station is the
    brute-force nearest centreline point of ``p + h v``, the current station that less the
    step's travel (to first order in the offset), the lateral offset the placed 4 mm, the
    frame the alignment's there."""
    alignment = _alignment()
    p = _placed(alignment, station, 0.004, 0.5)
    _, tangent, lateral, _ = alignment.frame(station)
    v = [30.0 * tangent[k] + 0.1 * lateral[k] for k in range(3)]
    out = [[0.0] * at.ROW_SIZE]
    at.predicted_frames(alignment.tables(), [p + v], STEP, [station - 30.0 * STEP], out)
    row = out[0]
    predicted = _nearest_station(alignment, p[0] + STEP * v[0], p[1] + STEP * v[1],
                                 station + 30.0 * STEP)
    assert row[at.PREDICTED_STATION] == pytest.approx(predicted, abs=2.0e-6)
    # the current station is the predicted one less h v . tangent: the step's travel of the
    # centreline point, not of a point off it (0.5 m above the canted plane lies up to 47 mm
    # towards the curve's centre): off by up to h |v| kappa y_h = 2.0e-5 m on R 350 m
    assert row[at.CURRENT_STATION] == pytest.approx(station, abs=2.2e-5)
    # the height above the canted plane has no lateral share: the placed offset exactly
    assert row[at.LATERAL_OFFSET] == pytest.approx(0.004, abs=1.0e-7)
    frame = alignment.frame(row[at.PREDICTED_STATION])
    rates = alignment.frame_rates(row[at.PREDICTED_STATION])
    assert row[0:12] == pytest.approx([c for vec in frame for c in vec], abs=1.0e-12)
    assert row[12:21] == pytest.approx([c for vec in rates for c in vec], abs=1.0e-15)


@pytest.mark.parametrize("station", [100.0, 200.0, 320.0])
def test_frame_rates_are_the_derivatives_of_the_frame(station):
    """``rate_values`` against central differences of ``frame_values`` over +-1 mm (on the
    clothoids, the curve and the exit transition)."""
    alignment = _alignment()
    t = alignment.tables()
    ahead = at.frame_values(t, at.state(t, station + 1.0e-3))
    behind = at.frame_values(t, at.state(t, station - 1.0e-3))
    rates = at.rate_values(t, at.state(t, station))
    numeric = [(a - b) / 2.0e-3 for a, b in zip(ahead[3:12], behind[3:12])]
    assert rates == pytest.approx(numeric, abs=1.0e-8)
    assert max(abs(r) for r in rates) > 1.0e-3  # the test sees curvature


def test_project_reports_no_convergence_as_nan_and_the_method_raises():
    """A point 240 m from a R 100 m curve with a guess far along it (found by a random
    search): no convergence in 50 steps gives NaN from the table function, a RuntimeError
    from the method."""
    alignment = Alignment([{"type": "curve", "length": 2000.0, "radius": 100.0,
                            "direction": "left", "cant": 0.0}], TWO_S)
    x, y, guess = 189.54785792019572, -139.63548787034227, 292.7169778246077
    assert math.isnan(at.project(alignment.tables(), x, y, guess))
    with pytest.raises(RuntimeError, match="did not converge"):
        alignment.project(x, y, guess)


def test_compiled_functions_give_the_python_values(monkeypatch, tmp_path):
    """The functions compiled by numba (vehicle_models.machine_code.native_code.native_module) on the numpy
    tables against the Python functions on the lists: equal to 1e-12 m (the math library's
    last bits may differ)."""
    pytest.importorskip("numba")
    from vehicle_models.machine_code.native_code import NATIVE_ENV, native_module
    from vehicle_models.machine_code.track_ahead import KERNELS

    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1")
    compiled = native_module(at, KERNELS)
    assert getattr(compiled, "machine_code", False)
    alignment = _alignment()
    rng = np.random.default_rng(3)
    stations = rng.uniform(-10.0, 400.0, 12)
    points = []
    for s in stations:
        p = _placed(alignment, float(s), rng.uniform(-0.01, 0.01), 0.45)
        _, tangent, _, _ = alignment.frame(float(s))
        points.append(p + [40.0 * tangent[0], 40.0 * tangent[1], 0.0])
    python = [[0.0] * at.ROW_SIZE for _ in points]
    at.predicted_frames(alignment.tables(), points, STEP, list(stations), python)
    out = np.empty((len(points), at.ROW_SIZE))
    compiled.predicted_frames(alignment.tables(arrays=True), np.array(points), STEP,
                              np.array(stations), out)
    assert np.abs(out - np.array(python)).max() <= 1.0e-12 * max(1.0, np.abs(out).max())
