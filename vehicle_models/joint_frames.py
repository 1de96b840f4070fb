"""Joint-frame arithmetic of Exudyn's rigid-body spring-damper connectors (floats only).

With ``useIntrinsicFormulation=False`` a connector's user function receives the displacement,
Tait-Bryan ``xyz`` rotation, velocity and angular velocity of marker 1 relative to marker 0,
all in marker 0's joint frame (velocities as ``A0^T (v1 - v0)``, no ``omega0 x r`` term:
measured), and its return vector acts as ``-f`` on marker 1. ``g`` is marker 0's joint
rotation matrix (row-major tuple of 9 floats) in the frame the caller wants, e.g. global axes.
"""

from __future__ import annotations

import math

import numpy as np

Vec = tuple[float, float, float]

#: Maps a wheelset's axle (body y) to the joint z axis: columns are joint x, y, z in body axes.
AXLE_TO_JOINT_Z = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])

#: The same as a row-major tuple, the ``g`` of a marker 0 with that joint frame in body axes.
AXLE_TO_JOINT_Z_ROWS = tuple(float(c) for c in AXLE_TO_JOINT_Z.flatten())


def rotate(g: tuple, x: float, y: float, z: float) -> Vec:
    """``g`` (row-major 3x3) times ``(x, y, z)``: arithmetic only, so it can be recorded."""
    return (g[0] * x + g[1] * y + g[2] * z, g[3] * x + g[4] * y + g[5] * z,
            g[6] * x + g[7] * y + g[8] * z)


def joint_state(g: tuple, displacement, rotation, velocity, angular_velocity, ops=None
                ) -> tuple[Vec, Vec, Vec, Vec]:
    """Position, velocity, joint-z axis and angular velocity of marker 1 in ``g``'s frame.

    ``ops``: an operations backend of :mod:`contact.ops` to trace or record the arithmetic
    (its ``matvec`` skips the zero entries of ``g``); None for plain floats.
    """
    alpha, beta = rotation[0], rotation[1]
    if ops is None:
        cb = math.cos(beta)
        return (rotate(g, displacement[0], displacement[1], displacement[2]),
                rotate(g, velocity[0], velocity[1], velocity[2]),
                rotate(g, math.sin(beta), -math.sin(alpha) * cb, math.cos(alpha) * cb),
                rotate(g, angular_velocity[0], angular_velocity[1], angular_velocity[2]))
    rows = (tuple(g[0:3]), tuple(g[3:6]), tuple(g[6:9]))
    cb = ops.cos(beta)
    return (ops.matvec(rows, tuple(displacement[0:3])), ops.matvec(rows, tuple(velocity[0:3])),
            ops.matvec(rows, (ops.sin(beta), -ops.sin(alpha) * cb, ops.cos(alpha) * cb)),
            ops.matvec(rows, tuple(angular_velocity[0:3])))


def joint_x_axis(g: tuple, rotation) -> Vec:
    """Marker 1's joint x axis in ``g``'s frame (first column of ``Rx(a) Ry(b) Rz(c)``)."""
    sa, ca = math.sin(rotation[0]), math.cos(rotation[0])
    sb, cb = math.sin(rotation[1]), math.cos(rotation[1])
    sc, cc = math.sin(rotation[2]), math.cos(rotation[2])
    return rotate(g, cb * cc, ca * sc + sa * sb * cc, sa * sc - ca * sb * cc)


def joint_load(g: tuple, force: Vec, moment: Vec, ops=None) -> list:
    """Connector return vector for a force and moment (in ``g``'s frame) acting ON marker 1
    (``ops`` as in :func:`joint_state`)."""
    fx, fy, fz = force
    mx, my, mz = moment
    if ops is not None:
        minus_gt = tuple(tuple(-g[3 * j + i] for j in range(3)) for i in range(3))
        return ops.matvec(minus_gt, tuple(force)) + ops.matvec(minus_gt, tuple(moment))
    return [-(g[0] * fx + g[3] * fy + g[6] * fz), -(g[1] * fx + g[4] * fy + g[7] * fz),
            -(g[2] * fx + g[5] * fy + g[8] * fz), -(g[0] * mx + g[3] * my + g[6] * mz),
            -(g[1] * mx + g[4] * my + g[7] * mz), -(g[2] * mx + g[5] * my + g[8] * mz)]
