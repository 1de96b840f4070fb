"""Coordinates of the Lagrange model (vehicle_models/lagrange/coordinates.py): each test
names its independent reference."""

import pytest

from studies.parameters import load_vehicle
from vehicle_models.lagrange import LagrangeModel


@pytest.mark.parametrize("name, count", [("uz_highspeed_2axle", 17),
                                         ("uz_locomotive_3axle", 21),
                                         ("single_wheelset", 2)])
def test_dof_count(name, count, straight):
    """Reference: seed 000 section 5.1 (17 coordinates for two-axle, 21 for three-axle bogies)."""
    model = LagrangeModel(load_vehicle(name), straight, speed=30.0)
    assert model.n == count == len(model.dof_names)
    assert model.dof_names[-1].endswith(".yaw")
    if count == 17:
        assert model.dof_names[:4] == ["body.y", "body.roll", "body.yaw", "bogie1.y"]
        assert model.dof_names[9:11] == ["ws1.y", "ws1.yaw"]
