"""Shared data and helpers of the parameter-loader tests (tests/studies/parameters/): the
shipped sets, a copy of a shipped set with one edit, the one-line error of a load.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from studies import parameters as P
from studies.parameters import ParameterError

VEHICLES = ["manchester_vehicle1", "single_wheelset", "uz_highspeed_2axle", "uz_locomotive_3axle"]
TRACKS = ["curve_R350_h150", "curve_R350_h150_erri_low", "curve_R600_h150_1435",
          "curve_R650_h150", "straight", "straight_1435_uic60", "straight_erri_low",
          "straight_erri_low_elastic"]
COACH = "uz_highspeed_2axle"


def _edited(tmp_path: Path, kind: str, name: str, old: str, new: str,
            filename: str | None = None) -> Path:
    """Copy of a shipped set with ``old`` replaced by ``new`` (``old`` must occur once)."""
    text = (P.DATA_DIR / kind / f"{name}.yaml").read_text(encoding="utf-8")
    assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times in {name}.yaml"
    path = tmp_path / (filename or f"{name}.yaml")
    path.write_text(text.replace(old, new), encoding="utf-8")
    return path


def _error(loader, target, **kwargs) -> ParameterError:
    with pytest.raises(ParameterError) as info:
        loader(target, **kwargs)
    message = str(info.value)
    assert "\n" not in message, message
    return info.value
