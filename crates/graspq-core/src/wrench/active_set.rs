//! Local solution of the force-closure problem `r = min_{‖ν‖=1} h_W(ν)` (ZQ eqs. 36–37 in max
//! form) by an active-set Newton method on its KKT system in the polar form.
//!
//! With `u = ν / h_W(ν)` the problem reads `1/r = max ‖u‖` subject to `h_W(u) ≤ 1`, where
//!
//! * `W_c^1` (eq. 38): `h_W = max_i h_i`, one constraint `h_i(u) ≤ 1` per contact;
//! * `W_c^M` (eqs. 39–40, the `O(m)` form): `h_W = Σ_i max(0, h_i)`, one constraint
//!   `Σ_{i∈P} h_i(u) ≤ 1` over the contacts `P` with `h_i > 0`, and `h_i(u) = 0` for the
//!   contacts `Z` on the switch, whose sets `conv(0 ∪ W_i)` touch with a whole segment.
//!
//! On an active set the KKT conditions are `u = Σ_c λ_c ∇g_c(u)` and `g_c(u) = 0`: the foot of
//! the perpendicular from the origin on the touched face is a combination of support points
//! `x_i = ∇h_i` (eqs. 46–47). A contact *term* touches either at its support point or — when
//! `ν` is normal to the affine hull of `W_i`, the apex of its polar cone, where the support
//! point is undetermined — with the whole of `W_i` (*flat*: `h_i(u) = aᵢᵀu` and `dᵀu = 0` for
//! its tangential columns `d`, with free multipliers). Newton's method uses the exact residual
//! and the Jacobian `[[I − Σ λ ∇²g, −∇g], [∇gᵀ, 0]]`, the Hessians `∇²h_i = ∂x_i/∂u` in closed
//! form ([`support_hessian`]; forward differences of the support points where `h_i` is not twice
//! differentiable); active sets that several first guesses lead to are solved once (a memo of
//! converged systems). It converges quadratically on the curved
//! parts of `W`, where a polytope needs very many points (Levenberg–Marquardt steps take over
//! when Newton's do not descend, from a loose start). Between Newton solves the active set
//! changes by the signs of the multipliers (and, for flat terms, whether the combination lies in
//! `W_i`) and by the most violated contact; a few first active sets are tried (terms at a point,
//! then the least determined one or two flat; for `W_c^M` several widths of "on the switch").
//!
//! The method is local. It only tightens an attained value: the returned `h_W(ν)` is evaluated
//! at the returned `ν` over the whole set, so it is an upper bound of `r` whatever the active
//! set, and callers keep it only when it improves on what they had.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use super::aggregate::{Criterion, WrenchSet};
use super::contact::ContactModel;
use super::linalg::{dot, norm, scale};
use super::support::{contact_support, support_hessian};
use nalgebra::{DMatrix, DVector};

/// Rows beyond `D` allowed in the KKT system (dependent rows of flat contacts, see [`newton`]).
const MAX_ROWS: usize = 2;

/// A contact in a constraint, touching at a point or flat (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Term {
    contact: usize,
    flat: bool,
}

/// `Σ_terms h(u) = rhs` with one multiplier, plus the flat terms' tangential rows.
#[derive(Debug, Clone, PartialEq)]
struct Con {
    terms: Vec<Term>,
    rhs: f64,
}

impl Con {
    /// One contact touching at a point: `h_i(u) = rhs`.
    fn point(contact: usize, rhs: f64) -> Con {
        Con {
            terms: vec![Term {
                contact,
                flat: false,
            }],
            rhs,
        }
    }
}

/// The tangential columns of contact `i` (the directions of `W_i`'s affine hull).
fn flat_dirs<const D: usize>(set: &WrenchSet<'_, D>, i: usize) -> Vec<[f64; D]> {
    let c = &set.cols[i];
    match c.model {
        ContactModel::Fpc => vec![],
        ContactModel::Pcwf { .. } if D == 3 => vec![c.b],
        ContactModel::Pcwf { .. } => vec![c.b, c.c],
        _ => vec![c.b, c.c, c.s],
    }
}

/// The number of [`flat_dirs`] of contact `i`, without building them (row counts are taken on
/// every Jacobian).
fn flat_dims<const D: usize>(set: &WrenchSet<'_, D>, i: usize) -> usize {
    match set.cols[i].model {
        ContactModel::Fpc => 0,
        ContactModel::Pcwf { .. } if D == 3 => 1,
        ContactModel::Pcwf { .. } => 2,
        _ => 3,
    }
}

/// Whether `λ a + Σ α_k d_k` is `λ` times a point of `W_i` (the friction laws, eqs. 1–4).
fn in_cone(model: ContactModel, lam: f64, alpha: &[f64]) -> bool {
    let slack = 1e-9 * lam.abs() + 1e-300;
    let t = alpha.iter().take(2).map(|a| a * a).sum::<f64>().sqrt();
    let s = alpha.get(2).copied().unwrap_or(0.0).abs();
    // `x / c` of the laws, with a zero coefficient allowing only a zero component.
    let ratio = |x: f64, c: f64| {
        if c > 0.0 {
            x / c
        } else if x <= slack {
            0.0
        } else {
            f64::INFINITY
        }
    };
    let bound = lam + slack;
    match model {
        ContactModel::Fpc => true,
        ContactModel::Pcwf { mu } => ratio(t, mu) <= bound,
        ContactModel::Sfcl { mu, mu_s } => ratio(t, mu) + ratio(s, mu_s) <= bound,
        ContactModel::Sfce { mu, mu_s } => ratio(t, mu).hypot(ratio(s, mu_s)) <= bound,
    }
}

fn rows_of<const D: usize>(set: &WrenchSet<'_, D>, c: &Con) -> usize {
    1 + c
        .terms
        .iter()
        .filter(|t| t.flat)
        .map(|t| flat_dims(set, t.contact))
        .sum::<usize>()
}

fn rows<const D: usize>(set: &WrenchSet<'_, D>, cons: &[Con]) -> usize {
    cons.iter().map(|c| rows_of(set, c)).sum()
}

/// Every constraint row at `u` in the order of the multipliers: its value `g(u)` (`Σ h − rhs`
/// for a constraint, `dᵀu` for a flat term's tangential rows) and its gradient `∇g(u)`.
fn constraint_rows<const D: usize>(
    set: &WrenchSet<'_, D>,
    cons: &[Con],
    u: &[f64; D],
) -> Vec<(f64, [f64; D])> {
    let mut out = Vec::new();
    for c in cons {
        let (mut v, mut g) = (-c.rhs, [0.0; D]);
        let mut extra: Vec<(f64, [f64; D])> = Vec::new();
        for t in &c.terms {
            let col = &set.cols[t.contact];
            let (h, x) = if t.flat {
                extra.extend(
                    flat_dirs(set, t.contact)
                        .into_iter()
                        .map(|d| (dot(&d, u), d)),
                );
                (dot(&col.a, u), col.a)
            } else {
                contact_support(col, u, set.cone)
            };
            v += h;
            for r in 0..D {
                g[r] += x[r];
            }
        }
        out.push((v, g));
        out.extend(extra);
    }
    out
}

/// The KKT residual `[(u − Σ λ ∇g)/‖u‖ ; g(u)]` and, when asked, its Jacobian (module docs).
fn kkt<const D: usize>(
    set: &WrenchSet<'_, D>,
    cons: &[Con],
    u: &[f64; D],
    z: &[f64],
    jacobian: bool,
) -> (DVector<f64>, Option<DMatrix<f64>>) {
    let n = z.len();
    let ul = norm(u).max(f64::MIN_POSITIVE);
    let rows = constraint_rows(set, cons, u);
    let mut f = DVector::zeros(D + n);
    for r in 0..D {
        let s: f64 = rows.iter().zip(z).map(|((_, g), l)| l * g[r]).sum();
        f[r] = (u[r] - s) / ul;
    }
    for (k, (v, _)) in rows.iter().enumerate() {
        f[D + k] = *v;
    }
    if !jacobian {
        return (f, None);
    }
    let mut jac = DMatrix::zeros(D + n, D + n);
    for r in 0..D {
        jac[(r, r)] = 1.0 / ul;
    }
    for (k, (_, g)) in rows.iter().enumerate() {
        for r in 0..D {
            jac[(r, D + k)] = -g[r] / ul;
            jac[(D + k, r)] = g[r];
        }
    }
    // −Σ λ ∇²h over the point terms (flat rows are linear): closed form, or forward
    // differences where `h_i` is not twice differentiable at `u`.
    let step = 1e-7 * ul;
    let mut row = 0;
    for c in cons {
        let lam = z[row];
        row += rows_of(set, c);
        if lam == 0.0 {
            continue;
        }
        for t in c.terms.iter().filter(|t| !t.flat) {
            let col = &set.cols[t.contact];
            if let Some(hess) = support_hessian(col, u, set.cone) {
                for r in 0..D {
                    for k in 0..D {
                        jac[(r, k)] -= lam * hess[r][k] / ul;
                    }
                }
                continue;
            }
            let (_, x) = contact_support(col, u, set.cone);
            for k in 0..D {
                let mut w = *u;
                w[k] += step;
                let (_, xk) = contact_support(col, &w, set.cone);
                for r in 0..D {
                    jac[(r, k)] -= lam * (xk[r] - x[r]) / step / ul;
                }
            }
        }
    }
    (f, Some(jac))
}

/// Newton's method on the KKT system of a fixed active set: the final `(u, z)` and whether
/// the residual vanished.
fn newton<const D: usize>(
    set: &WrenchSet<'_, D>,
    cons: &[Con],
    mut u: [f64; D],
    mut z: Vec<f64>,
) -> ([f64; D], Vec<f64>, bool) {
    let mut history: Vec<f64> = Vec::new();
    for it in 0..30 {
        let (f, jac) = kkt(set, cons, &u, &z, true);
        let fn0 = f.norm();
        if !fn0.is_finite() {
            return (u, z, false);
        }
        if fn0 <= 1e-14 {
            return (u, z, true);
        }
        // Newton converges fast or not at all: slow progress means a wrong active set.
        if it >= 6 && fn0 > 0.5 * history[it - 3] {
            return (u, z, false);
        }
        history.push(fn0);
        let Some(jac) = jac else {
            return (u, z, false);
        };
        // LU first; least squares when it fails (two flat contacts' rows are dependent: forces
        // at two points exert no moment about the line through them, so the Jacobian may be
        // rank deficient), by the normal equations with a 1e-12 ridge, which an SVD matched on
        // every probe grasp at a fraction of its cost (it was 14% of a hammer search); then
        // Levenberg–Marquardt steps of growing damping, which still descend on ‖F‖ from starts
        // outside Newton's basin. The normal equations are formed only when LU fails.
        let normal_eq = std::cell::OnceCell::new();
        let candidate = |k: usize| -> Option<DVector<f64>> {
            let d = match k {
                0 => jac.clone().lu().solve(&(-&f))?,
                _ => {
                    let (jtj, jtf, scale_j) = normal_eq.get_or_init(|| {
                        let jtj = jac.transpose() * &jac;
                        let jtf = jac.transpose() * &f;
                        let scale_j = jtj.diagonal().amax().max(f64::MIN_POSITIVE);
                        (jtj, jtf, scale_j)
                    });
                    // k = 1: least squares with a ridge of 1e-12 (the near-minimum-norm step of
                    // a rank-deficient system, a fraction of an SVD's cost); k ≥ 2: damped
                    let damp = scale_j * 10f64.powi(2 * (k as i32) - 14);
                    let mut m = jtj.clone();
                    for i in 0..m.nrows() {
                        m[(i, i)] += damp;
                    }
                    m.cholesky()?.solve(&(-jtf))
                }
            };
            d.iter().all(|v| v.is_finite()).then_some(d)
        };
        let mut moved = false;
        let mut lu_solved = false;
        for k in 0..8 {
            // the least-squares step equals the LU step when LU succeeds: skip it then
            if k == 1 && lu_solved {
                continue;
            }
            let Some(delta) = candidate(k) else {
                continue;
            };
            lu_solved |= k == 0;
            // Newton and least-squares steps backtrack; a damped step is short already, and
            // one that does not descend at once rarely does when halved (it would only spend
            // residual evaluations on a wrong active set).
            let mut t = 1.0;
            for _ in 0..if k < 2 { 12 } else { 2 } {
                let mut uc = u;
                for r in 0..D {
                    uc[r] += t * delta[r];
                }
                let zc: Vec<f64> = z
                    .iter()
                    .enumerate()
                    .map(|(k, v)| v + t * delta[D + k])
                    .collect();
                if kkt(set, cons, &uc, &zc, false).0.norm() < (1.0 - 1e-4 * t) * fn0 {
                    (u, z, moved) = (uc, zc, true);
                    break;
                }
                t *= 0.5;
            }
            if moved {
                break;
            }
        }
        if !moved {
            return (u, z, fn0 <= 1e-12);
        }
    }
    let ok = kkt(set, cons, &u, &z, false).0.norm() <= 1e-12;
    (u, z, ok)
}

/// Least-squares multipliers of the first block at `u` (Newton's starting multipliers).
fn initial_multipliers<const D: usize>(
    set: &WrenchSet<'_, D>,
    cons: &[Con],
    u: &[f64; D],
) -> Vec<f64> {
    let grads = constraint_rows(set, cons, u);
    let n = grads.len();
    let zero = vec![0.0; n];
    let g = DMatrix::from_fn(D, n, |r, c| grads[c].1[r]);
    let b = DVector::from_column_slice(u);
    // Normal equations by Cholesky with a tiny ridge (cheap, the rows are few; the ridge picks
    // near-minimum-norm multipliers when rows are dependent); an SVD if that fails.
    let gtg = g.transpose() * &g;
    let tiny = 1e-13 * gtg.trace().max(f64::MIN_POSITIVE);
    let mut m = gtg;
    for i in 0..n {
        m[(i, i)] += tiny;
    }
    let fast = m
        .cholesky()
        .map(|c| c.solve(&(g.transpose() * &b)))
        .filter(|x| x.iter().all(|v| v.is_finite()));
    match fast.or_else(|| g.svd(true, true).solve(&b, 1e-12).ok()) {
        Some(sol) if sol.iter().all(|v| v.is_finite()) => sol.iter().copied().collect(),
        _ => zero,
    }
}

/// One active-set change after a converged Newton solve, or `None` at a KKT point.
fn update<const D: usize>(
    set: &WrenchSet<'_, D>,
    cons: &mut Vec<Con>,
    u: &[f64; D],
    z: &[f64],
) -> Option<()> {
    let wm = set.criterion == Criterion::WM;
    let zs: f64 = z
        .iter()
        .map(|v| v.abs())
        .sum::<f64>()
        .max(f64::MIN_POSITIVE);
    let neg = -1e-12 * zs;
    let lam0 = z[0];
    // Dual feasibility, constraint by constraint.
    let mut row = 0;
    let mut worst: Option<(f64, usize)> = None;
    for (k, c) in cons.iter().enumerate() {
        let lam = z[row];
        if lam < neg && worst.is_none_or(|w| lam < w.0) {
            worst = Some((lam, k));
        }
        row += rows_of(set, c);
    }
    if let Some((_, k)) = worst {
        if k == 0 && wm || cons.len() == 1 {
            return None; // the main constraint itself: not a local solution here
        }
        cons.remove(k);
        return Some(());
    }
    // Flat terms whose combination leaves W_i touch at a point instead; for W_c^M a contact on
    // the switch whose multiplier exceeds the main one joins the main constraint.
    let mut row = 0;
    for k in 0..cons.len() {
        let lam = z[row];
        let mut r = row + 1;
        for ti in 0..cons[k].terms.len() {
            let t = cons[k].terms[ti];
            if t.flat {
                let nd = flat_dims(set, t.contact);
                if !in_cone(set.cols[t.contact].model, lam, &z[r..r + nd]) {
                    cons[k].terms[ti].flat = false;
                    return Some(());
                }
                r += nd;
            }
        }
        if wm && k > 0 && lam > lam0 * (1.0 + 1e-12) {
            let c = cons.remove(k);
            cons[0].terms.extend(c.terms);
            return Some(());
        }
        row += rows_of(set, &cons[k]);
    }
    // Primal feasibility: the most violated contact joins (W_c^1: its own constraint; W_c^M: a
    // switch constraint `h_i = 0`, or a main term that went negative moves to the switch).
    let ul = norm(u);
    let nu = scale(1.0 / ul, u);
    let h: Vec<f64> = set.contact_values(&nu).iter().map(|v| v * ul).collect();
    let member = |i: usize| cons.iter().any(|c| c.terms.iter().any(|t| t.contact == i));
    let room = rows(set, cons) < D;
    if wm {
        let total: f64 = h.iter().map(|v| v.max(0.0)).sum();
        if total <= 1.0 + 1e-12 {
            return None;
        }
        if let Some(ti) = cons[0].terms.iter().position(|t| h[t.contact] < -1e-12) {
            let t = cons[0].terms.remove(ti);
            if cons[0].terms.is_empty() {
                return None;
            }
            cons.push(Con {
                terms: vec![t],
                rhs: 0.0,
            });
            return Some(());
        }
    }
    // W_c^1: a contact above the face gets its own constraint; W_c^M: one positive outside the
    // main constraint goes on the switch first.
    let (above, rhs) = if wm { (1e-12, 0.0) } else { (1.0 + 1e-12, 1.0) };
    let cand = (0..h.len())
        .filter(|&i| !member(i) && h[i] > above)
        .max_by(|&a, &b| h[a].total_cmp(&h[b]))?;
    room.then(|| cons.push(Con::point(cand, rhs)))
}

/// Active sets solved to a KKT point of their own system, with the solution `(u, z)`.
type Memo<const D: usize> = Vec<(Vec<Con>, [f64; D], Vec<f64>)>;

/// One active-set run from the unit `nu0` (value `h0`); the best attained `(ν, h_W(ν))` and
/// whether the run ended at a KKT point.
fn run<const D: usize>(
    set: &WrenchSet<'_, D>,
    nu0: [f64; D],
    h0: f64,
    mut cons: Vec<Con>,
    memo: &mut Memo<D>,
) -> ([f64; D], f64, bool) {
    let mut best = (nu0, h0);
    let mut u = scale(1.0 / h0, &nu0);
    let mut z = initial_multipliers(set, &cons, &u);
    for _change in 0..3 * D {
        if cons.is_empty() || rows(set, &cons) > MAX_ROWS + D {
            break;
        }
        // The runs of different first active sets often meet on the same one: solve it once.
        let (u1, z1, converged) = match memo.iter().find(|m| m.0 == cons) {
            Some(m) => (m.1, m.2.clone(), true),
            None => {
                let (u1, z1, converged) = newton(set, &cons, u, z.clone());
                if converged {
                    memo.push((cons.clone(), u1, z1.clone()));
                }
                (u1, z1, converged)
            }
        };
        let nu = scale(1.0 / norm(&u1), &u1);
        if !nu.iter().all(|v| v.is_finite()) {
            break;
        }
        let h = set.support(&nu).0;
        if h < best.1 {
            best = (nu, h);
        }
        if !converged {
            // Probably a constraint too many (e.g. a near-active contact that does not touch):
            // drop the least active single-contact point constraint and start again.
            let first = usize::from(set.criterion == Criterion::WM);
            let Some(k) = (first..cons.len())
                .rev()
                .find(|&k| cons[k].terms.len() == 1 && !cons[k].terms[0].flat)
            else {
                break;
            };
            if cons.len() == 1 {
                break;
            }
            cons.remove(k);
            u = scale(1.0 / h0, &nu0);
            z = initial_multipliers(set, &cons, &u);
            continue;
        }
        u = u1;
        if update(set, &mut cons, &u, &z1).is_none() {
            return (best.0, best.1, h <= best.1);
        }
        z = initial_multipliers(set, &cons, &u);
    }
    (best.0, best.1, false)
}

/// An active set with its terms at a point, then with the one and the two terms whose support
/// points are least determined at `ν` (smallest tangential part) lying flat.
fn flat_variants<const D: usize>(
    set: &WrenchSet<'_, D>,
    nu0: &[f64; D],
    base: Vec<Con>,
) -> Vec<Vec<Con>> {
    let mut order: Vec<(f64, usize, usize)> = Vec::new();
    for (k, c) in base.iter().enumerate() {
        for (ti, t) in c.terms.iter().enumerate() {
            let dirs = flat_dirs(set, t.contact);
            if dirs.is_empty() {
                continue;
            }
            let tn: f64 = dirs.iter().map(|d| dot(d, nu0).powi(2)).sum::<f64>().sqrt();
            let sn: f64 = dirs.iter().map(|d| dot(d, d)).sum::<f64>().sqrt();
            order.push((tn / sn.max(f64::MIN_POSITIVE), k, ti));
        }
    }
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut tries = vec![base.clone()];
    for nflat in 1..=2.min(order.len()) {
        let mut c = base.clone();
        for &(_, k, ti) in order.iter().take(nflat) {
            c[k].terms[ti].flat = true;
        }
        // Keep the rows within bounds: drop the least active single-term constraints.
        while rows(set, &c) > MAX_ROWS + D && c.len() > 1 {
            match c.iter().rposition(|x| x.terms.iter().all(|t| !t.flat)) {
                Some(k) if k > 0 || set.criterion == Criterion::W1 => {
                    c.remove(k);
                }
                _ => break,
            }
        }
        if rows(set, &c) <= MAX_ROWS + D {
            tries.push(c);
        }
    }
    // A contact whose support point is clearly undetermined at `ν` (its tangential part
    // vanishes to the width of a loose certificate) lies flat: try that first, since its
    // point term's curvature `μ/τ` would only stall Newton.
    if order.first().is_some_and(|o| o.0 < FLAT_FIRST) && tries.len() > 1 {
        tries.swap(0, 1);
    }
    tries
}

/// Relative tangential part below which a contact's flat active set is tried first.
const FLAT_FIRST: f64 = 1e-3;

/// Active-set Newton from `nu0`, the contacts within `delta` of touching forming the first
/// active set; returns `(ν, h_W(ν))`, the best attained value seen (never worse than at `nu0`).
/// Tries the contacts all touching at a point, then the one and the two whose support points
/// are least determined lying flat.
pub fn active_set_newton<const D: usize>(
    set: &WrenchSet<'_, D>,
    nu0: [f64; D],
    delta: f64,
) -> ([f64; D], f64) {
    let nu0 = scale(1.0 / norm(&nu0), &nu0);
    let h0 = set.support(&nu0).0;
    let best = (nu0, h0);
    if !h0.is_finite() || h0 <= 0.0 || !nu0.iter().all(|v| v.is_finite()) {
        return best;
    }
    let h = set.contact_values(&nu0);
    let point = |i| Term {
        contact: i,
        flat: false,
    };
    // First active sets: W_c^1 the contacts near the maximum; W_c^M the contacts clearly
    // positive in the main constraint and those near zero on the switch, for a few widths of
    // "near" (a loose start cannot tell a small positive value from a switch).
    let bases: Vec<Vec<Con>> = match set.criterion {
        Criterion::W1 => {
            let mut near: Vec<usize> = (0..h.len()).filter(|&i| h[i] >= h0 - delta).collect();
            near.sort_by(|&a, &b| h[b].total_cmp(&h[a]));
            near.truncate(D);
            vec![near.into_iter().map(|i| Con::point(i, 1.0)).collect()]
        }
        Criterion::WM => {
            let mut out: Vec<Vec<Con>> = Vec::new();
            for width in [delta / 30.0, delta / 3.0, delta] {
                let main: Vec<Term> = (0..h.len()).filter(|&i| h[i] > width).map(point).collect();
                if main.is_empty() {
                    continue;
                }
                let mut cons = vec![Con {
                    terms: main,
                    rhs: 1.0,
                }];
                let mut sw: Vec<usize> = (0..h.len()).filter(|&i| h[i].abs() <= width).collect();
                sw.sort_by(|&a, &b| h[a].abs().total_cmp(&h[b].abs()));
                sw.truncate(D - 1);
                cons.extend(sw.into_iter().map(|i| Con::point(i, 0.0)));
                if !out.contains(&cons) {
                    out.push(cons);
                }
            }
            out
        }
    };
    let mut tries = Vec::new();
    for base in bases {
        tries.extend(flat_variants(set, &nu0, base));
    }
    let mut best = best;
    let mut memo = Memo::new();
    for cons in tries {
        let (nu, hv, kkt_point) = run(set, nu0, h0, cons, &mut memo);
        if hv < best.1 {
            best = (nu, hv);
        }
        if kkt_point {
            break;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_dims_counts_flat_dirs() {
        fn check<const D: usize>() {
            for model in [
                ContactModel::Fpc,
                ContactModel::Pcwf { mu: 0.5 },
                ContactModel::Sfcl { mu: 0.5, mu_s: 0.2 },
                ContactModel::Sfce { mu: 0.5, mu_s: 0.2 },
            ] {
                let cols = [super::super::grasp_matrix::ContactColumns::<D> {
                    a: [1.0; D],
                    b: [0.5; D],
                    c: [0.25; D],
                    s: [0.125; D],
                    model,
                }];
                let set = WrenchSet {
                    cols: &cols,
                    criterion: Criterion::W1,
                    cone: super::super::support::Cone::Exact,
                };
                assert_eq!(
                    flat_dims(&set, 0),
                    flat_dirs(&set, 0).len(),
                    "{model:?}, D = {D}"
                );
            }
        }
        check::<6>();
        check::<3>();
    }

    #[test]
    fn flat_combinations_obey_each_friction_law() {
        let pcwf = ContactModel::Pcwf { mu: 0.5 };
        assert!(in_cone(pcwf, 1.0, &[0.3, 0.4]) && !in_cone(pcwf, 1.0, &[0.3, 0.41]));
        let rigid = ContactModel::Pcwf { mu: 0.0 };
        assert!(in_cone(rigid, 1.0, &[0.0, 0.0]) && !in_cone(rigid, 1.0, &[1e-3, 0.0]));
        let sfcl = ContactModel::Sfcl { mu: 0.5, mu_s: 0.2 };
        assert!(in_cone(sfcl, 2.0, &[0.5, 0.0, 0.2])); // 1 + 1 ≤ 2
        assert!(!in_cone(sfcl, 2.0, &[0.5, 0.0, 0.21]));
        // μ_s = 0: no spin moment at all, the disc law alone
        let no_spin = ContactModel::Sfcl { mu: 0.5, mu_s: 0.0 };
        assert!(in_cone(no_spin, 1.0, &[0.5, 0.0, 0.0]));
        assert!(!in_cone(no_spin, 1.0, &[0.6, 0.0, 0.0]));
        assert!(!in_cone(no_spin, 1.0, &[0.0, 0.0, 1e-3]));
        let sfce = ContactModel::Sfce { mu: 0.5, mu_s: 0.2 };
        assert!(in_cone(sfce, 1.0, &[0.3, 0.0, 0.1])); // √(0.36 + 0.25) ≤ 1
        assert!(!in_cone(sfce, 1.0, &[0.4, 0.0, 0.15])); // √(0.64 + 0.5625) > 1
        assert!(in_cone(ContactModel::Fpc, 1.0, &[]));
    }
}
