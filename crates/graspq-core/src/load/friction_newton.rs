//! Newton's method on the KKT conditions of `max_{‖u‖=1} min_i ρ_i(u)`, the witness problem of
//! the minimal friction `μ*` ([`crate::load::min_friction`]): the second-order polish of its lower
//! bound.
//!
//! At the maximiser `u*` three kinds of condition bind:
//!
//! * a set `A` of contacts *tie*, `ρ_i(u*) = t` (`i ∈ A`, ratios of [`crate::load::friction_ratio`]);
//! * a set `T` of μ-free parts bind, `g_j(u*) = 0` (frictionless contacts, soft fingers' spin);
//! * a set `F` of contacts lie *flat* on the supporting hyperplane: their whole wrench set is
//!   on the face exposed by `u*`, `a_i·u* = b_i·u* = c_i·u* (= s_i·u*) = 0`. This is generic (a
//!   facet of `W_c^1(μ*)` made of a whole contact set and a few support points), and there
//!   `ρ_i` is `0/0`: the maximiser is a vertex of linear conditions, not a kink of ratios.
//!
//! With the Lagrangian `L = t + Σ_A λ_i (ρ_i − t) + Σ_T κ_j g_j + Σ_F η_e e·u − ν(uᵀu − 1)` the
//! KKT system
//!
//! ```text
//! Σ λ_i ∇ρ_i + Σ κ_j ∇g_j + Σ η_e e − 2ν u = 0,  Σ λ_i = 1,  ρ_i = t,  g_j = 0,  e·u = 0,  uᵀu = 1
//! ```
//!
//! is square in `(u, t, λ, κ, η, ν)`, and Newton's method on it converges quadratically when
//! the guess of `A`, `T`, `F` is right. Where fewer conditions bind than the sphere has
//! dimensions, the maximiser lies on a curved ridge, and the Hessians `∇²ρ_i` are what a linear
//! model lacks. The sets are guessed from the near-ties at the starting point at several widths.
//! A flat contact's ratio is undefined at the vertex itself, so the witness is pushed off it
//! into the contacts' cones by a step `ε d` (`a_i·d = 1`, `B_iᵀd = 0`, `s_i·d = 0` for `i ∈ F`)
//! at a few sizes `ε`. Every candidate is judged only by the closed-form `r(u)`, so the lower
//! bound stays certified whatever Newton does.
use crate::load::friction_ratio::{Piece, Tie, flatness, psi, ratio, ratio_model};
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::{dot, norm, unit};
use nalgebra::{DMatrix, DVector};

/// The widths (relative to `r(u)`) within which a contact counts as tied, or (relative to its
/// columns) as flat, at the start.
const WIDTHS: [f64; 6] = [1e-10, 1e-8, 1e-6, 1e-4, 1e-3, 1e-2];

/// Newton steps per guess.
const STEPS: usize = 30;

/// The sizes of the step off a vertex with flat contacts.
const PUSH: [f64; 6] = [1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9];

/// A guess of the binding conditions: ratio ties, μ-free ties (contact indices), the flat
/// contacts and the contacts on their axis, with the unit vectors `e` of their conditions
/// `e·u = 0` (`a, b, c, s` of a flat contact, `b, c` of one on its axis).
#[derive(Debug, Clone, PartialEq)]
struct Guess<const D: usize> {
    ratios: Vec<usize>,
    free: Vec<usize>,
    flat: Vec<usize>,
    on_axis: Vec<usize>,
    rows: Vec<[f64; D]>,
}

/// The unit vectors of a flat contact's columns (`a`, and `b`, `c`, `s` where they act).
pub(crate) fn flat_rows<const D: usize>(c: &ContactColumns<D>) -> Vec<[f64; D]> {
    let mut v = vec![c.a];
    if c.model != ContactModel::Fpc {
        v.extend([c.b, c.c]);
    }
    if c.model.is_soft() && c.model.mu_s() > 0.0 {
        v.push(c.s);
    }
    v.iter().filter_map(unit).collect()
}

/// The guess at `u` for a width (module docs), at most `D` conditions besides the sphere.
fn guess<const D: usize>(cols: &[ContactColumns<D>], r: f64, u: &[f64; D], width: f64) -> Guess<D> {
    // flat contacts, flattest first, while at least one ratio tie is left room
    let mut flat: Vec<(f64, usize)> = cols
        .iter()
        .enumerate()
        .filter(|(_, c)| c.model != ContactModel::Fpc)
        .map(|(i, c)| (flatness(c, u), i))
        .filter(|&(x, _)| x <= width)
        .collect();
    flat.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut rows: Vec<[f64; D]> = Vec::new();
    flat.retain(|&(_, i)| {
        let e = flat_rows(&cols[i]);
        let fits = rows.len() + e.len() < D;
        if fits {
            rows.extend(e);
        }
        fits
    });
    let flat: Vec<usize> = flat.iter().map(|x| x.1).collect();
    // contacts on their axis (`B_iᵀu = 0` with `f > 0`: `ρ_i = +∞`, kept so by `b·u = c·u = 0`)
    let mut axis: Vec<(f64, usize)> = cols
        .iter()
        .enumerate()
        .filter(|(i, c)| c.model != ContactModel::Fpc && !flat.contains(i))
        .map(|(i, c)| (psi(c, u) / norm(&c.b).max(norm(&c.c)).max(1e-300), i))
        .filter(|&(x, _)| x <= width)
        .collect();
    axis.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut on_axis = Vec::new();
    for (_, i) in axis {
        let e: Vec<[f64; D]> = [cols[i].b, cols[i].c].iter().filter_map(unit).collect();
        if rows.len() + e.len() < D {
            rows.extend(e);
            on_axis.push(i);
        }
    }
    let (pieces, ties) = ratio_model(cols, u);
    let mut a: Vec<(f64, usize)> = pieces
        .iter()
        .filter(|p| {
            !flat.contains(&p.contact)
                && !on_axis.contains(&p.contact)
                && p.value <= r * (1.0 + width)
        })
        .map(|p| ((p.value - r) / r, p.contact))
        .collect();
    let mut t: Vec<(f64, usize)> = ties
        .iter()
        .filter(|g| !flat.contains(&g.contact) && g.value <= width * r.max(1.0) * norm(&g.grad))
        .map(|g| (g.value / norm(&g.grad).max(1e-300), g.contact))
        .collect();
    a.sort_by(|x, y| x.0.total_cmp(&y.0));
    t.sort_by(|x, y| x.0.total_cmp(&y.0));
    a.truncate(D - rows.len());
    t.truncate(D - rows.len() - a.len());
    Guess {
        ratios: a.iter().map(|x| x.1).collect(),
        free: t.iter().map(|x| x.1).collect(),
        flat,
        on_axis,
        rows,
    }
}

/// The best `(r(v), v)` over Newton's iterates from `u` for each guess, or `(lower, u)` if none
/// is better.
pub(crate) fn newton_polish<const D: usize>(
    cols: &[ContactColumns<D>],
    lower: f64,
    u: [f64; D],
) -> (f64, [f64; D]) {
    let len = norm(&u);
    if !(lower > 0.0 && lower.is_finite() && len > 0.0 && len.is_finite()) {
        return (lower, u);
    }
    // the ratios are homogeneous of degree 0: the same witness on the unit sphere
    let mut best = (lower, u.map(|x| x / len));
    let mut tried: Vec<Guess<D>> = Vec::new();
    for width in WIDTHS {
        let g = guess(cols, best.0, &best.1, width);
        if g.ratios.is_empty() || tried.contains(&g) {
            continue;
        }
        if let Some(found) = kkt_newton(cols, &g, best.1)
            && found.0 > best.0
        {
            best = found;
        }
        tried.push(g);
    }
    best
}

/// The pieces and ties of the guess at `u`, in its order; `None` if one is missing (its ratio
/// became infinite or its μ-free part stopped binding).
fn chosen<const D: usize>(
    cols: &[ContactColumns<D>],
    u: &[f64; D],
    g: &Guess<D>,
) -> Option<(Vec<Piece<D>>, Vec<Tie<D>>)> {
    let (pieces, ties) = ratio_model(cols, u);
    let p = g
        .ratios
        .iter()
        .map(|&i| pieces.iter().find(|p| p.contact == i).cloned())
        .collect::<Option<Vec<_>>>()?;
    let t = g
        .free
        .iter()
        .map(|&j| ties.iter().find(|t| t.contact == j).cloned())
        .collect::<Option<Vec<_>>>()?;
    Some((p, t))
}

/// The pieces and ties of a guess at one iterate (computed once per iterate: the residual and
/// the Jacobian there share it).
type Model<const D: usize> = (Vec<Piece<D>>, Vec<Tie<D>>);

/// The [`Model`] at the iterate `x = (u, …)`.
fn model_at<const D: usize>(
    cols: &[ContactColumns<D>],
    g: &Guess<D>,
    x: &DVector<f64>,
) -> Option<Model<D>> {
    let u: [f64; D] = std::array::from_fn(|r| x[r]);
    chosen(cols, &u, g)
}

/// The gradients of the linear conditions at `u`: the μ-free ties, then the flat rows.
fn linear_grads<const D: usize>(ties: &[Tie<D>], g: &Guess<D>) -> Vec<[f64; D]> {
    ties.iter()
        .map(|t| t.grad)
        .chain(g.rows.iter().copied())
        .collect()
}

/// The witness `v` of an iterate: `u` normalised, pushed off the flat contacts' vertex by `ε d`
/// at each size of [`PUSH`] (module docs); the best by `r`.
pub(crate) fn witness<const D: usize>(
    cols: &[ContactColumns<D>],
    flat: &[usize],
    u: &[f64; D],
) -> Option<(f64, [f64; D])> {
    let len = norm(u);
    if !(len > 0.0 && len.is_finite()) {
        return None;
    }
    let u = u.map(|x| x / len);
    let mut best = Some((ratio(cols, &u), u)).filter(|(r, _)| r.is_finite());
    if flat.is_empty() {
        return best;
    }
    // d: least norm with a_i·d = 1, B_iᵀd = 0, s_i·d = 0 (i flat), u·d = 0
    let mut rows: Vec<([f64; D], f64)> = vec![(u, 0.0)];
    for &i in flat {
        let c = &cols[i];
        let e = flat_rows(c);
        let an = norm(&c.a);
        for (k, v) in e.into_iter().enumerate() {
            rows.push((v, if k == 0 && an > 0.0 { 1.0 } else { 0.0 }));
        }
    }
    let m = DMatrix::<f64>::from_fn(rows.len(), D, |r, k| rows[r].0[k]);
    let rhs = DVector::<f64>::from_fn(rows.len(), |r, _| rows[r].1);
    let d = m.svd(true, true).solve(&rhs, 1e-12).ok()?;
    let dn = d.norm();
    if !(dn > 0.0 && dn.is_finite()) {
        return best;
    }
    for eps in PUSH {
        let v: [f64; D] = std::array::from_fn(|k| u[k] + eps * d[k] / dn);
        let n = norm(&v);
        let v = v.map(|x| x / n);
        let r = ratio(cols, &v);
        if r.is_finite() && best.is_none_or(|b| r > b.0) {
            best = Some((r, v));
        }
    }
    best
}

/// Newton on the KKT system of a guess from `u`: the best `(r(v), v)` over its iterates.
fn kkt_newton<const D: usize>(
    cols: &[ContactColumns<D>],
    g: &Guess<D>,
    u: [f64; D],
) -> Option<(f64, [f64; D])> {
    let (pieces, ties) = chosen(cols, &u, g)?;
    let lin = linear_grads(&ties, g);
    let (k, l) = (pieces.len(), lin.len());
    let n = D + 1 + k + l + 1; // u, t, λ, (κ, η), ν
    // multipliers by least squares on the stationarity and Σλ = 1 at the start
    let mut m = DMatrix::<f64>::zeros(D + 1, k + l + 1);
    let mut rhs = DVector::<f64>::zeros(D + 1);
    for r in 0..D {
        for (c, p) in pieces.iter().enumerate() {
            m[(r, c)] = p.grad[r];
        }
        for (c, e) in lin.iter().enumerate() {
            m[(r, k + c)] = e[r];
        }
        m[(r, k + l)] = -2.0 * u[r];
    }
    for c in 0..k {
        m[(D, c)] = 1.0;
    }
    rhs[D] = 1.0;
    let mult = m.svd(true, true).solve(&rhs, 1e-14).ok()?;
    let mut x = DVector::<f64>::zeros(n);
    for r in 0..D {
        x[r] = u[r];
    }
    x[D] = pieces.iter().map(|p| p.value).fold(f64::INFINITY, f64::min);
    for c in 0..k + l + 1 {
        x[D + 1 + c] = mult[c];
    }
    let mut best: Option<(f64, [f64; D])> = None;
    let mut model = (pieces, ties);
    let mut res = residual(g, &x, &model);
    if !res.iter().all(|v| v.is_finite()) {
        return None;
    }
    for _ in 0..STEPS {
        let jac = jacobian(g, &x, &model)?;
        let Ok(dx) = jac.svd(true, true).solve(&(-&res), 1e-15) else {
            break;
        };
        // the first step (halved as needed) that lowers the residual
        let mut step = 1.0;
        let mut next = None;
        while step > 1e-3 {
            let y = &x + step * &dx;
            if let Some(my) = model_at(cols, g, &y) {
                let ry = residual(g, &y, &my);
                if ry.iter().all(|v| v.is_finite()) && ry.norm() < res.norm() {
                    next = Some((y, ry, my));
                    break;
                }
            }
            step *= 0.5;
        }
        let Some((y, ry, my)) = next else { break };
        let still = (step * dx.rows(0, D).norm()) <= 1e-16;
        (x, res, model) = (y, ry, my);
        let v: [f64; D] = std::array::from_fn(|r| x[r]);
        if let Some(found) = witness(cols, &g.flat, &v)
            && best.is_none_or(|b| found.0 > b.0)
        {
            best = Some(found);
        }
        if still || res.norm() <= 1e-15 {
            break;
        }
    }
    best
}

/// The KKT residual at `x = (u, t, λ, κ, η, ν)` (module docs).
fn residual<const D: usize>(g: &Guess<D>, x: &DVector<f64>, model: &Model<D>) -> DVector<f64> {
    let u: [f64; D] = std::array::from_fn(|r| x[r]);
    let (pieces, ties) = model;
    let lin = linear_grads(ties, g);
    let (k, l) = (pieces.len(), lin.len());
    let nu = x[D + 1 + k + l];
    let mut f = DVector::<f64>::zeros(D + 1 + k + l + 1);
    for r in 0..D {
        let mut s = -2.0 * nu * u[r];
        for (c, p) in pieces.iter().enumerate() {
            s += x[D + 1 + c] * p.grad[r];
        }
        for (c, e) in lin.iter().enumerate() {
            s += x[D + 1 + k + c] * e[r];
        }
        f[r] = s;
    }
    f[D] = (0..k).map(|c| x[D + 1 + c]).sum::<f64>() - 1.0;
    for (c, p) in pieces.iter().enumerate() {
        f[D + 1 + c] = p.value - x[D];
    }
    for (c, t) in ties.iter().enumerate() {
        f[D + 1 + k + c] = t.value;
    }
    for (c, e) in g.rows.iter().enumerate() {
        f[D + 1 + k + ties.len() + c] = dot(e, &u);
    }
    f[D + 1 + k + l] = u.iter().map(|v| v * v).sum::<f64>() - 1.0;
    f
}

/// The Jacobian of [`residual`] in `x` (rows in its order, columns `u, t, λ, κ, η, ν`).
fn jacobian<const D: usize>(
    g: &Guess<D>,
    x: &DVector<f64>,
    model: &Model<D>,
) -> Option<DMatrix<f64>> {
    let u: [f64; D] = std::array::from_fn(|r| x[r]);
    let (pieces, ties) = model;
    let lin = linear_grads(ties, g);
    let (k, l) = (pieces.len(), lin.len());
    let n = D + 1 + k + l + 1;
    let nu = x[D + 1 + k + l];
    let mut j = DMatrix::<f64>::zeros(n, n);
    for r in 0..D {
        for q in 0..D {
            let mut h = if r == q { -2.0 * nu } else { 0.0 };
            for (c, p) in pieces.iter().enumerate() {
                h += x[D + 1 + c] * p.hess[r][q];
            }
            j[(r, q)] = h;
        }
        for (c, p) in pieces.iter().enumerate() {
            j[(r, D + 1 + c)] = p.grad[r];
            j[(D + 1 + c, r)] = p.grad[r];
        }
        for (c, e) in lin.iter().enumerate() {
            j[(r, D + 1 + k + c)] = e[r];
            j[(D + 1 + k + c, r)] = e[r];
        }
        j[(r, n - 1)] = -2.0 * u[r];
        j[(n - 1, r)] = 2.0 * u[r];
    }
    for c in 0..k {
        j[(D, D + 1 + c)] = 1.0;
        j[(D + 1 + c, D)] = -1.0;
    }
    j.iter().all(|v| v.is_finite()).then_some(j)
}
