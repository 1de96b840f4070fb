"""Dry (Coulomb) friction regularised for implicit integration (pure functions, SI units)."""

from __future__ import annotations

from contact.ops import FLOAT

__all__ = ["dry_friction_force"]


def dry_friction_force(velocity: float, *, friction_force: float,
                       regularisation_speed: float, ops=FLOAT) -> float:
    """Regularised Coulomb friction ``T tanh(v / v_reg)`` [N], in the sense of the velocity.

    The caller applies it against the relative velocity. ``tanh`` replaces ``sign`` so that
    Newton's method sees a continuous law; below ``v_reg`` the friction acts as a viscous
    damper of coefficient ``T / v_reg``.

    Parameters
    ----------
    velocity : float
        Sliding velocity [m/s].
    friction_force : float
        Friction force T [N] when sliding, >= 0.
    regularisation_speed : float
        v_reg [m/s], > 0.
    ops : namespace
        Operations backend (:mod:`contact.ops`; a recording backend records the law).

    Returns
    -------
    float
        Friction force [N].

    References
    ----------
    Seed 000 (dry friction in the suspension) and seed 001 (dry friction dampers of the track
    supports); the smoothing is ours.
    """
    if friction_force == 0.0:
        return 0.0
    return friction_force * ops.tanh(velocity / regularisation_speed)
