//! Grasp search on a triangle mesh: contact points moved along the surface. Each step moves
//! every contact against the tangential part of `∂d/∂r_j` (Danskin + the closed-form support
//! gradients, see [`sensitivity`](super::sensitivity)) and projects it back onto the mesh
//! (closest point), with Armijo backtracking; multi-start from seeded area-weighted samples
//! ([`super::multi_start`]).
use super::criterion::evaluate;
use super::multi_start::{SearchOptions, SearchResult, Trial, best_trial, run_starts};
use crate::mesh::{ContactFrame, Mesh, SeededRng, SurfacePoint};
use crate::wrench::ContactModel;
use crate::{GraspqError, Result};
use nalgebra::{Point3, Vector3};

fn frames_of(points: &[SurfacePoint]) -> Vec<ContactFrame> {
    points
        .iter()
        .map(|p| {
            let (o, t) = crate::mesh::tangent_basis(&p.normal);
            ContactFrame {
                r: p.point,
                n: p.normal,
                o,
                t,
            }
        })
        .collect()
}

fn value_and_tangent_gradient(
    points: &[SurfacePoint],
    models: &[ContactModel],
    opts: &SearchOptions,
    h: f64,
) -> Option<(f64, Vec<Vector3<f64>>)> {
    let frames = frames_of(points);
    let ev = evaluate(&frames, models, &opts.criterion, &opts.distance).ok()?;
    let value = ev.value;
    let grads = match ev.sensitivities {
        Some(s) => frames
            .iter()
            .zip(&s)
            .map(|(f, s)| s.r - f.n * f.n.dot(&s.r))
            .collect(),
        None => {
            let mut g = Vec::with_capacity(frames.len());
            for j in 0..frames.len() {
                let mut gj = Vector3::zeros();
                for dir in [frames[j].o, frames[j].t] {
                    let mut fp = frames.clone();
                    let mut fm = frames.clone();
                    fp[j].r += dir * h;
                    fm[j].r -= dir * h;
                    let vp = evaluate(&fp, models, &opts.criterion, &opts.distance)
                        .ok()?
                        .value;
                    let vm = evaluate(&fm, models, &opts.criterion, &opts.distance)
                        .ok()?
                        .value;
                    gj += dir * ((vp - vm) / (2.0 * h));
                }
                g.push(gj);
            }
            g
        }
    };
    Some((value, grads))
}

fn flat(points: &[SurfacePoint]) -> Vec<f64> {
    points
        .iter()
        .flat_map(|p| [p.point.x, p.point.y, p.point.z])
        .collect()
}

fn local_search(
    mesh: &Mesh,
    models: &[ContactModel],
    start: Vec<SurfacePoint>,
    opts: &SearchOptions,
) -> Trial {
    let (lo, hi) = mesh.bounds();
    let diag = (hi - lo).norm();
    let h = 1e-6 * diag;
    let start_flat = flat(&start);
    let mut evaluations = 1;
    let Some((mut value, mut grad)) = value_and_tangent_gradient(&start, models, opts, h) else {
        return Trial {
            start: start_flat.clone(),
            start_value: f64::INFINITY,
            params: start_flat,
            value: f64::INFINITY,
            evaluations,
            screened: 0,
            local_looks: 0,
            iterations: 0,
        };
    };
    let start_value = value;
    let mut pts = start;
    let gmax = |g: &[Vector3<f64>]| g.iter().map(|v| v.norm()).fold(1e-300, f64::max);
    let mut step = 0.02 * diag / gmax(&grad);
    let mut iterations = 0;
    while iterations < opts.max_iter && step * gmax(&grad) > 1e-9 * diag {
        let trial: Vec<SurfacePoint> = pts
            .iter()
            .zip(&grad)
            .map(|(p, g)| mesh.settle(mesh.project_unchecked(&(p.point - g * step))))
            .collect();
        let decrease: f64 = pts
            .iter()
            .zip(&trial)
            .zip(&grad)
            .map(|((p, q), g)| -g.dot(&(q.point - p.point)))
            .sum();
        evaluations += 1;
        match value_and_tangent_gradient(&trial, models, opts, h) {
            Some((v, g)) if v <= value - 1e-4 * decrease.max(0.0) && v < value => {
                pts = trial;
                value = v;
                grad = g;
                step *= 1.5;
                iterations += 1;
            }
            _ => step *= 0.3,
        }
    }
    Trial {
        start: start_flat,
        start_value,
        params: flat(&pts),
        value,
        evaluations,
        screened: 0,
        local_looks: 0,
        iterations,
    }
}

/// The start of trial `s` of a search with seed `seed`: `models.len()` area-weighted samples of
/// the mesh from the seed `SeededRng::fork(seed, s)` draws, settled onto their triangles.
fn sampled_start(mesh: &Mesh, contacts: usize, seed: u64, s: usize) -> Vec<SurfacePoint> {
    let seed = SeededRng::fork(seed, s as u64).next_u64();
    mesh.sample_iter(seed)
        .take(contacts)
        .map(|p| mesh.settle(p))
        .collect()
}

/// Maximises the grasp quality over contact positions on `mesh` (minimises `d`, or maximises
/// `Q`) for contacts of the given `models`, from `opts.starts` starts in parallel. Start `s` is
/// `models.len()` seeded area-weighted samples ([`SearchOptions::seed`] and `s` fix them),
/// except that `initial` points, when given, replace start 0 (projected onto the surface).
/// Trial parameters are the contact points, flattened `(x, y, z)` per contact. Errors: no
/// models, `initial` of the wrong length, counts beyond [`SearchOptions::validate`] and
/// [`crate::limits::check_contacts`], bad models, `Interrupted`.
pub fn optimize_on_mesh(
    mesh: &Mesh,
    models: &[ContactModel],
    initial: Option<&[Point3<f64>]>,
    opts: &SearchOptions,
) -> Result<SearchResult> {
    if models.is_empty() {
        return Err(GraspqError::Empty {
            item: "contacts".into(),
            min: 1,
        });
    }
    if let Some(initial) = initial
        && initial.len() != models.len()
    {
        return Err(GraspqError::Shape {
            item: "initial".into(),
            expected: format!("({}, 3)", models.len()),
            got: format!("({}, 3)", initial.len()),
        });
    }
    opts.validate()?;
    crate::limits::check_contacts(models.len())?;
    for (i, m) in models.iter().enumerate() {
        m.validate(i)?;
    }
    let first = match initial {
        Some(points) => Some(
            mesh.project_many(points)?
                .into_iter()
                .map(|p| mesh.settle(p))
                .collect::<Vec<_>>(),
        ),
        None => None,
    };
    let starts: Vec<usize> = (0..opts.starts).collect();
    let history = run_starts(&starts, &opts.control, |&s| {
        let start = match (&first, s) {
            (Some(first), 0) => first.clone(),
            _ => sampled_start(mesh, models.len(), opts.seed, s),
        };
        local_search(mesh, models, start, opts)
    })?;
    let points_of = |t: &Trial| -> Vec<SurfacePoint> {
        t.params
            .chunks_exact(3)
            .map(|c| mesh.project_unchecked(&Point3::new(c[0], c[1], c[2])))
            .collect()
    };
    let best = best_trial(&history, opts, |t, audit| {
        evaluate(&frames_of(&points_of(t)), models, &opts.criterion, audit)
            .map_or(f64::INFINITY, |e| e.value)
    });
    let pts = points_of(&history[best]);
    Ok(SearchResult {
        best,
        frames: frames_of(&pts),
        history,
    })
}
