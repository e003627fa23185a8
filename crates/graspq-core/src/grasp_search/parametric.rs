//! Grasp search over surface parameters within bounds (ZQ Example 2): multi-start projected
//! gradient descent, the gradient by the chain rule `∂d/∂θ = Σ ∂d/∂(r,n,o,t) · ∂(r,n,o,t)/∂θ`
//! through the closed-form support-function gradients and the surface parametrisation.
use super::criterion::{SearchCriterion, evaluate, evaluate_near, exceeds};
use super::optimizer::{LocalMin, minimize_box_screened};
use crate::control::Control;
use crate::limits;
use crate::mesh::{ContactFrame, Primitive, SeededRng, Surface};
use crate::wrench::{ContactModel, DistanceOptions};
use crate::{GraspqError, Result};
use nalgebra::Vector6;
use rayon::prelude::*;

/// One contact of a parametric search: the surface it lies on, its model, and its parameter
/// bounds (`lo == hi` fixes a parameter).
#[derive(Debug, Clone, PartialEq)]
pub struct ParamContact {
    /// The surface.
    pub surface: Primitive,
    /// Contact model.
    pub model: ContactModel,
    /// Bounds per surface parameter.
    pub bounds: Vec<(f64, f64)>,
}

/// Search settings.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOptions {
    /// What to optimise.
    pub criterion: SearchCriterion,
    /// Number of starts: the first is the given initial point, the others uniform in the box.
    pub starts: usize,
    /// Seed of the random starts.
    pub seed: u64,
    /// Accepted steps per start.
    pub max_iter: usize,
    /// Screening: `screen · starts` seeded uniform candidates are evaluated (value only) and
    /// the best `starts − 1` become the random starts (0 = plain uniform starts).
    pub screen: usize,
    /// Options of the distance maximiser.
    pub distance: DistanceOptions,
    /// Let the local look near the last worst direction reject line-search points and give
    /// gradient samples, so that only the other points get a certified evaluation
    /// ([`super::optimizer`]; default). `false` certifies every point, e.g. as a baseline (a
    /// `W_c^M` hammer trial then takes about 2.8× as long).
    pub local_look: bool,
    /// Cancellation and progress: checked before each screening candidate and each start
    /// (one progress step per start); a cancelled search returns `Interrupted`.
    pub control: Control,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            criterion: SearchCriterion::w1(),
            starts: 8,
            seed: 0,
            max_iter: 40,
            screen: 16,
            distance: search_distance_options(),
            local_look: true,
            control: Control::default(),
        }
    }
}

impl SearchOptions {
    /// Checks the counts a caller chose: `1 ≤ starts ≤ MAX_SEARCH_STARTS`,
    /// `max_iter ≤ MAX_SEARCH_ITER`, `screen · (starts − 1) ≤ MAX_SCREEN_CANDIDATES`
    /// ([`crate::limits`]).
    pub fn validate(&self) -> Result<()> {
        if self.starts == 0 {
            return Err(GraspqError::OutOfRange {
                item: "starts".into(),
                index: 0,
                requirement: ">= 1".into(),
                value: 0.0,
            });
        }
        let starts = self.starts as u128;
        limits::check("starts", starts, limits::MAX_SEARCH_STARTS as u128, || {
            format!("{starts} local searches would be run and kept in the history")
        })?;
        let iter = self.max_iter as u128;
        limits::check("max_iter", iter, limits::MAX_SEARCH_ITER as u128, || {
            format!("each of {starts} starts could take {iter} steps")
        })?;
        let cands = (self.screen as u128).saturating_mul(starts - 1);
        limits::check(
            "screen",
            cands,
            limits::MAX_SCREEN_CANDIDATES as u128,
            || {
                format!(
                    "screen * (starts - 1) = {cands} candidate grasps would be evaluated and kept"
                )
            },
        )
    }
}

/// Distance options used inside searches: a loose certificate (`tol = 1e-3`) and a smaller
/// iteration cap than a one-off evaluation. The value and the worst direction that drive the
/// search are still polished to machine precision (the KKT Newton step of
/// [`crate::wrench::distance`]); the best grasp is re-scored exactly by the caller if needed.
pub fn search_distance_options() -> DistanceOptions {
    DistanceOptions {
        tol: 1e-3,
        max_iter: 150,
        ..DistanceOptions::default()
    }
}

/// One start of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    /// The starting parameters (flattened over contacts).
    pub start: Vec<f64>,
    /// Value at the start (`d`, or `−Q`).
    pub start_value: f64,
    /// The local optimum's parameters.
    pub params: Vec<f64>,
    /// Value there (`d`, or `−Q`; lower is better).
    pub value: f64,
    /// Objective evaluations (certified distances, see [`search_distance_options`]).
    pub evaluations: usize,
    /// Line-search points rejected without an evaluation, by a value attained near the worst
    /// direction of the point the line search started from ([`crate::wrench::distance_exceeds`]).
    pub screened: usize,
    /// Gradient samples taken from a local look near that worst direction instead of an
    /// evaluation ([`crate::wrench::local_worst_direction`]).
    pub local_looks: usize,
    /// Accepted steps.
    pub iterations: usize,
}

/// The result of a search: the best trial, its contact frames, and every trial.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchResult {
    /// Index of the best trial in `history`.
    pub best: usize,
    /// Contact frames of the best grasp.
    pub frames: Vec<ContactFrame>,
    /// Every trial, in start order.
    pub history: Vec<Trial>,
}

impl SearchResult {
    /// The best trial.
    pub fn best_trial(&self) -> &Trial {
        &self.history[self.best]
    }
}

fn frames_of(contacts: &[ParamContact], x: &[f64]) -> Result<Vec<ContactFrame>> {
    let mut off = 0;
    contacts
        .iter()
        .map(|c| {
            let k = c.surface.param_count();
            let f = c.surface.contact(&x[off..off + k]);
            off += k;
            f
        })
        .collect()
}

/// The value, its gradient in the parameters (chain rule through the surfaces' frame
/// derivatives), and the worst direction for the line-search screen; with `near`, from a
/// local look near that worst direction of a nearby grasp instead of the certified distance
/// ([`evaluate_near`]; `None` for `Q`).
fn value_and_gradient(
    contacts: &[ParamContact],
    models: &[ContactModel],
    x: &[f64],
    opts: &SearchOptions,
    near: Option<&Vector6<f64>>,
) -> Option<(f64, Vec<f64>, Option<Vector6<f64>>)> {
    let mut frames = Vec::with_capacity(contacts.len());
    let mut grads = Vec::with_capacity(contacts.len());
    let mut off = 0;
    for c in contacts {
        let k = c.surface.param_count();
        let (f, g) = c.surface.contact_gradient(&x[off..off + k]).ok()?;
        frames.push(f);
        grads.push(g);
        off += k;
    }
    let ev = match near {
        Some(u) => evaluate_near(&frames, models, &opts.criterion, &opts.distance, u)?,
        None => evaluate(&frames, models, &opts.criterion, &opts.distance).ok()?,
    };
    let grad = match ev.sensitivities {
        Some(sens) => {
            let mut g = Vec::with_capacity(x.len());
            for (s, fg) in sens.iter().zip(&grads) {
                for k in 0..fg.dr.len() {
                    g.push(
                        s.r.dot(&fg.dr[k])
                            + s.n.dot(&fg.dn[k])
                            + s.o.dot(&fg.d_o[k])
                            + s.t.dot(&fg.dt[k]),
                    );
                }
            }
            g
        }
        None => {
            // Central differences (stiffness Q), 1e-6 of each parameter's range.
            let mut g = vec![0.0; x.len()];
            let mut off = 0;
            for c in contacts {
                for (k, (lo, hi)) in c.bounds.iter().enumerate() {
                    let h = 1e-6 * (hi - lo).abs().max(1e-6);
                    let i = off + k;
                    if hi > lo {
                        let mut xp = x.to_vec();
                        let mut xm = x.to_vec();
                        xp[i] += h;
                        xm[i] -= h;
                        let fp = evaluate(
                            &frames_of(contacts, &xp).ok()?,
                            models,
                            &opts.criterion,
                            &opts.distance,
                        )
                        .ok()?
                        .value;
                        let fm = evaluate(
                            &frames_of(contacts, &xm).ok()?,
                            models,
                            &opts.criterion,
                            &opts.distance,
                        )
                        .ok()?
                        .value;
                        g[i] = (fp - fm) / (2.0 * h);
                    }
                }
                off += c.bounds.len();
            }
            g
        }
    };
    Some((ev.value, grad, ev.worst_direction))
}

/// The index of the best trial: the lowest value, except that trials whose values lie within
/// the search's certificate width of the lowest are told apart by their distances certified
/// to the default width (`certified(trial, options)`). A search value is a local optimum of
/// `q` within `tol` of the truth (`tol = 1e-3`, [`search_distance_options`]), so near-tied trial
/// ends — several trials converging on the same corner of the hammer's box, 1e-4 apart — could
/// otherwise be ranked by the noise of the loose certificate (a hammer search picked an end
/// 2.5e-4 worse than it looked, and short of the grid optimum another trial had reached).
/// Trial values are left as they were evaluated.
pub(crate) fn best_trial(
    history: &[Trial],
    opts: &SearchOptions,
    certified: impl Fn(&Trial, &DistanceOptions) -> f64 + Sync,
) -> usize {
    let lowest = (0..history.len())
        .min_by(|&a, &b| history[a].value.total_cmp(&history[b].value))
        .unwrap_or(0);
    let SearchCriterion::Distance { .. } = opts.criterion else {
        return lowest; // `Q` is evaluated exactly
    };
    let v = history[lowest].value;
    let width = 2.0 * opts.distance.tol * v.abs();
    let audit = DistanceOptions {
        tol: DistanceOptions::default().tol,
        ..opts.distance
    };
    let near: Vec<usize> = (0..history.len())
        .filter(|&k| history[k].value <= v + width)
        .collect();
    if near.len() < 2 {
        return lowest;
    }
    let exact: Vec<f64> = near
        .par_iter()
        .map(|&k| certified(&history[k], &audit))
        .collect();
    (0..near.len())
        .min_by(|&a, &b| exact[a].total_cmp(&exact[b]).then(near[a].cmp(&near[b])))
        .map_or(lowest, |i| near[i])
}

/// Maximises the grasp quality over the contacts' surface parameters (minimises `d`, or
/// maximises `Q`) from `initial` (flattened parameters) and `opts.starts − 1` seeded random
/// starts, in parallel. Errors: bounds of the wrong length, non-finite or inverted bounds, an
/// initial point of the wrong length, counts beyond [`SearchOptions::validate`], `Interrupted`
/// when `opts.control` is cancelled (checked between starts).
pub fn optimize_parametric(
    contacts: &[ParamContact],
    initial: &[f64],
    opts: &SearchOptions,
) -> Result<SearchResult> {
    if contacts.is_empty() {
        return Err(GraspqError::Empty {
            item: "contacts".into(),
            min: 1,
        });
    }
    opts.validate()?;
    crate::limits::check_contacts(contacts.len())?;
    let mut lo = Vec::new();
    let mut hi = Vec::new();
    for (j, c) in contacts.iter().enumerate() {
        if c.bounds.len() != c.surface.param_count() {
            return Err(GraspqError::Shape {
                item: format!("bounds[{j}]"),
                expected: format!("({}, 2)", c.surface.param_count()),
                got: format!("({}, 2)", c.bounds.len()),
            });
        }
        for (k, &(a, b)) in c.bounds.iter().enumerate() {
            let idx = 2 * (lo.len());
            for (o, v) in [a, b].into_iter().enumerate() {
                if !v.is_finite() {
                    return Err(GraspqError::NonFinite {
                        item: "bounds".into(),
                        index: idx + o,
                        value: v,
                    });
                }
            }
            if b < a {
                return Err(GraspqError::OutOfRange {
                    item: "bounds".into(),
                    index: idx + 1,
                    requirement: format!(">= the lower bound {a} (contact {j}, parameter {k})"),
                    value: b,
                });
            }
            lo.push(a);
            hi.push(b);
        }
    }
    if initial.len() != lo.len() {
        return Err(GraspqError::Shape {
            item: "initial".into(),
            expected: format!("({},)", lo.len()),
            got: format!("({},)", initial.len()),
        });
    }
    for (i, v) in initial.iter().enumerate() {
        if !v.is_finite() {
            return Err(GraspqError::NonFinite {
                item: "initial".into(),
                index: i,
                value: *v,
            });
        }
    }
    let models: Vec<ContactModel> = contacts.iter().map(|c| c.model).collect();
    for (i, m) in models.iter().enumerate() {
        m.validate(i)?;
    }
    let uniform = |k: usize| -> Vec<f64> {
        let mut rng = SeededRng::fork(opts.seed, k as u64);
        (0..lo.len())
            .map(|i| rng.uniform_in(lo[i], hi[i]))
            .collect()
    };
    let mut starts = vec![initial.to_vec()];
    if opts.screen == 0 {
        starts.extend((1..opts.starts).map(uniform));
    } else {
        let value = |x: &Vec<f64>| {
            frames_of(contacts, x)
                .and_then(|fr| evaluate(&fr, &models, &opts.criterion, &opts.distance))
                .map_or(f64::INFINITY, |v| v.value)
        };
        let mut cands: Vec<(f64, Vec<f64>)> = (1..=opts.screen * (opts.starts - 1))
            .into_par_iter()
            .map(|k| {
                opts.control.check()?;
                let x = uniform(k);
                Ok((value(&x), x))
            })
            .collect::<Result<_>>()?;
        cands.sort_by(|a, b| a.0.total_cmp(&b.0));
        starts.extend(cands.into_iter().take(opts.starts - 1).map(|c| c.1));
    }
    let f = |x: &[f64]| value_and_gradient(contacts, &models, x, opts, None);
    let look = |x: &[f64], u: &Option<Vector6<f64>>| {
        let u = u.as_ref().filter(|_| opts.local_look)?;
        value_and_gradient(contacts, &models, x, opts, Some(u)).map(|(_, g, _)| g)
    };
    let screen = |x: &[f64], u: &Option<Vector6<f64>>, threshold: f64| {
        opts.local_look
            && u.as_ref().is_some_and(|u| {
                frames_of(contacts, x).is_ok_and(|fr| {
                    exceeds(&fr, &models, &opts.criterion, &opts.distance, u, threshold)
                })
            })
    };
    opts.control.begin(starts.len() as u64);
    let history: Vec<Trial> = starts
        .par_iter()
        .with_max_len(1) // trials differ widely in cost: one per task
        .map(|x0| {
            opts.control.check()?;
            let x0c: Vec<f64> = (0..x0.len()).map(|i| x0[i].clamp(lo[i], hi[i])).collect();
            let LocalMin {
                x,
                value,
                start_value,
                evaluations,
                screened,
                local_looks,
                iterations,
            } = minimize_box_screened(f, screen, look, &x0c, &lo, &hi, opts.max_iter);
            opts.control.step()?;
            Ok(Trial {
                start: x0.clone(),
                start_value,
                params: x,
                value,
                evaluations,
                screened,
                local_looks,
                iterations,
            })
        })
        .collect::<Result<_>>()?;
    let best = best_trial(&history, opts, |t, audit| {
        frames_of(contacts, &t.params)
            .and_then(|fr| evaluate(&fr, &models, &opts.criterion, audit))
            .map_or(f64::INFINITY, |e| e.value)
    });
    let frames = frames_of(contacts, &history[best].params)?;
    Ok(SearchResult {
        best,
        frames,
        history,
    })
}
