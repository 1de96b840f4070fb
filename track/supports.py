"""Inertial elastic track supports under the wheels (seed 001), pure functions of floats.

Model
-----
Seed 001 represents the track "as a system of individual inertial elastic supports with dry
friction dampers" on a Winkler base: under each wheel a reduced mass of the track
superstructure ``M_r`` (and a reduced moment of inertia ``J_r`` in roll, its eq. 1 and 5 carry
``(M + M_r) z''`` and ``(J_x + J_r) beta''`` while the wheel is on the rail), held by a vertical
and a lateral support of stiffness ``c(x)`` and damping, with dry friction, and a one-sided
vertical connection: "deloading" when static plus dynamic deflection is zero or less.

Here the reduced masses are their own bodies (the wheel sits on them through the linearised
Hertz contact, so a wheel may lift off its rail and a rail may lift off its supports), and
their values follow from the rail as a beam on an elastic foundation (Hetenyi 1946; see
:mod:`track.beam_foundation`):

* point stiffness of a support ``k_p = 2 k L`` and damping ``c_p = (3/2) c L`` with the
  characteristic length ``L = (4 EI / k)^(1/4)``;
* reduced mass: the rail and sleeper mass per unit length ``m'`` weighted by the static
  deflection line ``w(x) = w0 eta(|x|/L)``, ``M_r = m' int (w/w0)^2 dx = (3/2) m' L``
  (``int_{-inf}^{inf} e^(-2u)(cos u + sin u)^2 du = 3/2``): the mass that has the kinetic energy
  of the moving rail for a deflection ``w0`` under the wheel. Seed 001 lets the reduced mass
  depend on the rail deflection without printing the law; on a linear Winkler beam the
  deflection per unit load is ``1/k_p = L / (2 k)``, so the participating length ``L`` (and
  ``M_r``) grows with the deflection the track allows: a softer support (larger deflection
  for the same wheel load) engages more rail. Along a track whose stiffness varies (seed 001
  eq. 13, :func:`track.support_stiffness.support_stiffness`) it changes from sleeper to sleeper,
  :func:`reduced_mass_at_stiffness`.

Wheels on one rail interact through the beam: the deflection under wheel ``i`` is
``w_i = sum_j F_ij P_j`` with ``F_ij = eta(|x_i - x_j| / L) / k_p``
(:func:`track.beam_foundation.flexibility_matrix`). For supports that are separate bodies the
same static behaviour follows from the stiffness matrix ``K = F^-1``: a support spring
``sum_j K_ij`` under each wheel and coupling springs ``-K_ij`` between the supports of wheels
``i`` and ``j`` (:func:`neighbour_springs`).

References
----------
.. [1] Seed 001: "On modeling of car's wheel set movement", eq. (1), (5), (8)-(13), Pic. 3-4.
.. [2] M. Hetenyi, *Beams on Elastic Foundation*, University of Michigan Press, 1946, ch. II.
.. [3] Seed 000: the track as two elastic beams on a laterally and vertically elastic-viscous
   base.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from contact.friction import dry_friction_force
from contact.geometry import flange_force
from track.beam_foundation import deflection_shape
from track.support_stiffness import support_stiffness

__all__ = ["REDUCED_MASS_FACTOR", "StiffnessAlongTrack", "neighbour_flexibility",
           "neighbour_shares", "neighbour_springs", "rail_stiffness_along_track",
           "reduced_mass", "reduced_mass_at_stiffness", "support_reaction",
           "window_reduced_mass"]

#: ``int (w/w0)^2 d(x/L)`` of the static deflection line of a Winkler beam [-] (see module).
REDUCED_MASS_FACTOR = 1.5


def reduced_mass(mass_per_length: float, characteristic_length_m: float) -> float:
    """Reduced track mass under a wheel, ``M_r = (3/2) m' L`` [kg].

    Parameters
    ----------
    mass_per_length : float
        Mass of the rail and its share of sleepers and fastenings per unit length of rail
        ``m'`` [kg/m], >= 0.
    characteristic_length_m : float
        ``L = (4 EI / k)^(1/4)`` [m], > 0 (:func:`track.beam_foundation.characteristic_length`).

    Returns
    -------
    float
        ``M_r`` [kg].

    References
    ----------
    Seed 001 (reduced mass of the track ``M_r``, eq. 1); Hetenyi (1946) for the deflection
    line weighting the mass (derivation in the module docstring).
    """
    if not (math.isfinite(mass_per_length) and mass_per_length >= 0.0):
        raise ValueError(f"mass_per_length must be >= 0 [kg/m], got {mass_per_length!r}")
    if not characteristic_length_m > 0.0:
        raise ValueError(f"characteristic_length_m must be > 0 [m], got "
                         f"{characteristic_length_m!r}")
    return REDUCED_MASS_FACTOR * mass_per_length * characteristic_length_m


def reduced_mass_at_stiffness(point_stiffness: float, *, mass_per_length: float,
                              bending_stiffness: float) -> float:
    """Reduced mass ``(3/2) m' L`` of a support of point stiffness ``k_p`` [kg].

    From ``k_p = 8 EI / L^3`` (Hetenyi), ``L = (8 EI / k_p)^(1/3)``: the softer the support, the
    larger the deflection per unit load and the longer the rail that moves with the wheel.

    Parameters
    ----------
    point_stiffness : float
        ``k_p`` [N/m], > 0.
    mass_per_length : float
        ``m'`` [kg/m], >= 0.
    bending_stiffness : float
        ``EI`` of the rail [N m^2], > 0.

    Returns
    -------
    float
        ``M_r`` [kg].
    """
    if not point_stiffness > 0.0:
        raise ValueError(f"point_stiffness must be > 0 [N/m], got {point_stiffness!r}")
    if not bending_stiffness > 0.0:
        raise ValueError(f"bending_stiffness must be > 0 [N m^2], got {bending_stiffness!r}")
    length = (8.0 * bending_stiffness / point_stiffness) ** (1.0 / 3.0)
    return reduced_mass(mass_per_length, length)


def support_reaction(compression: float, compression_rate: float, *, stiffness: float,
                     damping: float, friction_force: float, regularisation_speed: float,
                     onset_length: float) -> float:
    """Upward reaction of a one-sided elastic-viscous support with a dry friction damper [N].

    ``R = k d + c d' + T tanh(d' / v_reg)`` while the support is compressed (``d > 0``), zero
    once it is unloaded (seed 001: "deloading" when static plus dynamic deflection is <= 0).
    The elastic-viscous part is the unilateral law of :func:`contact.flange_force` with its C1
    onset over ``onset_length``; the friction is ramped in over the same length and the total
    is never negative (a support pushes, it does not pull).

    Parameters
    ----------
    compression : float
        ``d`` [m]: deflection of the support, positive when compressed.
    compression_rate : float
        ``d'`` [m/s].
    stiffness, damping : float
        ``k`` [N/m] and ``c`` [N s/m] of the support.
    friction_force : float
        ``T`` [N] of the dry friction damper (0: none).
    regularisation_speed : float
        ``v_reg`` [m/s] of the friction, > 0.
    onset_length : float
        Smooth-onset length [m], >= 0.

    Returns
    -------
    float
        ``R`` [N], >= 0.

    References
    ----------
    Seed 001, eq. (11) and the one-sided connection of its vertical reactions.
    """
    if compression <= 0.0:
        return 0.0
    f = flange_force(compression, compression_rate, rail_stiffness=stiffness,
                     rail_damping=damping, onset_length=onset_length)
    if friction_force:
        ramp = compression / onset_length if compression < onset_length else 1.0
        f += ramp * dry_friction_force(compression_rate, friction_force=friction_force,
                                       regularisation_speed=regularisation_speed)
    return f if f > 0.0 else 0.0


def neighbour_flexibility(positions: Sequence[float], *, point_stiffness: float,
                          characteristic_length_m: float) -> np.ndarray:
    """Flexibility of one rail for wheels at ``positions``, ``F_ij = eta(|x_i - x_j| / L) / k_p``
    [m/N]: the static deflection under wheel ``i`` is ``w_i = sum_j F_ij P_j``.

    The matrix of :func:`track.beam_foundation.flexibility_matrix`, written with the point
    stiffness ``k_p = 2 k L`` and the characteristic length ``L`` (which a support set may give
    separately: a direct stiffness with the beam's ``L``).

    Parameters
    ----------
    positions : sequence of float
        Stations of the wheels along the rail [m].
    point_stiffness : float
        ``k_p`` [N/m] of one wheel alone, > 0.
    characteristic_length_m : float
        ``L`` [m], > 0.

    Returns
    -------
    numpy.ndarray, shape (n, n)

    References
    ----------
    Hetenyi (1946), ch. II (superposition of point loads on an infinite beam).
    """
    if not point_stiffness > 0.0:
        raise ValueError(f"point_stiffness must be > 0 [N/m], got {point_stiffness!r}")
    x = np.asarray(positions, dtype=float).reshape(-1)
    if not np.all(np.isfinite(x)):
        raise ValueError("positions must be finite")
    distance = x[:, None] - x[None, :]
    return np.asarray(deflection_shape(distance, characteristic_length_m),
                      dtype=float).reshape(x.size, x.size) / point_stiffness


def neighbour_springs(positions: Sequence[float], *, point_stiffness: float,
                      characteristic_length_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Support and coupling springs of separate supports that reproduce the beam's interaction.

    For wheels at ``positions`` on one rail, the beam's flexibility
    ``F_ij = eta(|x_i - x_j| / L) / k_p`` (:func:`neighbour_flexibility`) inverted, ``K = F^-1``,
    is split into a support spring
    ``k_i = sum_j K_ij`` under each wheel and couplings ``k_ij = -K_ij`` between the supports
    of wheels ``i != j`` (a coupling acts on the difference of their deflections): then the
    static deflections under any wheel loads are those of the beam, ``w = F P``.

    Parameters
    ----------
    positions : sequence of float
        Stations of the wheels along the rail [m].
    point_stiffness : float
        ``k_p = 2 k L`` [N/m] of one wheel alone, > 0.
    characteristic_length_m : float
        ``L`` [m], > 0.

    Returns
    -------
    support : numpy.ndarray, shape (n,)
        ``k_i`` [N/m].
    coupling : numpy.ndarray, shape (n, n)
        ``k_ij`` [N/m], symmetric, zero diagonal; to first order ``eta k_p``, so negative for
        wheels between ``3 pi L / 4`` and ``7 pi L / 4`` apart, where one wheel lifts the rail
        under the other.

    References
    ----------
    Hetenyi (1946), ch. II (superposition of point loads on an infinite beam).
    """
    flex = neighbour_flexibility(positions, point_stiffness=point_stiffness,
                                 characteristic_length_m=characteristic_length_m)
    stiff = np.linalg.inv(flex)
    stiff = 0.5 * (stiff + stiff.T)
    support = stiff.sum(axis=1)
    coupling = -stiff
    np.fill_diagonal(coupling, 0.0)
    return support, coupling


class StiffnessAlongTrack:
    """Support stiffness of one rail along the track (seed 001 eq. 13), cached per sleeper bay.

    ``c(x) = c_det(x_j) (1 + Delta_n (r_j - 0.5))`` of
    :func:`track.support_stiffness.support_stiffness`, evaluated for blocks of bays at a time
    so that a contact law can ask for it at every call.

    Parameters
    ----------
    base_stiffness : float
        ``c0`` [N/m].
    first_amplitude, second_amplitude : float
        ``A``, ``B`` [N/m].
    rail_length, sleeper_spacing : float
        ``L`` and ``a`` [m].
    variation : float
        ``Delta_n`` [-].
    seed : int
        Seed of the bay random numbers.
    """

    BLOCK = 512

    def __init__(self, *, base_stiffness: float, first_amplitude: float,
                 second_amplitude: float, rail_length: float, sleeper_spacing: float,
                 variation: float, seed: int) -> None:
        self._kwargs = dict(base_stiffness=base_stiffness, first_amplitude=first_amplitude,
                            second_amplitude=second_amplitude, rail_length=rail_length,
                            sleeper_spacing=sleeper_spacing, variation=variation, seed=seed)
        self.sleeper_spacing = float(sleeper_spacing)
        self._blocks: dict[int, np.ndarray] = {}

    def __call__(self, x: float) -> float:
        """Stiffness [N/m] at station ``x`` [m]."""
        bay = math.floor(x / self.sleeper_spacing)
        block, index = divmod(bay, self.BLOCK)
        values = self._blocks.get(block)
        if values is None:
            start = block * self.BLOCK
            stations = (np.arange(start, start + self.BLOCK) + 0.5) * self.sleeper_spacing
            values = support_stiffness(stations, **self._kwargs)
            self._blocks[block] = values
        return float(values[index])


def neighbour_shares(wheelset_x: Sequence[float], wheelsets_per_bogie: int, *,
                     vertical_stiffness: float, vertical_length: float | None,
                     lateral_stiffness: float, lateral_length: float | None
                     ) -> tuple[np.ndarray, np.ndarray, list[tuple[int, int, float, float]],
                                np.ndarray]:
    """Support spring shares and couplings of the supports under the wheelsets of one bogie
    (wheels on one beam, :func:`neighbour_springs`).

    Parameters
    ----------
    wheelset_x : sequence of float
        Longitudinal positions [m] of all wheelsets; wheelset ``i`` is on bogie
        ``i // wheelsets_per_bogie``, and the wheelsets of one bogie interact.
    vertical_stiffness, lateral_stiffness : float
        Point stiffness ``k_p`` [N/m] of a vertical and a lateral support.
    vertical_length, lateral_length : float or None
        Characteristic lengths ``L`` [m] of the beam vertically and laterally; None: no
        interaction in that direction.

    Returns
    -------
    vertical, lateral : numpy.ndarray
        Per wheelset its support spring over ``k_p`` [-] (1 without interaction).
    couplings : list of (int, int, float, float)
        Per pair ``a < b`` of one bogie the coupling springs [N/m], vertical and lateral.
    static : numpy.ndarray
        Per wheelset the static sink per unit wheel load times ``k_p``: ``sum_j F_ij k_p``
        [-] (1 without vertical interaction).
    """
    n = len(wheelset_x)
    vertical, lateral, static = np.ones(n), np.ones(n), np.ones(n)
    couplings = []
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(i // wheelsets_per_bogie, []).append(i)
    x = wheelset_x
    for members in groups.values():
        pos = [x[i] for i in members]
        kv = ky = None
        if vertical_length is not None:
            support, kv = neighbour_springs(pos, point_stiffness=vertical_stiffness,
                                            characteristic_length_m=vertical_length)
            vertical[members] = support / vertical_stiffness
            # static sink per unit wheel load, times k_p: w_i = sum_j F_ij Q
            static[members] = neighbour_flexibility(
                pos, point_stiffness=vertical_stiffness,
                characteristic_length_m=vertical_length).sum(axis=1) \
                * vertical_stiffness
        if lateral_length is not None:
            support, ky = neighbour_springs(pos, point_stiffness=lateral_stiffness,
                                            characteristic_length_m=lateral_length)
            lateral[members] = support / lateral_stiffness
        for a in range(len(members)):
            for b in range(a + 1, len(members)):
                couplings.append((members[a], members[b],
                                  0.0 if kv is None else float(kv[a, b]),
                                  0.0 if ky is None else float(ky[a, b])))
    return vertical, lateral, couplings, static


def window_reduced_mass(left_stiffness: float, right_stiffness: float, *,
                        mass_per_length: float, bending_stiffness: float) -> float:
    """Reduced mass of both rails under a wheelset [kg] for the support stiffnesses [N/m]
    under its left and right wheel: twice :func:`reduced_mass_at_stiffness` at their mean."""
    k = 0.5 * (left_stiffness + right_stiffness)
    return 2.0 * reduced_mass_at_stiffness(k, mass_per_length=mass_per_length,
                                           bending_stiffness=bending_stiffness)


def rail_stiffness_along_track(base_stiffness: float, variation: dict
                               ) -> tuple[StiffnessAlongTrack, StiffnessAlongTrack]:
    """The support stiffness along the left and the right rail (seed 001 eq. 13): two
    :class:`StiffnessAlongTrack` of ``base_stiffness`` [N/m] and the ``variation`` settings
    (keys ``first_amplitude``, ``second_amplitude``, ``rail_length``, ``sleeper_spacing``,
    ``variation`` and ``seed``: the left rail's bay random numbers, ``seed + 1`` the
    right's)."""
    var = variation
    kwargs = dict(base_stiffness=base_stiffness,
                  first_amplitude=var["first_amplitude"],
                  second_amplitude=var["second_amplitude"],
                  rail_length=var["rail_length"], sleeper_spacing=var["sleeper_spacing"],
                  variation=var["variation"])
    return (StiffnessAlongTrack(seed=var["seed"], **kwargs),
            StiffnessAlongTrack(seed=var["seed"] + 1, **kwargs))
