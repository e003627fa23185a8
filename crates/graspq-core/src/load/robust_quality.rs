//! Robust quality: Monte Carlo statistics of the distance `d(0, W)`
//! (ZQ eqs. 36–37) of a grasp under Gaussian perturbations of its contacts, seeded and
//! reproducible whatever the thread count.
//!
//! # Noise model
//!
//! Sample `k` draws from its own stream `SeededRng::fork(seed, k)`; every `g` is a standard
//! normal draw ([`SeededRng::normal`], Box–Muller), vector draws are `dim` independent normals.
//! For each contact `i` in order: `g_p` (`dim` draws), `g_n` (`dim` draws), then one `g_μ` for
//! the sample:
//!
//! * `p' = p + σ_p g_p` (each contact independently);
//! * `n' = normalize(n + σ_n (g_n − (g_n·n) n))`; with `σ_n = 0`, `n' = n` exactly (no
//!   renormalisation), and the tangent stays; otherwise the tangent is recomputed from `n'`
//!   (exact cones are symmetric about `n`, so `W_i` does not depend on it);
//! * `μ'_i = max(0, μ_i + σ_μ g_μ)`, one `g_μ` per sample shared by all contacts; `μ_s` fixed.
//!
//! With an object (any [`Projection`]: a [`crate::mesh::Mesh`], or an analytic
//! [`crate::mesh::Primitive`], projected exactly; spatial grasps), a perturbed point is
//! projected onto the surface and the normal noise is applied to the surface's inward normal
//! there (a zero `σ_p` keeps
//! the nominal point and normal). Zero noise gives the nominal grasp exactly, bit for bit.
//!
//! # Statistics
//!
//! `p_force_closure` is the fraction of samples with `force_closure` (the distance's flag, as
//! [`crate::distance::batch::distance_batch`] reports it), with its 95 % Wilson score interval
//! (`z = 1.959963984540054`). `mean` (summed as `x₀ + Σ(x − x₀)/n`, exact for equal values) and `std` (`ddof = 1`;
//! `0` for one sample) and the
//! quantiles at 5, 25, 50, 75, 95 % of `d` use numpy's default `"linear"` rule
//! (`h = (n − 1)q`, `x⌊h⌋ + (h − ⌊h⌋)(x⌊h⌋+1 − x⌊h⌋)` on the sorted values). Sums run in
//! sample order, so the result does not depend on the schedule.
use crate::control::Control;
use crate::distance::batch::{BatchSpec, Built, batch_builder};
use crate::distance::result::DistanceOptions;
use crate::error::{GraspqError, Result};
use crate::limits;
use crate::mesh::{Projection, SeededRng};
use crate::rows::{self, OnError, Rows};
use crate::wrench_set::aggregate::Criterion;
use crate::wrench_set::contact::{PlanarContact, PlanarModel, SpatialContact, tangent_from_normal};
use crate::wrench_set::grasp_matrix::{PlanarGrasp, SpatialGrasp};
use nalgebra::{Point3, Vector2, Vector3};

/// The perturbation model and sample count (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    /// `σ_p`: standard deviation of each position coordinate (the contacts' length unit).
    pub position_sigma: f64,
    /// `σ_n`: standard deviation of the normal's tangential perturbation (radians, to first
    /// order).
    pub normal_sigma: f64,
    /// `σ_μ`: standard deviation of the friction coefficient (one draw per sample).
    pub mu_sigma: f64,
    /// Number of samples `≥ 1`.
    pub samples: usize,
    /// Seed of the streams `SeededRng::fork(seed, k)`.
    pub seed: u64,
}

impl Noise {
    /// Checks the sigmas (finite, `≥ 0`) and the sample count (`≥ 1`, at most
    /// [`limits::MAX_SAMPLES`]).
    pub fn validate(&self) -> Result<()> {
        for (item, v) in [
            ("position_sigma", self.position_sigma),
            ("normal_sigma", self.normal_sigma),
            ("mu_sigma", self.mu_sigma),
        ] {
            if !v.is_finite() {
                return Err(GraspqError::NonFinite {
                    item: item.into(),
                    index: 0,
                    value: v,
                });
            }
            if v < 0.0 {
                return Err(GraspqError::OutOfRange {
                    item: item.into(),
                    index: 0,
                    requirement: ">= 0".into(),
                    value: v,
                });
            }
        }
        if self.samples == 0 {
            return Err(GraspqError::OutOfRange {
                item: "samples".into(),
                index: 0,
                requirement: ">= 1".into(),
                value: 0.0,
            });
        }
        limits::check(
            "samples",
            self.samples as u128,
            limits::MAX_SAMPLES as u128,
            || format!("{} distances would be computed", self.samples),
        )
    }
}

/// Monte Carlo statistics of `d` under [`Noise`] (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct RobustQuality {
    /// Fraction of samples that are force closure.
    pub p_force_closure: f64,
    /// 95 % Wilson score interval of `p_force_closure`.
    pub p_interval: (f64, f64),
    /// Mean of `d`.
    pub mean: f64,
    /// Sample standard deviation of `d` (`ddof = 1`; `0` for one sample).
    pub std: f64,
    /// Quantiles of `d` at 5, 25, 50, 75, 95 % (numpy's `"linear"` rule).
    pub quantiles: [f64; 5],
    /// Number of samples.
    pub samples: usize,
    /// Each sample's `d`, in sample order.
    pub values: Vec<f64>,
}

/// The 95 % normal quantile of the Wilson interval.
pub const WILSON_Z: f64 = 1.959963984540054;

/// The Wilson score interval of `successes` out of `n` at normal quantile `z`, clamped so that
/// `0 ≤ lo ≤ p̂ ≤ hi ≤ 1` with `p̂ = successes / n`: the rounded formula can land an ulp inside
/// its own estimate (`p̂ = 1` gave `hi = 0.9999999999999998`), and the interval must contain it.
/// So `p̂ = 0` gives `lo = 0` and `p̂ = 1` gives `hi = 1` exactly.
pub fn wilson_interval(successes: usize, n: usize, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let nf = n as f64;
    let p = successes as f64 / nf;
    let z2 = z * z;
    let denom = 1.0 + z2 / nf;
    let centre = (p + z2 / (2.0 * nf)) / denom;
    let half = z / denom * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt();
    let lo = (centre - half).min(p).max(0.0);
    let hi = (centre + half).max(p).min(1.0);
    (lo, hi)
}

/// numpy's `quantile(x, q)` with `method="linear"` on sorted `x`.
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The statistics of the samples `(d, force_closure)`, in sample order.
pub(crate) fn statistics(rows: &[(f64, bool)]) -> RobustQuality {
    let n = rows.len();
    let values: Vec<f64> = rows.iter().map(|r| r.0).collect();
    let fc = rows.iter().filter(|r| r.1).count();
    // shifted by the first value: exact when every sample is the same (zero noise)
    let x0 = values[0];
    let mean = x0 + values.iter().map(|x| x - x0).sum::<f64>() / n as f64;
    let std = if n > 1 {
        (values.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    let mut sorted = values.clone();
    sorted.sort_by(f64::total_cmp);
    RobustQuality {
        p_force_closure: fc as f64 / n as f64,
        p_interval: wilson_interval(fc, n, WILSON_Z),
        mean,
        std,
        quantiles: [0.05, 0.25, 0.5, 0.75, 0.95].map(|q| quantile(&sorted, q)),
        samples: n,
        values,
    }
}

fn normals<const N: usize>(rng: &mut SeededRng) -> [f64; N] {
    std::array::from_fn(|_| rng.normal())
}

/// Sample `k` of a spatial grasp (module docs).
fn perturb_spatial(
    grasp: &SpatialGrasp,
    noise: &Noise,
    object: Option<&dyn Projection>,
    k: usize,
) -> Result<SpatialGrasp> {
    let mut rng = SeededRng::fork(noise.seed, k as u64);
    let draws: Vec<([f64; 3], [f64; 3])> = grasp
        .contacts()
        .iter()
        .map(|_| (normals::<3>(&mut rng), normals::<3>(&mut rng)))
        .collect();
    let g_mu = rng.normal();
    let contacts = grasp
        .contacts()
        .iter()
        .zip(&draws)
        .map(|(c, (gp, gn))| {
            let mut point = c.point + noise.position_sigma * Vector3::from(*gp);
            let (mut n, mut tangent) = (c.normal, c.tangent);
            if let (Some(object), true) = (object, noise.position_sigma > 0.0) {
                let (x, inward) = object.project_point(&Point3::from(point))?;
                point = x.coords;
                n = inward;
                tangent = tangent_from_normal(&n);
            }
            if noise.normal_sigma > 0.0 {
                let g = Vector3::from(*gn);
                n = (n + noise.normal_sigma * (g - g.dot(&n) * n)).normalize();
                tangent = tangent_from_normal(&n);
            }
            let model = c
                .model
                .with_mu((c.model.mu() + noise.mu_sigma * g_mu).max(0.0));
            Ok(SpatialContact {
                point,
                normal: n,
                tangent,
                model,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    SpatialGrasp::new(contacts, grasp.frame())
}

/// Sample `k` of a planar grasp (module docs, with 2-D draws).
fn perturb_planar(grasp: &PlanarGrasp, noise: &Noise, k: usize) -> Result<PlanarGrasp> {
    let mut rng = SeededRng::fork(noise.seed, k as u64);
    let draws: Vec<([f64; 2], [f64; 2])> = grasp
        .contacts()
        .iter()
        .map(|_| (normals::<2>(&mut rng), normals::<2>(&mut rng)))
        .collect();
    let g_mu = rng.normal();
    let contacts = grasp
        .contacts()
        .iter()
        .zip(&draws)
        .map(|(c, (gp, gn))| {
            let point = c.point + noise.position_sigma * Vector2::from(*gp);
            let mut n = c.normal;
            if noise.normal_sigma > 0.0 {
                let g = Vector2::from(*gn);
                n = (n + noise.normal_sigma * (g - g.dot(&n) * n)).normalize();
            }
            let model = match c.model {
                PlanarModel::Fpc => PlanarModel::Fpc,
                PlanarModel::Pcwf { mu } => PlanarModel::Pcwf {
                    mu: (mu + noise.mu_sigma * g_mu).max(0.0),
                },
            };
            PlanarContact {
                point,
                normal: n,
                model,
            }
        })
        .collect();
    PlanarGrasp::new(contacts, grasp.frame())
}

/// `(d, force_closure)` of sample `k` of a nominal grasp; errors name the sample.
fn sample(
    nominal: &Built,
    criterion: Criterion,
    opts: &DistanceOptions,
    noise: &Noise,
    object: Option<&dyn Projection>,
    k: usize,
) -> Result<(f64, bool)> {
    let in_sample = |e: GraspqError| GraspqError::Degenerate {
        item: "samples".into(),
        reason: format!("sample {k}: {e}"),
    };
    Ok(match nominal {
        Built::Spatial(g) => {
            let r = perturb_spatial(g, noise, object, k)
                .map_err(in_sample)?
                .distance_with(criterion, opts);
            (r.d, r.force_closure)
        }
        Built::Planar(g) => {
            let r = perturb_planar(g, noise, k)
                .map_err(in_sample)?
                .distance_with(criterion, opts);
            (r.d, r.force_closure)
        }
    })
}

fn check_run(noise: &Noise, opts: &DistanceOptions, grasps: usize, contacts: usize) -> Result<()> {
    noise.validate()?;
    opts.validate()?;
    limits::check(
        "samples x contacts",
        (grasps as u128) * (noise.samples as u128) * (contacts as u128),
        limits::MAX_SAMPLES as u128,
        || {
            format!(
                "{grasps} grasps x {} samples x {contacts} contacts",
                noise.samples
            )
        },
    )
}

/// The samples of every nominal grasp, in parallel over `(grasp, sample)`, one progress step
/// per sample: per grasp its statistics, or the error of its first sample that could not be
/// drawn. An interrupt ends the whole run.
fn run_all(
    nominal: &[Built],
    criterion: Criterion,
    opts: &DistanceOptions,
    noise: &Noise,
    object: Option<&dyn Projection>,
    threads: Option<usize>,
    control: &Control,
) -> Result<Vec<Result<RobustQuality>>> {
    let s = noise.samples;
    let total = nominal.len() * s;
    let run = || -> Result<Vec<Result<(f64, bool)>>> {
        control.begin(total as u64);
        crate::alloc::par_map("robust_quality samples", total, |j| {
            control.step()?;
            Ok(sample(
                &nominal[j / s],
                criterion,
                opts,
                noise,
                object,
                j % s,
            ))
        })
    };
    let samples = rows::on_threads(threads, run)?;
    Ok(samples
        .chunks(s)
        .map(|c| {
            let values = c.iter().cloned().collect::<Result<Vec<_>>>()?;
            Ok(statistics(&values))
        })
        .collect())
}

impl SpatialGrasp {
    /// Robust quality of the grasp (module [`crate::load::robust_quality`]): the statistics of
    /// `d(0, W)` (ZQ eqs. 36–37) over `noise.samples` perturbed copies in the grasp's own torque
    /// frame, optionally re-projected onto `object`. `threads = None` uses all cores.
    pub fn robust_quality(
        &self,
        criterion: Criterion,
        opts: &DistanceOptions,
        noise: &Noise,
        object: Option<&dyn Projection>,
        threads: Option<usize>,
        control: &Control,
    ) -> Result<RobustQuality> {
        if let Some(t) = threads {
            crate::distance::batch::check_threads(t)?;
        }
        check_run(noise, opts, 1, self.contacts().len())?;
        let nominal = [Built::Spatial(self.clone())];
        let mut r = run_all(&nominal, criterion, opts, noise, object, threads, control)?;
        r.remove(0)
    }

    /// Sample `k` of [`SpatialGrasp::robust_quality`]: the perturbed grasp whose distance is
    /// its `values[k]` (module docs; to inspect or re-solve one sample).
    pub fn robust_sample(
        &self,
        noise: &Noise,
        object: Option<&dyn Projection>,
        k: usize,
    ) -> Result<SpatialGrasp> {
        noise.validate()?;
        perturb_spatial(self, noise, object, k)
    }
}

impl PlanarGrasp {
    /// Robust quality of a planar grasp (as [`SpatialGrasp::robust_quality`], 2-D draws, no
    /// object).
    pub fn robust_quality(
        &self,
        criterion: Criterion,
        opts: &DistanceOptions,
        noise: &Noise,
        threads: Option<usize>,
        control: &Control,
    ) -> Result<RobustQuality> {
        if let Some(t) = threads {
            crate::distance::batch::check_threads(t)?;
        }
        check_run(noise, opts, 1, self.contacts().len())?;
        let nominal = [Built::Planar(self.clone())];
        let mut r = run_all(&nominal, criterion, opts, noise, None, threads, control)?;
        r.remove(0)
    }

    /// Sample `k` of [`PlanarGrasp::robust_quality`] (as [`SpatialGrasp::robust_sample`]).
    pub fn robust_sample(&self, noise: &Noise, k: usize) -> Result<PlanarGrasp> {
        noise.validate()?;
        perturb_planar(self, noise, k)
    }
}

/// Robust quality of every grasp of a batch ([`BatchSpec`]: arrays, contact kind, `μ`, `μ_s`,
/// frame, criterion, options). Every grasp uses the same streams `fork(seed, k)` (common random
/// numbers), so entry `g` equals the single call on grasp `g`. The object applies to spatial
/// batches only.
pub fn robust_quality_batch(
    spec: &BatchSpec<'_>,
    noise: &Noise,
    object: Option<&dyn Projection>,
    threads: Option<usize>,
) -> Result<Vec<RobustQuality>> {
    robust_quality_batch_with(spec, noise, object, threads, &Control::default())
}

/// [`robust_quality_batch`], checking `control` between samples (one progress step each); the
/// first bad grasp is the error ([`robust_quality_batch_rows`] with [`OnError::Raise`]).
pub fn robust_quality_batch_with(
    spec: &BatchSpec<'_>,
    noise: &Noise,
    object: Option<&dyn Projection>,
    threads: Option<usize>,
    control: &Control,
) -> Result<Vec<RobustQuality>> {
    robust_quality_batch_rows(spec, noise, object, threads, control, OnError::Raise)?
        .into_all("robust_quality_batch results")
}

/// [`robust_quality_batch_with`], with a bad grasp (its arrays, or a sample that cannot be
/// drawn from it) either the batch's error ([`OnError::Raise`]: the first by index) or left out
/// and listed by index with its error ([`OnError::Skip`]).
pub fn robust_quality_batch_rows(
    spec: &BatchSpec<'_>,
    noise: &Noise,
    object: Option<&dyn Projection>,
    threads: Option<usize>,
    control: &Control,
    on_error: OnError,
) -> Result<Rows<RobustQuality>> {
    check_run(noise, &spec.options, spec.grasps, spec.contacts)?;
    let build = batch_builder(spec, threads)?;
    let mut nominal = Vec::new();
    let mut which = Vec::new();
    let mut errors = Vec::new();
    for g in 0..spec.grasps {
        match build(g) {
            Ok(grasp) => {
                nominal.push(grasp);
                which.push(g);
            }
            Err(e) if on_error == OnError::Raise => return Err(e),
            Err(e) => errors.push((g, e)),
        }
    }
    let stats = run_all(
        &nominal,
        spec.criterion,
        &spec.options,
        noise,
        object,
        threads,
        control,
    )?;
    let mut values: Vec<Option<RobustQuality>> =
        crate::alloc::with_capacity("robust_quality_batch results", spec.grasps)?;
    values.resize(spec.grasps, None);
    for (g, r) in which.into_iter().zip(stats) {
        match r {
            Ok(q) => values[g] = Some(q),
            Err(e) if on_error == OnError::Raise => return Err(e.in_grasp(g)),
            Err(e) => errors.push((g, e.in_grasp(g))),
        }
    }
    errors.sort_by_key(|(g, _)| *g);
    Ok(Rows { values, errors })
}
