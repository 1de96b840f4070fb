"""Shared parameter sets of the Lagrange model's tests (vehicle_models/lagrange/)."""

import pytest

from studies.parameters import load_track, load_vehicle


@pytest.fixture(scope="module")
def straight():
    return load_track("straight")


@pytest.fixture(scope="module")
def curve():
    return load_track("curve_R350_h150")


@pytest.fixture(scope="module")
def uz():
    return load_vehicle("uz_highspeed_2axle")
