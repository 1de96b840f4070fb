"""Static wheel loads of the Exudyn vehicles on straight track."""

import numpy as np
import pytest

import studies
from track import GRAVITY

SETS = [("uz_highspeed_2axle", []), ("uz_locomotive_3axle", []),
        ("manchester_vehicle1", ["track.rail_centre_distance=1.5"])]


@pytest.mark.parametrize("vehicle, overrides", SETS)
def test_wheel_loads_sum_to_weight(vehicle, overrides):
    """Reference: equilibrium of vertical forces. At rest on straight level track the normal
    forces of all wheels sum to the total weight (wheelsets included) within 0.1 %, and each
    wheel carries an equal share within 1 % (symmetric vehicle)."""
    result = studies.simulate(vehicle, "straight", speed_kmh=30.0, duration_s=0.5,
                              overrides=overrides)
    assert result.status == "ok"
    weight = result.summary["vehicle_mass_kg"] * GRAVITY
    loads = np.array([result[c][-1] for c in result.columns if c.endswith(".Q")])
    n_wheelsets = 6 if "3axle" in vehicle else 4
    assert len(loads) == 2 * n_wheelsets
    assert loads.sum() == pytest.approx(weight, rel=1e-3)
    assert loads == pytest.approx(np.full(len(loads), weight / len(loads)), rel=1e-2)


def test_vehicle_mass_is_the_sum_of_its_bodies():
    """Reference: the parameter file by hand (body + 2 frames + 4 wheelsets)."""
    veh = studies.load_vehicle("uz_highspeed_2axle")
    result = studies.simulate(veh, "straight", speed_kmh=30.0, duration_s=0.1)
    expected = (veh["car_body"]["mass"] + 2 * veh["bogie_frame"]["mass"]
                + 4 * veh["wheelset"]["mass"])
    assert result.summary["vehicle_mass_kg"] == pytest.approx(expected)
