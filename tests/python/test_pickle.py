"""Pickling and copying: every class graspq exports round-trips through
pickle, copy.copy and copy.deepcopy with every field equal bit for bit, and a result comes back
from a spawned multiprocessing pool. The test enumerates graspq's classes, so a new class
without a case here fails it."""

import copy
import math
import multiprocessing
import pathlib
import pickle

import numpy as np
import pytest

import graspq as gq

OBJECTS = pathlib.Path(__file__).resolve().parents[2] / "examples" / "objects"
EXCEPTIONS = {n for n in gq.__all__ if isinstance(getattr(gq, n), type) and issubclass(getattr(gq, n), BaseException)}
CLASSES = {n for n in gq.__all__ if isinstance(getattr(gq, n), type)} - EXCEPTIONS


def four(kind="sfce"):
    a = np.array([0.0, 1.7, 3.1, 4.6])
    p = np.stack([np.cos(a), np.sin(a), 0.3 * np.sin(2 * a)], axis=1)
    n = -p + np.array([0.0, 0.0, 0.1])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    make = {"fpc": lambda q, m: gq.Contact.fpc(q, m), "pcwf": lambda q, m: gq.Contact.pcwf(q, m, 0.4),
            "sfcl": lambda q, m: gq.Contact.sfcl(q, m, 0.4, 0.05), "sfce": lambda q, m: gq.Contact.sfce(q, m, 0.4, 0.05)}
    return p, n, [make[kind](q, m) for q, m in zip(p, n)]


def grasps():
    p, n, cs = four()
    planar = gq.Grasp([gq.Contact.pcwf([1.0, 0.1], [-1.0, 0.0], 0.3), gq.Contact.pcwf([-1.0, 0.0], [1.0, 0.0], 0.3),
                       gq.Contact.fpc([0.0, -1.0], [0.0, 1.0])])
    return [gq.Grasp(cs), gq.Grasp(four("pcwf")[2], torque_origin=[0.1, 0.2, 0.3], length_scale=2.0), planar]


def stiffness():
    t = np.linspace(0, 2 * np.pi, 5, endpoint=False)
    v = np.stack([np.cos(t), np.sin(t)], axis=1)
    pts = 0.5 * (v + np.roll(v, -1, axis=0))[:3]
    nrm = -pts / np.linalg.norm(pts, axis=1, keepdims=True)
    return gq.spring_stiffness(pts, nrm, 1.0, 0.5), v


def search():
    return gq.optimize_grasp(gq.Mesh.load(OBJECTS / "cuboid.obj"), ["pcwf"] * 3, starts=2, max_iter=2)


def primitives():
    return [gq.Sphere([0.1, 0.2, 0.3], 1.5), gq.Ellipsoid([0, 0, 1], [1.0, 2.0, 0.5]),
            gq.Cylinder([0, 1, 0], (1.0, 0.5), (-1.0, 2.0)), gq.Box([1, 1, 1], [0.5, 1.0, 1.5])]


def mesh():
    return gq.Mesh.load(OBJECTS / "cuboid.obj")


def fixture():
    return gq.optimal_fixture([[0, 0], [1, 0], [0.7, 0.6], [0.15, 0.45]], fingers=4, k=[1.0, 2.0, 1.0, 1.5])


# Instances of every class: class name -> a function returning some (the variants that store
# different things: planar and spatial, invariant and classic frames, None fields).
CASES = {
    "Contact": lambda: [
        gq.Contact.fpc([0, 0, 1], [0, 0, -1]), gq.Contact.pcwf([1, 0, 0], [-1, 0, 0], 0.3, tangent=[0, 1, 0]),
        gq.Contact.sfcl([1, 2, 3], [0, 0, 1], 0.2, 0.01), gq.Contact.sfce([1, 2, 3], [0, 1, 0], 0.2, 0.01),
        gq.Contact.pcwf([1.0, 0.5], [0.0, -1.0], 0.7), gq.Contact.fpc([1.0, 0.5], [-1.0, 0.0]),
    ],
    "Grasp": grasps,
    "Distance": lambda: [g.distance(criterion) for g in grasps() for criterion in ("w1", "wm")],
    "Ray": lambda: [grasps()[0].ray([0, 0, -1, 0, 0, 0.1]), grasps()[0].ray([0, 0, 1, 0, 0, 0], criterion="wm")],
    "ContactForces": lambda: [grasps()[0].contact_forces([0, 0, -1, 0, 0, 0]),
                              grasps()[0].contact_forces([0, 0, -1, 0, 0.1, 0], objective="max")],
    "TaskScale": lambda: [grasps()[0].task_scale(ellipsoid=np.eye(6)),
                          grasps()[0].task_scale(wrenches=np.eye(6)[:2])],
    "RobustQuality": lambda: [gq.robust_quality(four()[0], four()[1], mu=0.4, position_sigma=0.02, samples=7, seed=3)],
    "PrincipalStiffness": lambda: [gq.principal_stiffness(stiffness()[0])],
    "StiffnessQuality": lambda: [gq.stiffness_quality(*stiffness())],
    "MaxDeflection": lambda: [gq.max_deflection(*stiffness())],
    "FixtureResult": lambda: [fixture()],
    "FixtureRow": lambda: [fixture().table[0], fixture().table[-1]],
    "Mesh": lambda: [mesh(), gq.Box([0, 0, 0], [1, 2, 3]).to_mesh(4)],
    "Primitive": primitives,
    "Sphere": lambda: primitives()[:1],
    "Ellipsoid": lambda: primitives()[1:2],
    "Cylinder": lambda: primitives()[2:3],
    "Box": lambda: primitives()[3:],
    "Score": lambda: [gq.score(mesh(), *grasp_on_cuboid()), gq.score(mesh(), *grasp_on_cuboid(), stiffness=False)],
    "ScoreBatch": lambda: [gq.score_batch(mesh(), *batch_on_cuboid()),
                           gq.score_batch(mesh(), *batch_on_cuboid(), stiffness=False)],
    "Trial": lambda: search().history,
    "SearchResult": lambda: [search()],
}


def grasp_on_cuboid():
    p, n = mesh().sample_contacts(4, seed=2)
    return p, n


def batch_on_cuboid():
    p, n = mesh().sample_contacts(12, seed=4)
    return p.reshape(3, 4, 3), n.reshape(3, 4, 3)


def state(x, depth=0):
    """Everything observable of ``x``, recursively, in a form compared with ``==`` bit for bit:
    floats by their bits (NaN equal to itself), arrays by dtype, shape and bytes, graspq objects
    by their class and every property (and the values their methods compute)."""
    assert depth < 6
    if isinstance(x, float):
        return ("float", np.float64(x).tobytes())
    if isinstance(x, np.ndarray):
        return ("array", x.dtype.str, x.shape, x.tobytes())
    if isinstance(x, (list, tuple)):
        return (type(x).__name__, tuple(state(v, depth + 1) for v in x))
    if isinstance(x, dict):
        return ("dict", tuple((k, state(v, depth + 1)) for k, v in sorted(x.items())))
    if type(x).__module__ == "graspq" or type(x).__name__ in CLASSES:
        props = {}
        for name in dir(type(x)):
            if name.startswith("_"):
                continue
            attr = getattr(type(x), name)
            if callable(attr):
                continue
            props[name] = state(getattr(x, name), depth + 1)
        props.update(computed(x))
        return (type(x).__name__, tuple(sorted(props.items())))
    return (type(x).__name__, x)


def computed(x):
    """What a class's methods compute, for the classes whose state is behind methods."""
    if isinstance(x, gq.Grasp):
        out = {"grasp_matrix": state(x.grasp_matrix()), "w1": state(x.distance("w1").d),
               "wm": state(x.distance("wm").d), "min_singular_value": state(x.min_singular_value())}
        if not x.planar:
            out["objective"] = state(x.objective(np.eye(6)[2], "wm"))
        return out
    if isinstance(x, gq.Contact):
        one = gq.Grasp([x], torque_origin=np.zeros(len(x.point)), length_scale=1.0)
        return {"repr": own_repr(x), "in_grasp": state(one.grasp_matrix())}
    if isinstance(x, gq.Primitive):
        params = np.floor(x.param_bounds.mean(axis=1))  # integral: a box's first parameter is a face
        return {"contact": state(x.contact(params)), "mesh": state(x.to_mesh(6).vertices)}
    if isinstance(x, gq.Mesh):
        return {"sample": state(x.sample_contacts(5, seed=1))}
    if isinstance(x, gq.FixtureResult):
        return {"svg": x.svg()}
    if isinstance(x, gq.SearchResult):
        # (not its svg(): the silhouettes' path order changes from one call to the next)
        return {"ply": x.ply()}
    return {"repr": own_repr(x)}


def own_repr(x):
    """``repr(x)`` if its class defines one (the default names the address)."""
    return repr(x) if type(x).__repr__ is not object.__repr__ else None


def test_every_class_has_a_case():
    assert CLASSES - set(CASES) == set(), "add a pickling case for these new classes"
    assert set(CASES) - CLASSES == set()


@pytest.mark.parametrize("name", sorted(CASES))
def test_pickle_copy_and_deepcopy_round_trip_every_field(name):
    objects = CASES[name]()
    assert objects and all(isinstance(o, getattr(gq, name)) for o in objects)
    for x in objects:
        want = state(x)
        for protocol in range(2, pickle.HIGHEST_PROTOCOL + 1):
            y = pickle.loads(pickle.dumps(x, protocol=protocol))
            assert type(y) is type(x) and y is not x
            assert state(y) == want, (name, protocol)
        for y in (copy.copy(x), copy.deepcopy(x)):
            assert type(y) is type(x) and state(y) == want, name


def test_a_nested_structure_and_nan_fields_round_trip():
    s = gq.score(mesh(), *grasp_on_cuboid(), stiffness=False)
    assert s.q is None
    r = gq.robust_quality(four()[0], four()[1], mu=0.0, samples=3)
    bundle = {"score": s, "robust": r, "grasps": grasps(), "mesh": mesh()}
    back = pickle.loads(pickle.dumps(bundle))
    assert state(back) == state(bundle)
    assert math.isfinite(back["robust"].mean) and back["robust"].p_interval == r.p_interval


@pytest.mark.parametrize("name", sorted(EXCEPTIONS))
def test_errors_pickle_as_their_class(name):
    cls = getattr(gq, name)
    e = cls("points[0, 1] is not finite (got nan)")
    back = pickle.loads(pickle.dumps(e))
    assert type(back) is cls and back.args == e.args


def test_a_corrupt_state_raises_instead_of_building_a_wrong_object():
    from graspq._pickle import _rebuild

    with pytest.raises(gq.UnknownNameError, match="pickled class"):
        _rebuild("NoSuchClass", ())
    with pytest.raises(gq.ShapeError, match="pickled contact"):
        _rebuild("Contact", ([1.0, 2.0, 3.0, 4.0], [0.0, 0.0, 1.0, 0.0], None, "fpc", 0.0, 0.0))
    with pytest.raises(ValueError, match="expected tuple of length 6"):
        _rebuild("Distance", ("not", "a", "distance"))
    with pytest.raises(TypeError):
        _rebuild("Distance", ("not", "a", "distance", "of", "six", "fields"))


def _distance_of(grasp):
    """In a spawned child: a grasp arrives pickled, its Distance goes back pickled."""
    return grasp, grasp.distance("wm")


def test_results_come_back_from_a_spawned_pool():
    g = grasps()[0]
    want = g.distance("wm")
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        (g_back, d), = pool.map(_distance_of, [g])
    assert isinstance(d, gq.Distance) and state(d) == state(want)
    assert state(g_back) == state(g)
