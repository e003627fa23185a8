"""The grasp arrays of one object: an ``.npz`` file (``numpy.savez`` / ``savez_compressed``).

======== =========== ========= =====================================================
key      shape       required  meaning
======== =========== ========= =====================================================
points   (B, m, 3)   yes       contact points of grasp ``g`` (object frame)
normals  (B, m, 3)   yes       inward unit normals at those points
mu       (B,)        no        friction coefficient of each grasp (else the manifest's)
tangents (B, m, 3)   no        first tangent of each contact, handed to extra measures
======== =========== ========= =====================================================

Any real dtype is read as float64; other keys are ignored. The shapes are checked from the
``.npy`` headers alone (:func:`npz_shapes`), without reading the data, so planning a run costs
a few bytes per object. On a worker, :func:`open_arrays` memory-maps the members of an
uncompressed archive (``numpy.savez``), so a chunk reads only its own rows; the members of a
compressed archive are read whole, once per worker.
"""

from __future__ import annotations

import struct
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Literal, Optional

import numpy as np
import numpy.typing as npt

__all__ = ["GraspArrays", "ArraysError", "npz_shapes", "open_arrays", "check_shapes"]

REQUIRED = ("points", "normals")
OPTIONAL = ("mu", "tangents")


class ArraysError(ValueError):
    """The grasp arrays of an object are missing, unreadable or of the wrong shape."""


@dataclass(frozen=True)
class GraspArrays:
    """The arrays of one object (memory-mapped or in memory); ``count`` grasps of ``m`` contacts."""

    points: npt.NDArray[np.floating]
    normals: npt.NDArray[np.floating]
    mu: Optional[npt.NDArray[np.floating]]
    tangents: Optional[npt.NDArray[np.floating]]

    @property
    def count(self) -> int:
        """The number of grasps ``B``."""
        return int(self.points.shape[0])


def _member(name: str) -> str:
    return name + ".npy"


def _header(f: IO[bytes]) -> tuple[tuple[int, ...], bool, np.dtype]:
    version = np.lib.format.read_magic(f)  # type: ignore[no-untyped-call]
    if version == (1, 0):
        return np.lib.format.read_array_header_1_0(f)  # type: ignore[no-untyped-call, no-any-return]
    return np.lib.format.read_array_header_2_0(f)  # type: ignore[no-untyped-call, no-any-return]


def npz_shapes(path: Path) -> dict[str, tuple[int, ...]]:
    """The shapes of the known members of the archive at ``path``, from their headers only;
    raises :class:`ArraysError` naming the file and the problem."""
    try:
        with zipfile.ZipFile(path) as z:
            names = set(z.namelist())
            out: dict[str, tuple[int, ...]] = {}
            for key in REQUIRED + OPTIONAL:
                if _member(key) not in names:
                    continue
                with z.open(_member(key)) as f:
                    shape, _, dtype = _header(f)
                if dtype.kind not in "fiu":
                    raise ArraysError(f"{path}: {key} has dtype {dtype}, not a real number type")
                out[key] = tuple(int(s) for s in shape)
    except FileNotFoundError as e:
        raise ArraysError(f"{path}: no such file") from e
    except (OSError, zipfile.BadZipFile, ValueError) as e:
        if isinstance(e, ArraysError):
            raise
        raise ArraysError(f"{path}: not a readable .npz archive: {e}") from e
    check_shapes(path, out)
    return out


def check_shapes(path: Path, shapes: dict[str, tuple[int, ...]]) -> None:
    """Raises :class:`ArraysError` unless ``shapes`` are those of the format table."""
    for key in REQUIRED:
        if key not in shapes:
            raise ArraysError(f"{path}: no array {key!r} (required: points and normals, (B, m, 3))")
    p = shapes["points"]
    if len(p) != 3 or p[2] != 3 or p[1] < 1:
        raise ArraysError(f"{path}: points has shape {p}, expected (B, m, 3) with m >= 1")
    if p[0] < 1:
        raise ArraysError(f"{path}: points has no grasps (shape {p})")
    for key in ("normals", "tangents"):
        if key in shapes and shapes[key] != p:
            raise ArraysError(f"{path}: {key} has shape {shapes[key]}, expected {p} like points")
    if "mu" in shapes and shapes["mu"] != (p[0],):
        raise ArraysError(f"{path}: mu has shape {shapes['mu']}, expected ({p[0]},): one per grasp")


def _stored_offset(path: Path, info: zipfile.ZipInfo) -> int:
    """The byte offset of an uncompressed member's data in the archive file."""
    with open(path, "rb") as f:
        f.seek(info.header_offset)
        local = f.read(30)
        if local[:4] != b"PK\x03\x04":
            raise ArraysError(f"{path}: corrupt zip entry {info.filename}")
        name_len, extra_len = struct.unpack("<HH", local[26:30])
        return info.header_offset + 30 + name_len + extra_len


def _load(path: Path, z: zipfile.ZipFile, key: str) -> npt.NDArray[np.floating]:
    info = z.getinfo(_member(key))
    with z.open(info) as f:
        shape, fortran, dtype = _header(f)
        header_len = f.tell()
    if info.compress_type == zipfile.ZIP_STORED and dtype.kind == "f" and dtype.itemsize == 8:
        offset = _stored_offset(path, info) + header_len
        order: Literal["C", "F"] = "F" if fortran else "C"
        if int(np.prod(shape)) == 0:
            return np.zeros(shape, dtype=np.float64)
        return np.memmap(path, dtype=dtype, mode="r", offset=offset, shape=shape, order=order)
    with z.open(info) as f:
        a = np.lib.format.read_array(f, allow_pickle=False)  # type: ignore[no-untyped-call]
    return np.asarray(a, dtype=np.float64)


def open_arrays(path: Path) -> GraspArrays:
    """The arrays of the archive at ``path`` after :func:`npz_shapes`' checks."""
    shapes = npz_shapes(path)
    with zipfile.ZipFile(path) as z:
        a = {key: _load(path, z, key) for key in shapes}
    return GraspArrays(a["points"], a["normals"], a.get("mu"), a.get("tangents"))
