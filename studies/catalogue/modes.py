"""Study ``modes``: lateral modes of the linearised Exudyn vehicle, a table and one PNG each.

Outputs: ``modes.csv`` (frequency, damping ratio, label, dominant coordinate, lateral share),
``mode_NN.png`` (deformed over undeformed vehicle, drawn from Exudyn's graphics data with no
display), ``contact_sheet.png`` and ``summary.json``.
"""

from __future__ import annotations

from pathlib import Path

from studies.parameters import load_track, load_vehicle
from studies.plotting import contact_sheet, plot_mode_shape
from studies.registry import load_study_config
from studies.results import json_text, table_csv, write_atomic
from vehicle_models.linear.linearization import damped_modes, linearized_system
from vehicle_models.linear.mode_labels import dominant_coordinate
from vehicle_models.linear.mode_shapes import mode_shape_triangles

KMH = 1.0 / 3.6
#: Largest body-point displacement of a drawn mode shape [m] (the exaggeration).
DRAWN_AMPLITUDE_M = 0.25


def mode_table(vehicle: str | dict, track: str | dict, *, speed_kmh: float,
               number_of_modes: int = 10):
    """The lowest lateral modes of the Exudyn model and the linearised model itself.

    Returns
    -------
    modes : list of vehicle_models.linear.linearization.Mode
    names : list of str
        Coordinate names.
    model : vehicle_models.VehicleModel
    """
    veh = load_vehicle(vehicle) if isinstance(vehicle, str) else vehicle
    trk = load_track(track) if isinstance(track, str) else track
    mass, stiffness, damping, names, model = linearized_system(veh, trk, speed=speed_kmh * KMH)
    modes = damped_modes(mass, stiffness, damping, names)[:number_of_modes]
    return modes, names, model


def run(out_dir: Path, *, jobs: int | None = None, progress: bool = True) -> dict:
    """Run the study design ``modes.yaml`` into ``out_dir``."""
    config = load_study_config("modes")
    modes, names, model = mode_table(config["vehicle"], config["track"],
                                     speed_kmh=config["speed_kmh"],
                                     number_of_modes=config["number_of_modes"])
    out_dir.mkdir(parents=True, exist_ok=True)
    rows, images = [], []
    for i, mode in enumerate(modes, 1):
        undeformed, deformed = mode_shape_triangles(model, names, mode.shape,
                                                    amplitude_m=DRAWN_AMPLITUDE_M)
        image = out_dir / f"mode_{i:02d}.png"
        plot_mode_shape(undeformed, deformed, path=image,
                        size_px=tuple(config["image_size_px"]), shape=mode.shape,
                        scale_text="deformation exaggerated: the largest body-point "
                                   f"displacement is drawn as {DRAWN_AMPLITUDE_M} m; grey: "
                                   "undeformed",
                        title=f"{config['vehicle']} at {config['speed_kmh']} km/h - mode {i}: "
                              f"{mode.frequency_hz:.2f} Hz, damping {mode.damping_ratio:.3f}, "
                              f"{mode.label}")
        images.append(image)
        rows.append({"mode": i, "frequency_hz": mode.frequency_hz,
                     "damping_ratio": mode.damping_ratio, "label": mode.label,
                     "dominant_coordinate": dominant_coordinate(mode.energy),
                     "lateral_share": mode.lateral_share, "image": image.name})
        if progress:
            print(f"  mode {i}: {mode.frequency_hz:.2f} Hz, zeta {mode.damping_ratio:.3f}, "
                  f"{mode.label}", flush=True)
    columns = ["mode", "frequency_hz", "damping_ratio", "label", "dominant_coordinate",
               "lateral_share", "image"]
    write_atomic(out_dir / "modes.csv", table_csv({c: [r[c] for r in rows] for c in columns},
                                                  columns))
    contact_sheet(images, path=out_dir / "contact_sheet.png")
    summary = {"study": "modes", "vehicle": config["vehicle"], "track": config["track"],
               "speed_kmh": config["speed_kmh"], "cases": len(rows), "failed": [],
               "modes": rows}
    write_atomic(out_dir / "summary.json", json_text(summary))
    return summary
