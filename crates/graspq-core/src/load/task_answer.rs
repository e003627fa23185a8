//! The answer of a task scale ([`crate::load::task_scale`]): the largest `λ` with `λ·S ⊂ W`, its
//! certified interval, and the direction or vertex that limits it.
use nalgebra::SVector;

/// What limits the scale: the worst direction of an ellipsoid or the worst vertex of a polytope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TaskWorst<const D: usize> {
    /// The point `T v*` (`‖v*‖ = 1`) of `S` whose multiple `λ T v*` reaches the boundary of `W`.
    Direction(SVector<f64, D>),
    /// The index `k` of the polytope's vertex `w_k` with the smallest ray `t(w_k) = λ`.
    Wrench(usize),
}

/// The largest `λ` with `λ·S ⊂ W` and its certificate (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskScale<const D: usize> {
    /// `λ`: for an ellipsoid the value attained by the worst direction (`λ S` pokes out of `W`
    /// beyond it), for a polytope the smallest ray reached by admissible contact forces.
    pub scale: f64,
    /// The other end of the certified interval: the true `λ` lies between `scale` and `bound`
    /// (for an ellipsoid `bound ≤ scale`, `λ·S ⊂ W` is certain for `λ ≤ bound`; for a polytope
    /// `bound ≥ scale`, from the conic solver's dual).
    pub bound: f64,
    /// Whether `|scale − bound| ≤ tol·scale` (false: a budget ran out or a solve stalled; the
    /// interval is still valid).
    pub certified: bool,
    /// The worst direction or vertex.
    pub worst: TaskWorst<D>,
}
