"""LBR Example 1: the principal stiffnesses and the stiffness quality of a pentagon grasp.

Lin, Burdick & Rimon (2000), section IV, Example 1: a regular pentagon ABCDE of edge a = 1
held by three frictional fingers with linear springs k_n = k_t = k = 1, one at the midpoint of
CD and two on AB and AE at distance lambda * a from A. At lambda = 1 (fingers at B and E) the
paper gives Q = 2.34k, limited by the rotational stiffness, 18 % more than Mirtich and Canny's
fingers at A, C and D (Q = 1.98k). graspq builds the grasp from the exact geometry (the matrix
the paper prints is rounded; see docs/papers.md).

Run: python examples/stiffness.py
"""

import math

import numpy as np

import graspq as gq


def pentagon(a=1.0):
    """A (top), B, C, D, E clockwise; CD is horizontal, the centre is the origin."""
    r = a / (2.0 * math.sin(math.pi / 5.0))
    t = math.pi / 2.0 - 2.0 * math.pi / 5.0 * np.arange(5)
    return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)


def inward(p, q):
    """The unit inward normal of the edge p -> q of a clockwise polygon."""
    n = np.array([q[1] - p[1], p[0] - q[0]])
    return n / np.linalg.norm(n)


def example1(lam, k=1.0):
    v = pentagon()
    A, B, C, D, E = v
    points = np.array([(C + D) / 2, A + lam * (B - A), A + lam * (E - A)])
    normals = np.array([inward(C, D), inward(A, B), inward(E, A)])
    return gq.spring_stiffness(points, normals, k, k), v


K, v = example1(1.0)
p = gq.principal_stiffness(K)  # LBR Definition 1
print("K =", np.round(K, 4).tolist())
print(f"principal translational stiffnesses sigma = {np.round(p.sigma, 4)}")
print(f"principal rotational stiffness mu = {np.round(p.mu, 4)}, centre of compliance {np.round(p.center, 4)}")
np.testing.assert_allclose(p.sigma, [3.0, 3.0], rtol=1e-12)  # k_n + k_t summed over the fingers
assert abs(p.center[0]) < 1e-12  # on the pentagon's axis of symmetry
# the rotational stiffness about the centre of compliance is mu: K there is block-diagonal
Kc = gq.transform_stiffness(K, p.center)
assert abs(Kc[:2, 2]).max() < 1e-12 and abs(Kc[2, 2] - p.mu[0]) < 1e-12

q = gq.stiffness_quality(K, v)  # LBR Definition 2: Q = min(sigma_min, mu / rho_max^2)
print(f"Q = {q.q:.4f}k ({q.limiting}; paper 2.34k), rho_max = {q.rho_max[0]:.4f} at vertex {q.farthest_vertex}")
assert f"{q.q:.2f}" == "2.34" and f"{q.q:.4f}" == "2.3355"
assert q.limiting == "rotational" and q.farthest_vertex == [0]  # vertex A

# Mirtich and Canny's grasp: fingers at the vertices A, C, D, normals towards the centre.
acd = v[[0, 2, 3]]
K_acd = gq.spring_stiffness(acd, -acd / np.linalg.norm(acd, axis=1, keepdims=True), 1.0, 1.0)
q_acd = gq.stiffness_quality(K_acd, v).q
gain = 100 * (q.q / q_acd - 1)
print(f"Q(A, C, D) = {q_acd:.4f}k (paper 1.98k); the grasp at lambda = 1 is {gain:.2f} % stiffer (paper 18 %)")
assert f"{q_acd:.2f}" == "1.98" and f"{gain:.0f}" == "18"

# Q is homogeneous in k: doubling every spring doubles Q.
K2, _ = example1(1.0, k=2.0)
assert abs(gq.stiffness_quality(K2, v).q - 2 * q.q) < 1e-12
