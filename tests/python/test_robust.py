"""Bad input, limits and interrupts from Python: integer arguments named when they are bad, limits,
files as OSError, batch errors indexed as passed, and Ctrl-C during long calls."""

import _thread
import errno
import os
import signal
import time

import numpy as np
import pytest

import graspq as gq
from helpers import delivered_after, regular


def cube() -> gq.Mesh:
    return gq.Box([0.0, 0.0, 0.0], [1.0, 1.0, 1.0]).to_mesh(2)


def pairs(b: int) -> tuple[np.ndarray, np.ndarray]:
    p = np.tile([[1.0, 0, 0], [-1.0, 0, 0]], (b, 1, 1))
    return p, -p


def grasp() -> gq.Grasp:
    return gq.Grasp(
        [gq.Contact.pcwf([1, 0, 0], [-1, 0, 0], 0.5), gq.Contact.pcwf([-1, 0, 0], [1, 0, 0], 0.5)]
    )


# ---- integers -------------------------------------------------------------------------------


def test_negative_and_huge_counts_name_the_argument() -> None:
    m = cube()
    with pytest.raises(gq.OutOfRangeError, match=r"^n\[0\] must be >= 0 \(got -1\)$"):
        m.sample_contacts(-1)
    with pytest.raises(gq.OutOfRangeError, match=r"^n\[0\] must be < 2\*\*64 \(got 1000000000000000000000000000000\)$"):
        m.sample_contacts(10**30)
    with pytest.raises(gq.OutOfRangeError, match=r"^seed\[0\] must be >= 0"):
        m.sample_contacts(3, seed=-1)
    with pytest.raises(TypeError, match="n must be an integer"):
        m.sample_contacts(2.5)  # type: ignore[arg-type]
    # Every u64 is a seed; numpy integers are integers.
    assert m.sample_contacts(np.int64(3), seed=2**64 - 1)[0].shape == (3, 3)
    with pytest.raises(gq.OutOfRangeError, match=r"^resolution\[0\] must be >= 3 \(got -4\)$"):
        gq.Sphere([0, 0, 0], 1.0).to_mesh(-4)
    with pytest.raises(gq.OutOfRangeError, match=r"^fingers\[0\] must be >= 3 \(got -3\)"):
        gq.optimal_fixture(regular(5), fingers=-3)
    with pytest.raises(gq.OutOfRangeError, match=r"^fingers\[0\] must be 3 or 4 \(got 5\)"):
        gq.optimal_fixture(regular(5), fingers=5)
    with pytest.raises(gq.OutOfRangeError, match=r"^cone_edges\[0\] must be >= 3 \(got -8\)$"):
        grasp().distance(cone_edges=-8)
    with pytest.raises(gq.OutOfRangeError, match=r"^starts\[0\] must be >= 1 \(got -1\)$"):
        gq.optimize_grasp(m, ["pcwf"] * 2, initial=[[1, 0, 0], [-1, 0, 0]], starts=-1)


def test_limits_are_refused_before_allocating() -> None:
    m = cube()
    with pytest.raises(gq.ResourceLimitError, match="would need 56.0 GB"):
        m.sample_contacts(10**9)
    with pytest.raises(gq.ResourceLimitError, match=r"^n = 100001 exceeds the limit of 100000"):
        m.sample_antipodal(100_001, 0.5)
    with pytest.raises(gq.ResourceLimitError, match=r"^cone_edges = 4294967296 exceeds"):
        grasp().distance(cone_edges=2**32)
    p, n = pairs(2)
    with pytest.raises(gq.ResourceLimitError, match=r"^threads = 10000 exceeds the limit of 256"):
        gq.distance_batch(p, n, mu=0.5, threads=10_000)
    with pytest.raises(gq.OutOfRangeError, match=r"^threads\[0\] must be >= 1"):
        gq.distance_batch(p, n, mu=0.5, threads=0)
    with pytest.raises(gq.ResourceLimitError, match=r"^vertices = 400 exceeds the limit of 311"):
        gq.optimal_fixture(regular(400))
    with pytest.raises(gq.ResourceLimitError, match=r"^resolution = 100000 exceeds"):
        gq.Sphere([0, 0, 0], 1.0).to_mesh(100_000)
    with pytest.raises(gq.ResourceLimitError, match=r"^starts = 1000000 exceeds"):
        gq.optimize_grasp(m, ["pcwf"] * 2, initial=[[1, 0, 0], [-1, 0, 0]], starts=10**6)


# ---- names, values, files --------------------------------------------------------------------


def test_unknown_names_quote_the_string() -> None:
    p, n = pairs(2)
    with pytest.raises(gq.UnknownNameError, match=r'^contact "soft" is not known; expected one'):
        gq.distance_batch(p, n, mu=0.5, contact="soft")
    with pytest.raises(gq.UnknownNameError, match=r'^criterion "W2" is not known'):
        gq.distance_batch(p, n, mu=0.5, criterion="W2")
    with pytest.raises(gq.UnknownNameError, match=r'expected one of "w1", "wm", "q"'):
        gq.optimize_grasp(cube(), ["pcwf"] * 2, initial=[[1, 0, 0], [-1, 0, 0]], criterion="Q2")


def test_objective_of_nan_is_an_error_not_inf() -> None:
    u = np.zeros(6)
    u[3] = np.nan
    with pytest.raises(gq.NonFiniteError, match=r"^u\[3\] is not finite \(got NaN\)$"):
        grasp().objective(u)
    with pytest.raises(gq.NonFiniteError):
        grasp().q_wm_enumerated(u)
    q, g = grasp().objective(np.eye(6)[0])
    assert np.isfinite(q) and np.all(np.isfinite(g))


def test_float_face_indices_are_refused_not_truncated() -> None:
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    f = np.array([[0, 2, 1], [0, 1, 3.5], [0, 3, 2], [1, 2, 3]])
    with pytest.raises(
        gq.OutOfRangeError, match=r"^faces\[5\] must be a whole number >= 0 \(a vertex index\)"
    ):
        gq.Mesh(v, f)
    with pytest.raises(gq.OutOfRangeError, match=r"^faces\[0\]"):
        gq.Mesh(v, -np.ones((4, 3)))
    # Whole numbers of any dtype are indices.
    assert gq.Mesh(v, np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=float)).volume > 0


def test_files_raise_oserror_subclasses(tmp_path) -> None:
    with pytest.raises(FileNotFoundError) as e:
        gq.Mesh.load(tmp_path / "none.obj")
    assert e.value.errno == errno.ENOENT and e.value.filename == str(tmp_path / "none.obj")
    assert str(e.value) == f"[Errno 2] No such file or directory: '{tmp_path / 'none.obj'}'"
    with pytest.raises(IsADirectoryError):
        gq.Mesh.load(tmp_path)
    (tmp_path / "empty.stl").write_bytes(b"")
    with pytest.raises(gq.ParseError, match="a binary STL has at least 84 bytes"):
        gq.Mesh.load(tmp_path / "empty.stl")


# ---- batches ---------------------------------------------------------------------------------


def test_batch_errors_name_the_entry_as_passed() -> None:
    p, n = pairs(8)
    mu = np.full(8, 0.5)
    mu[7] = -1
    with pytest.raises(gq.OutOfRangeError, match=r"^mu\[7\] must be >= 0 \(got -1\)$"):
        gq.distance_batch(p, n, mu=mu)
    mu = np.full((8, 2), 0.5)
    mu[3, 1] = np.inf
    with pytest.raises(gq.NonFiniteError, match=r"^mu\[3, 1\] is not finite \(got inf\)$"):
        gq.distance_batch(p, n, mu=mu)
    bad = n.copy()
    bad[4, 1] = [0, 0, 0]
    with pytest.raises(gq.NotUnitError, match=r"^normals\[4, 1\] has norm 0"):
        gq.distance_batch(p, bad, mu=0.5)
    flat = p.copy()
    flat[5, 1] = flat[5, 0]
    with pytest.raises(gq.DegenerateError, match=r"^grasp 5: contacts is degenerate"):
        gq.distance_batch(flat, n, mu=0.5)
    with pytest.raises(gq.DegenerateError, match=r"^grasp 5: contacts is degenerate"):
        gq.score_batch(cube(), flat, n)
    with pytest.raises(gq.NotUnitError, match=r"^normals\[4, 1\]"):
        gq.score_batch(cube(), p, bad)


# ---- Ctrl-C ----------------------------------------------------------------------------------


def interrupted_within(deliver, call, delay: float = 0.3, deadline: float = 2.0) -> None:
    """`call()` raises KeyboardInterrupt within `deadline` s of `deliver` firing at `delay` s."""
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt), delivered_after(delay, deliver):
        call()
    assert time.monotonic() - start < delay + deadline


def test_ctrl_c_interrupts_a_long_fixture() -> None:
    # A 200-gon has 1.3 million edge triplets: minutes of work, stopped within a second.
    interrupted_within(_thread.interrupt_main, lambda: gq.optimal_fixture(regular(200)))
    # A real SIGINT too, and the module works normally afterwards.
    interrupted_within(
        lambda: os.kill(os.getpid(), signal.SIGINT), lambda: gq.optimal_fixture(regular(200))
    )
    assert gq.optimal_fixture(regular(6)).found


def test_ctrl_c_interrupts_a_long_batch() -> None:
    rng = np.random.default_rng(1)
    p = rng.normal(size=(200_000, 6, 3))
    n = -p / np.linalg.norm(p, axis=2, keepdims=True)
    interrupted_within(_thread.interrupt_main, lambda: gq.distance_batch(p, n, mu=0.5, threads=2))
