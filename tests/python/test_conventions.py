"""The one argument convention of graspq's Python API (docs/design.md,
"Arguments"), asserted by introspection so that it cannot regress: the array functions take
their data positionally and every option by keyword, with the same defaults everywhere; an
option passed positionally is a TypeError."""

import inspect
import warnings

import numpy as np
import pytest

import graspq as gq

P = inspect.Parameter

#: The functions over grasps given as arrays, and their positional data.
ARRAY_FUNCTIONS = {
    "distance_batch": ("points", "normals"),
    "min_friction_batch": ("points", "normals"),
    "robust_quality": ("points", "normals"),
    "robust_quality_batch": ("points", "normals"),
    "score": ("object", "points", "normals"),
    "score_batch": ("object", "points", "normals"),
    "optimize_grasp": ("object", "contact_types"),
}

#: The options shared across functions, and their one default.
DEFAULTS = {"mu": 0.5, "mu_s": 0.0, "contact": "pcwf", "criterion": "w1", "tol": None, "threads": None}

#: Where `mu` (and `mu_s`) are required: they define the thing built, so they have no default.
REQUIRED_MU = {"Contact.pcwf", "Contact.sfcl", "Contact.sfce", "Mesh.sample_antipodal"}


def public_callables():
    """(qualified name, callable) of every public function and method of graspq."""
    for name in gq.__all__:
        obj = getattr(gq, name)
        if isinstance(obj, type):
            if issubclass(obj, BaseException):
                continue
            for m, attr in vars(obj).items():
                if (not m.startswith("_") or m == "__new__") and callable(attr):
                    yield f"{name}.{m}", getattr(obj, m)
        elif callable(obj):
            yield name, obj


def signature(f):
    try:
        return inspect.signature(f)
    except (TypeError, ValueError):
        return None


def test_every_public_callable_has_a_signature():
    missing = [name for name, f in public_callables() if signature(f) is None]
    assert missing == []


@pytest.mark.parametrize("name", sorted(ARRAY_FUNCTIONS))
def test_array_functions_take_only_their_data_positionally(name):
    params = list(signature(getattr(gq, name)).parameters.values())
    data = ARRAY_FUNCTIONS[name]
    assert [p.name for p in params if p.kind != P.KEYWORD_ONLY] == list(data)
    assert all(p.kind == P.POSITIONAL_OR_KEYWORD and p.default is P.empty for p in params[: len(data)])
    for p in params[len(data):]:
        assert p.kind == P.KEYWORD_ONLY, (name, p.name)
        if p.name in DEFAULTS:
            assert p.default == DEFAULTS[p.name], (name, p.name, p.default)


def test_shared_options_have_one_default_and_are_keywords_in_every_function():
    required = set()
    for name, f in public_callables():
        for p in signature(f).parameters.values():
            if p.name in ("mu", "mu_s") and p.default is P.empty:
                required.add(name)
                continue
            if p.name in ("mu", "mu_s"):
                assert p.kind == P.KEYWORD_ONLY and p.default == DEFAULTS[p.name], (name, p)
            if "." not in name and p.name in DEFAULTS:  # module functions
                assert p.kind == P.KEYWORD_ONLY and p.default == DEFAULTS[p.name], (name, p)
    assert required == REQUIRED_MU


def test_every_module_function_with_a_shared_option_is_an_array_function():
    with_options = {name for name, f in public_callables() if "." not in name
                    and set(signature(f).parameters) & set(DEFAULTS)}
    assert with_options == set(ARRAY_FUNCTIONS)


def cuboid_batch():
    mesh = gq.Box([0, 0, 0], [1.0, 0.7, 0.5]).to_mesh(4)
    p, n = mesh.sample_contacts(8, seed=3)
    return mesh, p.reshape(2, 4, 3), n.reshape(2, 4, 3)


def test_mu_defaults_to_one_half_everywhere():
    mesh, p, n = cuboid_batch()
    d = gq.distance_batch(p, n)
    assert np.array_equal(d, gq.distance_batch(p, n, mu=0.5))
    assert np.array_equal(gq.score_batch(mesh, p, n, stiffness=False).w1, d)
    assert gq.robust_quality(p[0], n[0], samples=2).mean == d[0]


def test_options_passed_positionally_are_type_errors():
    mesh, p, n = cuboid_batch()
    with pytest.raises(TypeError, match=r"distance_batch\(\) takes 2 positional arguments \(points, normals\) and 3"):
        gq.distance_batch(p, n, 0.3)
    with pytest.raises(TypeError, match=r"score_batch\(\) takes 3 positional arguments \(object, points, normals\)"):
        gq.score_batch(mesh, p, n, "pcwf")
    with pytest.raises(TypeError, match="every option is keyword-only"):
        gq.robust_quality(p[0], n[0], 0.3, samples=2)
    with pytest.raises(TypeError, match="every option is keyword-only"):
        gq.min_friction_batch(p, n, "pcwf")
    with pytest.raises(TypeError, match=r"optimize_grasp\(\) takes 2 positional arguments"):
        gq.optimize_grasp(mesh, ["pcwf"] * 3, None)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the keyword forms do not warn
        gq.distance_batch(p, n, mu=0.3)
        gq.score(mesh, p[0], n[0], mu=0.3, stiffness=False)


def test_bad_calls_raise_type_errors_as_a_python_function_does():
    mesh, p, n = cuboid_batch()
    with pytest.raises(TypeError, match="multiple values for argument 'points'"):
        gq.distance_batch(p, n, points=p)
    with pytest.raises(TypeError, match="unexpected keyword argument 'nu'"):
        gq.distance_batch(p, n, nu=0.3)
    with pytest.raises(TypeError, match="takes 2 positional arguments"):
        gq.min_friction_batch(p, n, "pcwf", 0.0, 1, "extra")
    with pytest.raises(TypeError, match="missing a required argument: 'normals'"):
        gq.distance_batch(p)


@pytest.mark.parametrize("name", sorted(ARRAY_FUNCTIONS))
def test_the_array_functions_pickle_by_reference(name):
    import pickle

    f = getattr(gq, name)
    assert pickle.loads(pickle.dumps(f)) is f
    assert f.__doc__ and f.__name__ == name
