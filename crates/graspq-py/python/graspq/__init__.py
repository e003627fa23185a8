"""graspq: exact, frame-invariant quality of compliant grasps and fixtures.

Numpy in, numpy out. Every error raised for bad input is a subclass of :class:`GraspqError`,
itself a :class:`ValueError`, and carries the message of the Rust core.

* Stiffness (Lin, Burdick & Rimon 2000): :func:`spring_stiffness`, :func:`frictionless_stiffness`,
  :func:`hertz_stiffness`, :func:`three_finger_stiffness`, :func:`transform_stiffness`,
  :func:`principal_stiffness`, :func:`stiffness_quality`, :func:`max_deflection`.
* Wrench-space distances (Zheng & Qian 2009): :class:`Contact`, :class:`Grasp`,
  :class:`Distance`, :func:`distance_batch`; ray shooting and least contact forces
  (:meth:`Grasp.ray`, :meth:`Grasp.contact_forces`, :class:`Ray`, :class:`ContactForces`),
  task wrench sets (:meth:`Grasp.task_scale`, :class:`TaskScale`).
* Optimal fixtures of polygons (LBR section V): :func:`optimal_fixture`.
* Objects, scoring and search: :class:`Mesh`, the primitives :class:`Sphere`,
  :class:`Ellipsoid`, :class:`Cylinder`, :class:`Box`; :func:`score`, :func:`score_batch`,
  :func:`optimize_grasp`.
"""

from . import _graspq
from ._graspq import (
    ERROR_CLASSES,
    Box,
    Contact,
    ContactForces,
    Cylinder,
    DegenerateError,
    Distance,
    Ellipsoid,
    EmptyError,
    FixtureResult,
    FixtureRow,
    Grasp,
    GraspqError,
    MaxDeflection,
    Mesh,
    NonFiniteError,
    NotOrthogonalError,
    NotPositiveDefiniteError,
    NotSymmetricError,
    NotUnitError,
    OutOfRangeError,
    ParseError,
    Primitive,
    PrincipalStiffness,
    Ray,
    ResourceLimitError,
    RobustQuality,
    Score,
    ScoreBatch,
    SearchResult,
    ShapeError,
    Sphere,
    StiffnessQuality,
    TaskScale,
    Trial,
    UnknownNameError,
    __version__,
    frictionless_stiffness,
    hertz_stiffness,
    max_deflection,
    optimal_fixture,
    principal_stiffness,
    spring_stiffness,
    stiffness_quality,
    three_finger_stiffness,
    transform_stiffness,
)

from ._keywords import keyword_options

# One convention (docs/design.md, "Arguments"): the data positional, every option keyword-only,
# mu = 0.5 and mu_s = 0.0 by default.
distance_batch = keyword_options(_graspq.distance_batch, ("points", "normals"))
min_friction_batch = keyword_options(_graspq.min_friction_batch, ("points", "normals"))
_ROBUST_SHOWN = {"samples": 100, "seed": 0}
robust_quality = keyword_options(_graspq.robust_quality, ("points", "normals"), _ROBUST_SHOWN)
robust_quality_batch = keyword_options(_graspq.robust_quality_batch, ("points", "normals"), _ROBUST_SHOWN)
score = keyword_options(_graspq.score, ("object", "points", "normals"))
score_batch = keyword_options(_graspq.score_batch, ("object", "points", "normals"))
optimize_grasp = keyword_options(_graspq.optimize_grasp, ("object", "contact_types"))
del keyword_options

__all__ = [
    "Box",
    "Contact",
    "ContactForces",
    "Cylinder",
    "DegenerateError",
    "Distance",
    "ERROR_CLASSES",
    "Ellipsoid",
    "EmptyError",
    "FixtureResult",
    "FixtureRow",
    "Grasp",
    "GraspqError",
    "MaxDeflection",
    "Mesh",
    "NonFiniteError",
    "NotOrthogonalError",
    "NotPositiveDefiniteError",
    "NotSymmetricError",
    "NotUnitError",
    "OutOfRangeError",
    "ParseError",
    "Primitive",
    "PrincipalStiffness",
    "Ray",
    "ResourceLimitError",
    "RobustQuality",
    "Score",
    "ScoreBatch",
    "SearchResult",
    "ShapeError",
    "Sphere",
    "StiffnessQuality",
    "TaskScale",
    "Trial",
    "UnknownNameError",
    "__version__",
    "distance_batch",
    "frictionless_stiffness",
    "hertz_stiffness",
    "max_deflection",
    "min_friction_batch",
    "optimal_fixture",
    "optimize_grasp",
    "principal_stiffness",
    "robust_quality",
    "robust_quality_batch",
    "score",
    "score_batch",
    "spring_stiffness",
    "stiffness_quality",
    "three_finger_stiffness",
    "transform_stiffness",
]
