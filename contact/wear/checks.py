"""Input checks of the wear functions and their float-or-array return (shared by the wear
modules)."""

from __future__ import annotations

import numpy as np


def _out(value):
    value = np.asarray(value, dtype=float)
    return float(value) if value.ndim == 0 else value


def _check_positive(name: str, value) -> None:
    if not np.all(np.asarray(value, dtype=float) > 0.0):
        raise ValueError(f"{name} must be positive, got {value!r}")


def _check_non_negative(name: str, value) -> None:
    if np.any(np.asarray(value, dtype=float) < 0.0):
        raise ValueError(f"{name} must be >= 0, got {value!r}")
