//! Grasp search over surface parameters within bounds (ZQ Example 2): multi-start projected
//! gradient descent, the gradient by the chain rule `∂d/∂θ = Σ ∂d/∂(r,n,o,t) · ∂(r,n,o,t)/∂θ`
//! through the closed-form support-function gradients and the surface parametrisation.
use super::criterion::{evaluate, evaluate_near, exceeds};
use super::multi_start::{SearchOptions, SearchResult, Trial, best_trial, run_starts};
use super::optimizer::{LocalMin, minimize_box_screened};
use crate::mesh::{ContactFrame, Primitive, SeededRng, Surface};
use crate::par::prelude::*;
use crate::wrench::ContactModel;
use crate::{GraspqError, Result};
use nalgebra::Vector6;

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

impl ParamContact {
    /// The contacts of a search on `surfaces` (one per contact) with the given `models`, and
    /// bounds given as one flat list over every contact's parameters in order — the `(P, 2)`
    /// array of the Python API, `P` the total parameter count — or `None` for each surface's
    /// natural bounds ([`Surface::param_bounds`]). Errors: `models` or `bounds` of the wrong
    /// length (`Shape`, naming `contact_types` and `bounds`). The bounds themselves are checked
    /// by the search ([`optimize_parametric`]).
    pub fn from_flat_bounds(
        surfaces: &[Primitive],
        models: &[ContactModel],
        bounds: Option<&[(f64, f64)]>,
    ) -> Result<Vec<ParamContact>> {
        if models.len() != surfaces.len() {
            return Err(GraspqError::Shape {
                item: "contact_types".into(),
                expected: format!("({},) like object", surfaces.len()),
                got: format!("({},)", models.len()),
            });
        }
        let total: usize = surfaces.iter().map(|p| p.param_count()).sum();
        if let Some(b) = bounds
            && b.len() != total
        {
            return Err(GraspqError::Shape {
                item: "bounds".into(),
                expected: format!("({total}, 2)"),
                got: format!("({}, 2)", b.len()),
            });
        }
        let mut off = 0;
        Ok(surfaces
            .iter()
            .zip(models)
            .map(|(surface, model)| {
                let k = surface.param_count();
                let bounds = match bounds {
                    Some(b) => b[off..off + k].to_vec(),
                    None => surface.param_bounds(),
                };
                off += k;
                ParamContact {
                    surface: surface.clone(),
                    model: *model,
                    bounds,
                }
            })
            .collect())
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

/// Maximises the grasp quality over the contacts' surface parameters (minimises `d`, or
/// maximises `Q`) from `initial` (flattened parameters; `None`: the centre of the parameter
/// box) and `opts.starts − 1` seeded random starts ([`SearchOptions::screen`]), in parallel.
/// Errors: bounds of the wrong length, non-finite or inverted bounds, an initial point of the
/// wrong length, counts beyond [`SearchOptions::validate`], `Interrupted` when `opts.control`
/// is cancelled (checked between starts).
pub fn optimize_parametric(
    contacts: &[ParamContact],
    initial: Option<&[f64]>,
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
    let centre: Vec<f64> = lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect();
    let initial = initial.unwrap_or(&centre);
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
    let history = run_starts(&starts, &opts.control, |x0: &Vec<f64>| {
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
        Trial {
            start: x0.clone(),
            start_value,
            params: x,
            value,
            evaluations,
            screened,
            local_looks,
            iterations,
        }
    })?;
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
