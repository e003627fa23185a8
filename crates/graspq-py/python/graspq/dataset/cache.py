"""What each worker process keeps between tasks: the objects' meshes and grasp arrays.

Keyed by the file's absolute path, modification time and size, so a file changed between runs is
read again and an unchanged one is read once per worker process, not once per chunk. A file
that failed to load is remembered too (its error is raised again without re-reading), so a
broken object costs one attempt per worker. ``loads()`` counts the reads, for tests.
"""

from __future__ import annotations

import os
import threading
from collections import Counter, OrderedDict
from pathlib import Path
from typing import Callable, TypeVar, Union

import graspq as gq

from .arrays import GraspArrays, open_arrays

__all__ = ["clear", "grasp_arrays", "loads", "mesh"]

T = TypeVar("T")
Key = tuple[str, int, int]

#: How many objects' arrays a worker keeps (memory maps cost address space only).
ARRAYS_KEPT = 16
#: How many meshes a worker keeps.
MESHES_KEPT = 64

_lock = threading.Lock()
_meshes: "OrderedDict[Key, Union[gq.Mesh, BaseException]]" = OrderedDict()
_arrays: "OrderedDict[Key, Union[GraspArrays, BaseException]]" = OrderedDict()
_loads: Counter[str] = Counter()


def _key(path: Path) -> Key:
    st = os.stat(path)
    return (str(path), st.st_mtime_ns, st.st_size)


def _cached(store: "OrderedDict[Key, Union[T, BaseException]]", kept: int, path: Path, load: Callable[[Path], T]) -> T:
    key = _key(path)
    with _lock:
        if key not in store:
            for old in [k for k in store if k[0] == key[0]]:
                del store[old]
            _loads[key[0]] += 1
            try:
                store[key] = load(path)
            except Exception as e:  # remembered, raised again below
                store[key] = e
            while len(store) > kept:
                store.popitem(last=False)
        store.move_to_end(key)
        value = store[key]
    if isinstance(value, BaseException):
        raise value.with_traceback(None)
    return value


def mesh(path: Path) -> gq.Mesh:
    """The mesh at ``path``, read at most once per worker while the file is unchanged."""
    return _cached(_meshes, MESHES_KEPT, path, gq.Mesh.load)


def grasp_arrays(path: Path) -> GraspArrays:
    """The grasp arrays at ``path``, opened at most once per worker while the file is unchanged."""
    return _cached(_arrays, ARRAYS_KEPT, path, open_arrays)


def loads() -> dict[str, int]:
    """How many times this process has read each file (path -> count)."""
    with _lock:
        return dict(_loads)


def clear() -> None:
    """Forgets every cached mesh and array and the read counts."""
    with _lock:
        _meshes.clear()
        _arrays.clear()
        _loads.clear()
