"""Tests of studies/sweep/cases.py: the digest of a case's inputs and the order of the cases
(longest first, by their planned steps)."""

from __future__ import annotations

import pytest

from studies.sweep import Case


def test_inputs_digest_follows_the_resolved_parameter_file(tmp_path):
    """The digest holds the resolved sets: the same case id and name with an edited YAML file
    gives another digest; the same inputs give the same digest."""
    import yaml

    from studies.parameters import load_track
    from studies.sweep import case_inputs_digest

    data = yaml.safe_load(yaml.safe_dump(load_track("straight")))
    data.pop("file", None)
    path = tmp_path / "straight.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    case = Case(case_id="c", vehicle="uz_highspeed_2axle", track=str(path), speed_kmh=100.0,
                duration_s=1.0)
    first = case_inputs_digest(case)
    assert case_inputs_digest(case) == first
    data["rail"]["lateral_stiffness"] *= 2.0
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    assert case_inputs_digest(case) != first


def test_planned_steps_follow_the_step_policy():
    """``planned_steps`` is the duration over the step the run takes (the step policy's for a
    case given no step: 5 ms for the quasi-static conical case at 100 km/h, 1.25 ms for the
    profile contact; a given step as given)."""
    from studies.simulation import planned_steps

    assert planned_steps("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                         duration_s=10.0) == pytest.approx(2000.0)
    assert planned_steps("manchester_vehicle1", "curve_R600_h150_1435", speed_kmh=120.0,
                         duration_s=10.0) == pytest.approx(8000.0)
    assert planned_steps("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                         duration_s=10.0, step_s=2.0e-3) == pytest.approx(5000.0)


def test_longest_first_orders_by_planned_steps():
    """Most steps first, an unresolvable case last, ties in their given order."""
    from studies.sweep import longest_first

    short = Case("short", "uz_highspeed_2axle", "curve_R350_h150", 100.0, 5.0)
    tie = Case("tie", "uz_highspeed_2axle", "curve_R350_h150", 120.0, 5.0)
    profile = Case("profile", "manchester_vehicle1", "curve_R600_h150_1435", 120.0, 5.0)
    long = Case("long", "uz_highspeed_2axle", "curve_R350_h150", 100.0, 15.0)
    broken = Case("broken", "no_such_vehicle", "curve_R350_h150", 100.0, 50.0)
    order = [c.case_id for c in longest_first([broken, short, tie, profile, long])]
    assert order == ["profile", "long", "short", "tie", "broken"]
