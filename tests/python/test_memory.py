"""Requests the system cannot hold raise MemoryError, never abort the interpreter
(docs/limits.md, "Memory").

A broadcast view of 10^12 grasps costs numpy a few bytes but 96 TB once copied, more than any
address space: its copy is refused by the allocator on every machine, so these tests need no
memory limit. The subprocess tests set an address-space limit a little above the interpreter's
own use, so that one reservation (0.5 GB of samples, a 2-million-face mesh) exceeds it.
"""

import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import graspq as gq

P = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
N = -P
HUGE = 10**12


def huge(a: np.ndarray) -> np.ndarray:
    return np.broadcast_to(a, (HUGE, *a.shape))


def test_allocation_failed_is_a_memory_error_not_an_input_error() -> None:
    assert gq.ERROR_CLASSES["AllocationFailed"] is MemoryError
    assert not issubclass(MemoryError, ValueError)


@pytest.mark.parametrize(
    "call",
    [
        lambda: gq.distance_batch(huge(P), huge(N), mu=0.5),
        lambda: gq.distance_batch(huge(P), huge(N), mu=0.5, criterion="wm", threads=1),
        lambda: gq.min_friction_batch(huge(P), huge(N)),
        lambda: gq.score_batch(gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(1), huge(P), huge(N)),
        lambda: gq.robust_quality_batch(huge(P), huge(N), mu=0.5, samples=2),
    ],
    ids=["distance_batch", "distance_batch wm", "min_friction_batch", "score_batch", "robust_quality_batch"],
)
def test_a_batch_too_large_to_copy_raises_memory_error_at_once(call) -> None:
    t0 = time.perf_counter()
    with pytest.raises(MemoryError) as e:
        call()
    assert str(e.value) == "cannot allocate 96.0 TB for points (12000000000000 × 8 B)"
    assert time.perf_counter() - t0 < 5.0  # refused before any entry is read
    # the interpreter is fine and the same call at a normal size works
    d = gq.distance_batch(P[None], N[None], mu=0.5)
    assert d.shape == (1,) and d[0] < 0


def test_a_sample_count_beyond_the_limit_is_refused_before_allocating() -> None:
    mesh = gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(1)
    with pytest.raises(gq.ResourceLimitError, match=r"^n = 1000000000000000 exceeds the limit"):
        mesh.sample_contacts(10**15)


LIMITED = """
import resource, sys
import numpy as np
import graspq as gq
# the interpreter's current address space plus HEADROOM bytes
with open("/proc/self/statm") as f:
    used = int(f.read().split()[0]) * resource.getpagesize()
resource.setrlimit(resource.RLIMIT_AS, (used + HEADROOM, resource.RLIM_INFINITY))
try:
    CALL
except MemoryError as e:
    print("MemoryError:", e)
    sys.exit(0)
print("no error")
sys.exit(1)
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="RLIMIT_AS and /proc are Linux's")
@pytest.mark.parametrize(
    "call, message",
    [
        (
            "gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(1).sample_contacts(10**7)",
            "MemoryError: cannot allocate 560.0 MB for samples (10000000 × 56 B)",
        ),
        ("gq.Sphere([0, 0, 0], 1.0).to_mesh(1024)", "MemoryError: cannot allocate 1.1 GB for mesh (1139736704 × 1 B)"),
    ],
    ids=["sample_contacts", "to_mesh"],
)
def test_under_a_memory_limit_a_call_within_the_limits_raises_instead_of_aborting(call, message) -> None:
    code = LIMITED.replace("HEADROOM", str(300 * 2**20)).replace("CALL", call)
    r = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, (r.returncode, r.stdout, r.stderr)  # not -6 (SIGABRT)
    assert r.stdout.startswith(message), r.stdout
