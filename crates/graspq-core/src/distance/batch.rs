//! Batch evaluation of ZQ eqs. 36–37 over many grasps with the same contact count, on rayon.
//!
//! Arrays are flat and row-major (`(B, m, dim)` points and normals), as numpy hands them over.
//! `threads = Some(n)` runs on a rayon pool of `n` threads kept for the process (the global
//! pool is untouched); `None` uses rayon's global pool (all cores).
use crate::alloc;
use crate::control::Control;
use crate::distance::result::DistanceOptions;
use crate::error::{GraspqError, Result};
use crate::limits;
use crate::rows::{self, OnError};
use crate::wrench_set::aggregate::Criterion;
use crate::wrench_set::contact::{ContactModel, PlanarContact, SpatialContact};
use crate::wrench_set::grasp_matrix::{PlanarGrasp, SpatialGrasp, TorqueFrame};
use crate::wrench_set::names::ContactKind;
use crate::wrench_set::support::Cone;
use nalgebra::{Vector2, Vector3};

/// A batch of grasps with `contacts` contacts each (flat row-major arrays).
#[derive(Debug, Clone, Copy)]
pub struct BatchSpec<'a> {
    /// 3 (spatial, 6-D wrenches) or 2 (planar, 3-D wrenches).
    pub dim: usize,
    /// Number of grasps `B`.
    pub grasps: usize,
    /// Contacts per grasp `m`.
    pub contacts: usize,
    /// `B·m·dim` contact positions.
    pub points: &'a [f64],
    /// `B·m·dim` unit inward normals.
    pub normals: &'a [f64],
    /// Optional `B·m·3` first tangents (spatial only).
    pub tangents: Option<&'a [f64]>,
    /// `μ`: one value, one per grasp (`B`) or one per contact (`B·m`).
    pub mu: &'a [f64],
    /// `μ_s` for soft fingers, broadcast like `mu` (ignored otherwise).
    pub mu_s: &'a [f64],
    /// Contact model (its coefficients are `mu` and `mu_s`).
    pub contact: ContactKind,
    /// Classic form torque origin (`dim` values); `None` with `length_scale = None` = invariant.
    pub torque_origin: Option<&'a [f64]>,
    /// Classic form length scale `L`.
    pub length_scale: Option<f64>,
    /// `W_c^1` or `W_c^M`.
    pub criterion: Criterion,
    /// Cone and tolerance.
    pub options: DistanceOptions,
}

/// Results of [`distance_batch`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BatchResult {
    /// `d` per grasp.
    pub d: Vec<f64>,
    /// `u*` per grasp, row-major `(B, 6)` or `(B, 3)`.
    pub u: Vec<f64>,
    /// Force closure per grasp.
    pub force_closure: Vec<bool>,
    /// Wrench dimension (6 or 3).
    pub wrench_dim: usize,
    /// The grasps left out ([`OnError::Skip`]), by index with their errors; their `d` and `u`
    /// are NaN and `force_closure` false. Empty with [`OnError::Raise`].
    pub errors: Vec<(usize, GraspqError)>,
}

fn broadcast<'v>(
    item: &str,
    v: &'v [f64],
    b: usize,
    m: usize,
) -> Result<Box<dyn Fn(usize, usize) -> f64 + Sync + 'v>> {
    match v.len() {
        1 => Ok(Box::new(move |_, _| v[0])),
        n if n == b => Ok(Box::new(move |g, _| v[g])),
        n if Some(n) == b.checked_mul(m) => Ok(Box::new(move |g, i| v[g * m + i])),
        n => Err(GraspqError::Shape {
            item: item.into(),
            expected: format!("a scalar, ({b},) or ({b}, {m})"),
            got: format!("({n},)"),
        }),
    }
}

/// Checks the entries of a broadcast coefficient array (`μ` or `μ_s`, as
/// [`ContactModel::validate`] does) that grasp `g` uses (one per grasp or per contact), or a
/// scalar when `g` is `None` (once for the whole batch), and names a bad one as the caller indexed it: `mu[0]` (a scalar), `mu[g]` (one per
/// grasp) or `mu[g, i]` (one per contact, an error of grasp `g`).
fn check_coefficients(item: &str, v: &[f64], b: usize, m: usize, g: Option<usize>) -> Result<()> {
    // (flat entry, the grasp to name for a per-contact entry, the index the message shows)
    let (entries, per_contact) = match (v.len(), g) {
        (1, None) => (0..1, false),
        (1, Some(_)) => (0..0, false), // the batch's scalar, checked once
        (n, Some(g)) if n == b => (g..g + 1, false),
        (_, Some(g)) => (g * m..(g + 1) * m, true),
        (_, None) => (0..0, false),
    };
    for j in entries {
        let index = if per_contact { j % m } else { j };
        let check = match item {
            "mu" => ContactModel::Pcwf { mu: v[j] },
            _ => ContactModel::Sfcl {
                mu: 0.0,
                mu_s: v[j],
            },
        }
        .validate(index);
        if let Err(e) = check {
            return Err(if per_contact { e.in_grasp(j / m) } else { e });
        }
    }
    Ok(())
}

/// Checks the classic frame's torque origin and length scale once for the whole batch.
fn check_frame(origin: Option<&[f64]>, length: Option<f64>) -> Result<()> {
    for (k, &o) in origin.unwrap_or(&[]).iter().enumerate() {
        if !o.is_finite() {
            return Err(GraspqError::NonFinite {
                item: "torque_origin".into(),
                index: k,
                value: o,
            });
        }
    }
    match length {
        Some(l) if !l.is_finite() => Err(GraspqError::NonFinite {
            item: "length_scale".into(),
            index: 0,
            value: l,
        }),
        Some(l) if l <= 0.0 => Err(GraspqError::OutOfRange {
            item: "length_scale".into(),
            index: 0,
            requirement: "> 0".into(),
            value: l,
        }),
        _ => Ok(()),
    }
}

fn shape(item: &str, got: usize, want: usize, desc: String) -> Result<()> {
    if got != want {
        return Err(GraspqError::Shape {
            item: item.into(),
            expected: desc,
            got: format!("{got} values"),
        });
    }
    Ok(())
}

/// Checks a caller's thread count: `1 ..= MAX_THREADS` ([`crate::limits::MAX_THREADS`]).
pub fn check_threads(threads: usize) -> Result<()> {
    if threads == 0 {
        return Err(GraspqError::OutOfRange {
            item: "threads".into(),
            index: 0,
            requirement: ">= 1".into(),
            value: 0.0,
        });
    }
    limits::check(
        "threads",
        threads as u128,
        limits::MAX_THREADS as u128,
        || format!("a pool of {threads} threads would be started and kept for the process"),
    )
}

/// The grasps of a batch, built on demand from the flat arrays.
pub(crate) enum Built {
    Spatial(SpatialGrasp),
    Planar(PlanarGrasp),
}

/// The checks of a batch's arrays (shapes, coefficients, frame, threads) and a builder of its
/// grasp `g` from them, shared by the batch measures ([`distance_batch_with`],
/// [`crate::load::min_friction::min_friction_batch_with`], the robust quality).
pub(crate) fn batch_builder<'s>(
    spec: &'s BatchSpec<'_>,
    threads: Option<usize>,
) -> Result<impl Fn(usize) -> Result<Built> + Sync + 's> {
    let (b, m, dim) = (spec.grasps, spec.contacts, spec.dim);
    if dim != 2 && dim != 3 {
        return Err(GraspqError::Shape {
            item: "points".into(),
            expected: "(B, m, 2) or (B, m, 3)".into(),
            got: format!("(B, m, {dim})"),
        });
    }
    // Every grasp of the batch has `m` contacts: checked once for all of them.
    let invariant = spec.torque_origin.is_none() && spec.length_scale.is_none();
    crate::distance::grasp::check_contact_count(m, invariant)?;
    if let Some(t) = threads {
        check_threads(t)?;
    }
    if let Cone::Linearised { edges } = spec.options.cone {
        Cone::linearised(edges)?;
    }
    // Sizes beyond `usize` cannot match any slice: `usize::MAX` stands for them.
    let n = b
        .checked_mul(m)
        .and_then(|k| k.checked_mul(dim))
        .unwrap_or(usize::MAX);
    shape("points", spec.points.len(), n, format!("({b}, {m}, {dim})"))?;
    shape(
        "normals",
        spec.normals.len(),
        n,
        format!("({b}, {m}, {dim})"),
    )?;
    if let Some(t) = spec.tangents {
        let n3 = b
            .checked_mul(m)
            .and_then(|k| k.checked_mul(3))
            .unwrap_or(usize::MAX);
        shape("tangents", t.len(), n3, format!("({b}, {m}, 3)"))?;
    }
    if let Some(o) = spec.torque_origin {
        shape("torque_origin", o.len(), dim, format!("({dim},)"))?;
    }
    check_frame(spec.torque_origin, spec.length_scale)?;
    if dim == 2 {
        spec.contact.planar_model(0.0)?;
    }
    let mu = broadcast("mu", spec.mu, b, m)?;
    let soft = spec.contact.needs_mu_s();
    // A scalar coefficient is the whole batch's; one per grasp or per contact is checked with
    // its grasp (a bad entry is that grasp's error).
    let (check_mu, check_mu_s) = (spec.contact.needs_mu(), soft);
    if check_mu {
        check_coefficients("mu", spec.mu, b, m, None)?;
    }
    let mu_s = if soft {
        check_coefficients("mu_s", spec.mu_s, b, m, None)?;
        Some(broadcast("mu_s", spec.mu_s, b, m)?)
    } else {
        None
    };

    // Grasp g, its contacts named by their index i within the grasp.
    let grasp = move |g: usize| -> Result<Built> {
        fn row(a: &[f64], j: usize, k: usize) -> &[f64] {
            &a[j * k..(j + 1) * k]
        }
        let at = |a, i: usize, k: usize| row(a, g * m + i, k);
        if dim == 3 {
            let mut cs = Vec::with_capacity(m);
            for i in 0..m {
                let p = Vector3::from_column_slice(at(spec.points, i, 3));
                let nn = Vector3::from_column_slice(at(spec.normals, i, 3));
                let t = spec
                    .tangents
                    .map(|t| Vector3::from_column_slice(at(t, i, 3)));
                let ms = mu_s.as_ref().map_or(0.0, |f| f(g, i));
                let model = spec.contact.spatial_model(mu(g, i), ms);
                cs.push(SpatialContact::new_indexed(i, p, nn, model, t)?);
            }
            let frame = TorqueFrame::from_options(spec.torque_origin, spec.length_scale);
            Ok(Built::Spatial(SpatialGrasp::new(cs, frame)?))
        } else {
            let mut cs = Vec::with_capacity(m);
            for i in 0..m {
                let p = Vector2::from_column_slice(at(spec.points, i, 2));
                let nn = Vector2::from_column_slice(at(spec.normals, i, 2));
                let model = spec.contact.planar_model(mu(g, i))?;
                cs.push(PlanarContact::new_indexed(i, p, nn, model)?);
            }
            let frame = TorqueFrame::from_options(spec.torque_origin, spec.length_scale);
            Ok(Built::Planar(PlanarGrasp::new(cs, frame)?))
        }
    };
    // Its errors are the batch's as the caller indexed the arrays: `normals[g, i]`, `mu[g]`,
    // `mu[g, i]`, `grasp g: ...`.
    let build = move |g: usize| -> Result<Built> {
        if check_mu {
            check_coefficients("mu", spec.mu, b, m, Some(g))?;
        }
        if check_mu_s {
            check_coefficients("mu_s", spec.mu_s, b, m, Some(g))?;
        }
        grasp(g).map_err(|e| e.in_grasp(g))
    };
    Ok(build)
}

/// `d(0, W)` for every grasp of the batch, in parallel ([`distance_batch_with`] without a
/// [`Control`]).
pub fn distance_batch(spec: &BatchSpec<'_>, threads: Option<usize>) -> Result<BatchResult> {
    distance_batch_with(spec, threads, &Control::default())
}

/// `d(0, W)` for every grasp of the batch, in parallel, checking `control` between grasps
/// (one progress step per grasp). Errors name entries as the caller indexed them: `mu[g]` or
/// `mu[g, i]` as `mu` was broadcast, `normals[g, i]` for contact `i` of grasp `g`, and
/// `grasp g: ...` for a grasp that is degenerate as a whole ([`GraspqError::InGrasp`]); when
/// several grasps are bad, the first one is reported ([`distance_batch_rows`] with
/// [`OnError::Raise`]).
pub fn distance_batch_with(
    spec: &BatchSpec<'_>,
    threads: Option<usize>,
    control: &Control,
) -> Result<BatchResult> {
    distance_batch_rows(spec, threads, control, OnError::Raise)
}

/// [`distance_batch_with`], with bad grasps either the batch's error ([`OnError::Raise`]) or
/// left out and listed in [`BatchResult::errors`] ([`OnError::Skip`]); arrays that do not fit
/// the batch (shapes, `μ`'s broadcast, the frame, the thread count) are always an error.
pub fn distance_batch_rows(
    spec: &BatchSpec<'_>,
    threads: Option<usize>,
    control: &Control,
    on_error: OnError,
) -> Result<BatchResult> {
    let b = spec.grasps;
    let wdim = if spec.dim == 3 { 6 } else { 3 };
    let build = batch_builder(spec, threads)?;
    let one = |g: usize| -> Result<(f64, [f64; 6], bool)> {
        control.step()?;
        let grasp = build(g)?;
        let mut u = [0.0; 6];
        Ok(match grasp {
            Built::Spatial(s) => {
                let r = s.distance_with(spec.criterion, &spec.options);
                u.copy_from_slice(r.u.as_slice());
                (r.d, u, r.force_closure)
            }
            Built::Planar(p) => {
                let r = p.distance_with(spec.criterion, &spec.options);
                u[..3].copy_from_slice(r.u.as_slice());
                (r.d, u, r.force_closure)
            }
        })
    };
    // Every buffer sized by `b` is reserved before any work, fallibly ([`crate::alloc`]).
    let mut out = BatchResult {
        d: alloc::with_capacity("distance_batch d", b)?,
        u: alloc::with_capacity(
            "distance_batch u",
            alloc::product::<f64>("distance_batch u", b, wdim)?,
        )?,
        force_closure: alloc::with_capacity("distance_batch force_closure", b)?,
        wrench_dim: wdim,
        errors: Vec::new(),
    };
    // One grasp per task: per-grasp cost is heavy-tailed (a few degenerate grasps take many times
    // the median), and rayon cannot split a leaf it has started, so coarse leaves leave a thread
    // idle. Building a grasp is cheap next to its distance, so the rows are checked by a pass
    // of builds alone ([`rows::run`]).
    let check = |g: usize| build(g).map(|_| ());
    let rows = rows::run(
        "distance_batch rows",
        b,
        threads,
        control,
        on_error,
        check,
        one,
    )?;
    for row in rows.values {
        let (d, u, fc) = row.unwrap_or((f64::NAN, [f64::NAN; 6], false));
        out.d.push(d);
        out.u.extend_from_slice(&u[..wdim]);
        out.force_closure.push(fc);
    }
    out.errors = rows.errors;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec<'a>(b: usize, m: usize, p: &'a [f64], mu: &'a [f64]) -> BatchSpec<'a> {
        BatchSpec {
            dim: 3,
            grasps: b,
            contacts: m,
            points: p,
            normals: p,
            tangents: None,
            mu,
            mu_s: &[0.0],
            contact: ContactKind::Pcwf,
            torque_origin: None,
            length_scale: None,
            criterion: Criterion::W1,
            options: DistanceOptions::default(),
        }
    }

    #[test]
    fn counts_whose_arrays_cannot_exist_are_shape_errors_not_overflows() {
        let p = [0.0; 6];
        let e = distance_batch(&spec(usize::MAX / 2, 2, &p, &[0.5]), None).unwrap_err();
        assert_eq!(e.kind(), "Shape");
        assert!(
            e.to_string().starts_with("points has shape 6 values"),
            "{e}"
        );
    }

    #[test]
    fn a_batch_of_single_contacts_says_what_the_invariant_form_needs() {
        let p = [1.0, 0.0, 0.0];
        let e = distance_batch(&spec(1, 1, &p, &[0.5]), None).unwrap_err();
        assert_eq!(e.kind(), "Degenerate");
        assert!(e.to_string().contains("at least 2 contacts"), "{e}");
        let e = distance_batch(&spec(1, 0, &[], &[0.5]), None).unwrap_err();
        assert_eq!(e.to_string(), "contacts is empty: at least 2 needed");
    }
}
