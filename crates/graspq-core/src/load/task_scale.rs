//! Task wrench sets (Borst et al.'s task wrench space, Pollard's object wrench space): the
//! largest `λ` such that `λ·S` lies inside the grasp's wrench set `W` (`W_c^1` or `W_c^M`, ZQ
//! eqs. 24–27 and 38–40, exact cones), in the user's units with torques about `about`
//! ([`crate::load::physical`]).
//!
//! * **Ellipsoid** `S = {T v : ‖v‖ ≤ 1}` with `T` of shape `D × k` and full column rank `k`.
//!   `λS ⊂ W` ⇔ `λ v ∈ P = {v : T v ∈ W}` for every unit `v`, so `λ` is the inscribed radius of
//!   `P` about the origin. For `k = D`, `P = T⁻¹W` is the wrench set of the columns `T⁻¹a_i,
//!   T⁻¹b_i, …` (a linear image keeps every primitive set `W_i` and their hull and Minkowski sums),
//!   so `λ = −d(0, T⁻¹W)` with the certificate of ZQ eqs. 36–37 ([`crate::distance::certified`]). For
//!   `k < D`, `P` is a section of `W`, whose support function `h_P(y) = max{yᵀv : T v ∈ W}` is a
//!   small SOCP ([`crate::solve::preimage`]); the same inner-polytope search then brackets its
//!   inscribed radius ([`crate::convex::inscribed_radius`]). `T = I` gives `λ = −d` of the classic frame
//!   with origin `about` and `L = 1`.
//! * **Polytope** `S = conv{w_k}`: `W` is convex and holds the origin, so `λS ⊂ W` ⇔ every
//!   `λ w_k ∈ W`, and `λ = min_k t(w_k)`, the rays of [`crate::load::forces`].
use crate::distance::certified::distance_of_linear_image;
use crate::distance::result::DistanceOptions;
use crate::error::{GraspqError, Result};
use crate::load::forces::{check_ray, check_wrench};
use crate::load::preimage::section_radius;
use crate::load::task_answer::{TaskScale, TaskWorst};
use crate::solve::contact_forces::{NormalBound, ray};
use crate::solve::load_scale::{exponent, times_pow2};
use crate::wrench_set::aggregate::Criterion;
use crate::wrench_set::grasp_matrix::{ContactColumns, PlanarGrasp, SpatialGrasp};
use nalgebra::{DMatrix, SVector, Vector2, Vector3};

/// `T = 2^e t` must be finite, of shape `D × k` with `1 ≤ k ≤ D`, and of full column rank
/// (`t` is `T` scaled to order one, non-finite entries left as they were; messages give `T`'s
/// values).
fn check_ellipsoid<const D: usize>(t: &DMatrix<f64>, e: i32) -> Result<()> {
    let k = t.ncols();
    if t.nrows() != D || k == 0 || k > D {
        return Err(GraspqError::Shape {
            item: "ellipsoid".into(),
            expected: format!("({D}, k) with 1 <= k <= {D}"),
            got: format!("({}, {})", t.nrows(), k),
        });
    }
    // row-major index, as the caller wrote the matrix
    for r in 0..D {
        for c in 0..k {
            let x = t[(r, c)];
            if !x.is_finite() {
                return Err(GraspqError::NonFinite {
                    item: "ellipsoid".into(),
                    index: r * k + c,
                    value: x,
                });
            }
        }
    }
    let sv = t.clone().svd(false, false).singular_values;
    let (lo, hi) = sv.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &s| {
        (lo.min(s), hi.max(s))
    });
    if hi <= 0.0 || lo <= 1e-12 * hi {
        let (lo, hi) = (times_pow2(lo, e), times_pow2(hi, e));
        return Err(GraspqError::Degenerate {
            item: "ellipsoid".into(),
            reason: format!(
                "T must have full column rank {k}: its singular values range from {lo:e} to {hi:e}"
            ),
        });
    }
    Ok(())
}

/// The columns `T⁻¹ a_i, T⁻¹ b_i, …` of the linear image `T⁻¹ W` (`T` square, invertible).
fn image<const D: usize>(
    cols: &[ContactColumns<D>],
    tinv: &DMatrix<f64>,
) -> Vec<ContactColumns<D>> {
    let map = |v: &[f64; D]| -> [f64; D] {
        std::array::from_fn(|r| (0..D).map(|c| tinv[(r, c)] * v[c]).sum())
    };
    cols.iter()
        .map(|c| ContactColumns {
            a: map(&c.a),
            b: map(&c.b),
            c: map(&c.c),
            s: map(&c.s),
            model: c.model,
        })
        .collect()
}

/// The ellipsoid scale on physical columns (module docs).
fn ellipsoid_scale<const D: usize>(
    cols: &[ContactColumns<D>],
    t: &DMatrix<f64>,
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Result<TaskScale<D>> {
    opts.validate()?;
    // `T = 2^e T'` with `T'` of order one (exact): `λ S ⊂ W` ⇔ `(2^e λ) S' ⊂ W`, so `λ` is the
    // scale of `S'` times `2^−e` and the worst point `T v*` is `T' v*` times `2^e`. Unscaled, an
    // ellipsoid of size 1e155 or 1e-250 loses its singular values to overflow or underflow.
    let top = t.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let e = exponent(top);
    let unit_t = t.map(|x| times_pow2(x, -e));
    check_ellipsoid::<D>(&unit_t, e)?;
    let out = unit_ellipsoid_scale(cols, &unit_t, criterion, opts)?;
    let worst = match out.worst {
        TaskWorst::Direction(v) => TaskWorst::Direction(v.map(|x| times_pow2(x, e))),
        w => w,
    };
    let scale = times_pow2(out.scale, -e);
    if !scale.is_finite() {
        let (r, c) = t.iamax_full();
        return Err(GraspqError::OutOfRange {
            item: "ellipsoid".into(),
            index: r * t.ncols() + c,
            requirement: "large enough that the scale λ (the ellipsoid's inverse size times \
                          the grasp's) is a finite f64 (it overflows for this ellipsoid)"
                .into(),
            value: t[(r, c)],
        });
    }
    Ok(TaskScale {
        scale,
        bound: times_pow2(out.bound, -e),
        certified: out.certified,
        worst,
    })
}

/// [`ellipsoid_scale`] for a checked `T` whose largest entry is about one.
fn unit_ellipsoid_scale<const D: usize>(
    cols: &[ContactColumns<D>],
    t: &DMatrix<f64>,
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Result<TaskScale<D>> {
    if t.ncols() < D {
        return section_radius(cols, t, criterion, opts);
    }
    let tinv = t
        .clone()
        .try_inverse()
        .ok_or_else(|| GraspqError::Degenerate {
            item: "ellipsoid".into(),
            reason: "T is not invertible".into(),
        })?;
    let r = distance_of_linear_image(&image(cols, &tinv), criterion, opts);
    // W's support along ν = T⁻ᵀ y, y = −u*, is reached by S at T y
    let y = -r.u;
    let worst = SVector::<f64, D>::from_fn(|i, _| (0..D).map(|j| t[(i, j)] * y[j]).sum());
    let scale = (-r.d).max(0.0);
    let bound = (-r.bound).max(0.0);
    Ok(TaskScale {
        scale,
        bound,
        certified: r.certified,
        worst: TaskWorst::Direction(worst),
    })
}

/// `λ = min_k t(w_k)`, the rays of [`crate::load::forces`] on one set of physical columns (module
/// docs); `force_rows` is 3 (spatial) or 2 (planar).
fn polytope_scale<const D: usize>(
    cols: &[ContactColumns<D>],
    force_rows: usize,
    wrenches: &[[f64; D]],
    criterion: Criterion,
    tol: f64,
) -> Result<TaskScale<D>> {
    if wrenches.is_empty() {
        return Err(GraspqError::Empty {
            item: "wrenches".into(),
            min: 1,
        });
    }
    for (k, w) in wrenches.iter().enumerate() {
        check_wrench(&format!("wrenches[{k}]"), w, false)?;
    }
    let mut best: Option<(f64, f64, usize)> = None;
    let mut all_solved = true;
    for (k, w) in wrenches.iter().enumerate() {
        // the zero wrench lies in every W (f = 0 is admissible): it limits nothing
        if w.iter().all(|&x| x == 0.0) {
            continue;
        }
        let r = ray(cols, force_rows, w, NormalBound::of(criterion));
        check_ray(&format!("wrenches[{k}]"), w, &r)?;
        all_solved &= r.solved;
        let upper = r.value + r.gap.max(0.0);
        best = Some(match best {
            Some((s, b, i)) if s <= r.value => (s, b.min(upper), i),
            Some((_, b, _)) => (r.value, b.min(upper), k),
            None => (r.value, upper, k),
        });
    }
    let Some((scale, bound, worst)) = best else {
        return Err(GraspqError::Degenerate {
            item: "wrenches".into(),
            reason: format!(
                "all {} wrenches are zero: the task set is the origin",
                wrenches.len()
            ),
        });
    };
    Ok(TaskScale {
        scale,
        bound,
        certified: all_solved && bound - scale <= tol * scale.abs(),
        worst: TaskWorst::Wrench(worst),
    })
}

impl SpatialGrasp {
    /// The largest `λ` with `λ·{T v : ‖v‖ ≤ 1} ⊂ W` (module docs), `T` of shape `6 × k`, wrenches
    /// `(F, T)` with torques about `about` (default the origin).
    pub fn task_scale_ellipsoid(
        &self,
        t: &DMatrix<f64>,
        about: Option<Vector3<f64>>,
        criterion: Criterion,
        opts: &DistanceOptions,
    ) -> Result<TaskScale<6>> {
        let cols = self.physical_columns(&about.unwrap_or_else(Vector3::zeros))?;
        ellipsoid_scale(&cols, t, criterion, opts)
    }

    /// The largest `λ` with `λ·conv{w_k} ⊂ W`: `min_k t(w_k)` over the rays (module docs).
    pub fn task_scale_wrenches(
        &self,
        wrenches: &[[f64; 6]],
        about: Option<Vector3<f64>>,
        criterion: Criterion,
        opts: &DistanceOptions,
    ) -> Result<TaskScale<6>> {
        opts.validate()?;
        let cols = self.physical_columns(&about.unwrap_or_else(Vector3::zeros))?;
        polytope_scale(&cols, 3, wrenches, criterion, opts.tol)
    }
}

impl PlanarGrasp {
    /// Planar [`SpatialGrasp::task_scale_ellipsoid`]: `T` of shape `3 × k`, wrenches
    /// `(f_x, f_y, τ)`.
    pub fn task_scale_ellipsoid(
        &self,
        t: &DMatrix<f64>,
        about: Option<Vector2<f64>>,
        criterion: Criterion,
        opts: &DistanceOptions,
    ) -> Result<TaskScale<3>> {
        let cols = self.physical_columns(&about.unwrap_or_else(Vector2::zeros))?;
        ellipsoid_scale(&cols, t, criterion, opts)
    }

    /// Planar [`SpatialGrasp::task_scale_wrenches`].
    pub fn task_scale_wrenches(
        &self,
        wrenches: &[[f64; 3]],
        about: Option<Vector2<f64>>,
        criterion: Criterion,
        opts: &DistanceOptions,
    ) -> Result<TaskScale<3>> {
        opts.validate()?;
        let cols = self.physical_columns(&about.unwrap_or_else(Vector2::zeros))?;
        polytope_scale(&cols, 2, wrenches, criterion, opts.tol)
    }
}
