"""Type stubs of graspq (checked against the compiled module by mypy.stubtest in CI)."""

import os
from typing import Literal, Optional, Sequence, Union, final, overload

import numpy as np
import numpy.typing as npt
from typing_extensions import disjoint_base

__version__: str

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

_ArrayLike = npt.ArrayLike
_NDArrayF = npt.NDArray[np.float64]
_NDArrayB = npt.NDArray[np.bool_]

# The names of graspq's choices (parsed in any ASCII case; these are the canonical spellings).
_Criterion = Literal["w1", "wm"]
_ContactName = Literal["fpc", "pcwf", "sfcl", "sfce"]
_SearchCriterion = Literal["w1", "wm", "q", "stiffness"]
_Limiting = Literal["translational", "rotational"]
_OnError = Literal["raise", "skip"]

# Use _ArrayLike for inputs and _NDArrayF for returned arrays (private aliases: stubtest skips them).
# ---- errors: every input error is a ValueError subclass carrying the core's message
class GraspqError(ValueError): ...
class NonFiniteError(GraspqError): ...
class ShapeError(GraspqError): ...
class EmptyError(GraspqError): ...
class NotSymmetricError(GraspqError): ...
class NotPositiveDefiniteError(GraspqError): ...
class OutOfRangeError(GraspqError): ...
class NotUnitError(GraspqError): ...
class DegenerateError(GraspqError): ...
class NotOrthogonalError(GraspqError): ...
class UnknownNameError(GraspqError): ...
class ParseError(GraspqError): ...
class ResourceLimitError(GraspqError): ...

# Every error kind of the core and its class (Io: OSError, Interrupted: KeyboardInterrupt,
# AllocationFailed: MemoryError).
ERROR_CLASSES: dict[str, type[BaseException]]

# ---- stiffness
# LBR stiffness quality. Planar or spatial is chosen by the shapes: (n, 2) points / 3x3 K is
# planar, (n, 3) points / 6x6 K spatial. Rotational quantities are arrays in both cases
# (length 1 in the plane, 3 in space).
def spring_stiffness(
    points: _ArrayLike, normals: _ArrayLike, kn: _ArrayLike, kt: _ArrayLike
) -> _NDArrayF: ...
def frictionless_stiffness(points: _ArrayLike, normals: _ArrayLike, k: _ArrayLike) -> _NDArrayF: ...
def hertz_stiffness(
    preload: float,
    young1: float,
    poisson1: float,
    radius1: float,
    young2: float,
    poisson2: float,
    radius2: float = ...,
) -> float: ...
def three_finger_stiffness(
    edge_points: _ArrayLike,
    normals: _ArrayLike,
    k: _ArrayLike,
    f_total: float,
    finger_radius: float = 0.0,
) -> _NDArrayF: ...
def transform_stiffness(
    K: _ArrayLike,
    d_b: _ArrayLike,
    R_w: Optional[_ArrayLike] = None,
    R0: Optional[_ArrayLike] = None,
) -> _NDArrayF: ...

@final
class PrincipalStiffness:
    @property
    def dim(self) -> int: ...
    @property
    def sigma(self) -> _NDArrayF: ...
    @property
    def sigma_directions(self) -> _NDArrayF: ...
    @property
    def mu(self) -> _NDArrayF: ...
    @property
    def omega(self) -> _NDArrayF: ...
    @property
    def v(self) -> _NDArrayF: ...
    @property
    def pitch(self) -> _NDArrayF: ...
    @property
    def axis_point(self) -> _NDArrayF: ...
    @property
    def center(self) -> Optional[_NDArrayF]: ...
    @property
    def energy_semi_axes(self) -> dict[str, _NDArrayF]: ...

def principal_stiffness(K: _ArrayLike) -> PrincipalStiffness: ...

@final
class StiffnessQuality:
    @property
    def dim(self) -> int: ...
    @property
    def q(self) -> float: ...
    @property
    def sigma(self) -> _NDArrayF: ...
    @property
    def mu(self) -> _NDArrayF: ...
    @property
    def mu_eq(self) -> _NDArrayF: ...
    @property
    def rho_max(self) -> _NDArrayF: ...
    @property
    def pitch(self) -> _NDArrayF: ...
    @property
    def axis_point(self) -> _NDArrayF: ...
    @property
    def center(self) -> Optional[_NDArrayF]: ...
    @property
    def limiting(self) -> _Limiting: ...
    @property
    def farthest_vertex(self) -> list[int]: ...

def stiffness_quality(K: _ArrayLike, vertices: _ArrayLike) -> StiffnessQuality: ...

@final
class MaxDeflection:
    @property
    def value(self) -> float: ...
    @property
    def vertex(self) -> int: ...
    @property
    def wrench(self) -> _NDArrayF: ...
    @property
    def displacement(self) -> _NDArrayF: ...
    def __float__(self) -> float: ...

def max_deflection(K: _ArrayLike, vertices: _ArrayLike) -> MaxDeflection: ...

# ---- wrench
# ZQ wrench-space distances. Planar (2-D points/normals, 3-D wrench space) or spatial (3-D,
# 6-D wrench space) is chosen by the shape of p. Invariant G_i (ZQ eqs. 28-32) unless
# torque_origin / length_scale are given (classic form, eqs. 5-7).
@final
class Contact:
    @staticmethod
    def fpc(p: _ArrayLike, n: _ArrayLike, *, tangent: Optional[_ArrayLike] = None) -> Contact: ...
    @staticmethod
    def pcwf(
        p: _ArrayLike, n: _ArrayLike, mu: float, *, tangent: Optional[_ArrayLike] = None
    ) -> Contact: ...
    @staticmethod
    def sfcl(
        p: _ArrayLike, n: _ArrayLike, mu: float, mu_s: float, *, tangent: Optional[_ArrayLike] = None
    ) -> Contact: ...
    @staticmethod
    def sfce(
        p: _ArrayLike, n: _ArrayLike, mu: float, mu_s: float, *, tangent: Optional[_ArrayLike] = None
    ) -> Contact: ...
    @property
    def point(self) -> _NDArrayF: ...
    @property
    def normal(self) -> _NDArrayF: ...
    @property
    def tangent(self) -> _NDArrayF: ...
    @property
    def model(self) -> _ContactName: ...

@final
class Distance:
    @property
    def d(self) -> float: ...
    @property
    def u(self) -> _NDArrayF: ...
    @property
    def force_closure(self) -> bool: ...
    @property
    def bound(self) -> float: ...
    @property
    def gap(self) -> float: ...
    @property
    def certified(self) -> bool: ...
    @property
    def iterations(self) -> int: ...

@final
class Grasp:
    def __new__(
        cls,
        contacts: Sequence[Contact],
        torque_origin: Optional[_ArrayLike] = None,
        length_scale: Optional[float] = None,
    ) -> Grasp: ...
    def distance(
        self,
        criterion: _Criterion = "w1",
        cone_edges: Optional[int] = None,
        tol: Optional[float] = None,
        threshold: Optional[float] = None,
    ) -> Distance: ...
    def objective(
        self, u: _ArrayLike, criterion: _Criterion = "w1", cone_edges: Optional[int] = None
    ) -> tuple[float, _NDArrayF]: ...
    def q_wm_enumerated(self, u: _ArrayLike) -> float: ...
    def grasp_matrix(self) -> _NDArrayF: ...
    def min_singular_value(self) -> float: ...
    def isotropy(self) -> float: ...
    def ellipsoid_volume(self) -> float: ...
    @property
    def planar(self) -> bool: ...
    @property
    def length_scale(self) -> float: ...
    @property
    def torque_origin(self) -> _NDArrayF: ...
    def min_friction(self) -> float: ...
    def min_friction_interval(self) -> tuple[float, float, bool]: ...
    def ray(
        self, w: _ArrayLike, about: Optional[_ArrayLike] = None, criterion: _Criterion = "w1"
    ) -> Ray: ...
    def contact_forces(
        self,
        w_ext: _ArrayLike,
        about: Optional[_ArrayLike] = None,
        objective: Literal["sum", "max"] = "sum",
    ) -> ContactForces: ...
    def task_scale(
        self,
        *,
        ellipsoid: Optional[_ArrayLike] = None,
        wrenches: Optional[_ArrayLike] = None,
        about: Optional[_ArrayLike] = None,
        criterion: _Criterion = "w1",
        tol: Optional[float] = None,
    ) -> TaskScale: ...

@final
class TaskScale:
    @property
    def scale(self) -> float: ...
    @property
    def bound(self) -> float: ...
    @property
    def certified(self) -> bool: ...
    @property
    def worst(self) -> Union[_NDArrayF, int]: ...

@final
class Ray:
    @property
    def t(self) -> float: ...
    @property
    def forces(self) -> _NDArrayF: ...
    @property
    def spins(self) -> _NDArrayF: ...
    @property
    def gap(self) -> float: ...
    @property
    def solved(self) -> bool: ...

@final
class ContactForces:
    @property
    def feasible(self) -> bool: ...
    @property
    def value(self) -> float: ...
    @property
    def forces(self) -> _NDArrayF: ...
    @property
    def spins(self) -> _NDArrayF: ...
    @property
    def gap(self) -> float: ...
    @property
    def solved(self) -> bool: ...

# The array functions (distance_batch, min_friction_batch, robust_quality[_batch], score[_batch],
# optimize_grasp) take the object and the contact arrays positionally and every option by keyword
# (docs/design.md, "Arguments").
# With on_error="skip" a batch call leaves out the grasps whose input is bad and returns, last,
# their (row, exception) pairs in row order; their values are NaN (None in a list).
_RowErrors = list[tuple[int, GraspqError]]

@overload
def distance_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    cone_edges: Optional[int] = None,
    threads: Optional[int] = None,
    tangents: Optional[_ArrayLike] = None,
    return_u: Literal[False] = False,
    tol: Optional[float] = None,
    threshold: Optional[float] = None,
    on_error: Literal["raise"] = "raise",
) -> _NDArrayF: ...
@overload
def distance_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    cone_edges: Optional[int] = None,
    threads: Optional[int] = None,
    tangents: Optional[_ArrayLike] = None,
    return_u: Literal[True],
    tol: Optional[float] = None,
    threshold: Optional[float] = None,
    on_error: Literal["raise"] = "raise",
) -> tuple[_NDArrayF, _NDArrayF]: ...
@overload
def distance_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    cone_edges: Optional[int] = None,
    threads: Optional[int] = None,
    tangents: Optional[_ArrayLike] = None,
    return_u: Literal[False] = False,
    tol: Optional[float] = None,
    threshold: Optional[float] = None,
    on_error: Literal["skip"],
) -> tuple[_NDArrayF, _RowErrors]: ...
@overload
def distance_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    cone_edges: Optional[int] = None,
    threads: Optional[int] = None,
    tangents: Optional[_ArrayLike] = None,
    return_u: Literal[True],
    tol: Optional[float] = None,
    threshold: Optional[float] = None,
    on_error: Literal["skip"],
) -> tuple[_NDArrayF, _NDArrayF, _RowErrors]: ...
@overload
def distance_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    cone_edges: Optional[int] = None,
    threads: Optional[int] = None,
    tangents: Optional[_ArrayLike] = None,
    return_u: bool = False,
    tol: Optional[float] = None,
    threshold: Optional[float] = None,
    on_error: _OnError = "raise",
) -> Union[_NDArrayF, tuple[_NDArrayF, _NDArrayF], tuple[_NDArrayF, _RowErrors], tuple[_NDArrayF, _NDArrayF, _RowErrors]]: ...

# ---- minimal friction and robust quality
@overload
def min_friction_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    threads: Optional[int] = None,
    on_error: Literal["raise"] = "raise",
) -> _NDArrayF: ...
@overload
def min_friction_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    threads: Optional[int] = None,
    on_error: Literal["skip"],
) -> tuple[_NDArrayF, _RowErrors]: ...
@overload
def min_friction_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    threads: Optional[int] = None,
    on_error: _OnError = "raise",
) -> Union[_NDArrayF, tuple[_NDArrayF, _RowErrors]]: ...
@final
class RobustQuality:
    """Monte Carlo statistics of the distance under contact noise (docs/robust.md)."""
    @property
    def p_force_closure(self) -> float: ...
    @property
    def p_interval(self) -> tuple[float, float]: ...
    @property
    def mean(self) -> float: ...
    @property
    def std(self) -> float: ...
    @property
    def quantiles(self) -> _NDArrayF: ...
    @property
    def samples(self) -> int: ...
    @property
    def values(self) -> _NDArrayF: ...

def robust_quality(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    position_sigma: float = 0.0,
    normal_sigma: float = 0.0,
    mu_sigma: float = 0.0,
    samples: int = ...,
    seed: int = ...,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    object: Optional[Union[Mesh, Primitive]] = None,
    tol: Optional[float] = None,
    threads: Optional[int] = None,
) -> RobustQuality: ...
@overload
def robust_quality_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    position_sigma: float = 0.0,
    normal_sigma: float = 0.0,
    mu_sigma: float = 0.0,
    samples: int = ...,
    seed: int = ...,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    object: Optional[Union[Mesh, Primitive]] = None,
    tol: Optional[float] = None,
    threads: Optional[int] = None,
    on_error: Literal["raise"] = "raise",
) -> list[RobustQuality]: ...
@overload
def robust_quality_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    position_sigma: float = 0.0,
    normal_sigma: float = 0.0,
    mu_sigma: float = 0.0,
    samples: int = ...,
    seed: int = ...,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    object: Optional[Union[Mesh, Primitive]] = None,
    tol: Optional[float] = None,
    threads: Optional[int] = None,
    on_error: Literal["skip"],
) -> tuple[list[Optional[RobustQuality]], _RowErrors]: ...
@overload
def robust_quality_batch(
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    mu: _ArrayLike = 0.5,
    criterion: _Criterion = "w1",
    contact: _ContactName = "pcwf",
    mu_s: Optional[_ArrayLike] = 0.0,
    position_sigma: float = 0.0,
    normal_sigma: float = 0.0,
    mu_sigma: float = 0.0,
    samples: int = ...,
    seed: int = ...,
    torque_origin: Optional[_ArrayLike] = None,
    length_scale: Optional[float] = None,
    object: Optional[Union[Mesh, Primitive]] = None,
    tol: Optional[float] = None,
    threads: Optional[int] = None,
    on_error: _OnError = "raise",
) -> Union[list[RobustQuality], tuple[list[Optional[RobustQuality]], _RowErrors]]: ...

# ---- fixture
@final
class FixtureRow:
    """One admissible edge combination of an optimal-fixture search (a row of its table)."""
    @property
    def edges(self) -> list[int]: ...
    @property
    def q(self) -> float: ...
    @property
    def status(self) -> Literal["optimal", "supremum on boundary", "no equilibrium", "unstable"]: ...
    @property
    def sigma_min(self) -> float: ...
    @property
    def mu_eq(self) -> Optional[float]: ...
    @property
    def q_upper(self) -> float: ...
    @property
    def center(self) -> Optional[_NDArrayF]: ...
    @property
    def points(self) -> _NDArrayF: ...
    @property
    def intervals(self) -> list[tuple[float, float]]: ...

@final
class FixtureResult:
    """The optimal fixture of a polygon (LBR V): best grasp and per-combination table."""
    @property
    def found(self) -> bool: ...
    @property
    def status(self) -> Literal["optimal", "supremum on boundary", "no admissible combination"]: ...
    @property
    def fingers(self) -> int: ...
    @property
    def q(self) -> float: ...
    @property
    def points(self) -> _NDArrayF: ...
    @property
    def edges(self) -> list[int]: ...
    @property
    def preloads(self) -> _NDArrayF: ...
    @property
    def normals(self) -> _NDArrayF: ...
    @property
    def center(self) -> Optional[_NDArrayF]: ...
    @property
    def farthest_vertex(self) -> Optional[_NDArrayF]: ...
    @property
    def sigma(self) -> Optional[_NDArrayF]: ...
    @property
    def mu(self) -> float: ...
    @property
    def mu_eq(self) -> float: ...
    @property
    def rho_max(self) -> float: ...
    @property
    def limiting(self) -> Optional[_Limiting]: ...
    @property
    def gap(self) -> float: ...
    @property
    def region(self) -> _NDArrayF: ...
    @property
    def table(self) -> list[FixtureRow]: ...
    def svg(self, title: Optional[str] = None) -> str: ...

def optimal_fixture(
    vertices: _ArrayLike,
    fingers: int = 3,
    k: _ArrayLike = ...,
    f_total: float = 1.0,
    finger_radius: float = 0.0,
) -> FixtureResult: ...

# ---- mesh
@final
class Mesh:
    """Closed triangle mesh. ``Mesh(mesh.vertices, mesh.faces)`` accepts trimesh's arrays."""

    def __new__(cls, vertices: _ArrayLike, faces: _ArrayLike) -> Mesh: ...
    @staticmethod
    def load(path: Union[str, os.PathLike[str]]) -> Mesh: ...
    @property
    def vertices(self) -> _NDArrayF: ...
    @property
    def faces(self) -> npt.NDArray[np.int64]: ...
    @property
    def center_of_mass(self) -> _NDArrayF: ...
    @property
    def hull_vertices(self) -> _NDArrayF: ...
    @property
    def volume(self) -> float: ...
    @property
    def area(self) -> float: ...
    @property
    def max_radius(self) -> float: ...
    @property
    def bounding_sphere(self) -> tuple[_NDArrayF, float]: ...
    def sample_contacts(self, n: int, seed: int = 0) -> tuple[_NDArrayF, _NDArrayF]: ...
    def sample_antipodal(self, n: int, mu: float, seed: int = 0) -> tuple[_NDArrayF, _NDArrayF]: ...
    def project(self, points: _ArrayLike) -> tuple[_NDArrayF, _NDArrayF]: ...
    def cast_ray(self, origin: _ArrayLike, direction: _ArrayLike) -> Optional[tuple[_NDArrayF, _NDArrayF]]: ...

@disjoint_base
class Primitive:
    def contact(self, params: _ArrayLike) -> tuple[_NDArrayF, _NDArrayF, _NDArrayF, _NDArrayF]: ...
    @property
    def param_bounds(self) -> _NDArrayF: ...
    def to_mesh(self, resolution: int = 32) -> Mesh: ...

@final
class Sphere(Primitive):
    def __new__(cls, center: _ArrayLike, radius: float) -> Sphere: ...

@final
class Ellipsoid(Primitive):
    def __new__(cls, center: _ArrayLike, semi_axes: _ArrayLike) -> Ellipsoid: ...

@final
class Cylinder(Primitive):
    def __new__(cls, center: _ArrayLike, radii: tuple[float, float], y_range: tuple[float, float]) -> Cylinder: ...

@final
class Box(Primitive):
    def __new__(cls, center: _ArrayLike, half_extents: _ArrayLike) -> Box: ...

@final
class Score:
    """Every measure of one grasp on an object (ZQ eqs. 36-37, LBR Definition 2)."""
    @property
    def w1(self) -> float: ...
    @property
    def wm(self) -> float: ...
    @property
    def force_closure(self) -> bool: ...
    @property
    def w1_graspit(self) -> float: ...
    @property
    def wm_graspit(self) -> float: ...
    @property
    def q(self) -> Optional[float]: ...

@final
class ScoreBatch:
    """The measures of B grasps, one (B,) array per measure of Score."""
    @property
    def w1(self) -> _NDArrayF: ...
    @property
    def wm(self) -> _NDArrayF: ...
    @property
    def force_closure(self) -> _NDArrayB: ...
    @property
    def w1_graspit(self) -> _NDArrayF: ...
    @property
    def wm_graspit(self) -> _NDArrayF: ...
    @property
    def q(self) -> Optional[_NDArrayF]: ...
    def __len__(self, /) -> int: ...

@final
class Trial:
    """One start of a grasp search and the local optimum it reached."""
    @property
    def start(self) -> _NDArrayF: ...
    @property
    def start_value(self) -> float: ...
    @property
    def params(self) -> _NDArrayF: ...
    @property
    def value(self) -> float: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def screened(self) -> int: ...
    @property
    def local_looks(self) -> int: ...
    @property
    def iterations(self) -> int: ...

@final
class SearchResult:
    """The best grasp a search found and every trial."""
    @property
    def value(self) -> float: ...
    @property
    def params(self) -> _NDArrayF: ...
    @property
    def points(self) -> _NDArrayF: ...
    @property
    def normals(self) -> _NDArrayF: ...
    @property
    def best(self) -> int: ...
    @property
    def history(self) -> list[Trial]: ...
    def svg(
        self,
        path: Optional[Union[str, os.PathLike[str]]] = None,
        *,
        bodies: Optional[list[Mesh]] = None,
        title: Optional[str] = None,
    ) -> str:
        """The best grasp in front, top and side views (SVG): outlines, contacts, normals and
        friction cones (ZQ eq. 2). Written to ``path`` if given."""
        ...
    def ply(
        self,
        path: Optional[Union[str, os.PathLike[str]]] = None,
        *,
        bodies: Optional[list[Mesh]] = None,
    ) -> str:
        """The best grasp as an ASCII PLY scene with a marker and a cone per contact."""
        ...

def score(
    object: Union[Mesh, Primitive],
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    contact: _ContactName = "pcwf",
    mu: float = 0.5,
    mu_s: float = 0.0,
    kn: float = 1.0,
    kt: float = 1.0,
    stiffness: bool = True,
    tol: Optional[float] = None,
) -> Score: ...
@overload
def score_batch(
    object: Union[Mesh, Primitive],
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    contact: _ContactName = "pcwf",
    mu: float = 0.5,
    mu_s: float = 0.0,
    kn: float = 1.0,
    kt: float = 1.0,
    stiffness: bool = True,
    tol: Optional[float] = None,
    threads: Optional[int] = None,
    on_error: Literal["raise"] = "raise",
) -> ScoreBatch: ...
@overload
def score_batch(
    object: Union[Mesh, Primitive],
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    contact: _ContactName = "pcwf",
    mu: float = 0.5,
    mu_s: float = 0.0,
    kn: float = 1.0,
    kt: float = 1.0,
    stiffness: bool = True,
    tol: Optional[float] = None,
    threads: Optional[int] = None,
    on_error: Literal["skip"],
) -> tuple[ScoreBatch, _RowErrors]: ...
@overload
def score_batch(
    object: Union[Mesh, Primitive],
    points: _ArrayLike,
    normals: _ArrayLike,
    *,
    contact: _ContactName = "pcwf",
    mu: float = 0.5,
    mu_s: float = 0.0,
    kn: float = 1.0,
    kt: float = 1.0,
    stiffness: bool = True,
    tol: Optional[float] = None,
    threads: Optional[int] = None,
    on_error: _OnError = "raise",
) -> Union[ScoreBatch, tuple[ScoreBatch, _RowErrors]]: ...
def optimize_grasp(
    object: Union[Mesh, list[Primitive]],
    contact_types: Sequence[_ContactName],
    *,
    initial: Optional[_ArrayLike] = None,
    bounds: Optional[_ArrayLike] = None,
    criterion: _SearchCriterion = "w1",
    starts: int = 8,
    seed: int = 0,
    mu: float = 0.5,
    mu_s: float = 0.0,
    max_iter: int = 40,
    kn: float = 1.0,
    kt: float = 1.0,
    local_look: bool = True,
) -> SearchResult: ...
