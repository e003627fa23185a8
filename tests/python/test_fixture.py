"""graspq.optimal_fixture: LBR V from Python (Examples 2, 4, 5), the table, the SVG, and one test
per input error."""

import math
import xml.dom.minidom

import numpy as np
import pytest

import graspq as gq

QUAD = [[0.0, 0.0], [1.0, 0.0], [0.7, 0.6], [0.15, 0.45]]
S3 = math.sqrt(3.0)
HEX_NOTCHED = [
    [0.5, S3 / 2],
    [-0.5, S3 / 2],
    [-0.625, 3 * S3 / 8],
    [-0.375, S3 / 8],
    [-1.0, 0.0],
    [-0.5, -S3 / 2],
    [0.5, -S3 / 2],
    [1.0, 0.0],
    [0.375, S3 / 8],
    [0.625, 3 * S3 / 8],
]


def test_example4_four_fingers():
    r = gq.optimal_fixture(QUAD, fingers=4)
    assert r.found and r.status == "optimal"
    assert f"{r.sigma[0]:.3f}" == "1.684"
    assert f"{r.mu_eq:.3f}" == "1.882"
    assert f"{r.q:.3f}" == "1.684"
    assert r.limiting == "translational"
    np.testing.assert_allclose(r.center, [0.5, 0.125], atol=1e-6)
    assert r.edges == [0, 0, 1, 3]
    assert r.points.shape == (4, 2) and r.points.flags["C_CONTIGUOUS"]
    assert r.gap <= 1e-6
    assert abs(r.preloads.sum() - 1.0) < 1e-12
    # The table: one row per admissible combination, best first, with its edges and q.
    t = r.table
    assert t[0].edges == [0, 0, 1, 3] and t[0].q == r.q
    assert [e.q for e in t] == sorted((e.q for e in t), reverse=True)
    np.testing.assert_array_equal(t[0].points, r.points)
    np.testing.assert_array_equal(t[0].center, r.center)
    assert t[0].mu_eq == r.mu_eq and t[0].q <= t[0].q_upper <= t[0].q * (1 + 1e-6)
    assert t[0].sigma_min == pytest.approx(r.sigma[0], rel=1e-12)
    for e in t:
        # Q = min(σ_min, μ_eq) (Definition 2) where the combination has a grasp, else 0
        if e.status in ("optimal", "supremum on boundary"):
            assert e.mu_eq is not None and e.q == pytest.approx(min(e.sigma_min, e.mu_eq), rel=1e-12)
            assert e.points.shape == (4, 2) and len(e.intervals) == 4
        else:
            assert e.q == 0 and e.mu_eq is None and e.center is None and e.points.shape == (0, 2)


def test_example2_three_fingers_and_scaling_with_preload_and_size():
    for b, f_t in [(1.0, 1.0), (2.0, 3.0)]:
        v = np.array(HEX_NOTCHED) * b
        r = gq.optimal_fixture(v, fingers=3, k=10.0, f_total=f_t)
        assert r.edges == [0, 4, 6]
        assert abs(r.q - S3 / 2 * f_t / b) < 1e-7
        assert abs(r.rho_max - b) < 1e-7 * b
        assert r.gap == 0.0
        other = next(e for e in r.table if e.edges == [1, 5, 9])
        assert abs(other.q - 6 * S3 / 19 * f_t / b) < 1e-7
        # the concurrency point (the centre) lies in the region S of concurrency points, a
        # convex polygon: on the inner side of each of its edges
        reg, c = r.region, r.center
        assert c is not None and len(reg) >= 3
        e = np.roll(reg, -1, axis=0) - reg
        side = e[:, 0] * (c[1] - reg[:, 1]) - e[:, 1] * (c[0] - reg[:, 0])
        assert np.all(side * np.sign(side.sum()) >= -1e-9 * b * b)


def test_example5_rectangle_and_per_edge_stiffness():
    rect = [[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]]
    r = gq.optimal_fixture(rect, fingers=4, k=1.0)
    assert abs(r.q - 2.0) < 1e-9
    # Per-edge k: doubling every edge doubles Q.
    r2 = gq.optimal_fixture(rect, fingers=4, k=np.full(4, 2.0))
    assert abs(r2.q - 4.0) < 1e-8


def test_clockwise_input_keeps_input_edge_indices():
    cw = QUAD[:1] + QUAD[1:][::-1]
    r = gq.optimal_fixture(cw, fingers=4)
    assert abs(r.q - gq.optimal_fixture(QUAD, fingers=4).q) < 1e-9
    # Edge i of the clockwise list is edge 3 - i of the counter-clockwise one.
    assert sorted(r.edges) == sorted(3 - e for e in [0, 0, 1, 3])


def test_no_admissible_combination_is_a_result():
    r = gq.optimal_fixture([[0, 0], [1, 0], [1, 1], [0, 1]], fingers=3)
    assert not r.found
    assert r.status == "no admissible combination"
    assert r.q == 0.0 and r.points.shape == (0, 2) and r.edges == [] and r.center is None
    assert "no admissible combination" in r.svg()


def test_svg_is_well_formed():
    for n in (3, 4):
        svg = gq.optimal_fixture(QUAD, fingers=n).svg(title="quad <&>")
        doc = xml.dom.minidom.parseString(svg)
        assert doc.documentElement.tagName == "svg"
        assert len(doc.getElementsByTagName("circle")) >= n + 2


@pytest.mark.parametrize(
    "kwargs, exc, text",
    [
        (dict(vertices=[[0, 0], [1, 0]]), gq.DegenerateError, "at least 3 vertices"),
        (dict(vertices=[[0, 0], [1, 0], [1, 1], [1, 0]]), gq.DegenerateError, "coincide"),
        (dict(vertices=[[0, 0], [1, 1], [2, 2]]), gq.DegenerateError, "collinear"),
        (dict(vertices=[[0, 0], [2, 2], [2, 0], [0, 2]]), gq.DegenerateError, "not simple"),
        (dict(vertices=[[0, 0], [1, np.nan], [0, 1]]), gq.NonFiniteError, "vertices[1, 1] is not finite"),
        (dict(vertices=QUAD, finger_radius=-1.0), gq.OutOfRangeError, "finger_radius"),
        (dict(vertices=QUAD, k=0.0), gq.OutOfRangeError, "k[0] must be > 0"),
        (dict(vertices=QUAD, k=[1.0, 1.0, -1.0, 1.0]), gq.OutOfRangeError, "k[2]"),
        (dict(vertices=QUAD, f_total=0.0), gq.OutOfRangeError, "f_total"),
        (dict(vertices=QUAD, fingers=5), gq.OutOfRangeError, "fingers"),
        (dict(vertices=QUAD, k=[1.0, 2.0]), gq.ShapeError, "(4,)"),
        (dict(vertices=[[0, 0, 0], [1, 0, 0], [0, 1, 0]]), gq.ShapeError, "vertices"),
    ],
)
def test_errors(kwargs, exc, text):
    with pytest.raises(exc) as info:
        gq.optimal_fixture(**kwargs)
    assert text in str(info.value)
    assert isinstance(info.value, ValueError)
