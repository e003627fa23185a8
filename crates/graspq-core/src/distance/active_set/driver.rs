//! The active-set runs from a first guess: first active sets (contacts near touching, the least
//! determined lying flat), the run of Newton solves and active-set changes, and the memo of
//! solved systems.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use super::newton::{initial_multipliers, newton};
use super::terms::{Con, MAX_ROWS, Term, flat_dirs, rows};
use super::update::update;
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::linalg::{dot, norm, scale};
/// Active sets solved to a KKT point of their own system, with the solution `(u, z)`.
pub(super) type Memo<const D: usize> = Vec<(Vec<Con>, [f64; D], Vec<f64>)>;

/// One active-set run from the unit `nu0` (value `h0`); the best attained `(ν, h_W(ν))` and
/// whether the run ended at a KKT point.
pub(super) fn run<const D: usize>(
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
pub(super) fn flat_variants<const D: usize>(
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
pub(super) const FLAT_FIRST: f64 = 1e-3;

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
