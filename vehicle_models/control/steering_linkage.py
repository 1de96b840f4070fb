"""Set points of the radial steering linkages, updated once per time step (PreStep).

Each steering wheelset has a yaw spring to its bogie frame whose set point (the spring's
``offset``) the PreStep sets
(:func:`vehicle_models.assembly.steering_and_tilt.build_steering_link`):

* ``forced`` (seed 000's SFIWS, forced installation of the wheelsets): the wheelset's yaw
  relative to its frame follows ``gain * dx / x_b`` times the frame's yaw relative to the car
  body (``dx`` the wheelset's distance from the bogie centre, ``x_b`` the bogie centre's from
  the body centre: both then lie on the curve's radii), through a first-order lag of
  ``lag_s``;
* ``self_steering`` (seed 000's RSASW, radial self-adjustment): the set point is minus the
  other wheelsets' yaw relative to the same frame, so the spring resists their same-direction
  yaw and leaves the radial, opposite yaw free.

:class:`SteeringUpdate` plans the reads once and then, per step, reads only the rotation
matrices its mode needs (one ``GetNodeOutput`` each) and computes with floats. When it
replaced the former per-step code (dicts of numpy matrices) it gave the same floats: runs of
both modes on the 2- and 3-axle vehicles hashed alike. ``tests/vehicle_models/
test_steering_linkage.py`` checks it against exact constructions.

References
----------
.. [1] Seed 000 of this project, "Determination of the effectiveness of the application of
   radial wheel pair installation and body tilt on high-speed vehicles when driving on curved
   sections of the track", section 5.2 and Fig. 5 (the standard undercarriage, radial
   self-adjustment RSASW, forced adjustment SFIWS) and conclusion 2.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import exudyn as exu

_ROTATION = exu.OutputVariableType.RotationMatrix


def relative_yaw(forward_a: Sequence[float], lateral_a: Sequence[float],
                 lateral_b: Sequence[float]) -> float:
    """Yaw [rad] of body b's lateral axis relative to the axes of body a.

    ``atan2(-(y_b . x_a), y_b . y_a)``: positive when b is turned anticlockwise about a's
    vertical axis (b's lateral axis then points backwards in a's frame).

    Parameters
    ----------
    forward_a, lateral_a : sequence of 3 floats
        Body a's forward (x) and lateral (y) axes in global coordinates [-].
    lateral_b : sequence of 3 floats
        Body b's lateral axis in global coordinates [-].

    Returns
    -------
    float
        The yaw angle [rad], in (-pi, pi].
    """
    return math.atan2(-(lateral_b[0] * forward_a[0] + lateral_b[1] * forward_a[1]
                        + lateral_b[2] * forward_a[2]),
                      lateral_b[0] * lateral_a[0] + lateral_b[1] * lateral_a[1]
                      + lateral_b[2] * lateral_a[2])


def _axes(matrix: Sequence[float], frame) -> tuple[tuple, tuple]:
    """Forward and lateral axes (columns 0 and 1 of ``R F^T``) of a body whose Exudyn
    rotation matrix is ``matrix`` (9 floats, row by row) and whose model axes are ``frame``
    (3x3 rows, None: the identity)."""
    r = matrix
    if frame is None:
        return (r[0], r[3], r[6]), (r[1], r[4], r[7])
    (f0, f1, f2), (g0, g1, g2) = frame[0], frame[1]
    return (tuple(r[3 * i] * f0 + r[3 * i + 1] * f1 + r[3 * i + 2] * f2 for i in range(3)),
            tuple(r[3 * i] * g0 + r[3 * i + 1] * g1 + r[3 * i + 2] * g2 for i in range(3)))


class SteeringUpdate:
    """The PreStep's update of a model's steering set points (see the module docstring).

    Parameters
    ----------
    model : vehicle_models.VehicleModel
        A model with steering links (``steering_links``), assembled (not imported here: the
        model, a layer above, imports this module).

    Notes
    -----
    The frame product ``R F^T`` is summed in index order; for the models' frames (signed
    permutations, ``AXLE_TO_JOINT_Z``) it is exact, as numpy's matrix product was.
    """

    def __init__(self, model) -> None:
        st = model.vehicle["steering"]
        self.model = model
        self.forced = model.steering_mode == "forced"
        frames = model.frame_names
        bogie = dict(zip(model.wheelset_names, model.layout.wheelset_bogie))
        names = (*frames, "car_body") if self.forced else (*model.wheelset_names, *frames)
        #: (name, node, model axes or None) of each body read per step
        self.reads = [(name, model.nodes[name],
                       _frame_rows(model.body_frames.get(model.bodies[name])))
                      for name in names]
        self.lag_s = float(st["lag_s"]) if self.forced else 0.0
        # per link: (link, its frame, the factor gain * dx / x_b or the other wheelsets)
        self.links = []
        for ws, link in model.steering_links.items():
            ib = bogie[ws]
            if self.forced:
                factor = st["gain"] * link["dx"] / model.layout.bogie_x[ib]
                self.links.append((link, frames[ib], factor, ()))
            else:
                others = tuple(w for w, b in bogie.items() if b == ib and w != ws)
                self.links.append((link, frames[ib], None, others))
        #: the frame of each wheelset
        self.frame_of = {ws: frames[ib] for ws, ib in bogie.items()}
        #: the time [s] of the last update (None before the first: its lag step is zero)
        self.last_time: float | None = None

    def __call__(self, t: float) -> None:
        """Set every link's set point for the step starting at time ``t`` [s]."""
        model = self.model
        dt = 0.0 if self.last_time is None else t - self.last_time
        self.last_time = t
        mbs = model.mbs
        get = mbs.GetNodeOutput
        axes = {name: _axes(get(node, _ROTATION).tolist(), frame)
                for name, node, frame in self.reads}
        if self.forced:
            forward_body, lateral_body = axes["car_body"]
        else:  # each wheelset's yaw relative to its frame
            relative = {ws: relative_yaw(*axes[frame], axes[ws][1])
                        for ws, frame in self.frame_of.items()}
        lag = self.lag_s
        share = min(1.0, dt / lag) if lag > 0.0 else 1.0  # of the rest, reached in this step
        for link, frame, factor, others in self.links:
            if self.forced:  # radial position: the frame's yaw to the body scaled
                target = factor * relative_yaw(forward_body, lateral_body, axes[frame][1])
            else:  # minus the other wheelsets' yaw on the frame
                target = -sum(relative[w] for w in others)
            link["command"] += (target - link["command"]) * share
            offset = [0.0] * 6
            offset[4] = -link["command"]
            mbs.SetObjectParameter(link["object"], "offset", offset)


def _frame_rows(frame) -> tuple | None:
    """A body frame (3x3 array or None) as rows of floats."""
    return None if frame is None else tuple(tuple(float(v) for v in row) for row in frame)


__all__ = ["SteeringUpdate", "relative_yaw"]
