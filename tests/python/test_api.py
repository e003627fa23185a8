"""The wheel's public surface: `__all__` is exactly what the compiled module exports, every public
function, class, method and property has a docstring (naming the paper equation where there is
one), and the names of choices are the core's (one parser, quoting the string given)."""

import inspect
import re

import numpy as np
import pytest

import graspq as gq
from graspq import _graspq

# Not documented by a docstring of its own: module data.
DATA = {"__version__", "ERROR_CLASSES"}


def test_all_is_exactly_the_native_modules_public_names() -> None:
    native = {n for n in dir(_graspq) if not n.startswith("_")} | {"__version__"}
    assert set(gq.__all__) == native
    assert len(gq.__all__) == len(set(gq.__all__))
    # the array functions are the native ones behind the keyword convention (graspq/_keywords.py)
    wrapped = {"distance_batch", "min_friction_batch", "robust_quality", "robust_quality_batch", "score",
               "score_batch", "optimize_grasp"}
    for name in gq.__all__:
        if name in wrapped:
            assert getattr(gq, name).__name__ == name and getattr(gq, name).__doc__ == getattr(_graspq, name).__doc__
        else:
            assert getattr(gq, name) is getattr(_graspq, name), name


def public_members(cls: type) -> list[str]:
    return [n for n, _ in inspect.getmembers(cls) if not n.startswith("_")]


def test_every_public_name_has_a_docstring() -> None:
    missing = []
    for name in sorted(set(gq.__all__) - DATA):
        obj = getattr(gq, name)
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            for m in public_members(obj):
                if not (getattr(obj, m).__doc__ or "").strip():
                    missing.append(f"{name}.{m}")
    assert missing == []


# The functions whose docstrings must cite the equation (or definition) they implement.
CITES = {
    "spring_stiffness": "LBR",
    "frictionless_stiffness": "LBR",
    "hertz_stiffness": "Hertz",
    "three_finger_stiffness": "Lemma 3",
    "transform_stiffness": "eqs. 1, 3",
    "principal_stiffness": "Definition 1",
    "stiffness_quality": "Definition 2",
    "max_deflection": "K⁻¹",
    "distance_batch": "eqs. 36–37",
    "optimal_fixture": "LBR V",
    "score": "eqs. 36–37",
    "score_batch": "score",
    "optimize_grasp": "ZQ Example 2",
}


@pytest.mark.parametrize("name", sorted(CITES))
def test_docstrings_name_their_equation(name: str) -> None:
    assert CITES[name] in getattr(gq, name).__doc__


def test_grasp_methods_cite_zq() -> None:
    for m, eq in [("distance", "eqs. 36–37"), ("objective", "eqs. 46–47"), ("q_wm_enumerated", "eqs. 39–40")]:
        assert eq in getattr(gq.Grasp, m).__doc__, m


def test_unknown_names_list_the_accepted_ones() -> None:
    p = np.tile([[1.0, 0, 0], [-1.0, 0, 0]], (2, 1, 1))
    cases = [
        (lambda: gq.distance_batch(p, -p, mu=0.5, contact="soft"), "contact", '"fpc", "pcwf", "sfcl", "sfce"'),
        (lambda: gq.distance_batch(p, -p, mu=0.5, criterion="w2"), "criterion", '"w1", "wm"'),
        (
            lambda: gq.optimize_grasp(gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(2), ["pcwf"], criterion="Q2"),
            "criterion",
            '"w1", "wm", "q"',
        ),
        (lambda: gq.score(gq.Sphere([0, 0, 0], 1), [[1, 0, 0]], [[-1, 0, 0]], contact="x"), "contact", '"fpc"'),
    ]
    for call, item, names in cases:
        with pytest.raises(gq.UnknownNameError) as e:
            call()
        m = re.match(r'^(\w+) "([^"]*)" is not known; expected one of (.*)$', str(e.value))
        assert m is not None, str(e.value)
        assert m.group(1) == item and m.group(3).startswith(names)


def test_typed_results_have_reprs() -> None:
    s = gq.Sphere([0, 0, 0], 1.0)
    pts = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0], [0, -1.0, 0], [0, 0, 1.0]])
    r = gq.score(s, pts, -pts, mu=0.5)
    assert repr(r).startswith("Score(w1=") and f"force_closure={r.force_closure}" in repr(r)
    b = gq.score_batch(s, pts[None], -pts[None], mu=0.5)
    assert repr(b) == "ScoreBatch(grasps=1)"
    row = gq.optimal_fixture([[0, 0], [1, 0], [0.7, 0.6], [0.15, 0.45]], fingers=4).table[0]
    assert repr(row).startswith("FixtureRow(edges=[0, 0, 1, 3]")
