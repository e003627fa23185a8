"""LBR Example 4: the optimal four-finger fixture of a quadrilateral.

Lin, Burdick & Rimon (2000), section V, Example 4 (Fig. 7): frictionless fingers of stiffness
k on the quadrilateral (0, 0), (1, 0), (0.7, 0.6), (0.15, 0.45). The paper prints
sigma_min = 1.684k, mu_eq = 1.882k, Q = 1.684k and the centre of compliance (0.5, 0.125)b.
graspq searches every admissible edge combination and certifies the global optimum.

Run: python examples/fixture.py
"""

import numpy as np

import graspq as gq

QUAD = [[0.0, 0.0], [1.0, 0.0], [0.7, 0.6], [0.15, 0.45]]

r = gq.optimal_fixture(QUAD, fingers=4, k=1.0)
print(f"status {r.status}, Q = {r.q:.4f}k, sigma = {np.round(r.sigma, 4)}, mu_eq = {r.mu_eq:.4f}k")
print(f"centre of compliance {np.round(r.center, 4)}, edges {r.edges}, certified gap {r.gap:.1e}")
assert r.found and r.status == "optimal"
assert f"{r.q:.3f}" == "1.684" and f"{r.q:.4f}" == "1.6838"  # the paper's 1.684k
assert f"{r.sigma[0]:.3f}" == "1.684" and f"{r.mu_eq:.3f}" == "1.882"
assert r.limiting == "translational"  # Q = sigma_min
np.testing.assert_allclose(r.center, [0.5, 0.125], atol=1e-6)
assert r.edges == [0, 0, 1, 3]  # two fingers on the base, one each on edges 1 and 3
assert r.gap <= 1e-6

# Q is in units of k, and the four-finger model does not depend on the size b of the polygon.
r3 = gq.optimal_fixture(QUAD, fingers=4, k=3.0)
r_big = gq.optimal_fixture(np.array(QUAD) * 2.5, fingers=4, k=1.0)
print(f"k = 3: Q = {r3.q:.4f}; b = 2.5: Q = {r_big.q:.4f}, centre {np.round(r_big.center, 4)}")
assert abs(r3.q - 3.0 * r.q) <= 1e-6 * r3.q
assert abs(r_big.q - r.q) <= 1e-6 * r.q
np.testing.assert_allclose(r_big.center, [1.25, 0.3125], atol=1e-5)

# One row per admissible edge combination, best first.
best = r.table[0]
print(f"{len(r.table)} admissible combinations; the best {best.edges} is {best.status}")
assert best.edges == r.edges and best.q == r.q
assert all(a.q >= b.q for a, b in zip(r.table, r.table[1:]))

svg = r.svg(title="LBR Example 4")
assert svg.startswith("<svg")
