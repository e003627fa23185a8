//! The inscribed radius of a section `P = {v ∈ ℝᵏ : T v ∈ W}` of a grasp wrench set, for a task
//! ellipsoid `{T v : ‖v‖ ≤ 1}` of rank `k` below the wrench space's dimension
//! ([`crate::load::task_scale`]). `P` is compact and convex, and its support function
//! `h_P(y) = max{yᵀv : T v ∈ W}` is one small SOCP ([`crate::solve::section_support`]), so the
//! inner-polytope search of [`crate::convex::inscribed_radius`] brackets `λ = min_{‖y‖=1} h_P(y)` as it
//! does for `W` itself: every vertex is a point of `P` (a lower bound over the whole sphere) and
//! every support value an attained upper bound. The support values are those of the conic
//! solver, exact to its tolerance (about `1e−10` of the set's size), which bounds how tight the
//! certificate can be.
use crate::convex::inscribed_radius::{Inscribed, inscribed_radius};
use crate::convex::support_map::SupportMap;
use crate::distance::result::DistanceOptions;
use crate::error::Result;
use crate::load::task_answer::{TaskScale, TaskWorst};
use crate::solve::section_support;
use crate::wrench_set::aggregate::Criterion;
use crate::wrench_set::grasp_matrix::ContactColumns;
use nalgebra::{DMatrix, SVector};
use std::cell::Cell;

/// `P` of `K` dimensions for columns of `D` entries (data scaled to about unit size).
struct Section<'a, const D: usize> {
    cols: &'a [ContactColumns<D>],
    t: Vec<Vec<f64>>,
    criterion: Criterion,
    radius: f64,
    /// Support queries the solver could not answer (their value is replaced by a safe one).
    failures: Cell<usize>,
}

impl<const K: usize, const D: usize> SupportMap<K> for Section<'_, D> {
    fn support(&self, nu: &[f64; K]) -> (f64, [f64; K]) {
        // force rows: 3 of 6 (spatial), 2 of 3 (planar)
        let force_rows = if D == 6 { 3 } else { 2 };
        match section_support(self.cols, force_rows, &self.t, nu, self.criterion) {
            Some((h, v)) => (h, std::array::from_fn(|i| v[i])),
            None => {
                // an unanswered query: the origin is always in P, so h = 0 at x = 0 is a
                // valid point (never an overestimate of the lower bound)
                self.failures.set(self.failures.get() + 1);
                (0.0, [0.0; K])
            }
        }
    }
    fn radius(&self) -> f64 {
        self.radius
    }
    /// The conic solver's accuracy, not the closed forms' `1e-12` of [`crate::wrench_set::aggregate`].
    fn zero(&self) -> f64 {
        1e-9 * self.radius
    }
}

/// `λ` for a rank-deficient ellipsoid (`T` of shape `D × k`, `k < D`, full column rank;
/// checked by the caller).
pub(crate) fn section_radius<const D: usize>(
    cols: &[ContactColumns<D>],
    t: &DMatrix<f64>,
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Result<TaskScale<D>> {
    match t.ncols() {
        1 => section_k::<1, D>(cols, t, criterion, opts),
        2 => section_k::<2, D>(cols, t, criterion, opts),
        3 => section_k::<3, D>(cols, t, criterion, opts),
        4 => section_k::<4, D>(cols, t, criterion, opts),
        _ => section_k::<5, D>(cols, t, criterion, opts),
    }
}

fn section_k<const K: usize, const D: usize>(
    cols: &[ContactColumns<D>],
    t: &DMatrix<f64>,
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Result<TaskScale<D>> {
    // scale W and T to about unit size by powers of two: P scales by their ratio, exactly
    let extent = cols.iter().map(|c| c.extent()).fold(0.0, f64::max);
    let tmax = t.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let pow = |x: f64| 2f64.powi(x.log2().round() as i32);
    let (wsc, tsc) = (pow(extent), pow(tmax));
    let unit: Vec<ContactColumns<D>> = cols.iter().map(|c| c.folded().scaled(1.0 / wsc)).collect();
    let tt: Vec<Vec<f64>> = (0..D)
        .map(|r| (0..K).map(|c| t[(r, c)] / tsc).collect())
        .collect();
    let smin = (t / tsc).svd(false, false).singular_values.min();
    let w_radius: f64 = match criterion {
        Criterion::W1 => unit.iter().map(|c| c.radius()).fold(0.0, f64::max),
        Criterion::WM => unit.iter().map(|c| c.radius()).sum(),
    };
    let set = Section {
        cols: &unit,
        t: tt,
        criterion,
        radius: w_radius / smin,
        failures: Cell::new(0),
    };
    let back = wsc / tsc; // P of the data = back × P of the unit data
    let to_task = |y: &[f64; K]| -> SVector<f64, D> {
        SVector::from_fn(|r, _| (0..K).map(|c| t[(r, c)] * y[c]).sum())
    };
    let out = match inscribed_radius(&set, &[], opts.tol, opts.max_iter, None) {
        Inscribed::Radius { upper, nu, .. } if upper <= SupportMap::<K>::zero(&set) => TaskScale {
            // a support value of zero: the origin lies on the boundary of P, so λ = 0
            scale: 0.0,
            bound: 0.0,
            certified: set.failures.get() == 0,
            worst: TaskWorst::Direction(to_task(&nu)),
        },
        Inscribed::Radius {
            lower,
            upper,
            nu,
            converged,
            ..
        } => {
            let scale = upper.max(0.0) * back;
            let bound = lower.max(0.0).min(upper.max(0.0)) * back;
            TaskScale {
                scale,
                bound,
                certified: converged && set.failures.get() == 0,
                worst: TaskWorst::Direction(to_task(&nu)),
            }
        }
        Inscribed::Separated { nu, .. } | Inscribed::Flat { nu } => TaskScale {
            scale: 0.0,
            bound: 0.0,
            certified: set.failures.get() == 0,
            worst: TaskWorst::Direction(to_task(&nu)),
        },
    };
    Ok(out)
}
