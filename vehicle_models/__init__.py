"""Exudyn multibody models of railway vehicles; the only package that builds Exudyn items."""

from vehicle_models.assembly.model import VehicleModel
from vehicle_models.errors import IncompatibleParameters
from vehicle_models.run.recording import timeseries
from vehicle_models.settings.solver import SolverSettings
from vehicle_models.vehicle.layout import GRAVITY, Layout, vehicle_layout

__all__ = ["GRAVITY", "IncompatibleParameters", "Layout", "SolverSettings", "VehicleModel",
           "timeseries", "vehicle_layout"]
