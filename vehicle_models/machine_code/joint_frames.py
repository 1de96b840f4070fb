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


def node_joint_inputs(g, q, qt, refs, k: int) -> tuple:
    """The joint quantities a contact connector's user function receives, from the ODE2
    coordinates of the wheelset's Tait-Bryan node.

    The connector joins marker 0, a ground marker at the origin with joint rotation ``g``
    (row-major, joint axes to global), and marker 1, at the reference point of a wheelset
    whose node is Exudyn's ``RotationRxyz`` with the wheelset's joint axes as its own (axle =
    node z, :data:`AXLE_TO_JOINT_Z`). The node's coordinates start at index ``k`` of ``q``
    (displacements from the reference coordinates ``refs``, [m] then [rad]) and of ``qt``
    (their rates). Plain arithmetic on floats and indexable sequences (numba compiles it, see
    :func:`vehicle_models.machine_code.native_code.native`).

    With the node's angles ``theta`` its rotation is ``A = Rx Ry Rz``, its axle ``A e_z =
    (sin t1, -sin t0 cos t1, cos t0 cos t1)`` and its angular velocity ``G theta'`` with ``G =
    [e_x, Rx e_y, Rx Ry e_z]`` (Exudyn's node; tested against its output). The connector
    (``useIntrinsicFormulation=False``) sees all of them in marker 0's joint axes: ``g^T p``,
    ``g^T v``, ``g^T omega``, and the Tait-Bryan angles ``alpha, beta`` of ``g^T A``, whose
    third column is ``(sin b, -sin a cos b, cos a cos b)`` (:func:`joint_state`).

    Returns
    -------
    tuple of 11 float
        Displacement (3) [m], ``alpha``, ``beta`` [rad], velocity (3) [m/s] and angular
        velocity (3) [rad/s], in marker 0's joint axes.
    """
    t0 = refs[k + 3] + q[k + 3]
    t1 = refs[k + 4] + q[k + 4]
    c0, s0 = math.cos(t0), math.sin(t0)
    c1, s1 = math.cos(t1), math.sin(t1)
    ax, ay, az = s1, -s0 * c1, c0 * c1
    r0, r1, r2 = qt[k + 3], qt[k + 4], qt[k + 5]
    wx, wy, wz = r0 + ax * r2, c0 * r1 + ay * r2, s0 * r1 + az * r2
    px, py, pz = refs[k] + q[k], refs[k + 1] + q[k + 1], refs[k + 2] + q[k + 2]
    vx, vy, vz = qt[k], qt[k + 1], qt[k + 2]
    # the axle in marker 0's joint axes: the third column of g^T A
    a0 = g[0] * ax + g[3] * ay + g[6] * az
    a1 = g[1] * ax + g[4] * ay + g[7] * az
    a2 = g[2] * ax + g[5] * ay + g[8] * az
    beta = math.asin(min(1.0, max(-1.0, a0)))
    alpha = math.atan2(-a1, a2)
    return (g[0] * px + g[3] * py + g[6] * pz, g[1] * px + g[4] * py + g[7] * pz,
            g[2] * px + g[5] * py + g[8] * pz, alpha, beta,
            g[0] * vx + g[3] * vy + g[6] * vz, g[1] * vx + g[4] * vy + g[7] * vz,
            g[2] * vx + g[5] * vy + g[8] * vz,
            g[0] * wx + g[3] * wy + g[6] * wz, g[1] * wx + g[4] * wy + g[7] * wz,
            g[2] * wx + g[5] * wy + g[8] * wz)


def node_generalised_load(g, q, refs, k: int, load, out) -> None:
    """Write into ``out[k:k + 6]`` the generalised forces on a Tait-Bryan node's coordinates
    of a connector return vector ``load`` (6 values in marker 0's joint axes ``g``, acting as
    ``-load`` on marker 1 at the node's reference point; ``q``, ``refs``, ``k`` as in
    :func:`node_joint_inputs`).

    The global force is ``F = -g load[0:3]`` and the moment ``M = -g load[3:6]``; by virtual
    work (``delta phi = G delta theta``) they act on the coordinates as ``(F, G^T M)``, with
    ``G^T M = (M_x, cos t0 M_y + sin t0 M_z, axle . M)`` [N, N m].
    """
    t0 = refs[k + 3] + q[k + 3]
    t1 = refs[k + 4] + q[k + 4]
    c0, s0 = math.cos(t0), math.sin(t0)
    c1, s1 = math.cos(t1), math.sin(t1)
    ax, ay, az = s1, -s0 * c1, c0 * c1
    out[k] = -(g[0] * load[0] + g[1] * load[1] + g[2] * load[2])
    out[k + 1] = -(g[3] * load[0] + g[4] * load[1] + g[5] * load[2])
    out[k + 2] = -(g[6] * load[0] + g[7] * load[1] + g[8] * load[2])
    mx = -(g[0] * load[3] + g[1] * load[4] + g[2] * load[5])
    my = -(g[3] * load[3] + g[4] * load[4] + g[5] * load[5])
    mz = -(g[6] * load[3] + g[7] * load[4] + g[8] * load[5])
    out[k + 3] = mx
    out[k + 4] = c0 * my + s0 * mz
    out[k + 5] = ax * mx + ay * my + az * mz
