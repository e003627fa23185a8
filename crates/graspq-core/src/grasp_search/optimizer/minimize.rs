//! The minimiser's loop (module docs of [`super`]): BFGS steps with the weak Wolfe line search
//! while they make progress, steepest descent when a quasi-Newton step fails, and a
//! gradient-sampling step at a kink.
use super::bfgs::{bfgs_update, free_set, restrict};
use super::oracle::{Oracle, Valued, dot, norm_inf};
use super::sampling::sampling_step;
use super::wolfe::weak_wolfe;
use crate::mesh::SeededRng;

/// Radius of the first gradient-sampling ball (unit-box coordinates).
const EPS_START: f64 = 0.05;

/// The search stops when gradient sampling fails at this radius: 1e-4 of every parameter's
/// range (8 µm and 3e-4 rad on the ZQ hammer's handle). Searching to a finer radius changed
/// neither the best hammer value nor how many starts reach it, for many more evaluations.
const EPS_MIN: f64 = 1e-4;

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
    /// Line-search points rejected by the caller's screen without an evaluation.
    pub screened: usize,
    /// Gradient samples taken from the caller's local look instead of an evaluation.
    pub local_looks: usize,
    /// Accepted steps.
    pub iterations: usize,
}

/// Minimises `f` (returning value and gradient, or `None` where it is undefined) over the box
/// `lo ≤ x ≤ hi` from `x0` (clamped into the box), with at most `max_iter` accepted steps
/// (module docs). Coordinates with `lo == hi` stay fixed. Deterministic.
pub fn minimize_box<F>(f: F, x0: &[f64], lo: &[f64], hi: &[f64], max_iter: usize) -> LocalMin
where
    F: Fn(&[f64]) -> Option<(f64, Vec<f64>)>,
{
    minimize_box_screened(
        |x: &[f64]| f(x).map(|(v, g)| (v, g, ())),
        |_: &[f64], _: &(), _: f64| false,
        |_: &[f64], _: &()| None,
        x0,
        lo,
        hi,
        max_iter,
    )
}

/// [`minimize_box`] with a screen for line-search points and a local look for gradient samples
/// (module docs). `f` returns a hint with its value and gradient (e.g. the worst direction of a
/// distance); `exceeds(x, hint, t)` says whether the objective attains a value above `t` at `x`,
/// given the hint of an evaluated point nearby, and must never say so wrongly (it may say
/// `false` whenever it cannot tell); `near(x, hint)` gives a gradient at `x` from a look near
/// the hint's point, or `None` to have `x` evaluated instead.
pub fn minimize_box_screened<H, F, X, N>(
    f: F,
    exceeds: X,
    near: N,
    x0: &[f64],
    lo: &[f64],
    hi: &[f64],
    max_iter: usize,
) -> LocalMin
where
    F: Fn(&[f64]) -> Valued<H>,
    X: Fn(&[f64], &H, f64) -> bool,
    N: Fn(&[f64], &H) -> Option<Vec<f64>>,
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
    // the gradient in unit-box coordinates
    let scaled = |g: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| {
                if !fixed[i] && g[i].is_finite() {
                    g[i] * scale[i]
                } else {
                    0.0
                }
            })
            .collect()
    };
    let eval = |s: &[f64]| -> Valued<H> {
        let (v, g, hint) = f(&to_x(s))?;
        if !v.is_finite() {
            return None;
        }
        Some((v, scaled(&g), hint))
    };
    let screen = |s: &[f64], hint: &H, t: f64| exceeds(&to_x(s), hint, t);
    let look = |s: &[f64], hint: &H| near(&to_x(s), hint).map(|g| scaled(&g));
    let mut oracle = Oracle {
        eval: &eval,
        exceeds: &screen,
        near: &look,
        evaluations: 0,
        local_looks: 0,
        screened: 0,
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
    let Some(mut p) = oracle.eval(s0.clone()) else {
        return LocalMin {
            x: to_x(&s0),
            value: f64::INFINITY,
            start_value: f64::INFINITY,
            evaluations: 1,
            screened: 0,
            local_looks: 0,
            iterations: 0,
        };
    };
    let f0 = p.f;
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
            .then(|| weak_wolfe(&mut oracle, &p, &d, t_max))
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
        if let Some(q) = sampling_step(&mut oracle, &p, &fixed, n_free, eps, &mut rng) {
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
        evaluations: oracle.evaluations,
        screened: oracle.screened,
        local_looks: oracle.local_looks,
        iterations,
    }
}
