//! Box-constrained local minimisation of a nonsmooth objective, in coordinates scaled to the unit
//! box so that lengths and angles are commensurate.
//!
//! The distances are max–min functions: smooth almost everywhere, with kinks where the worst
//! direction or the touching contacts change, and force-closure optima that often sit at the
//! bottom of a narrow V-shaped ridge. Two methods share the work:
//!
//! * **BFGS with the weak Wolfe line search** (Lewis & Overton 2013, "Nonsmooth optimization via
//!   quasi-Newton methods"): on such functions the inverse-Hessian approximation becomes
//!   ill-conditioned along the ridge and so walks down it, where a gradient step zig-zags.
//!   Coordinates at a bound with the gradient pushing outward are held (a projected active set:
//!   their rows and columns of the approximation are cleared), and a step is cut where it meets
//!   the box.
//! * **Gradient sampling** (Burke, Lewis & Overton 2005) where both the quasi-Newton and the
//!   steepest-descent line search fail: along the negative minimum-norm convex combination of
//!   gradients sampled in an `ε`-ball. `ε` starts no larger than a few of the last steps (the
//!   kink is nearer than that) and halves at each failure; the search stops when it is below
//!   the resolution [`EPS_MIN`]. BFGS resumes after each sampling step with the approximation
//!   it had.
//!
//! On the ZQ hammer (64 seeded starts, no screening) this reaches the best known `W_c^1` and
//! `W_c^M` optima from 10 and 18 starts with 165 evaluations per start; the projected gradient
//! method with Barzilai–Borwein steps it replaced reached them from none, with 266.
use crate::mesh::SeededRng;

/// Radius of the first gradient-sampling ball (unit-box coordinates).
const EPS_START: f64 = 0.05;

/// The search stops when gradient sampling fails at this radius: 1e-4 of every parameter's
/// range (8 µm and 3e-4 rad on the ZQ hammer's handle). Searching to 1e-7 changed neither the
/// best hammer value (to 5 digits) nor how many of 64 starts reach it, for 2.5× the
/// evaluations.
const EPS_MIN: f64 = 1e-4;

/// Sufficient decrease and curvature constants of the weak Wolfe conditions.
const WOLFE_C1: f64 = 1e-4;
const WOLFE_C2: f64 = 0.9;

/// Evaluations per line search: at most 8 halvings without a decrease, and a decrease that
/// never meets the curvature condition is taken as it is after 10.
const LINE_SEARCH_EVALS: usize = 10;

/// A local minimum found from one start.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalMin {
    /// The minimiser.
    pub x: Vec<f64>,
    /// Objective value there.
    pub value: f64,
    /// Objective value at the (clamped) start.
    pub start_value: f64,
    /// Objective evaluations used.
    pub evaluations: usize,
    /// Accepted steps.
    pub iterations: usize,
}

fn norm_inf(v: &[f64]) -> f64 {
    v.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A point of the search (unit-box coordinates) with its value and gradient.
#[derive(Clone)]
struct Point {
    s: Vec<f64>,
    f: f64,
    g: Vec<f64>,
}

/// The weak Wolfe line search of Lewis & Overton (2013, §4.2) along `d` from `p`, with the step
/// cut at `t_max` (where `d` meets the box): bisection and doubling on the bracket of steps that
/// satisfy the sufficient-decrease but not yet the curvature condition. Returns the point
/// reached, or `None` when no step gave a sufficient decrease.
fn weak_wolfe<E>(eval: &E, p: &Point, d: &[f64], t_max: f64, evals: &mut usize) -> Option<Point>
where
    E: Fn(&[f64]) -> Option<(f64, Vec<f64>)>,
{
    let slope = dot(&p.g, d);
    let (mut alpha, mut beta) = (0.0, f64::INFINITY);
    let mut t = t_max.min(1.0);
    let mut best: Option<Point> = None;
    for k in 0..LINE_SEARCH_EVALS {
        let s: Vec<f64> =
            p.s.iter()
                .zip(d)
                .map(|(x, dx)| (x + t * dx).clamp(0.0, 1.0))
                .collect();
        *evals += 1;
        match eval(&s) {
            Some((f, g)) if f <= p.f + WOLFE_C1 * t * slope => {
                let q = Point { s, f, g };
                let curved = dot(&q.g, d) >= WOLFE_C2 * slope;
                best = Some(q);
                if curved || t >= t_max {
                    return best;
                }
                alpha = t;
            }
            _ => beta = t,
        }
        // no decrease down to 1/128 of the step: a kink here, for gradient sampling
        if best.is_none() && k + 1 >= 8 {
            break;
        }
        t = if beta.is_finite() {
            0.5 * (alpha + beta)
        } else {
            (2.0 * alpha).min(t_max)
        };
    }
    best
}

/// The coordinates free to move at `p`: not fixed by `lo == hi`, and not at a bound with the
/// gradient pushing outward.
fn free_set(p: &Point, fixed: &[bool]) -> Vec<bool> {
    (0..p.s.len())
        .map(|i| {
            let held = (p.s[i] <= 0.0 && p.g[i] > 0.0) || (p.s[i] >= 1.0 && p.g[i] < 0.0);
            !fixed[i] && !held
        })
        .collect()
}

/// Minimises `f` (returning value and gradient, or `None` where it is undefined) over the box
/// `lo ≤ x ≤ hi` from `x0` (clamped into the box), with at most `max_iter` accepted steps
/// (module docs). Coordinates with `lo == hi` stay fixed. Deterministic.
pub fn minimize_box<F>(f: F, x0: &[f64], lo: &[f64], hi: &[f64], max_iter: usize) -> LocalMin
where
    F: Fn(&[f64]) -> Option<(f64, Vec<f64>)>,
{
    let n = x0.len();
    let scale: Vec<f64> = (0..n).map(|i| hi[i] - lo[i]).collect();
    let fixed: Vec<bool> = scale.iter().map(|&d| d <= 0.0).collect();
    let to_x = |s: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| {
                if fixed[i] {
                    lo[i]
                } else {
                    lo[i] + s[i] * scale[i]
                }
            })
            .collect()
    };
    let eval = |s: &[f64]| -> Option<(f64, Vec<f64>)> {
        let (v, g) = f(&to_x(s))?;
        if !v.is_finite() {
            return None;
        }
        let gs = (0..n)
            .map(|i| {
                if !fixed[i] && g[i].is_finite() {
                    g[i] * scale[i]
                } else {
                    0.0
                }
            })
            .collect();
        Some((v, gs))
    };
    let s0: Vec<f64> = (0..n)
        .map(|i| {
            if fixed[i] {
                0.0
            } else {
                ((x0[i] - lo[i]) / scale[i]).clamp(0.0, 1.0)
            }
        })
        .collect();
    let mut evaluations = 1;
    let Some((f0, g0)) = eval(&s0) else {
        return LocalMin {
            x: to_x(&s0),
            value: f64::INFINITY,
            start_value: f64::INFINITY,
            evaluations,
            iterations: 0,
        };
    };
    let mut p = Point {
        s: s0,
        f: f0,
        g: g0,
    };
    let n_free = fixed.iter().filter(|&&x| !x).count();
    let mut iterations = 0;
    let mut eps = EPS_START;
    let mut rng = SeededRng::new(0x6A5);
    // Inverse-Hessian approximation on the free coordinates; `None`: steepest descent (first
    // step 0.05 of the box in the steepest coordinate). `kept`: the approximation set aside
    // when its step fails, resumed after a gradient-sampling step gets past the kink (a
    // steepest-descent step that does instead starts a new one).
    let mut h: Option<Vec<f64>> = None;
    let mut kept: Option<Vec<f64>> = None;
    let mut free = free_set(&p, &fixed);
    // steepest descent failed at the current point
    let mut stuck = false;
    let mut last_step = f64::INFINITY;
    while iterations < max_iter {
        let now = free_set(&p, &fixed);
        if now != free {
            h = h.map(|h| restrict(h, &free, &now));
            kept = kept.map(|h| restrict(h, &free, &now));
            free = now;
        }
        let gf: Vec<f64> = (0..n).map(|i| if free[i] { p.g[i] } else { 0.0 }).collect();
        let steepest = |gf: &[f64]| -> Vec<f64> {
            let step = EPS_START / norm_inf(gf).max(1e-300);
            gf.iter().map(|g| -step * g).collect()
        };
        let mut d: Vec<f64> = match &h {
            Some(h) => (0..n).map(|i| -dot(&h[i * n..(i + 1) * n], &gf)).collect(),
            None => steepest(&gf),
        };
        // A free coordinate at a bound moves only inward.
        for (di, &si) in d.iter_mut().zip(&p.s) {
            if (si <= 0.0 && *di < 0.0) || (si >= 1.0 && *di > 0.0) {
                *di = 0.0;
            }
        }
        let descent = dot(&d, &gf) < 0.0 && d.iter().all(|x| x.is_finite());
        if !descent {
            h = None;
            d = steepest(&gf);
        }
        // where the direction meets the box
        let mut t_max = f64::INFINITY;
        for (&di, &si) in d.iter().zip(&p.s) {
            if di > 0.0 {
                t_max = t_max.min((1.0 - si) / di);
            } else if di < 0.0 {
                t_max = t_max.min(-si / di);
            }
        }
        // (a steepest-descent search that failed at this point would fail again)
        let searched = (norm_inf(&gf) > 0.0 && t_max > 0.0 && !(stuck && h.is_none()))
            .then(|| weak_wolfe(&eval, &p, &d, t_max, &mut evaluations))
            .flatten();
        if let Some(q) = searched {
            last_step = (0..n).map(|i| (q.s[i] - p.s[i]).abs()).fold(0.0, f64::max);
            // (a steepest-descent step past a kink starts a new approximation)
            h = bfgs_update(h, &p, &q, &free);
            kept = None;
            p = q;
            stuck = false;
            iterations += 1;
            continue;
        }
        if h.is_some() {
            // the quasi-Newton step failed: steepest descent from the same point
            kept = h.take();
            continue;
        }
        // Steepest descent failed too: a kink. A gradient-sampling step, in a ball no larger
        // than a few of the last steps (the kink is nearer than that).
        stuck = true;
        eps = eps.min(4.0 * last_step).max(0.5 * EPS_MIN);
        if eps < EPS_MIN {
            break;
        }
        if let Some(q) = sampling_step(&eval, &p, &fixed, n_free, eps, &mut rng, &mut evaluations) {
            h = kept
                .take()
                .and_then(|k| bfgs_update(Some(k), &p, &q, &free));
            p = q;
            stuck = false;
            iterations += 1;
        } else {
            eps *= 0.5;
        }
    }
    LocalMin {
        x: to_x(&p.s),
        value: p.f,
        start_value: f0,
        evaluations,
        iterations,
    }
}

/// The inverse Hessian `h` carried from the free set `old` to `new`: rows and columns of held
/// coordinates cleared, a newly freed coordinate started at the mean free diagonal.
fn restrict(mut h: Vec<f64>, old: &[bool], new: &[bool]) -> Vec<f64> {
    let n = old.len();
    let (sum, count) = (0..n)
        .filter(|&i| old[i] && new[i])
        .fold((0.0, 0), |(s, c), i| (s + h[i * n + i], c + 1));
    let diag = if count > 0 { sum / count as f64 } else { 0.0 };
    for i in 0..n {
        if !new[i] || !old[i] {
            for j in 0..n {
                h[i * n + j] = 0.0;
                h[j * n + i] = 0.0;
            }
        }
        if new[i] && !old[i] {
            h[i * n + i] = diag;
        }
    }
    h
}

/// The BFGS update (Nocedal & Wright eq. 6.17) of the inverse Hessian `h` on the `free`
/// coordinates for the step `p → q`, the identity scaled by eq. 6.20 when `h` is `None`; `h`
/// unchanged when the curvature `sᵀy` is not positive (a step cut at the box, or across a kink).
fn bfgs_update(h: Option<Vec<f64>>, p: &Point, q: &Point, free: &[bool]) -> Option<Vec<f64>> {
    let n = p.s.len();
    let ds: Vec<f64> = (0..n)
        .map(|i| if free[i] { q.s[i] - p.s[i] } else { 0.0 })
        .collect();
    let y: Vec<f64> = (0..n)
        .map(|i| if free[i] { q.g[i] - p.g[i] } else { 0.0 })
        .collect();
    let sy = dot(&ds, &y);
    let curved = sy > 1e-14 * dot(&ds, &ds).sqrt() * dot(&y, &y).sqrt();
    if !curved {
        return h;
    }
    let mut hm = h.unwrap_or_else(|| {
        let gamma = sy / dot(&y, &y);
        (0..n * n)
            .map(|k| {
                let (i, j) = (k / n, k % n);
                if i == j && free[i] { gamma } else { 0.0 }
            })
            .collect()
    });
    let hy: Vec<f64> = (0..n).map(|i| dot(&hm[i * n..(i + 1) * n], &y)).collect();
    let yhy = dot(&y, &hy);
    let rho = 1.0 / sy;
    for i in 0..n {
        for j in 0..n {
            hm[i * n + j] +=
                rho * ((1.0 + rho * yhy) * ds[i] * ds[j] - hy[i] * ds[j] - ds[i] * hy[j]);
        }
    }
    Some(hm)
}

/// One gradient-sampling step (Burke, Lewis & Overton 2005) of radius `eps` from `p`: gradients
/// at `2·n_free + 2` seeded points of the `eps`-box, the negative minimum-norm combination as
/// direction, and a halving line search from length `eps`. `None` when it found no decrease.
fn sampling_step<E>(
    eval: &E,
    p: &Point,
    fixed: &[bool],
    n_free: usize,
    eps: f64,
    rng: &mut SeededRng,
    evaluations: &mut usize,
) -> Option<Point>
where
    E: Fn(&[f64]) -> Option<(f64, Vec<f64>)>,
{
    let n = p.s.len();
    let mut grads = vec![p.g.clone()];
    for _ in 0..2 * n_free + 2 {
        let x: Vec<f64> = (0..n)
            .map(|i| {
                if fixed[i] {
                    0.0
                } else {
                    (p.s[i] + eps * (2.0 * rng.uniform() - 1.0)).clamp(0.0, 1.0)
                }
            })
            .collect();
        *evaluations += 1;
        if let Some((_, g)) = eval(&x) {
            grads.push(g);
        }
    }
    let dir = min_norm_combination(&grads);
    let dnorm = dot(&dir, &dir).sqrt();
    if dnorm <= 1e-14 {
        return None;
    }
    let mut t = eps / dnorm;
    for _ in 0..6 {
        let s: Vec<f64> = (0..n)
            .map(|i| (p.s[i] - t * dir[i]).clamp(0.0, 1.0))
            .collect();
        *evaluations += 1;
        if let Some((f, g)) = eval(&s) {
            if f < p.f - 1e-6 * t * dnorm * dnorm {
                return Some(Point { s, f, g });
            }
        }
        t *= 0.5;
    }
    None
}

/// The minimum-norm point of the convex hull of `grads` (projected gradient on the simplex).
fn min_norm_combination(grads: &[Vec<f64>]) -> Vec<f64> {
    let k = grads.len();
    let n = grads[0].len();
    let mut w = vec![1.0 / k as f64; k];
    let lip: f64 = grads.iter().map(|g| dot(g, g)).sum::<f64>().max(1e-300);
    let all: Vec<usize> = (0..k).collect();
    let combo = |w: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| (0..k).map(|j| w[j] * grads[j][i]).sum())
            .collect()
    };
    for _ in 0..200 {
        let r = combo(&w);
        for j in 0..k {
            w[j] -= dot(&grads[j], &r) / lip;
        }
        super::sensitivity::project_simplex(&mut w, &all);
    }
    combo(&w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimises_a_quadratic_with_an_active_bound() {
        // min (x-3)² + 10 (y-0.5)² over [0,2]×[0,1]: x* = 2 (bound), y* = 0.5.
        let f = |x: &[f64]| {
            Some((
                (x[0] - 3.0).powi(2) + 10.0 * (x[1] - 0.5).powi(2),
                vec![2.0 * (x[0] - 3.0), 20.0 * (x[1] - 0.5)],
            ))
        };
        let r = minimize_box(f, &[0.1, 0.9], &[0.0, 0.0], &[2.0, 1.0], 100);
        assert!(
            (r.x[0] - 2.0).abs() < 1e-9 && (r.x[1] - 0.5).abs() < 1e-6,
            "{r:?}"
        );
        assert!((r.value - 1.0).abs() < 1e-9);
    }

    #[test]
    fn follows_a_nonsmooth_diagonal_valley() {
        // f = 5|x − y| + (x + y): the minimum over [0,1]² is at the corner (0, 0), reached only
        // along the kinked diagonal valley.
        let f = |x: &[f64]| {
            let s = (x[0] - x[1]).signum();
            Some((
                5.0 * (x[0] - x[1]).abs() + x[0] + x[1],
                vec![5.0 * s + 1.0, -5.0 * s + 1.0],
            ))
        };
        let r = minimize_box(f, &[0.9, 0.7], &[0.0, 0.0], &[1.0, 1.0], 200);
        assert!(r.value < 1e-3, "{r:?}");
    }

    #[test]
    fn walks_down_the_nonsmooth_rosenbrock_ridge() {
        // Lewis & Overton's (2013) example f = 8|x² − y| + (1 − x)²: the minimum (1, 1) lies at
        // the end of a curved V-shaped ridge, where gradient steps zig-zag across the kink.
        let f = |x: &[f64]| {
            let k = x[0] * x[0] - x[1];
            let s = if k >= 0.0 { 1.0 } else { -1.0 };
            Some((
                8.0 * k.abs() + (1.0 - x[0]).powi(2),
                vec![16.0 * s * x[0] - 2.0 * (1.0 - x[0]), -8.0 * s],
            ))
        };
        let r = minimize_box(f, &[-1.0, 1.5], &[-2.0, -2.0], &[2.0, 2.0], 200);
        assert!(r.value < 1e-6, "{r:?}");
        assert!(
            (r.x[0] - 1.0).abs() < 1e-3 && (r.x[1] - 1.0).abs() < 2e-3,
            "{r:?}"
        );
        assert_eq!(r.start_value, f(&[-1.0, 1.5]).unwrap().0);
        // (373 evaluations; the projected gradient method this replaced stopped at f = 3e-5
        // after its 200 steps and 1218 evaluations)
        assert!(r.evaluations < 600, "{} evaluations", r.evaluations);
    }

    #[test]
    fn a_quasi_newton_step_pointing_out_of_the_box_is_held_at_the_bound() {
        // f = (x + y − 3)² + 4(x − y)² over [0, 1]²: the minimum sits at the corner (1, 1), which
        // the coupled Hessian's steps overshoot in both coordinates.
        let f = |x: &[f64]| {
            let (a, b) = (x[0] + x[1] - 3.0, x[0] - x[1]);
            Some((
                a * a + 4.0 * b * b,
                vec![2.0 * a + 8.0 * b, 2.0 * a - 8.0 * b],
            ))
        };
        let r = minimize_box(f, &[0.0, 0.3], &[0.0, 0.0], &[1.0, 1.0], 100);
        assert!(
            (r.x[0] - 1.0).abs() < 1e-9 && (r.x[1] - 1.0).abs() < 1e-9,
            "{r:?}"
        );
        assert!((r.value - 1.0).abs() < 1e-9);
    }

    #[test]
    fn restrict_clears_held_coordinates_and_starts_freed_ones_at_the_mean_diagonal() {
        let h = vec![2.0, 0.5, 0.1, 0.5, 4.0, 0.2, 0.1, 0.2, 9.0];
        let r = restrict(h, &[true, true, false], &[true, false, true]);
        assert_eq!(r, vec![2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0]);
    }

    #[test]
    fn undefined_start_returns_infinity_without_moving() {
        let r = minimize_box(|_| None, &[0.5], &[0.0], &[1.0], 10);
        assert_eq!(
            (r.value, r.start_value, r.evaluations),
            (f64::INFINITY, f64::INFINITY, 1)
        );
        assert_eq!(r.x, vec![0.5]);
    }
}
