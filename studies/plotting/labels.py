"""Words and engineering units of the time-series columns, and the shading of a run's track
sections."""

from __future__ import annotations

import numpy as np

DEFAULT_COLUMNS = ("ws1.y", "ws1.yaw", "ws1.left.Y", "ws1.right.Y", "ws1.outer_rail_deflection",
                   "body.a_lat", "floor.centre.a_vert")

#: Quantity (last part of a column name) -> (words, scale from SI, engineering unit).
QUANTITIES = {
    "y": ("lateral displacement", 1e3, "mm"), "yaw": ("yaw angle", 1e3, "mrad"),
    "roll": ("roll angle", 1e3, "mrad"), "tilt": ("tilt angle", 1e3, "mrad"),
    "Y": ("lateral force Y", 1e-3, "kN"), "Q": ("vertical force Q", 1e-3, "kN"),
    "flange": ("flange force", 1e-3, "kN"),
    "flange_normal_force": ("flange normal force", 1e-3, "kN"),
    "rail_deflection": ("rail deflection", 1e3, "mm"),
    "outer_rail_deflection": ("outer rail deflection", 1e3, "mm"),
    "a_lat": ("lateral acceleration", 1.0, "m/s$^2$"),
    "a_vert": ("vertical acceleration", 1.0, "m/s$^2$"),
    "a_long": ("longitudinal acceleration", 1.0, "m/s$^2$"),
    "speed": ("speed", 3.6, "km/h"), "curvature": ("curvature", 1e3, "1/km"),
    "cant": ("cant", 1e3, "mm"), "wear_index": ("wear index T$\\gamma$", 1.0, "N"),
    "flange_wear_index": ("flange wear index T$\\gamma$", 1.0, "N"),
    "track_lateral": ("track lateral displacement", 1e3, "mm"),
    "track_vertical": ("track vertical displacement", 1e3, "mm"),
}
#: Kept for callers: SI unit of each quantity.
UNITS = {"y": "m", "yaw": "rad", "Y": "N", "Q": "N", "flange": "N", "rail_deflection": "m",
         "outer_rail_deflection": "m", "a_lat": "m/s2", "roll": "rad", "speed": "m/s",
         "curvature": "1/m", "cant": "m", "wear_index": "N"}


def _unit(column: str) -> str:
    return UNITS.get(column.rsplit(".", 1)[-1], "-")


def _body_words(parts: list[str]) -> str:
    """``ws1`` -> 'wheelset 1', ``ws1.left`` -> 'wheelset 1, left wheel', ``floor.bogie2`` ->
    'floor above bogie 2', ``body`` -> 'car body'."""
    head = parts[0]
    if head.startswith("ws") and head[2:].isdigit():
        words = f"wheelset {head[2:]}" + (" (leading)" if head == "ws1" else "")
        if len(parts) > 1:
            words += f", {parts[1]} wheel"
        return words
    if head.startswith("bogie") and head[5:].isdigit():
        return f"bogie frame {head[5:]}"
    if head == "floor" and len(parts) > 1:
        point = parts[1]
        return ("floor, centre" if point == "centre"
                else f"floor above bogie {point[5:]}" if point.startswith("bogie") else
                f"floor, {point}")
    return {"body": "car body", "track": "track"}.get(head, head)


def column_label(column: str) -> tuple[str, float, str]:
    """Words, scale from SI and engineering unit of a time-series column.

    ``ws1.right.Y`` -> ``("wheelset 1 (leading), right wheel: lateral force Y", 1e-3, "kN")``;
    unknown quantities keep their name, scale 1 and the SI unit ``-``.
    """
    parts = column.split(".")
    words, scale, unit = QUANTITIES.get(parts[-1], (parts[-1], 1.0, _unit(column)))
    if len(parts) == 1:
        return words, scale, unit
    return f"{_body_words(parts[:-1])}: {words}", scale, unit


def mark_sections(ax, x, curvature, *, legend: bool) -> None:
    """Shade the transitions and the circular curve of a run along its x axis (time or
    station), from the track curvature at each sample (:func:`studies.evaluation.
    section_labels`)."""
    from studies.evaluation import section_labels

    labels = section_labels(curvature)
    x = np.asarray(x, dtype=float)
    styles = {1: ("transition", "#f2d7a6"), 2: ("circular curve", "#f4b6b6")}
    used = set()
    start = 0
    for k in range(1, labels.size + 1):
        if k == labels.size or labels[k] != labels[start]:
            code = int(labels[start])
            if code in styles:
                name, colour = styles[code]
                ax.axvspan(x[start], x[k - 1], color=colour, alpha=0.5, lw=0,
                           label=name if legend and name not in used else None)
                used.add(name)
            start = k
