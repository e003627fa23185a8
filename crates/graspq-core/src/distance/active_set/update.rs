//! One change of the active set after a converged Newton solve: dual feasibility (negative
//! multipliers leave), flat terms whose combination leaves `W_i` (eqs. 1–4), the `W_c^M` switch
//! (eqs. 39–40), and the most violated contact joining.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use super::terms::{Con, flat_dims, in_cone, rows, rows_of};
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::linalg::{norm, scale};
/// One active-set change after a converged Newton solve, or `None` at a KKT point.
pub(super) fn update<const D: usize>(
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
