"""A grasp on a trimesh mesh: hand trimesh's arrays to graspq, score, sample and search.

graspq.Mesh(vertices, faces) takes trimesh's float64 (n, 3) vertices and int64 (m, 3) faces as
they are. On ZQ Example 1's cuboid (80 x 30 x 30, Zheng & Qian 2009, section 5) the paper's
optimal grasp, two antipodal couples of point contacts with friction mu = 0.2 at the ends of
the long faces, has d(0, W_c^1) = -2.8854 and d(0, W_c^M) = -11.4535 (docs/papers.md). The
invariant distances do not change when the object and its grasp are moved together; an
antipodal pair of point contacts is never force closure (d = 0), a pair of soft fingers is.

Run: python examples/trimesh_grasp.py  (needs trimesh: pip install trimesh)
"""

import numpy as np
import trimesh

import graspq as gq

box = trimesh.creation.box(extents=[80.0, 30.0, 30.0])  # centred at the origin
mesh = gq.Mesh(box.vertices, box.faces)
print(f"trimesh box: volume {mesh.volume:.1f}, area {mesh.area:.1f}, max radius {mesh.max_radius:.4f}")
assert abs(mesh.volume - box.volume) < 1e-9 * box.volume and abs(mesh.volume - 72000.0) < 1e-6
np.testing.assert_allclose(mesh.center_of_mass, box.center_mass, atol=1e-9)

# ZQ Example 1's optimal grasp, scored with a full certificate (tol=1e-10).
points = np.array([[40.0, 15.0, 0.0], [40.0, -15.0, 0.0], [-40.0, 0.0, 15.0], [-40.0, 0.0, -15.0]])
normals = np.array([[0.0, -1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0, 1.0]])
s = gq.score(mesh, points, normals, mu=0.2, tol=1e-10)
print(f"ZQ Example 1 on the trimesh box: d(0, W_c^1) = {s.w1:.4f}, d(0, W_c^M) = {s.wm:.4f}, "
      f"force closure {s.force_closure}, Q = {s.q:.4f}")
assert f"{s.w1:.4f}" == "-2.8854" and f"{s.wm:.4f}" == "-11.4535" and s.force_closure

# Move the object and its grasp together (a rotation and a translation): the invariant
# distances and Q stay; GraspIt!'s frame follows the centre of mass, so it stays too.
T = trimesh.transformations.concatenate_matrices(
    trimesh.transformations.translation_matrix([12.0, -5.0, 30.0]),
    trimesh.transformations.rotation_matrix(0.7, [1.0, 2.0, 3.0]),
)
moved = box.copy()
moved.apply_transform(T)
R, t = T[:3, :3], T[:3, 3]
s_moved = gq.score(gq.Mesh(moved.vertices, moved.faces), points @ R.T + t, normals @ R.T, mu=0.2, tol=1e-10)
print(f"moved: d(0, W_c^1) = {s_moved.w1:.4f}, d(0, W_c^M) = {s_moved.wm:.4f}, Q = {s_moved.q:.4f}")
for name in ("w1", "wm", "w1_graspit", "wm_graspit", "q"):
    a, b = getattr(s, name), getattr(s_moved, name)
    assert abs(a - b) <= 1e-8 * abs(a), (name, a, b)

# The box's mirror symmetry: the mirrored grasp (x -> -x) is as good.
M = np.diag([-1.0, 1.0, 1.0])
s_mirror = gq.score(mesh, points @ M, normals @ M, mu=0.2, tol=1e-10)
assert abs(s_mirror.w1 - s.w1) <= 1e-8 * abs(s.w1) and abs(s_mirror.wm - s.wm) <= 1e-8 * abs(s.wm)

# Antipodal pairs sampled on the mesh: two point contacts give a flat wrench set (d = 0, no
# force closure); two soft fingers at the same points resist the torque about their axis.
pairs, pair_normals = mesh.sample_antipodal(20, mu=0.5, seed=1)
hard = [gq.score(mesh, pr, nr, mu=0.5, stiffness=False) for pr, nr in zip(pairs, pair_normals)]
soft = [gq.score(mesh, pr, nr, contact="sfcl", mu=0.5, mu_s=2.0, stiffness=False)
        for pr, nr in zip(pairs, pair_normals)]
print(f"{len(pairs)} antipodal pairs: point contacts max d = {max(h.w1 for h in hard):.4f}, "
      f"soft fingers force closure {sum(x.force_closure for x in soft)} of {len(soft)}")
assert all(h.w1 == 0.0 and not h.force_closure for h in hard)
assert all(x.force_closure for x in soft)

# A search for four contacts along the surface, from seeded starts.
best = gq.optimize_grasp(mesh, ["pcwf"] * 4, criterion="w1", starts=4, seed=0, mu=0.5)
check = gq.score(mesh, best.points, best.normals, mu=0.5, tol=1e-10)
print(f"search: best d(0, W_c^1) = {best.value:.4f} (trial {best.best} of {len(best.history)}), "
      f"re-scored {check.w1:.4f}")
assert best.value < 0 and check.force_closure
assert best.value <= min(t.start_value for t in best.history) + 1e-9
assert abs(check.w1 - best.value) <= 1e-2 * abs(check.w1)  # the search certifies to tol 1e-3
assert best.svg().startswith("<svg") and best.ply().startswith("ply")
