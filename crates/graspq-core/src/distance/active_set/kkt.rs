//! The KKT system of an active set (module docs of [`super`]): constraint rows, the residual
//! `[(u − Σ λ ∇g)/‖u‖ ; g(u)]` and its Jacobian with the closed-form Hessians of the support
//! functions (ZQ eqs. 46–47 differentiated once more).
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use super::terms::{Con, flat_dirs, rows_of};
use crate::wrench_set::aggregate::WrenchSet;
use crate::wrench_set::linalg::{dot, norm};
use crate::wrench_set::support::{contact_support, support_hessian};
use nalgebra::{DMatrix, DVector};
/// Every constraint row at `u` in the order of the multipliers: its value `g(u)` (`Σ h − rhs`
/// for a constraint, `dᵀu` for a flat term's tangential rows) and its gradient `∇g(u)`.
pub(super) fn constraint_rows<const D: usize>(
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
pub(super) fn kkt<const D: usize>(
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
