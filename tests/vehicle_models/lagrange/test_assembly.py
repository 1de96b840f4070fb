"""Assembly of the linear system (vehicle_models/lagrange/assembly.py): the hand-derived linear
matrices and curving load against a different code path, the nonlinear laws."""

import numpy as np

from vehicle_models.lagrange import LagrangeModel


def test_linear_forms_equal_jacobian_of_nonlinear_laws(uz, straight):
    """Reference: central differences of the nonlinear contact and suspension laws (a
    different code path: 3-D contact vectors, load transfer by roll balance), saturation off.
    Tolerance 1e-4 of each row's largest entry."""
    kalker = LagrangeModel(uz, straight, speed=40.0)
    tangent = LagrangeModel(uz, straight, speed=40.0, linearisation="tangent", saturation=False)
    _, ca, ka = kalker.linear_matrices()
    _, cb, kb = tangent.linear_matrices()
    for a, b in ((ka, kb), (ca, cb)):
        scale = np.abs(a).max(axis=1, keepdims=True)
        assert np.max(np.abs(a - b) / scale) < 1e-4


def test_nonlinear_curving_equals_linear_when_flanges_stay_open(uz, straight):
    """Reference: the linear curving solution K^-1 f of linear_matrices/linear_curving_load
    (hand-derived curving terms) on a large-radius curve where the flanges stay open,
    against the nonlinear equilibrium with saturation off. Tolerance 0.5 % of the largest
    displacement of each kind."""
    curvature, cant = 1.0 / 5000.0, 0.02
    model = LagrangeModel(uz, straight, speed=30.0, saturation=False)
    _, _, k = model.linear_matrices(curvature=curvature, cant=cant)
    q_lin = np.linalg.solve(k, model.linear_curving_load(curvature=curvature, cant=cant))
    res = model.equilibrium_curving(curvature, cant)
    q_nl = np.array([res["q"][n] for n in model.dof_names])
    assert all(w["left"]["flange_force"] == w["right"]["flange_force"] == 0.0
               for w in res["wheelsets"])
    for suffix in (".y", ".roll", ".yaw"):
        idx = [i for i, n in enumerate(model.dof_names) if n.endswith(suffix)]
        scale = np.max(np.abs(q_lin[idx]))
        assert np.max(np.abs(q_nl[idx] - q_lin[idx])) < 0.005 * scale
