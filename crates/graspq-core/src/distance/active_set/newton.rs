//! Newton's method on the KKT system of a fixed active set, with least-squares and
//! Levenberg–Marquardt fallbacks, and the least-squares starting multipliers.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use super::kkt::{constraint_rows, kkt};
use super::terms::Con;
use crate::wrench_set::aggregate::WrenchSet;
use nalgebra::{DMatrix, DVector};
/// Newton's method on the KKT system of a fixed active set: the final `(u, z)` and whether
/// the residual vanished.
pub(super) fn newton<const D: usize>(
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
pub(super) fn initial_multipliers<const D: usize>(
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
