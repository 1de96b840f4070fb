"""The track ahead of moving points for the PreStep feed (vehicle_models.machine_code.track_ahead).

References: the alignment's own scalar methods (``Alignment.project``, ``frame``,
``frame_rates``: an independent evaluation per point in Python) and the machine-code path
against the Python path of the same function.
"""

from __future__ import annotations

import math

import pytest

from studies.simulation import resolve_case
from track import Alignment
from track.alignment_tables import CURRENT_STATION, LATERAL_OFFSET, PREDICTED_STATION
from vehicle_models.machine_code.native_code import NATIVE_ENV
from vehicle_models.machine_code.track_ahead import TrackAhead

STEP = 0.002


def _points(alignment: Alignment) -> tuple[list, list]:
    points, stations = [], []
    for s, y in ((60.0, 0.003), (150.0, -0.008), (260.0, 0.0), (500.0, 0.005)):
        origin, tangent, lateral, normal = alignment.frame(s)
        p = [origin[k] + y * lateral[k] + 0.47 * normal[k] for k in range(3)]
        points.append(p + [33.0 * tangent[0], 33.0 * tangent[1], 0.0])
        stations.append(s)
    return points, stations


@pytest.mark.parametrize("machine_code", [False, True])
def test_rows_are_the_alignments_projection_and_frames(monkeypatch, tmp_path, machine_code):
    """Each row: the station of ``p + h v`` projected by ``Alignment.project`` from the same
    guess, the frame and its rates there, the current station and lateral offset."""
    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1")
    _, track = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    alignment = Alignment(track["alignment"], track["rail_centre_distance"])
    ahead = TrackAhead(alignment, STEP, machine_code=machine_code)
    if machine_code:
        pytest.importorskip("numba")
        assert ahead.compiled
    points, stations = _points(alignment)
    rows = ahead.rows(points, stations)
    for p, s, row in zip(points, stations, rows):
        predicted = alignment.project(p[0] + STEP * p[3], p[1] + STEP * p[4],
                                      s + 2.0 * STEP * math.hypot(p[3], p[4]))
        assert row[PREDICTED_STATION] == pytest.approx(predicted, abs=1e-12)
        frame, rates = alignment.frame(predicted), alignment.frame_rates(predicted)
        assert row[0:21] == pytest.approx([c for v in (*frame, *rates) for c in v], abs=1e-12)
        current = predicted - STEP * (p[3] * frame[1][0] + p[4] * frame[1][1])
        assert row[CURRENT_STATION] == pytest.approx(current, abs=1e-12)
        origin, _, lateral, _ = alignment.frame(current)
        offset = sum((p[k] - origin[k]) * lateral[k] for k in range(3))
        assert row[LATERAL_OFFSET] == pytest.approx(offset, abs=1e-12)


def test_a_projection_that_does_not_converge_raises():
    """As ``Alignment.project``: a point 240 m from a R 100 m curve with a guess far along
    it does not converge in 50 Newton steps (found by a random search); a RuntimeError
    naming the point."""
    alignment = Alignment([{"type": "curve", "length": 2000.0, "radius": 100.0,
                            "direction": "left", "cant": 0.0}], 1.5)
    x, y, guess = 189.54785792019572, -139.63548787034227, 292.7169778246077
    with pytest.raises(RuntimeError):
        alignment.project(x, y, guess)
    ahead = TrackAhead(alignment, 0.0, machine_code=False)
    with pytest.raises(RuntimeError, match="did not converge"):
        ahead.rows([[x, y, 0.0, 0.0, 0.0, 0.0]], [guess])


@pytest.mark.parametrize("machine_code", [False, True])
def test_grouped_rows_are_the_rows_of_one_call_per_group(monkeypatch, tmp_path, machine_code):
    """``grouped_rows`` (the PreStep's one call for the wheelsets and the tangential
    elements): per group exactly the rows of a separate ``rows`` call (each point is
    evaluated on its own), an empty group included."""
    monkeypatch.setenv("RAILWAY_EXUDYN_CACHE", str(tmp_path))
    monkeypatch.setenv(NATIVE_ENV, "1")
    if machine_code:
        pytest.importorskip("numba")
    _, track = resolve_case("uz_highspeed_2axle", "curve_R350_h150")
    alignment = Alignment(track["alignment"], track["rail_centre_distance"])
    ahead = TrackAhead(alignment, STEP, machine_code=machine_code)
    points, stations = _points(alignment)
    groups = [(points[:3], stations[:3]), ([], []), (points[3:], stations[3:])]
    grouped = ahead.grouped_rows(groups)
    assert [len(rows) for rows in grouped] == [3, 0, 1]
    for (group_points, group_stations), rows in zip(groups, grouped):
        if group_points:
            assert rows == ahead.rows(group_points, group_stations)
    assert ahead.grouped_rows([]) == []
