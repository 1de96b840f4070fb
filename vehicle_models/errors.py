"""Errors of the vehicle models (the bottom layer: every sub-package may raise them)."""


class IncompatibleParameters(ValueError):
    """A vehicle and a track (or options) that cannot be simulated together."""
