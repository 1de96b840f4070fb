"""An independent, hand-derived Lagrange model of the lateral dynamics of seed 000's vehicle.

Pure NumPy/SciPy (no Exudyn): a reference against which the Exudyn multibody model of
:mod:`vehicle_models.assembly` can be checked. The derivation is written out in
``vehicle_models/lagrange_derivation.md``; the docstrings cite its sections (``[D n]``) and the
equations of seed 000 (``eq. n``).

Degrees of freedom
------------------
Lateral dynamics only (seed 000 section 5.1 neglects longitudinal, vertical and pitch motion):

* car body: lateral ``body.y``, roll ``body.roll``, yaw ``body.yaw``;
* every bogie frame: ``bogie{i}.y``, ``bogie{i}.roll``, ``bogie{i}.yaw``;
* every wheelset: ``ws{j}.y``, ``ws{j}.yaw``; its roll is not free but follows the conical
  contact geometry, ``phi = lambda * y_rel / e`` (the vertical contact supports of the
  multibody model are stiff, ~50 Hz in roll), so it is a holonomic constraint.

17 coordinates for two two-axle bogies, 21 for two three-axle bogies (as seed 000 counts them),
2 for the ``single_wheelset`` layout.

Coordinates are ABSOLUTE relative to the track: each body's coordinates are measured in the
track frame at its own station (the station moves at the running speed ``V``), lateral
positive left in the track plane, roll right-handed about the tangent (left side up), yaw
counter-clockwise seen from above relative to the local tangent. Seed 000 uses relative
coordinates (frames relative to the body, wheelsets relative to their frame, eq. 6 and Table 2);
the two sets are related by a constant linear map,
:meth:`LagrangeModel.relative_coordinate_transform`, with which the mass matrix takes the coupled
form of seed eq. (6)/(11).

Physics contained (and that of the multibody model it is meant to reproduce)
---------------------------------------------------------------------------
* Suspension springs and dampers per axlebox at ``(x_wheelset, +-d, r0)`` and per body support at
  ``(x_bogie, +-e_s, h_s)`` (longitudinal, lateral, vertical components, as assembly.py places
  them), anti-roll and yaw stiffness and yaw dampers body-bogie; the traction rod has no lateral
  effect. Potential energy of seed eq. (3)/(7), dissipation of eq. (5)/(8), written with the
  point displacements of the bodies [D 3-4].
* Geometric stiffness of the static vertical spring loads [D 3.3]. ``preload_geometry="follower"``
  (default) reproduces Exudyn's ``RigidBodySpringDamper`` with ``useIntrinsicFormulation=False``:
  the static force is constant in the joint frame of the connector's first marker (car body for
  the secondary, bogie frame for the primary) and so turns with that body; ``"dead"`` keeps it
  along the track normal (the textbook pendulum terms); ``"none"`` drops it.
* Gravity and centrifugal force on the canted curve, ``m (g sin(phi_c) - V^2/R cos(phi_c))`` on
  every body (seed eq. 7 and 11 terms ``M (g eps - Omega^2 R)``, with eps read as the cant angle
  ``h / 2S``) [D 2.4].
* Wheel-rail contact [D 5]: conical treads (normals tilted by ``atan(lambda)`` relative to an axle
  rolled by ``lambda y / e``), Kalker's linear creep (f11, f22, f23 of
  :func:`vehicle_models.wheel_rail.contact_parameters` at the static wheel load, scaled with the
  load as in the multibody model), the lateral creepage including the contact point's velocity
  ``r0 * dphi/dt`` (Klingel wavelength ``2 pi sqrt(r0 e / lambda + r0^2)``), the gravitational
  stiffness of the tilted normals (``(2 + lambda^2) W lambda / e``, see [D 5.3]: twice the
  often-quoted ``W lambda / e``), the gyroscopic moment of the spinning wheelset, and in the
  nonlinear laws Shen-Hedrick-Elkins saturation and flange push-out against elastic rails
  ``k_r (|y| - delta_f) + c_r d/dt`` (seed eq. 9-10) carried by a flange normal at the flange
  angle, with its own saturated creep force.
* Curving kinematics [D 2.3]: steady yaw rate ``V/R`` (spin creepage), longitudinal creepage
  ``e/R``, the versine ``x^2 / 2R`` and relative yaw ``x/R`` of the track frames at the stations
  of bodies and springs (the "radial" yaw of the wheelsets).

References
----------
.. [1] Seed 000, "Determination of the effectiveness of the application of radial wheel pair
   installation and body tilt on high-speed vehicles when driving on curved sections of the
   track", section 5, eq. (1)-(11).
.. [2] A. H. Wickens, "The dynamic stability of railway vehicle wheelsets and bogies having
   profiled wheels", Int. J. Solids Structures 1 (1965) 319-341.
.. [3] K. Knothe, F. Boehm, "History of stability of railway and road vehicles", Vehicle System
   Dynamics 31 (1999) 283-323.
.. [4] S. Iwnicki (ed.), Handbook of Railway Vehicle Dynamics, CRC/Taylor & Francis 2006,
   chapters "Wheel-rail contact" and "Stability" (linear wheelset equations).
.. [5] J. J. Kalker, Three-dimensional elastic bodies in rolling contact, Kluwer 1990.
.. [6] Z. Y. Shen, J. K. Hedrick, J. A. Elkins, Proc. 8th IAVSD Symposium, 1983.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import integrate, linalg, optimize

from contact.creep import linear_creep_forces, shen_hedrick_elkins
from track.kinematics import GRAVITY
from vehicle_models.wheel_rail import contact_parameters

__all__ = ["LagrangeModel", "Mode", "classical_wheelset_critical_speed",
           "linear_critical_speed"]

#: Choices of ``preload_geometry``.
PRELOAD_GEOMETRIES = ("follower", "dead", "none")

#: Choices of ``linearisation``.
LINEARISATIONS = ("kalker", "tangent")

#: Deflection over which the pretension ``P sign(u)`` of the lateral centring device is smoothed
#: (``tanh``) [m]; the same regularisation as the multibody model's, so that the linearised
#: systems agree.
PRELOAD_SMOOTHING = 1.0e-4


# ------------------------------------------------------------------------------ small helpers
def _skew(v) -> np.ndarray:
    """Matrix ``[v]x`` with ``[v]x w = v x w``."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _cross(p, q):
    return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])


def _dot(p, q) -> float:
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def _piecewise_linear(x: float, table) -> float:
    n = len(table)
    i = 1
    while i < n - 1 and x > table[i][0]:
        i += 1
    x0, y0 = table[i - 1]
    x1, y1 = table[i]
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0)


def _bump_stop(u: float, clearance: float, table) -> float:
    """Symmetric bump stop: 0 within the clearance, then the tabulated force of |u|."""
    m = abs(u)
    if m <= clearance:
        return 0.0
    f = _piecewise_linear(m, [(clearance, 0.0)] + [tuple(p) for p in table])
    return math.copysign(max(f, 0.0), u)


def _linear_stop(u: float, clearance: float, stiffness: float) -> float:
    excess = abs(u) - clearance
    return math.copysign(stiffness * excess, u) if excess > 0.0 else 0.0


@dataclass(frozen=True)
class Mode:
    """One eigenvalue of the first-order form of the linear equations.

    Attributes
    ----------
    eigenvalue : complex
        ``s = sigma + i omega_d`` [1/s] (the one of a conjugate pair with ``omega_d >= 0``).
    frequency_hz : float
        Damped frequency ``omega_d / 2 pi`` [Hz]; 0 for a real (aperiodic) eigenvalue.
    natural_frequency_hz : float
        ``|s| / 2 pi`` [Hz].
    damping_ratio : float
        ``-sigma / |s|`` [-]; negative for an unstable mode, 1 for a stable real eigenvalue.
    vector : numpy.ndarray
        Displacement part of the eigenvector (complex, one entry per DOF, scaled so that the
        dominant entry is 1).
    dominant_dof : str
        DOF with the largest share of kinetic energy ``M_ii |v_i|^2``.
    energy_share : numpy.ndarray
        Share of every DOF in that kinetic energy [-] (sums to 1).
    """

    eigenvalue: complex
    frequency_hz: float
    natural_frequency_hz: float
    damping_ratio: float
    vector: np.ndarray
    dominant_dof: str
    energy_share: np.ndarray


@dataclass
class _Body:
    name: str
    kind: str            # "body", "frame", "wheelset"
    mass: float
    inertia: tuple       # (Ixx roll, Iyy pitch/spin, Izz yaw)
    x: float             # station offset from the car-body centre [m], forward positive
    h: float             # centre-of-mass height above the track plane [m]
    dof: dict            # "y", "roll", "yaw" -> index in q (roll absent for a wheelset)
    wheelset: int = -1   # index among wheelsets


@dataclass
class _Element:
    """A linear spring-damper between body A (index, or None for the track) and body B.

    Its two attachment points coincide at rest at station ``x`` [m]; ``r_a``, ``r_b`` are their
    positions relative to the centres of mass of A and B [m] (x forward, y left, z up).
    ``supported_mass`` [kg] times the normal specific force is the static vertical force the
    spring carries (pushing A up and B down).
    """

    name: str
    a: int | None
    b: int
    x: float
    r_a: tuple
    r_b: tuple
    k: tuple = (0.0, 0.0, 0.0)
    c: tuple = (0.0, 0.0, 0.0)
    k_rot: tuple = (0.0, 0.0, 0.0)
    c_rot: tuple = (0.0, 0.0, 0.0)
    supported_mass: float = 0.0
    pair_a: int = -1     # index of the geometric pair (A's frame -> station x), -1 if trivial


# ------------------------------------------------------------------------------ track geometry
class _Geometry:
    """Track geometry seen by the moving vehicle: curvature, track roll and rail irregularities
    at a station, and the relative position of the track frames at two stations [D 2.3].

    Parameters
    ----------
    curvature, track_roll : callable
        ``s -> [1/m]`` and ``s -> [rad]`` (track roll ``= -asin(cant / 2S)``).
    heading : callable or None
        ``s -> [rad]``; when None the heading difference is integrated from the curvature.
    lateral_irregularity : callable or None
        ``s -> (left, right)`` lateral rail shifts [m, positive left].
    """

    def __init__(self, curvature: Callable, track_roll: Callable, heading: Callable | None = None,
                 lateral_irregularity: Callable | None = None) -> None:
        self.curvature = curvature
        self.track_roll = track_roll
        self._heading = heading
        self._irr = lateral_irregularity

    def heading_difference(self, s_a: float, s_b: float) -> float:
        if self._heading is not None:
            return self._heading(s_b) - self._heading(s_a)
        h = s_b - s_a
        k = [self.curvature(s_a + h * f) for f in (0.0, 0.25, 0.5, 0.75, 1.0)]
        return h / 12.0 * (k[0] + 4.0 * k[1] + 2.0 * k[2] + 4.0 * k[3] + k[4])

    def relative(self, s_a: float, s_b: float) -> tuple[float, float, float]:
        """``(off, dH, dphi)``: lateral position of the centreline at ``s_b`` in the frame at
        ``s_a`` [m], heading and track-roll differences frame(s_b) - frame(s_a) [rad]."""
        dh_mid = self.heading_difference(s_a, 0.5 * (s_a + s_b))
        dh = self.heading_difference(s_a, s_b)
        off = (s_b - s_a) / 6.0 * (4.0 * dh_mid + dh)        # Simpson, exact for clothoids
        return off, dh, self.track_roll(s_b) - self.track_roll(s_a)

    def relative_rate(self, s_a: float, s_b: float, speed: float) -> tuple[float, float, float]:
        """Time derivatives of :meth:`relative` for both stations moving at ``speed``."""
        dh = self.heading_difference(s_a, s_b)
        return (speed * (dh - self.curvature(s_a) * (s_b - s_a)),
                speed * (self.curvature(s_b) - self.curvature(s_a)),
                speed * (self.roll_gradient(s_b) - self.roll_gradient(s_a)))

    def roll_gradient(self, s: float, ds: float = 0.01) -> float:
        return (self.track_roll(s + ds) - self.track_roll(s - ds)) / (2.0 * ds)

    def irregularity(self, s: float) -> tuple[float, float]:
        if self._irr is None:
            return 0.0, 0.0
        return self._irr(s)

    def irregularity_gradient(self, s: float, ds: float = 1.0e-3) -> tuple[float, float]:
        if self._irr is None:
            return 0.0, 0.0
        lp, rp = self._irr(s + ds)
        lm, rm = self._irr(s - ds)
        return (lp - lm) / (2.0 * ds), (rp - rm) / (2.0 * ds)

    @classmethod
    def uniform(cls, curvature: float, cant: float, two_s: float) -> _Geometry:
        roll = -math.asin(cant / two_s)
        return cls(lambda s: curvature, lambda s: roll, heading=lambda s: curvature * s)


# ============================================================================== the model
class LagrangeModel:
    """Linear and nonlinear lateral dynamics of a vehicle (or single wheelset) in the
    track-following frame, derived by Lagrange's equations of the second kind (seed 000 eq. 1).

    Parameters
    ----------
    vehicle, track : dict
        Resolved parameter sets (:func:`studies.parameters.load_vehicle` / ``load_track``).
    speed : float
        Running speed V [m/s], > 0.
    spin_creep : bool
        Include the spin creepage terms (f23) [D 5.2].
    gravitational_stiffness : bool
        Include the generalised force of the tread normal loads on the tilted normals [D 5.3].
    wheelset_roll : bool
        Include the wheelset roll ``phi = lambda y / e`` in the kinematics: the contact point's
        lateral velocity ``r0 dphi/dt`` in the creepage, the roll inertia, the gyroscopic
        coupling and the roll moments' share of the lateral generalised force [D 5.1]. False
        gives Wickens' classical wheelset (the gravitational stiffness is then switched on or
        off by itself).
    gyroscopic : bool
        Include the gyroscopic coupling of the spinning wheelset [D 2.2] (needs wheelset_roll).
    preload_geometry : str
        Geometric stiffness of the static vertical spring loads: ``"follower"`` (default, as the
        multibody connectors), ``"dead"`` or ``"none"`` [D 3.3].
    saturation : bool
        Shen-Hedrick-Elkins saturation of the creep forces in the nonlinear laws
        (:meth:`equilibrium_curving`, :meth:`simulate` and the ``"tangent"`` linearisation).
    linearisation : str
        How :meth:`linear_matrices` (and so :meth:`eigen`, :func:`linear_critical_speed`) obtain
        the wheel-rail terms: ``"kalker"`` (default): the hand-derived linear Kalker forms with
        constant creep coefficients [D 5.4]; ``"tangent"``: the Jacobian (central differences)
        of this model's own nonlinear laws about the centred state, which adds what a numerical
        linearisation of the multibody model contains besides: the Shen-Hedrick-Elkins tangent
        about the static spin-creep force of the conical treads and the load dependence of the
        creep coefficients under the load transfer [D 5.7].

    Attributes
    ----------
    dof_names : list of str
        ``body.y, body.roll, body.yaw, bogie1.y, ..., ws1.y, ws1.yaw, ...`` (front first).
    n : int
        Number of DOFs (17 for two two-axle bogies, 21 for two three-axle bogies, 2 for a
        single wheelset).
    total_mass : float
        Mass of the vehicle [kg] (the axle load for a single wheelset).

    Notes
    -----
    Units: SI throughout (m, kg, s, N, rad). Curvature [1/m] positive for a left curve, cant [m]
    positive when the right rail is higher (README conventions); the cant angle is
    ``phi_c = asin(cant / 2S)``.
    """

    def __init__(self, vehicle: dict, track: dict, *, speed: float, spin_creep: bool = True,
                 gravitational_stiffness: bool = True, wheelset_roll: bool = True,
                 gyroscopic: bool = True, preload_geometry: str = "follower",
                 saturation: bool = True, linearisation: str = "kalker") -> None:
        if not speed > 0.0:
            raise ValueError(f"speed: expected a positive number [m/s], got {speed!r}")
        if linearisation not in LINEARISATIONS:
            raise ValueError(f"linearisation: expected one of {LINEARISATIONS}, got "
                             f"{linearisation!r}")
        if preload_geometry not in PRELOAD_GEOMETRIES:
            raise ValueError(f"preload_geometry: expected one of {PRELOAD_GEOMETRIES}, got "
                             f"{preload_geometry!r}")
        self.vehicle = vehicle
        self.track = track
        self.speed = float(speed)
        self.spin_creep = bool(spin_creep)
        self.gravitational_stiffness = bool(gravitational_stiffness)
        self.wheelset_roll = bool(wheelset_roll)
        self.gyroscopic = bool(gyroscopic) and self.wheelset_roll
        self.preload_geometry = preload_geometry
        self.saturation = bool(saturation)
        self.linearisation = linearisation

        ws = vehicle["wheelset"]
        self.r0 = float(ws["rolling_radius"])
        self.conicity = float(ws["conicity"])
        self.e = 0.5 * float(track["rail_centre_distance"])
        self.two_s = float(track["rail_centre_distance"])
        self.tread_angle = math.atan(self.conicity)
        self.flange_clearance = float(ws["flange_clearance"])
        self.flange_angle = float(ws["flange_angle"])
        self.flange_height = float(ws["flange_height"])
        rail = track["rail"]
        self.rail_lateral_stiffness = float(rail["lateral_stiffness"])
        self.rail_lateral_damping = float(rail["lateral_damping"])
        self.head_half_width = float(rail["head_half_width"])
        self.friction_coefficient = float(track["contact"]["friction_coefficient"])
        #: roll of the wheelset per unit lateral displacement relative to the rails [rad/m]
        self.roll_per_lateral = self.conicity / self.e

        self._build_bodies()
        self.reference_wheel_load = 0.5 * self.total_mass * GRAVITY / self.n_wheelsets
        cp = contact_parameters(vehicle, track, static_wheel_load=self.reference_wheel_load)
        self._f_ref = (cp.f11, cp.f22, cp.f23)
        self._build_elements()
        self._linear_cache: dict = {}

    # -------------------------------------------------------------------------- structure
    def _build_bodies(self) -> None:
        veh = self.vehicle
        ws = veh["wheelset"]
        bodies: list[_Body] = []
        names: list[str] = []

        def add(name, kind, mass, inertia, x, h, dofs, **kw):
            dof = {}
            for d in dofs:
                dof[d] = len(names)
                names.append(f"{name}.{d}")
            bodies.append(_Body(name, kind, float(mass), tuple(float(v) for v in inertia),
                                float(x), float(h), dof, **kw))

        self.layout_kind = veh.get("layout", "vehicle")
        if self.layout_kind == "single_wheelset":
            add("ws1", "wheelset", ws["mass"], ws["inertia"], 0.0, self.r0, ("y", "yaw"),
                wheelset=0)
            self.bogie_x: tuple = ()
            self.total_mass = float(veh["single_wheelset"]["axle_load"])
        else:
            bog = veh["bogies"]
            count = int(bog["count"])
            half = float(bog["semi_distance"])
            bogie_x = tuple(half - 2.0 * half * i / (count - 1) for i in range(count)) \
                if count > 1 else (0.0,)
            a = float(bog["semi_wheelbase"])
            offsets = (a, -a) if int(bog["wheelsets_per_bogie"]) == 2 else (a, 0.0, -a)
            body = veh["car_body"]
            frame = veh["bogie_frame"]
            add("body", "body", body["mass"], body["inertia"], 0.0, body["cg_height"],
                ("y", "roll", "yaw"))
            for i, xb in enumerate(bogie_x):
                add(f"bogie{i + 1}", "frame", frame["mass"], frame["inertia"], xb,
                    frame["cg_height"], ("y", "roll", "yaw"))
            j = 0
            self.wheelset_bogie = []
            for i, xb in enumerate(bogie_x):
                for dx in offsets:
                    add(f"ws{j + 1}", "wheelset", ws["mass"], ws["inertia"], xb + dx, self.r0,
                        ("y", "yaw"), wheelset=j)
                    self.wheelset_bogie.append(i + 1)   # body index of its frame
                    j += 1
            self.bogie_x = bogie_x
            self.total_mass = float(body["mass"] + count * frame["mass"] + j * ws["mass"])
        self.bodies = bodies
        self.dof_names: list[str] = names
        self.wheelsets = [b for b in bodies if b.kind == "wheelset"]
        self.n_wheelsets = len(self.wheelsets)
        self.n = len(names)

    def _build_elements(self) -> None:
        veh = self.vehicle
        elements: list[_Element] = []
        nonlinear: list[tuple] = []
        pairs: list[tuple[int, float]] = []     # (body index, station) of non-trivial pairs

        def pair(body_index: int, x: float) -> int:
            if abs(x - self.bodies[body_index].x) < 1e-12:
                return -1
            pairs.append((body_index, x))
            return len(pairs) - 1

        if self.layout_kind == "single_wheelset":
            sw = veh["single_wheelset"]
            elements.append(_Element("guide", None, 0, 0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0),
                                     k=(0.0, float(sw["lateral_stiffness"]), 0.0),
                                     k_rot=(0.0, 0.0, float(sw["yaw_stiffness"]))))
        else:
            prim = veh["primary_suspension"]
            sec = veh["secondary_suspension"]
            body = veh["car_body"]
            frame = veh["bogie_frame"]
            d = float(prim["lateral_semi_spacing"])
            es = float(sec["lateral_semi_spacing"])
            hs = float(sec["height"])
            hc, hf = float(body["cg_height"]), float(frame["cg_height"])
            n_b = len(self.bogie_x)
            n_w = self.n_wheelsets
            m_primary = (float(body["mass"]) + n_b * float(frame["mass"])) / (2.0 * n_w)
            m_secondary = float(body["mass"]) / (2.0 * n_b)
            for w, ib in zip(self.wheelsets, self.wheelset_bogie):
                fb = self.bodies[ib]
                iw = self.bodies.index(w)
                dx = w.x - fb.x
                pa = pair(ib, w.x)
                for side in (1.0, -1.0):
                    elements.append(_Element(
                        f"primary.{w.name}.{'left' if side > 0 else 'right'}", ib, iw, w.x,
                        (dx, side * d, self.r0 - hf), (0.0, side * d, 0.0),
                        k=tuple(prim["stiffness"]), c=tuple(prim["damping"]),
                        supported_mass=m_primary, pair_a=pa))
                stop = prim.get("lateral_stop")
                if stop is not None:
                    nonlinear.append(("axlebox_stop", ib, iw, w.x, (dx, 0.0, self.r0 - hf),
                                      (0.0, 0.0, 0.0), pa, dict(stop)))
            for ib in range(1, n_b + 1):
                fb = self.bodies[ib]
                pa = pair(0, fb.x)
                for side in (1.0, -1.0):
                    elements.append(_Element(
                        f"secondary.{fb.name}.{'left' if side > 0 else 'right'}", 0, ib, fb.x,
                        (fb.x, side * es, hs - hc), (0.0, side * es, hs - hf),
                        k=tuple(sec["stiffness"]), c=tuple(sec["damping"]),
                        supported_mass=m_secondary, pair_a=pa))
                elements.append(_Element(
                    f"centre.{fb.name}", 0, ib, fb.x, (fb.x, 0.0, hs - hc), (0.0, 0.0, hs - hf),
                    k=(float(sec["traction_rod_stiffness"]), 0.0, 0.0),
                    k_rot=(float(sec["anti_roll_stiffness"]), 0.0, float(sec["yaw_stiffness"])),
                    c_rot=(0.0, 0.0, float(sec["yaw_damping"])), pair_a=pa))
                if (sec.get("lateral_bump_stop") is not None or sec["lateral_preload"] > 0.0
                        or sec["lateral_friction_force"] > 0.0):
                    nonlinear.append(("secondary_lateral", 0, ib, fb.x, (fb.x, 0.0, hs - hc),
                                      (0.0, 0.0, hs - hf), pa, dict(sec)))
        self.elements = elements
        self.pairs = pairs
        # extended coordinates z = [q | virtual wheelset roll rho | geometric pairs | irr]
        self._i_rho = self.n
        self._i_geo = self.n + self.n_wheelsets
        self._i_irr = self._i_geo + 3 * len(pairs)
        self.nz = self._i_irr + self.n_wheelsets
        # nonlinear lateral elements: (kind, row of relative lateral deflection over z, data)
        self._nonlinear = []
        for kind, ia, ib, x, ra, rb, pa, data in nonlinear:
            el = _Element(kind, ia, ib, x, ra, rb, pair_a=pa)
            ja, jb = self._point_jacobian(el)
            self._nonlinear.append((kind, (jb - ja)[1].copy(), data))

    # -------------------------------------------------------------------------- kinematics
    def _motion_matrix(self, body_index: int | None, pair_index: int) -> np.ndarray:
        """6 x nz matrix of the small motion (dx, dy, dz, wx, wy, wz) of a body [D 2.1],
        expressed in the track frame at the station of the element using it (``pair_index``
        selects the geometric offset of the body's own frame relative to that station [D 2.3])."""
        m = np.zeros((6, self.nz))
        if body_index is None:
            return m
        b = self.bodies[body_index]
        m[1, b.dof["y"]] = 1.0
        m[5, b.dof["yaw"]] = 1.0
        if b.kind == "wheelset":
            m[3, self._i_rho + b.wheelset] = 1.0
            if self.wheelset_roll:
                m[3, b.dof["y"]] = self.roll_per_lateral
                m[3, self._i_irr + b.wheelset] = -self.roll_per_lateral
        else:
            m[3, b.dof["roll"]] = 1.0
        if pair_index >= 0:
            _, x_station = self.pairs[pair_index]
            ds = x_station - b.x
            g = self._i_geo + 3 * pair_index            # off, dH, dphi
            m[1, g + 0] = -1.0                           # centreline offset
            m[1, g + 1] = ds                             # frame yaw times distance
            m[1, g + 2] = b.h                            # frame roll about rail level
            m[3, g + 2] = -1.0
            m[5, g + 1] = -1.0
        return m

    def _point_jacobian(self, el: _Element) -> tuple[np.ndarray, np.ndarray]:
        """3 x nz Jacobians of the displacement of the attachment points on A and B:
        ``dp = dx + w x r`` [D 2.1]."""
        ma = self._motion_matrix(el.a, el.pair_a)
        mb = self._motion_matrix(el.b, -1)
        ja = ma[:3] - _skew(el.r_a) @ ma[3:]
        jb = mb[:3] - _skew(el.r_b) @ mb[3:]
        return ja, jb

    # -------------------------------------------------------------------------- suspension
    def _suspension_parts(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Elastic stiffness, geometric stiffness per unit normal specific force and damping over
        z [D 3-4]: the generalised suspension force is ``-(K_el + a_n K_geo) z - D dz/dt`` with
        ``a_n = g cos(phi_c) + V^2/R sin(phi_c)`` [m/s^2] scaling the static spring loads."""
        if "parts" in self._linear_cache:
            return self._linear_cache["parts"]
        nz = self.nz
        k_el = np.zeros((nz, nz))
        k_geo = np.zeros((nz, nz))
        d_mat = np.zeros((nz, nz))
        for el in self.elements:
            ma = self._motion_matrix(el.a, el.pair_a)
            mb = self._motion_matrix(el.b, -1)
            ja = ma[:3] - _skew(el.r_a) @ ma[3:]
            jb = mb[:3] - _skew(el.r_b) @ mb[3:]
            ra, rb = ma[3:], mb[3:]
            ju = jb - ja
            jr = rb - ra
            k_el += ju.T @ np.diag(el.k) @ ju + jr.T @ np.diag(el.k_rot) @ jr
            d_mat += ju.T @ np.diag(el.c) @ ju + jr.T @ np.diag(el.c_rot) @ jr
            if el.supported_mass and self.preload_geometry != "none":
                f0 = np.array([0.0, 0.0, -el.supported_mass])   # static force on B per unit a_n
                if self.preload_geometry == "follower":
                    # the static force turns with A: dF_B = w_A x F0 [D 3.3, eq. (G1)]; w_A
                    # includes the cant difference of A's frame (the yaw offsets drop out)
                    k_geo += jb.T @ _skew(f0) @ ra - ja.T @ _skew(f0) @ ra
                # lever arms turning with the bodies: dM_b = (w_b x r_b) x F_b [eq. (G2)], for
                # the bodies' own rotations only (the geometric offsets change the reference
                # frame, they do not turn a body against its loads)
                ra0 = self._motion_matrix(el.a, -1)[3:]
                k_geo += -rb.T @ _skew(f0) @ _skew(el.r_b) @ rb
                if el.a is not None:
                    k_geo += -ra0.T @ _skew(-f0) @ _skew(el.r_a) @ ra0
        self._linear_cache["parts"] = (k_el, k_geo, d_mat)
        return k_el, k_geo, d_mat

    def _suspension_matrices(self, normal_specific_force: float) -> tuple[np.ndarray, np.ndarray]:
        """Stiffness and damping over z for a normal specific force [m/s^2] [D 3-4]."""
        k_el, k_geo, d_mat = self._suspension_parts()
        return k_el + normal_specific_force * k_geo, d_mat

    def _nonlinear_linearisation(self) -> tuple[np.ndarray, np.ndarray]:
        """Tangent stiffness and damping of the nonlinear lateral elements at zero deflection
        (the smoothed pretension and dry friction of seed eq. 11) [D 3.4]."""
        kz = np.zeros((self.nz, self.nz))
        dz = np.zeros((self.nz, self.nz))
        for kind, row, data in self._nonlinear:
            if kind == "secondary_lateral":
                kz += np.outer(row, row) * data["lateral_preload"] / PRELOAD_SMOOTHING
                dz += np.outer(row, row) * (data["lateral_friction_force"]
                                            / data["friction_regularisation_speed"])
        return kz, dz

    def _nonlinear_suspension(self, z: np.ndarray, zdot: np.ndarray) -> np.ndarray:
        """Generalised force over z of the bump stops, pretension and dry friction."""
        out = np.zeros(self.nz)
        for kind, row, data in self._nonlinear:
            u = float(row @ z)
            if kind == "secondary_lateral":
                v = float(row @ zdot)
                f = 0.0
                if data["lateral_preload"]:
                    f += data["lateral_preload"] * math.tanh(u / PRELOAD_SMOOTHING)
                if data["lateral_friction_force"]:
                    f += data["lateral_friction_force"] * math.tanh(
                        v / data["friction_regularisation_speed"])
                stop = data.get("lateral_bump_stop")
                if stop is not None:
                    f += _bump_stop(u, stop["clearance"], stop["characteristic"])
            else:
                f = _linear_stop(u, data["clearance"], data["stiffness"])
            if f:
                out -= f * row
        return out

    # -------------------------------------------------------------------------- loads
    def _specific_forces(self, curvature: float, cant_angle: float,
                         speed: float) -> tuple[float, float]:
        """Lateral (left positive) and normal specific force of gravity and centrifugal force in
        the track frame [m/s^2] [D 2.4]."""
        v2k = speed * speed * curvature
        lateral = GRAVITY * math.sin(cant_angle) - v2k * math.cos(cant_angle)
        normal = GRAVITY * math.cos(cant_angle) + v2k * math.sin(cant_angle)
        return lateral, normal

    def creep_coefficients(self, normal_force: float | None = None) -> tuple[float, float, float]:
        """Kalker's f11, f22 [N] and f23 [N m] at a tread normal force [N] (default: the static
        one on straight track, ``W_wheel / cos(atan(lambda))``); scaled as in the multibody model,
        ``f11, f22 ~ N^(2/3)`` and ``f23 ~ N`` (Hertz ellipse of fixed shape)."""
        if normal_force is None:
            normal_force = self.reference_wheel_load / math.cos(self.tread_angle)
        ratio = normal_force / self.reference_wheel_load
        f11, f22, f23 = self._f_ref
        area = ratio ** (2.0 / 3.0)
        return f11 * area, f22 * area, (f23 * ratio if self.spin_creep else 0.0)

    def _mass_diagonal(self) -> np.ndarray:
        m = np.zeros(self.n)
        a_r = self.roll_per_lateral if self.wheelset_roll else 0.0
        for b in self.bodies:
            if b.kind == "wheelset":
                m[b.dof["y"]] = b.mass + a_r * a_r * b.inertia[0]
            else:
                m[b.dof["y"]] = b.mass
                m[b.dof["roll"]] = b.inertia[0]
            m[b.dof["yaw"]] = b.inertia[2]
        return m

    # -------------------------------------------------------------------------- linear model
    def mass_matrix(self) -> np.ndarray:
        """Mass matrix [kg, kg m^2] in the absolute coordinates: diagonal, ``m_b``, ``I_x``,
        ``I_z`` per body, ``m_w + (lambda/e)^2 I_wx`` for a wheelset's lateral DOF (its roll
        kinetic energy) [D 2.2, eq. (T)]."""
        return np.diag(self._mass_diagonal())

    def _tread_static(self, normal_sf: float):
        """Static tread state on the centred wheelset: mean tread normal force N [N] (the
        vertical balance includes the upward components ``F_s sin(delta)`` of the static spin
        pair), creep coefficients at N and the static spin force ``F_s = f23 sin(delta) / r0``
        per wheel [D 5.3]."""
        c, s = math.cos(self.tread_angle), math.sin(self.tread_angle)
        w_axle = self.total_mass * normal_sf / self.n_wheelsets
        n_tread = 0.5 * w_axle / c
        for _ in range(50):
            f11, f22, f23 = self.creep_coefficients(n_tread)
            f_s = f23 * s / self.r0
            new = 0.5 * (w_axle - 2.0 * f_s * s) / c
            if abs(new - n_tread) < 1e-9 * n_tread:
                break
            n_tread = new
        return w_axle, n_tread, (f11, f22, f23), f_s

    def _contact_linear(self, speed: float, normal_sf: float, kz: np.ndarray, dz: np.ndarray):
        """Linear creep, gravitational-stiffness and gyroscopic terms of every wheelset
        [D 5.4, eq. (C1)-(C3)]: returns the (C, K) contributions [n x n] and the load-transfer
        gains (one per wheelset) used by the curving load.

        ``kz``, ``dz`` (over z) give the suspension's roll moment on each wheelset, which
        enters through the load transfer that modulates the static spin pair [D 5.4 (C3)].
        """
        n = self.n
        c_mat = np.zeros((n, n))
        k_mat = np.zeros((n, n))
        lam, e, r0 = self.conicity, self.e, self.r0
        c, s = math.cos(self.tread_angle), math.sin(self.tread_angle)
        _, n_tread, (f11, f22, f23), f_s = self._tread_static(normal_sf)
        a_r = self.roll_per_lateral
        roll = self.wheelset_roll
        big_a = (1.0 + r0 * lam / e + lam * lam) if roll else 1.0
        w_eff = 2.0 * n_tread * c
        k_g = w_eff * a_r * (2.0 + lam * lam) if self.gravitational_stiffness else 0.0
        if roll:
            # static spin pair +-F_s tilted by the wheelset roll [D 5.3]
            k_g += 2.0 * f_s * s * a_r
        arm = s * e + c * r0                   # roll lever arm of a tread lateral force
        kappa_lt = 2.0 * f_s * arm / n_tread   # self-coupling of the load transfer
        gain = c * big_a * 2.0 * f_s / (n_tread * (2.0 * e * c + kappa_lt)) if roll else 0.0
        gains = []
        for w in self.wheelsets:
            iy, ip = w.dof["y"], w.dof["yaw"]
            k_mat[iy, iy] += k_g
            k_mat[iy, ip] += -2.0 * f22 * c * c * big_a
            k_mat[ip, iy] += 2.0 * f11 * e * lam / r0
            c_mat[iy, iy] += 2.0 * f22 * c * c * big_a * big_a / speed
            c_mat[iy, ip] += 2.0 * f23 * c * c * big_a / speed
            c_mat[ip, ip] += 2.0 * f11 * e * e / speed
            p = w.inertia[1] * speed / r0
            if self.gyroscopic:
                c_mat[iy, ip] += -a_r * p
                c_mat[ip, iy] += a_r * p
            if gain:
                # Q_y += -gain * M0, M0 = roll moment on the wheelset without the load
                # transfer: mean tread normals, first-order creep, suspension, gyroscopic
                irho = self._i_rho + w.wheelset
                dm_dq = np.zeros(n)
                dm_dv = np.zeros(n)
                dm_dq[iy] += -2.0 * n_tread * (c + s * lam)
                dm_dq[ip] += 2.0 * f22 * c * arm
                dm_dv[iy] += -2.0 * f22 * c * big_a * arm / speed
                dm_dv[ip] += -2.0 * f23 * c * arm / speed
                dm_dq += -kz[irho, :n]
                dm_dv += -dz[irho, :n]
                if self.gyroscopic:
                    dm_dv[ip] += p
                k_mat[iy, :] += gain * dm_dq
                c_mat[iy, :] += gain * dm_dv
            gains.append(gain)
        return c_mat, k_mat, gains

    def linear_matrices(self, *, curvature: float = 0.0, cant: float = 0.0,
                        speed: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Mass, damping and stiffness matrices of the linearised equations
        ``M q'' + C q' + K q = f`` about the centred position, flanges open, no saturation
        [D 6, eq. (L)].

        Parameters
        ----------
        curvature : float
            Track curvature [1/m]; it changes the matrices only through the normal specific
            force ``g cos(phi_c) + V^2/R sin(phi_c)`` (static loads, creep coefficients).
        cant : float
            Cant [m] (right rail minus left rail).
        speed : float, optional
            Running speed [m/s]; default the model's.

        Returns
        -------
        M, C, K : numpy.ndarray
            ``n x n`` [kg | kg m^2], [N s/m | ...], [N/m | ...] in the order of :attr:`dof_names`.
        """
        v = self.speed if speed is None else float(speed)
        if self.linearisation == "tangent":
            return self._tangent_matrices(curvature, cant, v)
        phi_c = math.asin(cant / self.two_s)
        _, normal_sf = self._specific_forces(curvature, phi_c, v)
        kz, dz = self._suspension_matrices(normal_sf)
        knl, dnl = self._nonlinear_linearisation()
        n = self.n
        k_mat = (kz + knl)[:n, :n].copy()
        c_mat = (dz + dnl)[:n, :n].copy()
        cc, kc, _ = self._contact_linear(v, normal_sf, kz + knl, dz + dnl)
        return self.mass_matrix(), c_mat + cc, k_mat + kc

    def _tangent_matrices(self, curvature: float, cant: float, speed: float):
        """``-dQ/dq`` and ``-dQ/dq'`` of the nonlinear generalised forces at the centred state
        by central differences [D 5.7]."""
        state = self._state_geometry(_Geometry.uniform(curvature, cant, self.two_s), 0.0, speed)
        n = self.n
        zeros = np.zeros(n)
        d_omega = np.zeros(self.n_wheelsets)
        k_mat = np.zeros((n, n))
        c_mat = np.zeros((n, n))
        for j in range(n):
            hq = 1.0e-6
            dq = np.zeros(n)
            dq[j] = hq
            fp, _ = self._forces(dq, zeros, d_omega, state, speed)
            fm, _ = self._forces(-dq, zeros, d_omega, state, speed)
            k_mat[:, j] = -(fp - fm) / (2.0 * hq)
            hv = 1.0e-5
            dv = np.zeros(n)
            dv[j] = hv
            fp, _ = self._forces(zeros, dv, d_omega, state, speed)
            fm, _ = self._forces(zeros, -dv, d_omega, state, speed)
            c_mat[:, j] = -(fp - fm) / (2.0 * hv)
        return self.mass_matrix(), c_mat, k_mat

    def linear_curving_load(self, *, curvature: float, cant: float,
                            speed: float | None = None) -> np.ndarray:
        """Right-hand side ``f`` [N | N m] of the linear equations on a uniform curve (flanges
        open): gravity and centrifugal force, the versine and relative yaw of the track frames
        in the springs, the ``e/R`` longitudinal and ``1/R`` spin creepages and the precession of
        the spinning wheelsets [D 6]. ``K^-1 f`` is the linear (flange-free) steady curving."""
        v = self.speed if speed is None else float(speed)
        phi_c = math.asin(cant / self.two_s)
        lat_sf, normal_sf = self._specific_forces(curvature, phi_c, v)
        kz, _ = self._suspension_matrices(normal_sf)
        kz = kz + self._nonlinear_linearisation()[0]
        geo = _Geometry.uniform(curvature, cant, self.two_s)
        zg = np.zeros(self.nz)
        for ip, (ib, x) in enumerate(self.pairs):
            zg[self._i_geo + 3 * ip: self._i_geo + 3 * ip + 3] = geo.relative(
                self.bodies[ib].x, x)
        f = -(kz[:self.n] @ zg)
        for b in self.bodies:
            f[b.dof["y"]] += b.mass * lat_sf
        c = math.cos(self.tread_angle)
        _, _, (f11, f22, f23), _ = self._tread_static(normal_sf)
        _, _, gains = self._contact_linear(v, normal_sf, kz, np.zeros_like(kz))
        big_a = (1.0 + self.r0 * self.conicity / self.e + self.conicity ** 2) \
            if self.wheelset_roll else 1.0
        arm = math.sin(self.tread_angle) * self.e + c * self.r0
        for w, gain in zip(self.wheelsets, gains):
            f[w.dof["yaw"]] += -2.0 * f11 * self.e ** 2 * curvature
            f[w.dof["y"]] += -2.0 * f23 * c * c * big_a * curvature
            m0 = -2.0 * f23 * c * curvature * arm - kz[self._i_rho + w.wheelset] @ zg
            if self.gyroscopic:
                precession = self.roll_per_lateral * w.inertia[1] * v / self.r0 * v * curvature
                f[w.dof["y"]] += precession
                m0 += w.inertia[1] * v / self.r0 * v * curvature
            f[w.dof["y"]] += -gain * m0
        return f

    def eigen(self, *, curvature: float = 0.0, cant: float = 0.0,
              speed: float | None = None) -> list[Mode]:
        """Eigenvalues of the first-order form ``x' = A x``, ``x = [q, q']``,
        ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` of :meth:`linear_matrices` [D 6].

        Parameters
        ----------
        curvature, cant, speed
            As for :meth:`linear_matrices`.

        Returns
        -------
        list of Mode
            One entry per conjugate pair and per real eigenvalue, sorted by damped frequency
            [Hz] (real eigenvalues, frequency 0, first), then by ``|s|``.
        """
        m, c, k = self.linear_matrices(curvature=curvature, cant=cant, speed=speed)
        n = self.n
        mdiag = np.diag(m)
        a = np.zeros((2 * n, 2 * n))
        a[:n, n:] = np.eye(n)
        a[n:, :n] = -k / mdiag[:, None]
        a[n:, n:] = -c / mdiag[:, None]
        vals, vecs = linalg.eig(a)
        modes = []
        for i, s in enumerate(vals):
            if s.imag < -1e-9 * max(1.0, abs(s)):
                continue
            mag = abs(s)
            vec = vecs[:n, i]
            energy = mdiag * np.abs(vec) ** 2
            j = int(np.argmax(energy))
            if abs(vec[j]) > 0.0:
                vec = vec / vec[j]
            zeta = -s.real / mag if mag > 0.0 else 0.0
            modes.append(Mode(complex(s), abs(s.imag) / (2.0 * math.pi), mag / (2.0 * math.pi),
                              float(zeta), vec, self.dof_names[j],
                              energy / energy.sum() if energy.sum() > 0 else energy))
        modes.sort(key=lambda md: (round(md.frequency_hz, 12), md.natural_frequency_hz))
        return modes

    def relative_coordinate_transform(self) -> np.ndarray:
        """Matrix T with ``q_absolute = T q_relative`` for seed 000's relative coordinates
        (eq. 6, Table 2): body (eta, theta, phi) absolute; each frame's lateral, roll, yaw
        relative to the body point above its centre of mass; each wheelset's lateral and yaw
        relative to its frame (point at axle height above the wheelset) [D 7].

        ``T.T @ M @ T`` is the mass matrix of seed eq. (6)/(11) (plus the wheelset roll inertia
        of [D 2.2]).
        """
        t = np.eye(self.n)
        if self.layout_kind == "single_wheelset":
            return t
        body = self.bodies[0]
        for b in self.bodies[1:]:
            if b.kind == "frame":
                t[b.dof["y"], body.dof["y"]] = 1.0
                t[b.dof["y"], body.dof["yaw"]] = b.x
                t[b.dof["y"], body.dof["roll"]] = -(b.h - body.h)
                t[b.dof["roll"], body.dof["roll"]] = 1.0
                t[b.dof["yaw"], body.dof["yaw"]] = 1.0
        for w, ib in zip(self.wheelsets, self.wheelset_bogie):
            f = self.bodies[ib]
            # wheelset absolute = frame absolute (through its own relative coordinates) + own
            t[w.dof["y"], :] += t[f.dof["y"], :] + (w.x - f.x) * t[f.dof["yaw"], :] \
                - (w.h - f.h) * t[f.dof["roll"], :]
            t[w.dof["yaw"], :] += t[f.dof["yaw"], :]
        return t

    # -------------------------------------------------------------------------- contact
    def _wheelset_contact(self, y: float, psi: float, ydot: float, psidot: float,
                          d_omega: float, curvature: float, axle_load_normal: float,
                          irr: tuple, irr_rate: tuple, roll_moment: float, speed: float,
                          details: bool = False):
        """Rail forces on one wheelset and their generalised forces [D 5.5].

        Parameters
        ----------
        y, psi, ydot, psidot : float
            Lateral displacement [m] and yaw [rad] relative to the track frame, and rates.
        d_omega : float
            Spin speed minus ``V / r0`` [rad/s].
        curvature : float
            Track curvature at the wheelset [1/m].
        axle_load_normal : float
            Load of the axle normal to the track plane [N] (wheelset included).
        irr, irr_rate : tuple of 2 float
            Lateral rail irregularities (left, right) [m] and their rates ``V dy/ds`` [m/s].
        roll_moment : float
            Roll moment on the wheelset from everything but the rails [N m] (suspension and the
            gyroscopic ``I_y Omega (V/R + psi')``); it sets the load transfer between the
            wheels (the reaction of the roll constraint).

        Returns
        -------
        q_y, q_psi : float
            Generalised forces of the rail forces on the wheelset's lateral [N] and yaw
            [N m] coordinates.
        axle_torque : float
            Moment of the rail forces about the axle [N m] (spin equation).
        info : dict, only with ``details=True``
        """
        lam, e, r0 = self.conicity, self.e, self.r0
        a_r = self.roll_per_lateral
        roll_on = self.wheelset_roll
        c, s = math.cos(self.tread_angle), math.sin(self.tread_angle)
        cg, sg = math.cos(self.flange_angle), math.sin(self.flange_angle)
        v = speed
        y_l, y_r = y - irr[0], y - irr[1]
        yd_l, yd_r = ydot - irr_rate[0], ydot - irr_rate[1]
        y_mean = 0.5 * (y_l + y_r)
        phi_g = a_r * y_mean                     # geometric roll (normals)
        phi = phi_g if roll_on else 0.0
        phidot = a_r * 0.5 * (yd_l + yd_r) if roll_on else 0.0
        cp, sp = math.cos(psi), math.sin(psi)
        cf, sf = math.cos(phi), math.sin(phi)
        axle = (-sp * cf, cp * cf, sf)
        up = (sp * sf, -cp * sf, cf)
        fwd = (cp, sp, 0.0)
        omega_spin = v / r0 + d_omega
        wz = v * curvature + psidot
        omega = (omega_spin * axle[0] + phidot * fwd[0], omega_spin * axle[1] + phidot * fwd[1],
                 omega_spin * axle[2] + wz)
        vc = (v * (1.0 - curvature * y), ydot, 0.0)
        mu = self.friction_coefficient
        f11r, f22r, f23r = self._f_ref
        nref = self.reference_wheel_load
        sat = self.saturation
        spin_on = self.spin_creep

        def creep(rho, normal, load):
            """Creep force vector [N] at a contact point ``rho`` with unit ``normal``."""
            if load <= 0.0:
                return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0, 0.0)
            lat = _cross(normal, fwd)
            wv = _cross(omega, rho)
            wv = (vc[0] + wv[0], vc[1] + wv[1], vc[2] + wv[2])
            xi_x = _dot(wv, fwd) / v
            xi_y = _dot(wv, lat) / v
            spin = _dot(omega, normal) / v if spin_on else 0.0
            ratio = load / nref
            area = ratio ** (2.0 / 3.0)
            fx, fy = linear_creep_forces(xi_x, xi_y, spin, f11r * area, f22r * area,
                                         f23r * ratio)
            if sat:
                fx, fy = shen_hedrick_elkins(fx, fy, mu * load)
            return ((fx * fwd[0] + fy * lat[0], fx * fwd[1] + fy * lat[1],
                     fx * fwd[2] + fy * lat[2]), (xi_x, xi_y, spin, fx, fy))

        wheels = []
        for side, y_k, yd_k in ((1.0, y_l, yd_l), (-1.0, y_r, yd_r)):
            xi = side * e - y_k
            r = r0 + side * lam * y_k
            rho = (xi * axle[0] - r * up[0], xi * axle[1] - r * up[1], xi * axle[2] - r * up[2])
            normal = (c * up[0] - side * s * axle[0], c * up[1] - side * s * axle[1],
                      c * up[2] - side * s * axle[2])
            # flange: push-out of an elastic rail, seed eq. (9)-(10)
            push = side * y_k - self.flange_clearance
            flange = None
            if push > 0.0:
                p_lat = self.rail_lateral_stiffness * push + self.rail_lateral_damping * side * yd_k
                if p_lat > 0.0:
                    xi_f = xi - side * self.head_half_width
                    r_f = r + 0.5 * self.flange_height
                    rho_f = (xi_f * axle[0] - r_f * up[0], xi_f * axle[1] - r_f * up[1],
                             xi_f * axle[2] - r_f * up[2])
                    n_f = (cg * up[0] - side * sg * axle[0], cg * up[1] - side * sg * axle[1],
                           cg * up[2] - side * sg * axle[2])
                    nf = p_lat / sg
                    fcr, fdet = creep(rho_f, n_f, nf)
                    ftot = (fcr[0] + nf * n_f[0], fcr[1] + nf * n_f[1], fcr[2] + nf * n_f[2])
                    flange = (rho_f, ftot, p_lat, push, fdet)
            wheels.append([side, rho, normal, flange, r])

        # tread loads: vertical balance and roll balance (reaction of the roll constraint)
        def tread_forces(loads):
            out = []
            for (side, rho, normal, flange, r), load in zip(wheels, loads):
                out.append(creep(rho, normal, load))
            return out

        n_bar = 0.5 * axle_load_normal / c
        loads = (n_bar, n_bar)
        creeps = tread_forces(loads)
        for _ in range(2):
            fz = 0.0
            mx = 0.0
            for (side, rho, normal, flange, r), (fcr, _) in zip(wheels, creeps):
                fz += fcr[2]
                mx += rho[1] * fcr[2] - rho[2] * fcr[1]
                if flange is not None:
                    rho_f, ftot = flange[0], flange[1]
                    fz += ftot[2]
                    mx += rho_f[1] * ftot[2] - rho_f[2] * ftot[1]
            n_bar = max(0.5 * (axle_load_normal - fz) / (c * math.cos(phi_g)), 0.0)
            for side, rho, normal, flange, r in wheels:
                mx += n_bar * (rho[1] * normal[2] - rho[2] * normal[1])
            # load transfer with the lever arm e cos(delta) consistent with phi = lambda y / e
            delta = -(mx + roll_moment) / (2.0 * e * c)
            loads = (max(n_bar + delta, 0.0), max(n_bar - delta, 0.0))
            creeps = tread_forces(loads)

        # generalised forces: creep and flange forces with the actual loads, tread normals with
        # the mean load (the load transfer is the workless reaction of the roll constraint)
        fy = mx = mz = 0.0
        torque = 0.0
        q_normal_y = 0.0
        info = {} if details else None
        for (side, rho, normal, flange, r), (fcr, cdet), load in zip(wheels, creeps, loads):
            fy += fcr[1]
            m = _cross(rho, fcr)
            mx += m[0]
            mz += m[2]
            torque += _dot(m, axle)
            if self.gravitational_stiffness:
                # tread normal at the mean load on the geometric (rolled) axle
                if roll_on:
                    rho_g, n_g = rho, normal
                else:
                    cfg, sfg = math.cos(phi_g), math.sin(phi_g)
                    axle_g = (-sp * cfg, cp * cfg, sfg)
                    up_g = (sp * sfg, -cp * sfg, cfg)
                    xi = side * e - (y_l if side > 0 else y_r)
                    rho_g = tuple(xi * axle_g[i] - r * up_g[i] for i in range(3))
                    n_g = tuple(c * up_g[i] - side * s * axle_g[i] for i in range(3))
                q_normal_y += n_bar * (n_g[1] + a_r * (rho_g[1] * n_g[2] - rho_g[2] * n_g[1]))
            if flange is not None:
                rho_f, ftot = flange[0], flange[1]
                fy += ftot[1]
                mf = _cross(rho_f, ftot)
                mx += mf[0]
                mz += mf[2]
                torque += _dot(mf, axle)
            if details:
                wheel = [fcr[i] + load * normal[i] for i in range(3)]
                if flange is not None:
                    wheel = [wheel[i] + flange[1][i] for i in range(3)]
                name = "left" if side > 0 else "right"
                info[name] = {
                    "Y": wheel[1], "Q": wheel[2], "normal_force": load,
                    "flange_force": flange[2] if flange is not None else 0.0,
                    "rail_deflection": flange[3] if flange is not None else 0.0,
                    "longitudinal_creepage": cdet[0], "lateral_creepage": cdet[1],
                    "spin_creepage": cdet[2], "creep_force_longitudinal": cdet[3],
                    "creep_force_lateral": cdet[4],
                    "flange_creep_force_longitudinal": flange[4][3] if flange else 0.0,
                    "flange_creep_force_lateral": flange[4][4] if flange else 0.0,
                }
        a_eff = a_r if roll_on else 0.0
        q_y = fy + a_eff * mx + q_normal_y
        q_psi = mz
        if details:
            info["q_y"] = q_y
            info["q_yaw"] = q_psi
            # lateral force of the rails consistent with the constraint [D 5.6]
            info["lateral_rail_force"] = q_y + a_eff * roll_moment
            info["roll"] = phi
            return q_y, q_psi, torque, info
        return q_y, q_psi, torque

    # -------------------------------------------------------------------------- nonlinear force
    def _state_geometry(self, geo: _Geometry, s_body: float, speed: float):
        """Geometric part of z and dz/dt, curvature, cant angle and transport rates per body."""
        zg = np.zeros(self.nz)
        zgd = np.zeros(self.nz)
        for ip, (ib, x) in enumerate(self.pairs):
            sa = s_body + self.bodies[ib].x
            sb = s_body + x
            i = self._i_geo + 3 * ip
            zg[i:i + 3] = geo.relative(sa, sb)
            zgd[i:i + 3] = geo.relative_rate(sa, sb, speed)
        kappa = np.array([geo.curvature(s_body + b.x) for b in self.bodies])
        roll = np.array([geo.track_roll(s_body + b.x) for b in self.bodies])
        roll_rate = np.array([speed * geo.roll_gradient(s_body + b.x) for b in self.bodies])
        irr = []
        irr_rate = []
        for w in self.wheelsets:
            il, ir = geo.irregularity(s_body + w.x)
            gl, gr = geo.irregularity_gradient(s_body + w.x)
            irr.append((il, ir))
            irr_rate.append((speed * gl, speed * gr))
            zg[self._i_irr + w.wheelset] = 0.5 * (il + ir)
            zgd[self._i_irr + w.wheelset] = 0.5 * speed * (gl + gr)
        return zg, zgd, kappa, roll, roll_rate, irr, irr_rate

    def _transport(self, kappa, roll_rate, speed) -> np.ndarray:
        """Quasi-velocity offsets tau with ``w = q' + tau`` [D 8]: ``-h p`` for lateral, ``p``
        for roll and ``V kappa`` for yaw (p: roll rate of the track frame at the station)."""
        tau = np.zeros(self.n)
        for i, b in enumerate(self.bodies):
            tau[b.dof["y"]] = -b.h * roll_rate[i]
            tau[b.dof["yaw"]] = speed * kappa[i]
            if "roll" in b.dof:
                tau[b.dof["roll"]] = roll_rate[i]
        return tau

    def _forces(self, q, qdot, d_omega, geo_state, speed, details=False):
        """Generalised forces (all but inertia) and axle torques [D 8]."""
        zg, zgd, kappa, roll, roll_rate, irr, irr_rate = geo_state
        n = self.n
        z = zg.copy()
        z[:n] = q
        zd = zgd.copy()
        zd[:n] = qdot
        # normal specific force per body (static loads of the geometric stiffness: evaluated
        # with the car body's values)
        lat_sf = np.empty(len(self.bodies))
        nrm_sf = np.empty(len(self.bodies))
        for i in range(len(self.bodies)):
            lat_sf[i], nrm_sf[i] = self._specific_forces(kappa[i], -roll[i], speed)
        kz, dz = self._suspension_matrices(nrm_sf[0])
        qz = -(kz @ z) - (dz @ zd) + self._nonlinear_suspension(z, zd)
        out = qz[:n].copy()
        for i, b in enumerate(self.bodies):
            out[b.dof["y"]] += b.mass * lat_sf[i]
        a_r = self.roll_per_lateral
        torques = np.zeros(self.n_wheelsets)
        infos = []
        for w in self.wheelsets:
            iw = self.bodies.index(w)
            iy, ip = w.dof["y"], w.dof["yaw"]
            roll_moment = qz[self._i_rho + w.wheelset]
            wz = speed * kappa[iw] + qdot[ip]
            if self.gyroscopic:
                p = w.inertia[1] * speed / self.r0
                roll_moment += p * wz
                out[iy] += a_r * p * wz
                phidot = a_r * (qdot[iy] - 0.5 * (irr_rate[w.wheelset][0]
                                                  + irr_rate[w.wheelset][1]))
                out[ip] += -p * phidot
            axle_load = self.total_mass / self.n_wheelsets * nrm_sf[iw]
            res = self._wheelset_contact(q[iy], q[ip], qdot[iy], qdot[ip], d_omega[w.wheelset],
                                         kappa[iw], axle_load, irr[w.wheelset],
                                         irr_rate[w.wheelset], roll_moment, speed,
                                         details=details)
            out[iy] += res[0]
            out[ip] += res[1]
            torques[w.wheelset] = res[2]
            if details:
                infos.append(res[3])
        if details:
            return out, torques, infos
        return out, torques

    # -------------------------------------------------------------------------- steady curving
    def equilibrium_curving(self, curvature: float, cant: float, *,
                            speed: float | None = None, initial_guess=None) -> dict:
        """Quasi-static steady curving on a uniform curve with the nonlinear contact laws
        (flange push-out, saturation) [D 9].

        Solves ``Q(q, q' = 0) = 0`` together with the spin balance (moment of the rail forces
        about each axle = 0, the spin speed perturbation as unknown) with
        :func:`scipy.optimize.root`; if the direct solve fails, by continuation in the
        curvature.

        Parameters
        ----------
        curvature : float
            [1/m], positive for a left curve.
        cant : float
            [m], positive when the right rail is higher.
        speed : float, optional
            [m/s]; default the model's.
        initial_guess : array_like, optional
            ``n`` displacements and ``n_wheelsets`` spin perturbations to start from; default
            the linear flange-free solution, wheelsets clipped to the flange clearance.

        Returns
        -------
        dict
            ``q`` (dict DOF name -> value [m | rad]), ``wheelsets`` (per wheelset: ``y``,
            ``yaw`` (angle of attack relative to the local tangent), ``spin_perturbation``,
            ``lateral_rail_force``, and per wheel ``left``/``right`` the forces of
            :meth:`_wheelset_contact`), ``sum_lateral_rail_force`` [N],
            ``uncompensated_acceleration`` [m/s^2] (V^2/R cos - g sin), ``total_mass``,
            ``residual`` (max |Q| [N]), ``success``.
        """
        v = self.speed if speed is None else float(speed)
        geo = _Geometry.uniform(curvature, cant, self.two_s)
        n, nw = self.n, self.n_wheelsets
        zeros = np.zeros(n)

        def solve_at(kappa, x0):
            g = _Geometry.uniform(kappa, cant * kappa / curvature if curvature else cant,
                                  self.two_s)
            state = self._state_geometry(g, 0.0, v)
            scale = np.ones(n + nw)
            scale[:n] = 1.0e-3
            scale[n:] = 1.0e-2

            def residual(x):
                xs = x * scale
                f, t = self._forces(xs[:n], zeros, xs[n:], state, v)
                return np.concatenate([f, t]) / 1.0e3

            sol = optimize.root(residual, x0 / scale, method="hybr", options={"xtol": 1e-12})
            if not sol.success or np.max(np.abs(sol.fun)) > 1e-6:
                sol2 = optimize.root(residual, sol.x, method="lm", options={"xtol": 1e-14,
                                                                            "ftol": 1e-14})
                if np.max(np.abs(sol2.fun)) < np.max(np.abs(sol.fun)):
                    sol = sol2
            return sol.x * scale, float(np.max(np.abs(sol.fun)) * 1.0e3)

        if initial_guess is None:
            _, _, k_lin = self.linear_matrices(curvature=curvature, cant=cant, speed=v)
            f_lin = self.linear_curving_load(curvature=curvature, cant=cant, speed=v)
            q0 = np.linalg.solve(k_lin, f_lin)
            lim = self.flange_clearance + 0.003
            for w in self.wheelsets:
                q0[w.dof["y"]] = float(np.clip(q0[w.dof["y"]], -lim, lim))
            x0 = np.concatenate([q0, np.zeros(nw)])
        else:
            x0 = np.asarray(initial_guess, dtype=float)
        x, res = solve_at(curvature, x0)
        if res > 1.0 and curvature != 0.0:       # continuation in curvature
            x = np.zeros(n + nw)
            for frac in np.linspace(0.1, 1.0, 10):
                x, res = solve_at(curvature * frac, x)
        state = self._state_geometry(geo, 0.0, v)
        f, torques, infos = self._forces(x[:n], zeros, x[n:], state, v, details=True)
        phi_c = math.asin(cant / self.two_s)
        a_unc = v * v * curvature * math.cos(phi_c) - GRAVITY * math.sin(phi_c)
        wheelsets = []
        for w, info in zip(self.wheelsets, infos):
            wheelsets.append({"name": w.name, "y": float(x[w.dof["y"]]),
                              "yaw": float(x[w.dof["yaw"]]),
                              "spin_perturbation": float(x[n + w.wheelset]),
                              "lateral_rail_force": info["lateral_rail_force"],
                              "left": info["left"], "right": info["right"]})
        return {
            "q": {name: float(val) for name, val in zip(self.dof_names, x[:n])},
            "wheelsets": wheelsets,
            "sum_lateral_rail_force": float(sum(wd["lateral_rail_force"] for wd in wheelsets)),
            "uncompensated_acceleration": a_unc,
            "total_mass": self.total_mass,
            "residual": float(max(np.max(np.abs(f)), np.max(np.abs(torques)))),
            "success": bool(max(np.max(np.abs(f)), np.max(np.abs(torques))) < 1.0),
        }

    # -------------------------------------------------------------------------- simulation
    def _geometry_from(self, alignment=None, track_geometry_fn=None) -> _Geometry:
        if track_geometry_fn is not None:
            def kappa(s):
                return float(track_geometry_fn(s)["curvature"])

            def roll(s):
                return -math.asin(float(track_geometry_fn(s).get("cant", 0.0)) / self.two_s)

            def irr(s):
                d = track_geometry_fn(s)
                return (float(d.get("left_lateral_irregularity", 0.0)),
                        float(d.get("right_lateral_irregularity", 0.0)))

            return _Geometry(kappa, roll, None, irr)
        from track import Alignment, RailIrregularities
        if alignment is None:
            alignment = Alignment(self.track["alignment"], self.track["rail_centre_distance"])
        items = self.track.get("irregularities") or []
        irr_fn = None
        if items:
            rails = RailIrregularities(items)

            def irr_fn(s):
                ll, _, lr, _ = rails.at(s)
                return ll, lr

        return _Geometry(alignment.curvature, alignment.track_roll, alignment.heading, irr_fn)

    def simulate(self, duration: float, *, alignment=None,
                 track_geometry_fn: Callable[[float], Mapping[str, float]] | None = None,
                 initial_state: Mapping[str, float] | Sequence[float] | None = None,
                 start_station: float = 0.0, t_eval: Sequence[float] | None = None,
                 method: str = "Radau", rtol: float = 1.0e-6, atol: float = 1.0e-9,
                 max_step: float = 0.01, full_output: bool = False):
        """Nonlinear time integration with :func:`scipy.integrate.solve_ivp` [D 8].

        Parameters
        ----------
        duration : float
            Simulated time [s].
        alignment : track.Alignment, optional
            Track geometry; default the track set's alignment and irregularities.
        track_geometry_fn : callable, optional
            Instead of an alignment: ``s -> {"curvature": [1/m], "cant": [m],
            "left_lateral_irregularity": [m], "right_lateral_irregularity": [m]}``.
        initial_state : mapping or sequence, optional
            ``{dof name: value}`` of initial displacements [m | rad] (velocities relative to
            the track zero), or an array of ``n`` displacements or ``2 n`` displacements and
            rates.
        start_station : float
            Station of the car-body centre (the single wheelset) at t = 0 [m].
        t_eval : sequence of float, optional
            Output times [s]; default every 0.01 s.
        method, rtol, atol, max_step
            Passed to :func:`scipy.integrate.solve_ivp` (implicit ``Radau`` by default: creep
            and the spin equations are stiff).
        full_output : bool
            Also return a dict with the solver result, spin perturbations and stations.

        Returns
        -------
        t : numpy.ndarray
            Times [s].
        q : numpy.ndarray
            ``(len(t), n)`` displacements in the order of :attr:`dof_names` [m | rad].
        """
        v = self.speed
        geo = self._geometry_from(alignment, track_geometry_fn)
        n, nw = self.n, self.n_wheelsets
        mdiag = self._mass_diagonal()
        spin_inertia = np.array([w.inertia[1] for w in self.wheelsets])
        q0 = np.zeros(n)
        qd0 = np.zeros(n)
        if initial_state is not None:
            if isinstance(initial_state, Mapping):
                for key, val in initial_state.items():
                    q0[self.dof_names.index(key)] = float(val)
            else:
                arr = np.asarray(initial_state, dtype=float)
                q0[:] = arr[:n]
                if arr.size == 2 * n:
                    qd0[:] = arr[n:]
        st0 = self._state_geometry(geo, start_station, v)
        x0 = np.concatenate([q0, qd0 + self._transport(st0[2], st0[4], v), np.zeros(nw)])

        def rhs(t, x):
            s = start_station + v * t
            state = self._state_geometry(geo, s, v)
            q = x[:n]
            qdot = x[n:2 * n] - self._transport(state[2], state[4], v)
            d_omega = x[2 * n:]
            f, torques = self._forces(q, qdot, d_omega, state, v)
            return np.concatenate([qdot, f / mdiag, torques / spin_inertia])

        if t_eval is None:
            t_eval = np.linspace(0.0, duration, int(round(duration / 0.01)) + 1)
        with warnings.catch_warnings():
            # Radau's two-step size predictor divides by the step before's values; when one
            # is zero numpy warns, the multiplier becomes inf and its min(1, .) gives the
            # one-step predictor: scipy's arithmetic, not the model's (whose warnings still
            # show)
            warnings.filterwarnings("ignore", "divide by zero", RuntimeWarning,
                                    module=r"scipy\.integrate\._ivp\.radau")
            sol = integrate.solve_ivp(rhs, (0.0, duration), x0, method=method, t_eval=t_eval,
                                      rtol=rtol, atol=atol, max_step=max_step)
        q = sol.y[:n].T
        if full_output:
            return sol.t, q, {"solver": sol, "spin_perturbation": sol.y[2 * n:].T,
                              "station": start_station + v * sol.t}
        return sol.t, q


# ============================================================================== functions
def _min_damping(vehicle, track, speed, options) -> float:
    modes = LagrangeModel(vehicle, track, speed=speed, **options).eigen()
    return min(md.damping_ratio for md in modes if md.natural_frequency_hz > 1e-6)


def linear_critical_speed(vehicle: dict, track: dict, *, speeds: Sequence[float],
                          tolerance: float = 1.0e-3, **options) -> float:
    """Lowest speed [m/s] at which the damping ratio of the least damped mode of the linear
    model crosses zero (scan over ``speeds``, then bisection) [D 6].

    Parameters
    ----------
    vehicle, track : dict
        Resolved parameter sets.
    speeds : sequence of float
        Increasing scan speeds [m/s]; the first must be stable.
    tolerance : float
        Bisection tolerance [m/s].
    **options
        Keyword options of :class:`LagrangeModel` (``spin_creep``, ...).

    Returns
    -------
    float
        Critical speed [m/s]; ``math.inf`` if every scanned speed is stable, ``nan`` if the
        first one is already unstable.
    """
    speeds = [float(v) for v in speeds]
    prev_v = None
    for v in speeds:
        z = _min_damping(vehicle, track, v, options)
        if z < 0.0:
            if prev_v is None:
                return math.nan
            lo, hi = prev_v, v
            while hi - lo > tolerance:
                mid = 0.5 * (lo + hi)
                if _min_damping(vehicle, track, mid, options) < 0.0:
                    hi = mid
                else:
                    lo = mid
            return 0.5 * (lo + hi)
        prev_v = v
    return math.inf


def classical_wheelset_critical_speed(*, mass: float, yaw_inertia: float,
                                      lateral_stiffness: float, yaw_stiffness: float,
                                      f11: float, f22: float, conicity: float,
                                      rolling_radius: float, contact_half_distance: float,
                                      lateral_kinematic_factor: float = 1.0) -> float:
    """Closed-form linear critical speed of a wheelset with lateral and yaw springs [D 10].

    The classical wheelset (Wickens 1965; Knothe & Boehm 1999; Iwnicki 2006, ch. "Stability"),
    spin creep, gravitational stiffness and gyroscopic terms neglected::

        m y'' + (2 f22 A^2 / V) y' - 2 f22 A psi + k_y y = 0
        I psi'' + (2 f11 e^2 / V) psi' + (2 f11 e lambda / r0) y + k_psi psi = 0

    (``A = 1`` classically; ``A = 1 + r0 lambda / e + lambda^2`` with the roll kinematics of
    [D 5.1]). With ``s`` the eigenvalue the characteristic polynomial is
    ``a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0`` with ``a4 = m I``, ``a3 = A3 / V``,
    ``a2 = B + C / V^2``, ``a1 = A1 / V``, ``a0 = k_y k_psi + 4 f11 f22 A e lambda / r0`` where
    ``A3 = 2 f11 e^2 m + 2 f22 A^2 I``, ``A1 = 2 f22 A^2 k_psi + 2 f11 e^2 k_y``,
    ``B = m k_psi + I k_y`` and ``C = 4 f11 f22 A^2 e^2``. The Hurwitz determinant
    ``a1 a2 a3 - a0 a3^2 - a4 a1^2`` vanishes (Hopf bifurcation) at

        V_crit^2 = A1 A3 C / (m I A1^2 + a0 A3^2 - A1 A3 B).

    Parameters
    ----------
    mass : float
        Wheelset mass m [kg] (with roll kinematics: ``m + (lambda/e)^2 I_x``).
    yaw_inertia : float
        Yaw moment of inertia I [kg m^2].
    lateral_stiffness, yaw_stiffness : float
        k_y [N/m] and k_psi [N m/rad] to the (moving) frame.
    f11, f22 : float
        Longitudinal and lateral creep coefficients per wheel [N] (times cos^2 of the tread
        angle for the lateral one, if the model tilts the contact planes).
    conicity, rolling_radius, contact_half_distance : float
        lambda [-], r0 [m], e [m].
    lateral_kinematic_factor : float
        A [-], see above.

    Returns
    -------
    float
        V_crit [m/s]; ``0`` if unstable at every speed (free wheelset), ``inf`` if stable at
        every speed.
    """
    m, inertia = float(mass), float(yaw_inertia)
    ky, kpsi = float(lateral_stiffness), float(yaw_stiffness)
    e, lam, r0 = float(contact_half_distance), float(conicity), float(rolling_radius)
    a = float(lateral_kinematic_factor)
    c1 = 2.0 * f22 * a * a
    c2 = 2.0 * f22 * a
    c3 = 2.0 * f11 * e * e
    c4 = 2.0 * f11 * e * lam / r0
    a3 = m * c3 + inertia * c1
    a1 = c1 * kpsi + c3 * ky
    b = m * kpsi + inertia * ky
    cc = c1 * c3
    a0 = ky * kpsi + c2 * c4
    numerator = a1 * a3 * cc
    denominator = m * inertia * a1 * a1 + a0 * a3 * a3 - a1 * a3 * b
    if numerator <= 0.0:
        return 0.0
    if denominator <= 0.0:
        return math.inf
    return math.sqrt(numerator / denominator)
