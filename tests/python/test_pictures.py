"""A search result draws itself: `SearchResult.svg()` (three orthographic views) and `.ply()`."""

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import graspq as gq

SVG = "{http://www.w3.org/2000/svg}"


def by_class(root, name):
    return [e for e in root.iter() if e.get("class") == name]


def test_a_mesh_search_draws_its_contacts_where_they_are(tmp_path):
    m = gq.Box([0, 0, 0], [40, 15, 15]).to_mesh(3)
    r = gq.optimize_grasp(m, ["pcwf", "pcwf", "sfcl"], criterion="w1", starts=2, seed=5, mu=0.3, mu_s=0.2, max_iter=8)
    path = tmp_path / "best.svg"
    text = r.svg(path, title="three fingers on a box")
    assert path.read_text() == text
    root = ET.fromstring(text)
    assert root.tag == SVG + "svg"
    dots = by_class(root, "contact")
    assert len(dots) == 3 * 3  # three contacts in each of three views
    assert len(by_class(root, "silhouette")) == 3  # one body in each view
    for d in dots:
        i = int(d.get("data-index"))
        xyz = [float(d.get(a)) for a in ("data-x", "data-y", "data-z")]
        np.testing.assert_allclose(xyz, r.points[i], atol=1e-3)
    assert "three fingers on a box" in text
    assert f"best value {r.value:.6f}" in text
    # the PLY: the box's triangles plus a marker and a cone per contact
    ply = r.ply(tmp_path / "best.ply")
    head, body = ply.split("end_header\n")
    assert head.startswith("ply\nformat ascii 1.0\n")
    nv = int(next(l.split()[2] for l in head.splitlines() if l.startswith("element vertex")))
    nf = int(next(l.split()[2] for l in head.splitlines() if l.startswith("element face")))
    assert len(body.splitlines()) == nv + nf
    assert nf > len(m.faces)
    assert sum(l.startswith("comment contact ") for l in head.splitlines()) == 3


def test_a_primitive_search_draws_the_primitives_or_the_bodies_given():
    s = gq.Sphere([0, 0, 0], 10)
    r = gq.optimize_grasp([s, s, s], ["pcwf"] * 3, criterion="w1", starts=1, seed=0, mu=0.5, max_iter=4)
    root = ET.fromstring(r.svg())
    assert len(by_class(root, "silhouette")) == 3 * 3  # each primitive, each view
    box = gq.Box([0, 0, 0], [10, 10, 10]).to_mesh(1)
    root = ET.fromstring(r.svg(bodies=[box]))
    assert len(by_class(root, "silhouette")) == 3
    # the contacts are on the sphere: |p| = 10 in every view's data
    for d in by_class(root, "contact"):
        xyz = np.array([float(d.get(a)) for a in ("data-x", "data-y", "data-z")])
        assert math.isclose(np.linalg.norm(xyz), 10.0, rel_tol=1e-4)


def test_a_picture_that_cannot_be_written_is_an_os_error(tmp_path):
    m = gq.Box([0, 0, 0], [4, 1, 1]).to_mesh(1)
    r = gq.optimize_grasp(m, ["pcwf"] * 2, starts=1, max_iter=1)
    with pytest.raises(FileNotFoundError, match="dir.svg"):
        r.svg(tmp_path / "no" / "such" / "dir.svg")
