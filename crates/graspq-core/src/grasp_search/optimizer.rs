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
//! On the ZQ hammer (64 seeded starts, no start screening) this reached the best known
//! `W_c^1` and `W_c^M` optima from 10 and 18 starts with 165 evaluations per start (every one
//! certified, before the screen below); the projected gradient method with Barzilai–Borwein
//! steps it replaced reached them from none, with 266.
//!
//! Most of the evaluations of these two methods need no certified value, and
//! [`minimize_box_screened`] lets the caller skip them:
//!
//! * **Rejected line-search points.** A rejection needs no exact value: any value the objective
//!   *attains* at the point above the sufficient-decrease threshold proves it. The caller's
//!   screen looks for one near the worst direction of the point the line search starts from
//!   (for a distance: the objective there and at the normals where the rays along it leave the
//!   wrench set, [`crate::wrench::distance_exceeds`]); only points it cannot reject are
//!   evaluated. Since an attained value never exceeds the maximum, a screened point is one the
//!   exact objective rejects too (the search's own evaluations are certified only to their
//!   `tol`, so the screen can be the more accurate of the two).
//! * **Gradient samples.** Gradient sampling needs gradients at random points within `ε` of the
//!   current one, not values, so it takes them from the caller's local look near the current
//!   point's worst direction ([`crate::wrench::local_worst_direction`]). Such a gradient is that
//!   of the nearby local maximum, which is the objective's unless another maximum overtakes it
//!   within `ε`. A wrong one makes a poorer direction, not a wrong result: the direction's line
//!   search is screened and evaluated like any other, so every accepted step lowers an
//!   evaluated value, and the value the search returns is an evaluated one.
//!
//! On the ZQ hammer (9 trials, one thread) the two cut the certified evaluations per trial from
//! 153 to 55 (`W_c^1`) and 167 to 38 (`W_c^M`), and over 64 seeded starts as many reached the
//! best known optima as without them (10 and 18).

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
    /// Line-search points rejected by the caller's screen without an evaluation.
    pub screened: usize,
    /// Gradient samples taken from the caller's local look instead of an evaluation.
    pub local_looks: usize,
    /// Accepted steps.
    pub iterations: usize,
}

fn norm_inf(v: &[f64]) -> f64 {
    v.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A point of the search (unit-box coordinates) with its value, gradient and the caller's hint
/// for screening points near it.
struct Point<H> {
    s: Vec<f64>,
    f: f64,
    g: Vec<f64>,
    hint: H,
}

/// A value, its gradient and the caller's hint.
type Valued<H> = Option<(f64, Vec<f64>, H)>;

/// A gradient from a local look near a hint's point.
type Look<'a, H> = &'a dyn Fn(&[f64], &H) -> Option<Vec<f64>>;

/// The evaluations and screens of one search, in unit-box coordinates.
struct Oracle<'a, H> {
    eval: &'a dyn Fn(&[f64]) -> Valued<H>,
    /// `exceeds(s, hint, t)`: whether a value attained at `s` is above `t` (the hint comes from
    /// an evaluated point nearby); `false` when it cannot tell.
    exceeds: &'a dyn Fn(&[f64], &H, f64) -> bool,
    /// `near(s, hint)`: a gradient at `s` from a local look near the hint's point (that of
    /// the local maximum found, not certified); `None` when it has none.
    near: Look<'a, H>,
    evaluations: usize,
    local_looks: usize,
    screened: usize,
}

impl<H> Oracle<'_, H> {
    fn eval(&mut self, s: Vec<f64>) -> Option<Point<H>> {
        self.evaluations += 1;
        let (f, g, hint) = (self.eval)(&s)?;
        Some(Point { s, f, g, hint })
    }

    /// A gradient sample at `s`: from a local look near `hint` where the caller has one, else
    /// a full evaluation.
    fn sample(&mut self, s: Vec<f64>, hint: &H) -> Option<Vec<f64>> {
        if let Some(g) = (self.near)(&s, hint) {
            self.local_looks += 1;
            return Some(g);
        }
        self.eval(s).map(|q| q.g)
    }

    /// The point if it may lie below `threshold` (evaluated), `None` if it does not (screened
    /// out, or evaluated above it) or is undefined.
    fn below(&mut self, s: Vec<f64>, near: &H, threshold: f64) -> Option<Point<H>> {
        if (self.exceeds)(&s, near, threshold) {
            self.screened += 1;
            return None;
        }
        self.eval(s).filter(|q| q.f <= threshold)
    }
}

/// The weak Wolfe line search of Lewis & Overton (2013, §4.2) along `d` from `p`, with the step
/// cut at `t_max` (where `d` meets the box): bisection and doubling on the bracket of steps that
/// satisfy the sufficient-decrease but not yet the curvature condition. Returns the point
/// reached, or `None` when no step gave a sufficient decrease.
fn weak_wolfe<H>(
    oracle: &mut Oracle<'_, H>,
    p: &Point<H>,
    d: &[f64],
    t_max: f64,
) -> Option<Point<H>> {
    let slope = dot(&p.g, d);
    let (mut alpha, mut beta) = (0.0, f64::INFINITY);
    let mut t = t_max.min(1.0);
    let mut best: Option<Point<H>> = None;
    for k in 0..LINE_SEARCH_EVALS {
        let s: Vec<f64> =
            p.s.iter()
                .zip(d)
                .map(|(x, dx)| (x + t * dx).clamp(0.0, 1.0))
                .collect();
        match oracle.below(s, &p.hint, p.f + WOLFE_C1 * t * slope) {
            Some(q) => {
                let curved = dot(&q.g, d) >= WOLFE_C2 * slope;
                best = Some(q);
                if curved || t >= t_max {
                    return best;
                }
                alpha = t;
            }
            None => beta = t,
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
fn free_set<H>(p: &Point<H>, fixed: &[bool]) -> Vec<bool> {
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
fn bfgs_update<H>(
    h: Option<Vec<f64>>,
    p: &Point<H>,
    q: &Point<H>,
    free: &[bool],
) -> Option<Vec<f64>> {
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
fn sampling_step<H>(
    oracle: &mut Oracle<'_, H>,
    p: &Point<H>,
    fixed: &[bool],
    n_free: usize,
    eps: f64,
    rng: &mut SeededRng,
) -> Option<Point<H>> {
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
        if let Some(g) = oracle.sample(x, &p.hint) {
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
        let threshold = p.f - 1e-6 * t * dnorm * dnorm;
        if let Some(q) = oracle
            .below(s, &p.hint, threshold)
            .filter(|q| q.f < threshold)
        {
            return Some(q);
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
#[path = "optimizer_tests.rs"]
mod tests;
