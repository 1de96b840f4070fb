"""Triangles of the vehicle's Exudyn graphics in a mode-shape configuration (for pictures).

Exudyn updates its graphics data (``SC.renderer.GetGraphicsData``) when the renderer redraws;
the software raytracer does so without any window or display. The redraw here uses a tiny
raytracer window only to trigger that update; the picture itself is drawn by
:func:`studies.plotting.plot_mode_shape` from the triangles returned, so it works in CI with no
X server.
"""

from __future__ import annotations

import warnings

import numpy as np

import exudyn as exu

from vehicle_models.assembly.model import VehicleModel


def _triangles(model: VehicleModel, coordinates: np.ndarray) -> dict[str, np.ndarray]:
    """Graphics triangles with the ODE2 coordinates set to ``coordinates``.

    Outside a simulation the renderer draws the *current* configuration (measured: setting the
    visualization configuration alone leaves the graphics unchanged), so the current
    coordinates are set for the redraw and restored afterwards.
    """
    mbs = model.mbs
    current = exu.ConfigurationType.Current
    saved = mbs.systemData.GetODE2Coordinates(configuration=current)
    mbs.systemData.SetODE2Coordinates(list(map(float, coordinates)), configuration=current)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            vs = model.SC.visualizationSettings
            vs.view0.window.renderWindowSize = [8, 8]
            for item in (vs.nodes, vs.connectors, vs.markers, vs.loads, vs.sensors):
                item.show = False
            model.SC.renderer.RedrawAndGetImage(useRaytracer=True)
        data = model.SC.renderer.GetGraphicsData(flatShapes=True)["triangles"]
    finally:
        mbs.systemData.SetODE2Coordinates(saved, configuration=current)
    return {"points": np.asarray(data["points"], dtype=float),
            "colors": np.asarray(data["colors"], dtype=float)}


def mode_shape_triangles(model: VehicleModel, names: list[str], shape: dict, *,
                         amplitude_m: float = 0.25) -> tuple[dict, dict]:
    """Triangles of the undeformed vehicle and of the vehicle deformed by a mode shape.

    Parameters
    ----------
    model : VehicleModel
        The linearised model (rotation-vector nodes; its coordinates are zero in the
        reference state).
    names : list of str
        Coordinate names in the order of the model's ODE2 coordinates.
    shape : dict of str to complex
        Mode shape by coordinate name; its real part is drawn.
    amplitude_m : float
        Largest displacement of any body point drawn [m] (rotations are scaled alike, with the
        body half-length as lever arm).

    Returns
    -------
    undeformed, deformed : dict
        ``points`` (n, 3, 3) [m] and ``colors`` (n, 3, 4) of the triangles.
    """
    q0 = np.array(model.mbs.systemData.GetODE2Coordinates(
        configuration=exu.ConfigurationType.Current))
    vector = np.array([shape.get(n, 0.0).real for n in names])
    lever = max(5.0, model.vehicle.get("bogies", {}).get("semi_distance", 5.0)
                if model.vehicle.get("bogies") else 5.0)
    size = max((abs(v) * (lever if n.rsplit(".", 1)[-1] in ("roll", "yaw", "pitch") else 1.0)
                for n, v in zip(names, vector)), default=0.0)
    scale = amplitude_m / size if size > 0.0 else 0.0
    undeformed = _triangles(model, q0)
    deformed = _triangles(model, q0 + scale * vector)
    return undeformed, deformed
