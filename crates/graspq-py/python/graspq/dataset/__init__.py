"""Dataset scale: score many objects × many grasps on Dask, Parquet out, resumable.

``pip install graspq[dataset]`` (Dask distributed and pyarrow; ``import graspq`` needs neither:
they are imported when a run starts). See docs/dataset.md for the manifest and ``.npz`` formats,
the output layout, the exactly-once argument and the cost model.

* :func:`score_dataset` — the run (embedded ``LocalCluster`` or a given Dask ``Client``);
* :func:`load_manifest`, :class:`Manifest`, :class:`ObjectEntry`, :class:`ManifestError`;
* :class:`DatasetSummary`, :class:`DatasetError` — what a run did, the errors table's rows;
* :data:`BUILTIN` (the default columns), :data:`OPTIONAL` (``min_friction``, ``mu*``, when
  asked for), :func:`register_measure`, :class:`MeasureOptions` — a place for more measures;
* :func:`worker_threads` — the Dask worker's thread count every batch call of a task uses;
* ``python -m graspq.dataset MANIFEST OUT`` — the CLI; ``python -m graspq.dataset.generate``
  — a small example dataset.
"""

from .arrays import ArraysError
from .manifest import Manifest, ManifestError, ObjectEntry, load_manifest
from .measures import BUILTIN, OPTIONAL, MeasureOptions, register_measure, registered
from .run import default_chunk, local_cluster, score_dataset
from .summary import DatasetError, DatasetSummary
from .workers import worker_threads

__all__ = [
    "ArraysError",
    "BUILTIN",
    "DatasetError",
    "DatasetSummary",
    "Manifest",
    "ManifestError",
    "MeasureOptions",
    "OPTIONAL",
    "ObjectEntry",
    "default_chunk",
    "load_manifest",
    "local_cluster",
    "register_measure",
    "registered",
    "score_dataset",
    "worker_threads",
]
