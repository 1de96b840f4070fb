"""Reduced track masses under the wheelsets (seed 001) as Exudyn bodies, "track windows".

Each wheelset rolls on its own window: a rigid body of the reduced track mass of both rails
(``2 M_r``, roll inertia ``2 M_r e^2``) that travels with the wheelset along the track while its
lateral, vertical and roll motions are the deflections of the rails under the wheels (seed 001
eq. 1 and 5 carry the reduced mass ``M_r`` and moment of inertia in the wheelset's vertical and
roll equations; here it is a body of its own under the Hertz contact, so that wheel and track
can separate). Its mass follows the support stiffness under it when that varies (eq. 13) and
the mass is derived from the beam (:meth:`TrackWindows.update`). Connectors:

* support (ground -> window): per rail a one-sided vertical support with dry friction and a
  lateral support, seed 001 (:func:`track.supports.support_reaction`), their stiffness
  varying along the track by seed 001 eq. 13 when set; the window's travel is held at the
  nominal station ``s0 + V t`` by a stiff longitudinal guide and its yaw and pitch to the
  track frame by stiff rotational guides (numerical guides, not physics: they carry the
  longitudinal creep reactions to the ground);
* contact (window -> wheelset): the same law as on rigid ground,
  :func:`contact.wheelset.wheelset_rail_forces`, evaluated in the window's frame, i.e.
  relative to the deflected rails, with the linearised Hertz stiffness of
  ``supports.contact_stiffness``; the creepages need the wheel's velocity relative to the rail
  *material*, which does not travel: the window's nominal travel speed ``V`` and the yaw rate
  ``V kappa`` of the design frame are added back (constants of time, so the connector's
  Jacobian stays exact; the stiff guides keep the window's deviation from them small);
* neighbour coupling (window -> window, ``supports.neighbour_interaction``): springs between
  the windows of one bogie that give the static interaction of wheels on a beam
  (:func:`track.supports.neighbour_springs`);
* inertial terms (ground -> wheelset, only with an imbalance or explicit gyroscopic moments):
  they are not rail forces, so their reaction goes to the ground, not to the track mass.

The connectors' user functions are in :mod:`vehicle_models.assembly.window_connectors`, the
supports' physics (shares and couplings of neighbouring wheels, stiffness along the track,
reduced mass) in :mod:`track.supports`; this module builds the windows and feeds them.

With a vanishing reduced mass, stiff lateral supports, no friction and a contact and support
stiffness whose series value is the ``rail.vertical_stiffness`` of the rigid-ground model (and
dampings in the same ratio), a window model reduces to that model (tested).

References
----------
Seed 001 eq. (1), (5), (8)-(13) and Pic. 3; Hetenyi (1946) for the beam.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

import exudyn as exu
from exudyn.rigidBodyUtilities import RigidBodyInertia

from track.supports import neighbour_shares, rail_stiffness_along_track, window_reduced_mass
from vehicle_models.assembly import window_connectors
from vehicle_models.assembly.window_connectors import local_frame
from vehicle_models.machine_code.joint_frames import AXLE_TO_JOINT_Z
from vehicle_models.vehicle.wheel_rail import TrackSupportParameters

__all__ = ["GUIDE_STIFFNESS", "RATE_STEP", "SUPPORT_ONSET_FRACTION", "TrackWindows",
           "local_frame"]

#: Stiffness of the longitudinal [N/m] and the yaw and pitch [N m/rad] guides of a window
#: (numerical, critically damped). Creep forces changing at a rate F' make the window's
#: travel speed deviate by F'/k from the nominal speed the creepages assume (5 kN at 30 Hz:
#: 1e-4 m/s, a creepage error of 4e-6 at 100 km/h), a creep yaw moment of 1 kN m turns it by
#: 0.1 urad. The windows have Euler-parameter nodes: with Exudyn's rotation-vector (Lie group)
#: nodes the numerical Jacobian of a connector user function misses its dependence on the
#: rotation, and guides this stiff stalled Newton's method (measured: 19 Jacobian
#: updates per 2 ms of simulated time, with the time step cut).
GUIDE_STIFFNESS = 1.0e10

#: Largest support onset length as a fraction of the static support deflection [-].
SUPPORT_ONSET_FRACTION = 0.2

#: Step of the finite difference for the design frame's rotation rate [m].
RATE_STEP = 0.5


class TrackWindows:
    """Builds and updates the track windows of a :class:`~vehicle_models.VehicleModel`.

    Parameters
    ----------
    model : VehicleModel
        The model being built (its ground, alignment, wheelsets and markers exist).
    supports : TrackSupportParameters
        Resolved supports (:func:`vehicle_models.vehicle.wheel_rail.track_support_parameters`).
    """

    def __init__(self, model, supports: TrackSupportParameters) -> None:
        self.model = model
        self.supports = supports
        self.names: list[str] = []
        base = model.contact
        explicit = base.explicit_spin_inertia is not None
        #: the wheel-rail law between wheelset and window: the inertial terms of the wheelset
        #: (imbalance, explicit gyroscopic moments) are not rail forces, their reaction must
        #: not load the track mass, so they are left out here ...
        self.contact = replace(base, vertical_stiffness=supports.contact_stiffness,
                               vertical_damping=supports.contact_damping, imbalance_mass=0.0,
                               explicit_spin_inertia=0.0 if explicit else None)
        #: ... and act through a connector to the ground: the same law with the rail
        #: stiffnesses zero returns only them (None when there are none)
        self.inertial = None
        if base.imbalance_mass > 0.0 or (explicit and base.explicit_spin_inertia > 0.0):
            self.inertial = replace(base, vertical_stiffness=0.0, vertical_damping=0.0,
                                    rail_lateral_stiffness=0.0, rail_lateral_damping=0.0)
        self.half_distance = model.contact.contact_half_distance
        self.marker_height = model.contact.rolling_radius
        self.mass = 2.0 * supports.reduced_mass
        self.masses: list[float] = []
        self.roll_inertia = self.mass * self.half_distance ** 2
        self.guide = (GUIDE_STIFFNESS, 2.0 * math.sqrt(GUIDE_STIFFNESS * self.mass))
        self.guide_rot = (GUIDE_STIFFNESS, 2.0 * math.sqrt(GUIDE_STIFFNESS * self.roll_inertia))
        var = supports.variation
        self.stiffness_left = self.stiffness_right = None
        if var:
            self.stiffness_left, self.stiffness_right = rail_stiffness_along_track(
                supports.vertical_stiffness, var)
        (self.vertical_share, self.lateral_share, self.couplings,
         self.static_factor) = self._neighbours()
        self._frames: list[tuple[float, tuple]] = []
        #: smooth-onset length of the supports [m]: the contacts' one, but at most a fifth of
        #: the static deflection, so that a stiff support works on its linear branch
        self.support_onset = min(model.solver.contact_onset_m,
                                 SUPPORT_ONSET_FRACTION * model.layout.static_wheel_load
                                 / supports.vertical_stiffness)

    # ------------------------------------------------------------------ parameters
    def _neighbours(self):
        """Support spring shares ``k_i / k_p`` and coupling pairs of the windows of one bogie."""
        sup = self.supports
        n = len(self.model.layout.wheelset_x)
        vertical, lateral, static = np.ones(n), np.ones(n), np.ones(n)
        couplings = []
        if not sup.neighbour_interaction:
            return vertical, lateral, couplings, static
        bogies = self.model.vehicle.get("bogies") or {}
        per_bogie = bogies.get("wheelsets_per_bogie", 1)
        return neighbour_shares(self.model.layout.wheelset_x, per_bogie,
                                vertical_stiffness=sup.vertical_stiffness,
                                vertical_length=sup.vertical_length,
                                lateral_stiffness=sup.lateral_stiffness,
                                lateral_length=sup.lateral_length)

    def vertical_stiffness(self, station: float, side: float) -> float:
        """Vertical support stiffness of one rail at a station [N/m] (eq. 13 when set)."""
        table = self.stiffness_left if side > 0.0 else self.stiffness_right
        return self.supports.vertical_stiffness if table is None else table(station)

    def static_deflection(self, index: int) -> float:
        """Static compression of the supports of window ``index`` under the static wheel
        loads [m]: ``w = sum_j F_ij Q`` with the neighbours' share, plus half the onset."""
        load = self.model.layout.static_wheel_load
        return (load * float(self.static_factor[index]) / self.supports.vertical_stiffness
                + 0.5 * self.support_onset)

    def station(self, index: int, t: float) -> float:
        """Nominal station of window ``index`` at time t [m]."""
        model = self.model
        return model.initial_station + model.layout.wheelset_x[index] + model.speed * t

    # ------------------------------------------------------------------ building
    def build(self) -> None:
        """Adds the windows, their supports, the couplings, and the wheelsets' contacts."""
        model = self.model
        mbs = model.mbs
        v = model.speed
        for index, name in enumerate(model.wheelset_names):
            s0 = self.station(index, 0.0)
            origin, t, l, u = model.alignment.frame(s0)
            window = f"track{index + 1}"
            kappa = model.alignment.curvature(s0)
            pose = (([origin[k] - self.static_deflection(index) * u[k] for k in range(3)],
                     np.array([t, l, u]).T, [v * t[k] for k in range(3)],
                     [v * kappa * u[k] for k in range(3)]))
            given = model.initial_state.bodies.get(window) if model.initial_state else None
            if given is not None:  # e.g. the settled state (vehicle_models.run.initial_state)
                pose = (list(given.position), given.rotation, list(given.velocity),
                        list(given.angular_velocity))
            body = mbs.CreateRigidBody(
                inertia=RigidBodyInertia(mass=self.mass, inertiaTensor=np.diag(
                    [self.roll_inertia] * 3)),
                referencePosition=pose[0], referenceRotationMatrix=pose[1],
                initialVelocity=pose[2], initialAngularVelocity=pose[3],
                gravity=[0.0, 0.0, 0.0],
                nodeType=exu.NodeType.RotationEulerParameters)  # see GUIDE_STIFFNESS
            model.bodies[window] = body
            model.nodes[window] = mbs.GetObject(body)["nodeNumber"]
            self.names.append(window)
            self.masses.append(self.mass)
            self._frames.append((math.nan, ()))
            m_support = model._marker(body, (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
            model._connector(model.ground_contact_marker, m_support,
                             user_function=self._support_function(index))
            m_contact = model._marker(body, (0.0, 0.0, self.marker_height), AXLE_TO_JOINT_Z)
            m_wheelset = model._marker(model.bodies[name], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
            model._connector(m_contact, m_wheelset, user_function=self._contact_function(index))
            if self.inertial is not None:
                model._connector(model.ground_contact_marker, m_wheelset,
                                 user_function=self._inertial_function(index))
        for a, b, k_v, k_y in self.couplings:
            m_a = model._marker(model.bodies[self.names[a]], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
            m_b = model._marker(model.bodies[self.names[b]], (0.0, 0.0, 0.0), AXLE_TO_JOINT_Z)
            model._connector(m_a, m_b, user_function=self._coupling_function(a, b, k_v, k_y))

    def _design(self, index: int, t: float) -> tuple:
        """Design frame at the window's nominal station and its roll and yaw rates (cached per t)."""
        cached_t, data = self._frames[index]
        if cached_t == t:
            return data
        alignment = self.model.alignment
        s = self.station(index, t)
        origin, tangent, lateral, normal = alignment.frame(s)
        _, _, lat_a, _ = alignment.frame(s - RATE_STEP)
        _, tan_b, lat_b, _ = alignment.frame(s + RATE_STEP)
        v = self.model.speed
        roll_rate = v * sum((lat_b[k] - lat_a[k]) * normal[k] for k in range(3)) / (2 * RATE_STEP)
        yaw_rate = v * alignment.curvature(s)
        data = (s, origin, tangent, lateral, normal, roll_rate, yaw_rate)
        self._frames[index] = (t, data)
        return data

    # ------------------------------------------------------------------ user functions
    # (vehicle_models.assembly.window_connectors)
    def _support_function(self, index: int):
        """Support connector of window ``index`` (ground -> window)."""
        return window_connectors.support_function(self, index)

    def _contact_function(self, index: int):
        """Contact connector of window ``index`` (window -> wheelset)."""
        return window_connectors.contact_function(self, index)

    def _inertial_function(self, index: int):
        """Imbalance force and explicit gyroscopic moments of a wheelset, against the ground."""
        return window_connectors.inertial_function(self, index)

    def _coupling_function(self, a: int, b: int, k_vertical: float, k_lateral: float):
        """Beam interaction of windows a and b (window -> window)."""
        return window_connectors.coupling_function(self, a, b, k_vertical, k_lateral)

    # ------------------------------------------------------------------ stepping
    @property
    def varying_mass(self) -> bool:
        """The reduced mass follows the support stiffness along the track (eq. 13 with a
        beam-derived mass): :func:`track.supports.reduced_mass_at_stiffness`."""
        sup = self.supports
        return bool(sup.variation) and sup.mass_per_length is not None

    def update(self, mbs, t: float) -> None:
        """PreStep: set each window's reduced mass for the support stiffness under it.

        A softer support deflects more under the same wheel load and engages a longer piece
        of rail: ``M_r = (3/2) m' (8 EI / k)^(1/3)`` (seed 001: the reduced mass depends on the
        rail deflection and changes as the car moves). Held for the step.
        """
        sup = self.supports
        for index, window in enumerate(self.names):
            s = self.station(index, t + self.model.step_s)
            mass = window_reduced_mass(self.vertical_stiffness(s, 1.0),
                                       self.vertical_stiffness(s, -1.0),
                                       mass_per_length=sup.mass_per_length,
                                       bending_stiffness=sup.bending_stiffness)
            inertia = mass * self.half_distance ** 2
            body = self.model.bodies[window]
            mbs.SetObjectParameter(body, "mass", mass)
            mbs.SetObjectParameter(body, "inertia", [inertia, inertia, inertia, 0.0, 0.0, 0.0])
            self.masses[index] = mass

    # ------------------------------------------------------------------ post-processing
    def rail_relative_states(self, index: int) -> tuple[np.ndarray, np.ndarray]:
        """Recorded wheelset states relative to its window, as the contact connector saw them,
        for all samples at once (the connector's arithmetic, the same floats).

        Returns
        -------
        states : numpy.ndarray, shape (n, 38)
            Per sample the arguments of ``contact.wheelset.details_function`` without the
            spin angle: position, velocity, axle and angular velocity in the window's axes
            (travel speed and yaw rate added back as in the connector), then the fields of the
            window's local track frame (:func:`local_frame`: origin, tangent, lateral, normal,
            their zero rates, the irregularities and their slopes at the wheelset's station).
        deflection : numpy.ndarray, shape (n, 3)
            Window lateral and vertical displacement [m] and roll [rad] from the design track.
        """
        from vehicle_models.machine_code.frames_along import FramesAlong, dot3, irregularities_along

        model = self.model
        name, window = model.wheelset_names[index], self.names[index]
        t = model.sensor_data(name, "position")[:, 0]
        data = {}
        for body in (name, window):
            for kind in ("position", "velocity", "rotation", "angular_velocity"):
                data[body, kind] = model.sensor_data(body, kind)[:, 1:]
        rw = data[window, "rotation"].reshape(-1, 3, 3)
        rs = data[name, "rotation"].reshape(-1, 3, 3)

        def to_window(vector):  # rw^T vector, row by row
            return (rw[:, 0, :] * vector[:, 0:1] + rw[:, 1, :] * vector[:, 1:2]
                    + rw[:, 2, :] * vector[:, 2:3])

        lever = self.marker_height * rw[:, :, 2]  # window origin -> its contact marker
        p = to_window(data[name, "position"] - data[window, "position"] - lever)
        ww = data[window, "angular_velocity"]
        vw = data[window, "velocity"] + np.cross(ww, lever)  # of the marker point
        v = to_window(data[name, "velocity"] - vw)
        w = to_window(data[name, "angular_velocity"] - ww)
        nominal = model.initial_station + model.layout.wheelset_x[index] + model.speed * t
        design = FramesAlong(model.locator, nominal, irregularities=False,
                             machine_code=model.solver.machine_code)
        v[:, 0] = v[:, 0] + model.speed
        w[:, 2] = w[:, 2] + model.speed * design.curvature  # the design yaw rate (_design)
        axle = to_window(rs[:, :, 1])
        values, slopes = irregularities_along(model.irregularities, nominal + p[:, 0])
        n = len(t)
        zero, one = np.zeros(n), np.ones(n)
        states = np.column_stack((p, v, axle, w, zero, zero, np.full(n, -self.marker_height),
                                  one, zero, zero, zero, one, zero, zero, zero, one,
                                  np.zeros((n, 6)), values, slopes))
        d = data[window, "position"] - design.origin
        deflection = np.column_stack((dot3(d, design.lateral), dot3(d, design.normal),
                                      dot3(rw[:, :, 1], design.normal)))
        return states, deflection

