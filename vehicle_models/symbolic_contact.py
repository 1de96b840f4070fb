"""Symbolic (C++) wheel-rail contact connectors: the law of :mod:`contact.wheelset`, recorded.

The contact connector of a wheelset (``VehicleModel._contact_function``) can be a Python
function calling :func:`contact.wheelset.wheelset_rail_forces` (``SolverSettings(
contact_functions="python")``), or the same formulation recorded once with Exudyn's symbolic
module and then evaluated in C++ (``"symbolic"``): :func:`contact.wheelset.rail_forces_in_basis`
runs on :data:`ESYM_OPS` instead of plain floats, so there is one contact law, with two
backends. The post-processing always evaluates the plain-float law on the recorded states.

What a symbolic function cannot do is evaluated in the PreStep function instead
(:meth:`SymbolicContacts.update`, once per time step, for each wheelset) and fed in through
named symbolic values:

- the track under the wheelset: the station of its position predicted at the end of the step
  (``p + h v``, projected on the alignment), the track frame there (origin, tangent, lateral,
  normal, the horizontal normal), curvature, cant and the rate of the track's roll, the rail
  irregularities and their slopes ``d/ds``. Inside the function the frame is carried to the
  wheelset's actual position along the track (a local circle, to second order): with ``xi``
  the distance along the tangent from that origin, the lateral offset is
  ``y - kappa xi^2 cos(phi) / 2``, the height ``z + kappa xi^2 sin(phi) / 2``, the tangent
  turns by ``kappa xi`` about the vertical, the track plane rolls by ``roll' xi`` about the
  tangent (transitions), and each irregularity is ``value + slope xi``;
- the wheelset's own axes (:func:`contact.wheelset.wheelset_basis`, a normalisation) at the
  joint angles ``alpha, beta`` of the start of the step, with their derivatives with respect to
  those angles (and of ``axle . normal``, ``up . normal`` along the track; central differences
  of the same function): inside, they are their first-order Taylor expansion.

The neglected terms are of second order in the change of the wheelset's roll/yaw within one
step (about 1e-4 rad) and in its distance from the predicted point (micrometres); the
projections of the velocities on the wheelset axes ignore the track normal's turn along
``xi``. Measured differences to the Python law are stated in the README (section Speed) and
bounded in ``tests/vehicle_models/test_symbolic_contact.py``.

Everything of :mod:`contact.wheelset` is supported (falling friction, imbalance, explicit
gyroscopic formulation). Tracks with seed 001 supports (``vehicle_models.track_windows``) keep
their Python contact functions, and without ``exudyn.symbolic`` the model falls back to Python
(:func:`symbolic_contacts` returns None).

Speed (README, section Speed): Exudyn 1.13.6 evaluates the recorded expression as a tree, so
every shared intermediate is evaluated again at each of its uses; vector operations (each
operand evaluated once) keep that in bounds, but the recorded law is still about four times
slower per call than the compiled Python connector (:mod:`vehicle_models.compiled_contact`),
and the reference case about 4 times slower. Exudyn also warns of memory allocations in every
step (the vector operations). Named symbolic vectors are kept at most 6 long
(:class:`vehicle_models.symbolic_functions.PackedValues`).
"""

from __future__ import annotations

import math

from contact.wheelset import (MIN_CREEP_SPEED, WheelsetKinematics, contact_spin,
                              rail_forces_in_basis, wheelset_basis)
from vehicle_models.symbolic_functions import (ESYM_OPS, PackedValues, esym,
                                               evaluate_recorded, record_connector)

#: Finite-difference step of the axes' derivatives with respect to the joint angles [rad].
ANGLE_STEP = 1.0e-6

#: Step [m] of the central differences along the track (track roll rate, axes projections).
ALONG_TRACK_STEP = 1.0e-3


# named scalars fed per wheelset (PackedValues)
_S_KAPPA, _S_COS_PHI, _S_SIN_PHI, _S_ALPHA, _S_BETA = 0, 1, 2, 3, 4
_S_AN, _S_AN_A, _S_AN_B, _S_UPN, _S_UPN_A, _S_UPN_B = 5, 6, 7, 8, 9, 10
_S_IRR, _S_SLOPE = 11, 15
_S_OT, _S_OL, _S_ON = 19, 20, 21  # origin . tangent, lateral, normal
_S_ROLL_RATE, _S_AN_S, _S_UPN_S = 22, 23, 24  # d/ds of the track roll, a_n and up_n
_N_SCALARS = 25


# named 3-vectors fed per wheelset
_VECTORS = ("tangent", "lateral", "normal", "horizontal", "forward", "axle", "up",
            "forward_a", "forward_b", "axle_a", "axle_b", "up_a", "up_b")


def joint_axle(alpha: float, beta: float) -> tuple[float, float, float]:
    """Joint z axis (the axle) of marker 1 for the Tait-Bryan angles ``alpha, beta``, in joint
    coordinates (third column of ``Rx(alpha) Ry(beta)``)."""
    cb = math.cos(beta)
    return (math.sin(beta), -math.sin(alpha) * cb, math.cos(alpha) * cb)


class SymbolicContacts:
    """The symbolic contact functions of one :class:`~vehicle_models.assembly.VehicleModel`
    and the PreStep feed of their slowly varying inputs (see the module docstring)."""

    def __init__(self, model) -> None:
        self.model = model
        self.params = model.contact
        self.step = model.step_s
        self.g = model._g  # joint -> global, row-major
        self.inputs: list[dict] = []
        self.functions: list = []  # keep the recorded functions alive

    # ------------------------------------------------------------ coordinates
    def _to_joint(self, x) -> list:
        g = self.g
        return [g[0] * x[0] + g[3] * x[1] + g[6] * x[2], g[1] * x[0] + g[4] * x[1] + g[7] * x[2],
                g[2] * x[0] + g[5] * x[1] + g[8] * x[2]]

    def _joint_angles(self, rotation) -> tuple[float, float]:
        """Tait-Bryan ``alpha, beta`` of a wheelset's marker relative to the ground marker, from
        the body's global rotation matrix (row-major 9)."""
        r = rotation
        # R_rel = G^T R A with A = AXLE_TO_JOINT_Z: column 2 of R A is column 1 of R (the axle)
        col = [r[1], r[4], r[7]]
        c2 = self._to_joint(col)
        return math.atan2(-c2[1], c2[2]), math.asin(max(-1.0, min(1.0, c2[0])))

    # ------------------------------------------------------------ feed
    def _feed(self, index: int, station: float, alpha: float, beta: float) -> None:
        model = self.model
        align = model.alignment
        origin, tangent, lateral, normal = align.frame(station)
        horizontal = (-tangent[1], tangent[0], 0.0)
        cos_phi = sum(horizontal[k] * lateral[k] for k in range(3))
        sin_phi = -sum(horizontal[k] * normal[k] for k in range(3))
        irr = model.irregularities
        values = irr.at(station)
        slopes = irr.slopes(station)
        n_j = self._to_joint(normal)
        axle = joint_axle(alpha, beta)
        up, forward, a_n, up_n = wheelset_basis(axle, n_j)
        eps = ANGLE_STEP
        diffs = []
        for da, db in ((eps, 0.0), (0.0, eps)):
            plus_axle = joint_axle(alpha + da, beta + db)
            minus_axle = joint_axle(alpha - da, beta - db)
            plus = wheelset_basis(plus_axle, n_j)
            minus = wheelset_basis(minus_axle, n_j)
            diffs.append(([(p - m) / (2 * eps) for p, m in zip(plus[1], minus[1])],
                          [(p - m) / (2 * eps) for p, m in zip(plus_axle, minus_axle)],
                          [(p - m) / (2 * eps) for p, m in zip(plus[0], minus[0])],
                          (plus[2] - minus[2]) / (2 * eps), (plus[3] - minus[3]) / (2 * eps)))
        (fa, aa, ua, ana, upa), (fb, ab, ub, anb, upb) = diffs
        inp = self.inputs[index]
        scalars = [0.0] * _N_SCALARS
        scalars[_S_KAPPA] = align.curvature(station)
        scalars[_S_COS_PHI], scalars[_S_SIN_PHI] = cos_phi, sin_phi
        scalars[_S_ALPHA], scalars[_S_BETA] = alpha, beta
        scalars[_S_AN:_S_AN + 3] = a_n, ana, anb
        scalars[_S_UPN:_S_UPN + 3] = up_n, upa, upb
        scalars[_S_IRR:_S_IRR + 4] = values
        scalars[_S_SLOPE:_S_SLOPE + 4] = slopes
        step = ALONG_TRACK_STEP
        scalars[_S_ROLL_RATE] = (align.track_roll(station + step)
                                 - align.track_roll(station - step)) / (2.0 * step)
        ahead_b = wheelset_basis(axle, self._to_joint(align.frame(station + step)[3]))
        behind_b = wheelset_basis(axle, self._to_joint(align.frame(station - step)[3]))
        scalars[_S_AN_S] = (ahead_b[2] - behind_b[2]) / (2.0 * step)
        scalars[_S_UPN_S] = (ahead_b[3] - behind_b[3]) / (2.0 * step)
        o_j = self._to_joint(origin)
        for slot, axis in ((_S_OT, tangent), (_S_OL, lateral), (_S_ON, normal)):
            scalars[slot] = sum(o_j[k] * c for k, c in enumerate(self._to_joint(axis)))
        inp["scalars"].SetVector(scalars)
        vectors = {"tangent": self._to_joint(tangent),
                   "lateral": self._to_joint(lateral), "normal": n_j,
                   "horizontal": self._to_joint(horizontal), "forward": list(forward),
                   "axle": list(axle), "up": list(up), "forward_a": fa, "forward_b": fb,
                   "axle_a": aa, "axle_b": ab, "up_a": ua, "up_b": ub}
        for name in _VECTORS:
            inp[name].SetVector(vectors[name])

    def update(self, positions: list, velocities: list) -> None:
        """PreStep: feed every wheelset's function from its position and velocity [m, m/s] at
        the start of the step (lists of 3 floats, in the order of ``model.wheelset_names``,
        finite); also keeps ``model.state.stations`` (the current stations) up to date."""
        model = self.model
        stations = model.state.stations
        locator = model.locator
        h = self.step
        for index, (name, p, v) in enumerate(zip(model.wheelset_names, positions, velocities)):
            s = locator.station(p[0], p[1], stations[index])
            stations[index] = s
            speed_along = math.hypot(v[0], v[1])
            predicted = locator.station(p[0] + h * v[0], p[1] + h * v[1], s + h * speed_along)
            alpha, beta = self._joint_angles(tuple(model.node_rotation(name).flatten()))
            self._feed(index, predicted, alpha, beta)

    # ------------------------------------------------------------ recording
    def function(self, index: int):
        """The recorded connector function of wheelset ``index``, fed with the design state."""
        inp = {"scalars": PackedValues(f"ws{index}_s", _N_SCALARS)}
        for name in _VECTORS:
            inp[name] = esym.Vector(f"ws{index}_{name}", [0.0, 0.0, 0.0])
        self.inputs.append(inp)
        model = self.model
        x = model.layout.wheelset_x[index]
        _, _, rot, _, _, _ = model._pose(x, 0.0, model.initial_lateral, on_rails=True)
        alpha, beta = self._joint_angles(tuple(float(c) for c in rot.flatten()))
        self._feed(index, model.state.stations[index], alpha, beta)
        law = _recorded_law(inp, self.params,
                            getattr(model, "contact_spin_angle", lambda t, angle: angle))
        fn, recorded = record_connector(model.mbs, law)
        self.functions.append((fn, law, inp, recorded))
        return fn

    def evaluate(self, index: int, displacement, rotation, velocity, angular_velocity) -> list:
        """The recorded function of wheelset ``index`` evaluated (from Python) at a joint state,
        with the inputs as last fed (for tests and error estimates)."""
        return evaluate_recorded(self.functions[index][3], 0.0, displacement, rotation, velocity,
                                 angular_velocity)


def _recorded_law(inp: dict, params, spin_angle_of):
    """A connector user function that records :func:`rail_forces_in_basis` on the fed
    inputs ``inp`` (joint coordinates throughout); ``spin_angle_of(t, joint_angle)`` gives the
    imbalance's spin angle (``VehicleModel.contact_spin_angle``, recorded as well)."""
    ops = ESYM_OPS
    unbalanced = params.imbalance_mass > 0.0
    sc = inp["scalars"]

    def contact(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                stiffness, damping, rotJ0, rotJ1, offset):
        kappa, cos_phi, sin_phi = sc[_S_KAPPA], sc[_S_COS_PHI], sc[_S_SIN_PHI]
        d_alpha = rotation[0] - sc[_S_ALPHA]
        d_beta = rotation[1] - sc[_S_BETA]
        d = displacement
        along = d * inp["tangent"] - sc[_S_OT]  # distance along the tangent from the origin
        bend = 0.5 * kappa * along ** 2
        v_t = velocity * inp["tangent"]
        turn = kappa * along  # heading change of the local circle
        speed = ops.max(ops.abs(v_t + turn * (velocity * inp["horizontal"])), MIN_CREEP_SPEED)

        def taylor(vec, name):  # vec . axis, axis to first order in the angles
            return (vec * inp[name] + d_alpha * (vec * inp[name + "_a"])
                    + d_beta * (vec * inp[name + "_b"]))

        w = angularVelocity
        w_axle = taylor(w, "axle")
        irregularities = [sc[_S_IRR + k] + sc[_S_SLOPE + k] * along for k in range(4)]
        y0 = d * inp["lateral"] - sc[_S_OL]
        z0 = d * inp["normal"] - sc[_S_ON]
        roll_rate = sc[_S_ROLL_RATE]
        roll = roll_rate * along  # the track plane's roll about the tangent
        v_l, v_n = velocity * inp["lateral"], velocity * inp["normal"]
        a_n = sc[_S_AN] + d_alpha * sc[_S_AN_A] + d_beta * sc[_S_AN_B] + along * sc[_S_AN_S]
        up_n = sc[_S_UPN] + d_alpha * sc[_S_UPN_A] + d_beta * sc[_S_UPN_B] + along * sc[_S_UPN_S]

        def in_axes(vec):
            return taylor(vec, "forward"), taylor(vec, "axle"), taylor(vec, "up")

        # the tangent carried along: turned by kappa xi about the vertical
        t_ax = tuple(a + turn * b for a, b in zip(in_axes(inp["tangent"]),
                                                  in_axes(inp["horizontal"])))
        l_ax, n_ax = in_axes(inp["lateral"]), (0.0, a_n, up_n)
        slopes = [sc[_S_SLOPE + k] for k in range(4)]

        def rail_direction(lateral_slope, vertical_slope):
            return tuple(t_ax[k] + lateral_slope * l_ax[k] + vertical_slope * n_ax[k]
                         for k in range(3))

        # rates of the track under the moving wheelset: lateral' = roll' n, normal' = -roll' lat
        kin = WheelsetKinematics(
            y0 + roll * z0 - bend * cos_phi, z0 - roll * y0 + bend * sin_phi, speed,
            v_l + roll * v_n - turn * cos_phi * v_t + v_t * roll_rate * z0, a_n, up_n,
            taylor(velocity, "forward"), taylor(velocity, "axle"), taylor(velocity, "up"),
            v_n - roll * v_l + turn * sin_phi * v_t,
            taylor(w, "forward"), contact_spin(speed, w_axle, params), taylor(w, "up"),
            taylor(w, "forward"), taylor(w, "up"), w_axle, *irregularities,
            rail_direction(slopes[0], slopes[1]), rail_direction(slopes[2], slopes[3]),
            *[v_t * slope for slope in slopes], v_t * sc[_S_AN_S], -v_t * roll_rate * y0)
        spin = spin_angle_of(t, rotation[2]) if unbalanced else None
        local = rail_forces_in_basis(kin, params, ops, spin_angle=spin)

        def axis(name, k):
            return (inp[name][k] + d_alpha * inp[name + "_a"][k]
                    + d_beta * inp[name + "_b"][k])

        rows = []
        for block in (0, 3):
            for k in range(3):
                row = [0.0] * 6
                row[block:block + 3] = [-axis("forward", k), -axis("axle", k), -axis("up", k)]
                rows.append(row)
        return esym.Matrix(rows) * local  # acts as -f on marker 1

    return contact


def symbolic_contacts(model) -> SymbolicContacts | None:
    """The model's :class:`SymbolicContacts` (created on first use), or None when this Exudyn
    has no symbolic module (the model then keeps the Python contact functions)."""
    if esym is None:
        return None
    feeder = model.__dict__.get("symbolic_contacts")
    if feeder is None:
        feeder = model.__dict__["symbolic_contacts"] = SymbolicContacts(model)
    return feeder
