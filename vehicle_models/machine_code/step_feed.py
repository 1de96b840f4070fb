"""The PreStep feed of a vehicle model in one machine-code call per step.

:class:`StepFeed` runs :func:`vehicle_models.machine_code.pre_step_kernels.conical_step` or
:func:`~vehicle_models.machine_code.pre_step_kernels.profile_step` (compiled with the track-ahead
and profile-feed kernels they call) on the ODE2 coordinates the PreStep reads: the wheelsets' and
the tangential elements' track, the contacts' feeds and the derailment check, the same floats
as the PreStep's Python path (:func:`vehicle_models.assembly.pre_step.pre_step`), which
stays for every case it does not cover (:func:`step_feed`).
"""

from __future__ import annotations

import numpy as np

from contact import profile_feed
from contact.profile_wheelset import PATCH_FEED, PATCHES
from track import irregularity_tables
from track.alignment_tables import ROW_SIZE
from track.irregularities import SLOPE_STEP
from vehicle_models.machine_code import pre_step_kernels
from vehicle_models.machine_code.compiled_contact import CompiledContacts, model_compiled_contacts
from vehicle_models.machine_code.native_code import native_module
from vehicle_models.machine_code.track_ahead import alignment_kernels, projection_error

#: The functions of :mod:`vehicle_models.machine_code.pre_step_kernels` compiled together.
KERNELS = ("_point", "_track_rows", "_derailment", "conical_step", "profile_step")
#: Index of the time step in :attr:`StepFeed.args` (the kernels take the tables, the
#: coordinates and their rates before these).
STEP_ARGUMENT = 5
#: The functions of :mod:`contact.profile_feed` compiled together for the PreStep feed (the
#: profile contact's, :mod:`vehicle_models.contact_kinds.profile`, too).
FEED_KERNELS = ("roll_and_rate", "wheel_feed", "wheelset_feeds")
#: The functions of :mod:`track.irregularity_tables` compiled together.
IRREGULARITY_KERNELS = ("kink_value", "dip_value", "sampled_value", "rail_values",
                        "slope_values", "curvature_values", "feed_values")


def step_kernels():
    """:mod:`vehicle_models.machine_code.pre_step_kernels` as machine code, linked to the machine
    code of :func:`track.alignment_tables.predicted_frames`,
    :func:`contact.profile_feed.wheelset_feeds` and
    :func:`track.irregularity_tables.feed_values`; None without machine code."""
    align = alignment_kernels()
    feeds = native_module(profile_feed, FEED_KERNELS)
    irregularities = native_module(irregularity_tables, IRREGULARITY_KERNELS)
    if not all(getattr(k, "machine_code", False) for k in (align, feeds, irregularities)):
        return None
    kernels = native_module(pre_step_kernels, KERNELS,
                            linked={"predicted_frames": align.predicted_frames,
                                    "wheelset_feeds": feeds.wheelset_feeds,
                                    "feed_values": irregularities.feed_values})
    return kernels if getattr(kernels, "machine_code", False) else None


def step_feed(model) -> StepFeed | None:
    """The model's :class:`StepFeed` (after ``mbs.Assemble()``), or None when the PreStep's
    Python path is to run: no machine code, contacts not in one generic object
    (``contact_coupling``), a tangential element read by
    ``GetMarkerOutput`` (an offset marker: the couplers)."""
    if model.contact_coupling != "generic" or not model.solver.machine_code:
        return None
    feeder = model_compiled_contacts(model)
    if feeder is None or feeder.feed_rows is None:
        return None
    located = model.tangential_feed.located()
    if located is None:
        return None
    kernels = step_kernels()
    if kernels is None:
        return None
    return StepFeed(model, feeder, located, kernels)


class StepFeed:
    """One machine-code call per step for the PreStep feed (see the module docstring).

    Parameters
    ----------
    model : vehicle_models.assembly.model.VehicleModel
        The assembled model.
    feeder : vehicle_models.machine_code.compiled_contact.CompiledContacts
        Its compiled contacts in one generic object (``feed_rows``; the profile kind's
        ``profile_rows`` too).
    located : list
        Its tangential elements
        (:meth:`vehicle_models.machine_code.element_functions.TangentialFeed. located`).
    kernels : module
        :func:`step_kernels`.
    """

    def __init__(self, model, feeder: CompiledContacts, located: list, kernels) -> None:
        self.model = model
        n, m = len(model.wheelset_names), len(located)
        self.fed = [fed for *_, fed in located]
        self.element_feeds = np.zeros((m, pre_step_kernels.ELEMENT_FEED_SIZE))
        self.stations = np.array(model.state.stations, dtype=float)
        self.points = np.zeros((n + m, 6))
        self.rows = np.zeros((n + m, ROW_SIZE))
        self.guesses = np.zeros(n + m)
        limit = model.lateral_limit()
        args = (np.array(model.position_indices, dtype=np.int64),
                np.array(model.position_references, dtype=float).reshape(n, 3),
                np.array([i for i, *_ in located], dtype=np.int64),
                np.array([ref for _, ref, *_ in located], dtype=float).reshape(m, 3),
                np.array([slot for _, _, slot, _ in located], dtype=np.int64),
                float(model.step_s), self.stations, self.points, self.guesses,
                self.rows, feeder.feed_rows, self.element_feeds,
                model.irregularities.tables(arrays=True), SLOPE_STEP, float(limit))
        profile_rows = getattr(feeder, "profile_rows", None)
        if profile_rows is not None:
            args += (feeder.profile.feed_tables(arrays=True), np.zeros((n, 2)), profile_rows,
                     PATCHES, len(PATCH_FEED))
            self.kernel = kernels.profile_step
        else:
            self.kernel = kernels.conical_step
        self.tables = model.alignment.tables(arrays=True)
        self.args = args

    def set_step(self, step: float) -> None:
        """Predict the positions ``step`` [s] ahead from now on (a stretch of another step,
        :meth:`vehicle_models.assembly.model.VehicleModel.solve`)."""
        self.args = (*self.args[:STEP_ARGUMENT], float(step), *self.args[STEP_ARGUMENT + 1:])

    def run(self, coordinates: np.ndarray, rates: np.ndarray) -> tuple[int, int, float]:
        """Feed this step from the ODE2 ``coordinates`` and their ``rates`` (arrays at the
        start of the step); keeps ``model.state.stations`` and sets the fed tangential
        elements' values. Returns ``(code, index, value)`` of the status of
        :mod:`vehicle_models.machine_code.pre_step_kernels` (``NOT_FINITE`` and ``DERAILED`` for the
        PreStep to report).

        Raises
        ------
        RuntimeError
            If a projection does not converge (as the Python path,
            :func:`vehicle_models.machine_code.track_ahead.projection_error`).
        """
        stations = self.model.state.stations
        self.stations[:] = stations
        code, index, value, count = self.kernel(self.tables, coordinates, rates, *self.args)
        stations[:] = self.stations.tolist()
        if code == pre_step_kernels.NO_PROJECTION:
            raise projection_error(self.points[index].tolist(), float(self.guesses[index]))
        for fed, row in zip(self.fed[:count], self.element_feeds):
            fed.SetVector(row.tolist())
        return code, index, value


__all__ = ["IRREGULARITY_KERNELS", "KERNELS", "StepFeed", "step_feed", "step_kernels"]
