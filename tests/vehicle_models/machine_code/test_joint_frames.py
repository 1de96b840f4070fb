"""The node-coordinate form of a contact connector's joint quantities and load
(:func:`vehicle_models.machine_code.joint_frames.node_joint_inputs`, :func:`node_generalised_load`)
against Exudyn's own construction: a rigid-body spring-damper connector between a rotated
ground marker and a free Tait-Bryan body (what it passes to its user function), and the same
load applied by that connector and by an ``ObjectGenericODE2`` (the motion it causes)."""

from __future__ import annotations

import math
import warnings

import exudyn as exu
import numpy as np
from exudyn.utilities import (InertiaCuboid, MarkerBodyRigid, ObjectConnectorRigidBodySpringDamper,
                              ObjectGenericODE2, RotXYZ2RotationMatrix)

from vehicle_models.machine_code.joint_frames import (AXLE_TO_JOINT_Z, node_generalised_load,
                                                      node_joint_inputs)

#: Marker 0's joint rotation: a heading of 0.7 rad, then the wheelset joint axes (the
#: ground_contact_marker of VehicleModel).
HEADING = 0.7
G0 = np.array([[math.cos(HEADING), -math.sin(HEADING), 0.0],
               [math.sin(HEADING), math.cos(HEADING), 0.0], [0.0, 0.0, 1.0]]) @ AXLE_TO_JOINT_Z
#: Reference coordinates of the body's Tait-Bryan node: position [m], angles [rad] (a yawed,
#: rolled wheelset at some place along a curve, spun by 2 rad).
REFERENCE = [12.0, -3.0, 0.46, -1.55, -0.72, 2.0]


def _system():
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    ground = mbs.CreateGround()
    m0 = mbs.AddMarker(MarkerBodyRigid(bodyNumber=ground, localHT=exu.HT(
        rotation=G0, translation=[0.0, 0.0, 0.0])))
    return sc, mbs, m0


def _body(mbs):
    b = mbs.CreateRigidBody(inertia=InertiaCuboid(1000.0, [0.6, 1.2, 0.6]),
                            referencePosition=REFERENCE[:3],
                            referenceRotationMatrix=RotXYZ2RotationMatrix(REFERENCE[3:]),
                            nodeType=exu.NodeType.RotationRxyz, gravity=[0.0, 0.0, 0.0],
                            initialVelocity=[20.0, -14.0, 0.1],
                            initialAngularVelocity=[3.0, -40.0, 25.0], returnDict=True)
    marker = mbs.AddMarker(MarkerBodyRigid(bodyNumber=b["bodyNumber"], localPosition=[0, 0, 0]))
    return b["nodeNumber"], marker


def _settings(steps=100, end=0.1):
    ss = exu.SimulationSettings()
    ss.timeIntegration.numberOfSteps = steps
    ss.timeIntegration.endTime = end
    ss.timeIntegration.verboseMode = 0
    with warnings.catch_warnings():  # the name is deprecated in Exudyn 1.13.6
        warnings.simplefilter("ignore", DeprecationWarning)
        ss.solutionSettings.writeSolutionToFile = False
    return ss


def test_joint_inputs_are_what_the_connector_receives():
    """At every call of the connector's user function during a tumbling flight (Exudyn's
    own relative kinematics), the node-coordinate form gives the same 11 numbers."""
    sc, mbs, m0 = _system()
    node, m1 = _body(mbs)
    g = tuple(float(v) for v in G0.flatten())
    pairs = []

    def connector(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                  stiffness, damping, rotJ0, rotJ1, offset):
        q = mbs.systemData.GetODE2Coordinates()
        qt = mbs.systemData.GetODE2Coordinates_t()
        exudyn_side = [*displacement, rotation[0], rotation[1], *velocity, *angularVelocity]
        pairs.append((exudyn_side, node_joint_inputs(g, q, qt, REFERENCE, 0)))
        return [0.0] * 6

    mbs.AddObject(ObjectConnectorRigidBodySpringDamper(
        markerNumbers=[m0, m1], stiffness=np.zeros((6, 6)), damping=np.zeros((6, 6)),
        useIntrinsicFormulation=False, springForceTorqueUserFunction=connector))
    mbs.Assemble()
    mbs.SolveDynamic(_settings())
    assert len(pairs) > 100
    exudyn_side, ours = (np.array([p[i] for p in pairs]) for i in (0, 1))
    assert np.ptp(exudyn_side[:, 3:5], axis=0).min() > 0.5  # the angles swept widely
    assert np.abs(ours - exudyn_side).max() < 1e-10


def test_generalised_load_moves_the_body_as_the_connector_load():
    """A fixed connector return vector on one body and its generalised forces on the twin
    body's coordinates (one ObjectGenericODE2): the same flight to rounding."""
    sc, mbs, m0 = _system()
    node_a, m1 = _body(mbs)
    node_b, _ = _body(mbs)
    g = tuple(float(v) for v in G0.flatten())
    load = [3.0e3, -1.0e3, 2.0e3, 400.0, -250.0, 900.0]  # joint axes, acting as -load

    def connector(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                  stiffness, damping, rotJ0, rotJ1, offset):
        return load

    def generic(mbs, t, itemNumber, q, q_t):
        out = np.zeros(6)
        node_generalised_load(g, q, REFERENCE, 0, load, out)
        return out

    mbs.AddObject(ObjectConnectorRigidBodySpringDamper(
        markerNumbers=[m0, m1], stiffness=np.zeros((6, 6)), damping=np.zeros((6, 6)),
        useIntrinsicFormulation=False, springForceTorqueUserFunction=connector))
    mbs.AddObject(ObjectGenericODE2(nodeNumbers=[node_b], massMatrix=np.zeros((0, 0)),
                                    stiffnessMatrix=np.zeros((0, 0)),
                                    dampingMatrix=np.zeros((0, 0)), forceVector=np.zeros(0),
                                    forceUserFunction=generic))
    mbs.Assemble()
    mbs.SolveDynamic(_settings(200, 0.2))
    ta = mbs.GetNodeOutput(node_a, exu.OutputVariableType.Coordinates)
    tb = mbs.GetNodeOutput(node_b, exu.OutputVariableType.Coordinates)
    free = np.array([20.0, -14.0, 0.1]) * 0.2  # the flight without the load
    assert np.abs(ta[:3] - free).max() > 1e-3  # the load moved the body
    assert np.abs(ta - tb).max() < 1e-10
