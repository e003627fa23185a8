"""The dataset manifest: a JSON file naming each object's mesh and grasp arrays.

```json
{"contact": "pcwf", "mu": 0.5, "mu_s": null, "kn": 1.0, "kt": 1.0,
 "objects": [{"name": "mug", "mesh": "mug.obj", "grasps": "mug_grasps.npz"}]}
```

Paths are relative to the manifest's folder (absolute paths are kept). ``contact`` (default
``"pcwf"``), ``mu`` (default 0.5), ``mu_s`` (null: 0), ``kn`` and ``kt`` (default 1) are the
arguments of :func:`graspq.score_batch` for every object. A malformed *manifest* (not JSON, a
setting out of range, no objects, two objects of one name) raises :class:`ManifestError`; a
malformed *object entry* (a missing path) is reported as that object's error by
:func:`graspq.dataset.score_dataset` and does not stop the others.
"""

from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Union

__all__ = ["CONTACTS", "Manifest", "ManifestError", "ObjectEntry", "load_manifest"]

#: The contact models of ``score_batch`` (ZQ eqs. 1-4), canonical spellings.
CONTACTS = ("fpc", "pcwf", "sfcl", "sfce")

#: An object's name is its folder in the output: letters, digits, ``.``, ``_``, ``-``, not
#: starting with ``.`` or ``_`` (which Parquet readers skip), at most 200 characters.
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,199}$")

_TOP_KEYS = {"contact", "mu", "mu_s", "kn", "kt", "objects"}


class ManifestError(ValueError):
    """The manifest cannot be used at all (the message names the file and the field)."""


@dataclass(frozen=True)
class ObjectEntry:
    """One object of the manifest: its name, mesh and grasp arrays (absolute paths).

    ``problem`` is None for a well-formed entry, else why it cannot be scored (the entry is
    reported under ``name`` and skipped)."""

    name: str
    mesh: Optional[Path]
    grasps: Optional[Path]
    problem: Optional[str] = None


@dataclass(frozen=True)
class Manifest:
    """A parsed manifest: the scoring settings shared by every object, and the objects."""

    path: Path
    contact: str
    mu: float
    mu_s: float
    kn: float
    kt: float
    objects: tuple[ObjectEntry, ...]

    def settings(self) -> dict[str, Any]:
        """The settings that decide the values (recorded in the output's ``_run.json``)."""
        return {"contact": self.contact, "mu": self.mu, "mu_s": self.mu_s, "kn": self.kn, "kt": self.kt}


def _number(doc: dict[str, Any], key: str, default: float, where: str, positive: bool = False) -> float:
    value = doc.get(key, default)
    if value is None:
        value = default
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ManifestError(f"{where}: {key} must be a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value) or value < 0 or (positive and value == 0):
        bound = "> 0" if positive else ">= 0"
        raise ManifestError(f"{where}: {key} must be finite and {bound}, got {value!r}")
    return value


def _entry(item: Any, i: int, base: Path) -> ObjectEntry:
    if not isinstance(item, dict):
        raise ManifestError(f"objects[{i}] must be an object with name, mesh and grasps, got {item!r}")
    name = item.get("name")
    if not isinstance(name, str) or not NAME.match(name):
        raise ManifestError(
            f"objects[{i}].name must match {NAME.pattern} (it names the output folder), got {name!r}"
        )
    paths: dict[str, Optional[Path]] = {}
    problems = []
    for key in ("mesh", "grasps"):
        value = item.get(key)
        if not isinstance(value, str) or not value:
            paths[key] = None
            problems.append(f"{key} must be a path, got {value!r}")
        else:
            paths[key] = (base / value).resolve()
    extra = sorted(set(item) - {"name", "mesh", "grasps"})
    if extra:
        problems.append(f"unknown keys {extra}")
    return ObjectEntry(name, paths["mesh"], paths["grasps"], "; ".join(problems) or None)


def load_manifest(path: Union[str, "os.PathLike[str]"]) -> Manifest:
    """Reads and validates the manifest at ``path`` (format in the module docstring)."""
    path = Path(path).resolve()
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except OSError as e:
        raise ManifestError(f"{path}: cannot read the manifest: {e}") from e
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ManifestError(f"{path}: not JSON: {e}") from e
    if not isinstance(doc, dict):
        raise ManifestError(f"{path}: the manifest must be a JSON object")
    unknown = sorted(set(doc) - _TOP_KEYS)
    if unknown:
        raise ManifestError(f"{path}: unknown keys {unknown} (known: {sorted(_TOP_KEYS)})")
    contact = doc.get("contact", "pcwf")
    if not isinstance(contact, str) or contact.lower() not in CONTACTS:
        raise ManifestError(f"{path}: contact must be one of {list(CONTACTS)}, got {contact!r}")
    where = str(path)
    mu = _number(doc, "mu", 0.5, where)
    mu_s = _number(doc, "mu_s", 0.0, where)
    kn = _number(doc, "kn", 1.0, where, positive=True)
    kt = _number(doc, "kt", 1.0, where, positive=True)
    items = doc.get("objects")
    if not isinstance(items, list) or not items:
        raise ManifestError(f"{path}: objects must be a non-empty list")
    base = path.parent
    objects = tuple(_entry(item, i, base) for i, item in enumerate(items))
    seen: dict[str, int] = {}
    for i, o in enumerate(objects):
        if o.name.lower() in seen:
            raise ManifestError(
                f"{path}: objects[{i}] and objects[{seen[o.name.lower()]}] share the name {o.name!r} "
                "(names are compared ignoring case: they name output folders)"
            )
        seen[o.name.lower()] = i
    return Manifest(path, contact.lower(), mu, mu_s, kn, kt, objects)
