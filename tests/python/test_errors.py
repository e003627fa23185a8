"""The exception hierarchy of the wheel, and every class raised by a real call.

Every input error is a ValueError subclass of `GraspqError`; files that cannot be read raise
`OSError` subclasses, interrupted calls `KeyboardInterrupt`, and buffers that cannot be allocated
`MemoryError`. `gq.ERROR_CLASSES` maps each
kind of the core to its class; `TRIGGERS` below raises each of them through the public API.
"""

from pathlib import Path
from typing import Callable

import numpy as np
import pytest

import graspq as gq
from helpers import delivered_after, regular

NAN = float("nan")


def interrupt_a_long_fixture() -> None:
    # Ctrl-C (simulated SIGINT) while a 200-gon's 1.3 million edge triplets are searched.
    with delivered_after(0.3):
        gq.optimal_fixture(regular(200))


def bad_obj(tmp: Path) -> None:
    f = tmp / "bad.obj"
    f.write_text("v 0 0 0\nf 1 2 x\n")
    gq.Mesh.load(f)


E = [0.0, 0.0, 1.0]
TRIGGERS: dict[str, tuple[Callable[[Path], object], str]] = {
    "NonFinite": (lambda t: gq.Contact.pcwf([NAN, 0, 0], E, 0.5), "p[0] is not finite"),
    "Shape": (lambda t: gq.Contact.pcwf([0, 0, 0, 0], [0, 0, 1, 0], 0.5), "p has shape (4,)"),
    "Empty": (lambda t: gq.Grasp([]), "contacts is empty"),
    "NotSymmetric": (
        lambda t: gq.principal_stiffness([[1, 2, 0], [0, 1, 0], [0, 0, 1]]),
        "K is not symmetric",
    ),
    "NotPositiveDefinite": (
        lambda t: gq.principal_stiffness(-np.eye(3)),
        "is not positive definite",
    ),
    "OutOfRange": (lambda t: gq.Contact.pcwf([0, 0, 0], E, -1.0), "mu[0] must be >= 0 (got -1)"),
    "NotUnit": (lambda t: gq.Contact.fpc([0, 0, 0], [0, 0, 2]), "normals[0] has norm 2"),
    "Degenerate": (
        lambda t: gq.Grasp([gq.Contact.fpc([0, 0, 0], E), gq.Contact.fpc([0, 0, 0], E)]),
        "contacts is degenerate",
    ),
    "NotOrthogonal": (
        lambda t: gq.Contact.fpc([0, 0, 0], E, tangent=E),
        "tangents[0] is not orthogonal",
    ),
    "UnknownName": (
        lambda t: gq.Grasp(
            [gq.Contact.fpc([0, 0, 0], E), gq.Contact.fpc([1, 0, 0], E)]
        ).distance("W3"),
        'criterion "W3" is not known; expected one of "w1", "wm"',
    ),
    "Parse": (bad_obj, "cannot parse "),
    "ResourceLimit": (
        lambda t: gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(1).sample_contacts(10**9),
        "n = 1000000000 exceeds the limit of 10000000: 1000000000 samples would need 56.0 GB",
    ),
    "Io": (lambda t: gq.Mesh.load(t / "missing.stl"), "No such file or directory"),
    "AllocationFailed": (
        lambda t: gq.distance_batch(np.broadcast_to(np.eye(3)[None], (10**13, 3, 3)), np.eye(3), mu=0.5),
        "cannot allocate 720.0 TB for points (90000000000000 × 8 B)",
    ),
    "Interrupted": (lambda t: interrupt_a_long_fixture(), ""),
}


def test_base_is_value_error() -> None:
    # A real input error is caught as a ValueError and as the base class, and is exactly its
    # kind's class.
    with pytest.raises(ValueError) as e:
        gq.Grasp([])
    assert isinstance(e.value, gq.GraspqError) and type(e.value) is gq.EmptyError
    assert gq.GraspqError.__mro__[1] is ValueError
    assert gq.GraspqError.__name__ == "GraspqError"


def test_every_kind_has_a_class_and_a_trigger() -> None:
    assert set(gq.ERROR_CLASSES) == set(TRIGGERS)
    assert gq.ERROR_CLASSES["Io"] is OSError
    assert gq.ERROR_CLASSES["Interrupted"] is KeyboardInterrupt
    assert gq.ERROR_CLASSES["AllocationFailed"] is MemoryError
    builtin = ("Io", "Interrupted", "AllocationFailed")
    for kind, cls in gq.ERROR_CLASSES.items():
        if kind in builtin:
            continue
        assert cls is getattr(gq, kind + "Error")
        assert issubclass(cls, gq.GraspqError) and issubclass(cls, ValueError), kind
        assert cls.__name__ == kind + "Error"
    # and no error class without a core kind
    classes = {
        name
        for name, obj in vars(gq).items()
        if isinstance(obj, type) and issubclass(obj, gq.GraspqError) and obj is not gq.GraspqError
    }
    assert classes == {k + "Error" for k in gq.ERROR_CLASSES if k not in builtin}


@pytest.mark.parametrize("kind", sorted(TRIGGERS))
def test_every_class_is_raised(kind: str, tmp_path: Path) -> None:
    call, message = TRIGGERS[kind]
    with pytest.raises(gq.ERROR_CLASSES[kind]) as e:
        call(tmp_path)
    assert message in str(e.value)
    if kind == "Io":
        assert isinstance(e.value, FileNotFoundError)
        assert e.value.filename == str(tmp_path / "missing.stl")
    # An input error is not also a file error, and the other way round.
    if kind not in ("Io", "Interrupted"):
        assert not isinstance(e.value, OSError)
    if kind == "AllocationFailed":
        assert not isinstance(e.value, ValueError)


def test_version_matches_package_metadata() -> None:
    from importlib.metadata import version

    assert gq.__version__ == version("graspq")


def test_wheel_not_shadowed_by_source_tree() -> None:
    # The compiled module must come from site-packages, not from a stray build in the repo.
    assert "site-packages" in gq.__file__
