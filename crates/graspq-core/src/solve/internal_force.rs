//! A certificate of force closure by a strictly internal force: the grasp is force closure
//! exactly when its grasp matrix is onto and some contact forces strictly inside their friction
//! cones (ZQ eqs. 1–4) balance each other, `Σ G_i x_i = 0` (every wrench `w = G y` is then
//! `G(x + εy)/ε` with `x + εy` still inside the cones). Used for the upper bound of the minimal
//! friction `μ*` (`wrench::min_friction`).
//!
//! In the unit-cone variables of `contact_forces` (`x_i = (f_n, g, σ)`, wrench
//! `f_n a + μ g_1 b + μ g_2 c + μ_s σ s`) the largest margin `τ` is an SOCP:
//!
//! ```text
//! maximise τ  s.t.  Σ G_i x_i = 0,  Σ f_n = 1,
//!                   f_n − τ ≥ 0 (FPC),  ‖g‖ ≤ f_n − τ (PCwF),
//!                   ‖g‖ ≤ ρ, ρ ± σ ≤ f_n − τ (SFCl),  ‖(g, σ)‖ ≤ f_n − τ (SFCe).
//! ```
//!
//! The solver's answer is only a candidate. It is checked in closed form: its equality residual
//! `r` is removed by the least-norm correction `δ = Mᵀ(MMᵀ)⁻¹(−r)` (`M` the matrix of all the
//! generator columns, solved by its SVD), and the corrected forces must lie inside their cones with a margin that
//! exceeds what the remaining rounding residual could need, `‖r'‖/σ_min(M)`.
use super::maximise::maximise;
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use clarabel::solver::SupportedConeT::{NonnegativeConeT, SecondOrderConeT, ZeroConeT};
use nalgebra::{DMatrix, DVector};

/// One contact's variables: `f_n`, the tangential pair (if `μ > 0`), `σ` (if `μ_s > 0`), and
/// SFCl's auxiliary `ρ`.
struct Vars {
    fn_: usize,
    g: Option<[usize; 2]>,
    sigma: Option<usize>,
    rho: Option<usize>,
}

/// Whether the contacts at friction `mu` (for every frictional contact; `μ_s` kept) are force
/// closure, shown by a verified strictly internal force. `false` means only "not shown".
pub(crate) fn internal_force_certifies<const D: usize>(
    cols: &[ContactColumns<D>],
    mu: f64,
) -> bool {
    let mut n = 0;
    let mut next = || {
        n += 1;
        n - 1
    };
    let vars: Vec<Vars> = cols
        .iter()
        .map(|c| {
            let fn_ = next();
            let frictional = c.model != ContactModel::Fpc && mu > 0.0;
            let g = frictional.then(|| [next(), next()]);
            let soft = c.model.is_soft() && c.model.mu_s() > 0.0;
            let sigma = soft.then(&mut next);
            let rho = (soft && matches!(c.model, ContactModel::Sfcl { .. }) && g.is_some())
                .then(&mut next);
            Vars { fn_, g, sigma, rho }
        })
        .collect();
    let tau = next();
    let nvar = n;
    // the generator columns (wrench of each force variable)
    let mut gens: Vec<(usize, [f64; D])> = Vec::new();
    for (c, v) in cols.iter().zip(&vars) {
        gens.push((v.fn_, c.a));
        if let Some([g1, g2]) = v.g {
            gens.push((g1, c.b.map(|x| mu * x)));
            gens.push((g2, c.c.map(|x| mu * x)));
        }
        if let Some(s) = v.sigma {
            let mu_s = c.model.mu_s();
            gens.push((s, c.s.map(|x| mu_s * x)));
        }
    }
    // rows of A x + slack = b
    let (mut ri, mut ci, mut vals, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0usize;
    let mut put = |entries: &[(usize, f64)], rhs: f64, row: &mut usize| {
        for &(k, x) in entries {
            if x != 0.0 {
                ri.push(*row);
                ci.push(k);
                vals.push(x);
            }
        }
        b.push(rhs);
        *row += 1;
    };
    // Σ G_i x_i = 0 and Σ f_n = 1 (zero cone)
    for r in 0..D {
        let e: Vec<(usize, f64)> = gens.iter().map(|(k, col)| (*k, col[r])).collect();
        put(&e, 0.0, &mut row);
    }
    let sum: Vec<(usize, f64)> = vars.iter().map(|v| (v.fn_, 1.0)).collect();
    put(&sum, 1.0, &mut row);
    let mut cones = vec![ZeroConeT(D + 1)];
    // non-negative rows: slack = f_n − τ (− ρ ∓ σ) ≥ 0, as −(...) x ≤ 0
    let mut nonneg = 0;
    for v in &vars {
        match (v.rho, v.sigma) {
            (Some(rho), Some(s)) => {
                for sign in [1.0, -1.0] {
                    put(
                        &[(v.fn_, -1.0), (tau, 1.0), (rho, 1.0), (s, sign)],
                        0.0,
                        &mut row,
                    );
                    nonneg += 1;
                }
            }
            (None, Some(s)) if v.g.is_none() => {
                // a soft finger without friction: |σ| ≤ f_n − τ
                for sign in [1.0, -1.0] {
                    put(&[(v.fn_, -1.0), (tau, 1.0), (s, sign)], 0.0, &mut row);
                    nonneg += 1;
                }
            }
            _ if v.g.is_none() => {
                put(&[(v.fn_, -1.0), (tau, 1.0)], 0.0, &mut row);
                nonneg += 1;
            }
            _ => {}
        }
    }
    cones.push(NonnegativeConeT(nonneg));
    // second-order cones: (lead, g, [σ]) with lead = f_n − τ, or ρ for SFCl
    for v in &vars {
        let Some([g1, g2]) = v.g else { continue };
        let mut len = 3;
        match v.rho {
            Some(rho) => put(&[(rho, -1.0)], 0.0, &mut row),
            None => put(&[(v.fn_, -1.0), (tau, 1.0)], 0.0, &mut row),
        }
        put(&[(g1, -1.0)], 0.0, &mut row);
        put(&[(g2, -1.0)], 0.0, &mut row);
        if let (Some(s), None) = (v.sigma, v.rho) {
            put(&[(s, -1.0)], 0.0, &mut row);
            len += 1;
        }
        cones.push(SecondOrderConeT(len));
    }
    let Some(x) = maximise(row, nvar, (ri, ci, vals), &b, &cones, tau) else {
        return false;
    };
    x[tau] > 0.0 && verify(cols, &vars, &gens, &x)
}

/// The closed-form check of a candidate internal force (module docs).
fn verify<const D: usize>(
    cols: &[ContactColumns<D>],
    vars: &[Vars],
    gens: &[(usize, [f64; D])],
    x: &[f64],
) -> bool {
    let m = DMatrix::<f64>::from_fn(D, gens.len(), |r, k| gens[k].1[r]);
    let residual = |x: &[f64]| -> DVector<f64> {
        DVector::from_fn(D, |r, _| gens.iter().map(|(k, col)| col[r] * x[*k]).sum())
    };
    if gens.len() < D {
        return false; // fewer columns than wrench dimensions: never onto
    }
    let svd = m.svd(true, true);
    let s = &svd.singular_values;
    let (smax, smin) = (s.max(), s.min());
    if smin.is_nan() || smin <= 1e-12 * smax {
        return false; // not onto (to rounding): never force closure
    }
    // the least-norm correction, from the same factorisation (M is onto)
    let Ok(delta) = svd.solve(&(-residual(x)), 0.0) else {
        return false;
    };
    let mut xc = x.to_vec();
    for (j, (k, _)) in gens.iter().enumerate() {
        xc[*k] += delta[j];
    }
    // the smallest margin of the corrected forces inside their cones
    let mut margin = f64::INFINITY;
    for (c, v) in cols.iter().zip(vars) {
        let f = xc[v.fn_];
        let g = v.g.map_or(0.0, |[g1, g2]| xc[g1].hypot(xc[g2]));
        let sg = v.sigma.map_or(0.0, |s| xc[s].abs());
        let inside = match c.model {
            ContactModel::Sfce { .. } => f - g.hypot(sg),
            _ => f - g - sg,
        };
        margin = margin.min(inside);
    }
    // what the rounding residual left could need, with the products' rounding
    let scale: f64 = gens
        .iter()
        .map(|(k, col)| col.iter().map(|v| v.abs()).sum::<f64>() * xc[*k].abs())
        .sum();
    let left = residual(&xc).norm() + 1e-15 * scale;
    margin > 0.0 && margin.is_finite() && left < 0.5 * smin * margin
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench_set::contact::SpatialContact;
    use crate::wrench_set::grasp_matrix::SpatialGrasp;
    use crate::wrench_set::grasp_matrix::TorqueFrame;
    use nalgebra::Vector3;

    /// Two soft fingers with normals tilted by `θ` from their line need `μ = tan θ`: a strictly
    /// internal force exists just above it and none just below.
    #[test]
    fn a_tilted_soft_pair_is_shown_just_above_tan_theta() {
        let theta: f64 = 0.5;
        let n1 = Vector3::new(theta.cos(), theta.sin(), 0.0);
        let n2 = Vector3::new(-theta.cos(), theta.sin(), 0.0);
        let m = ContactModel::Sfce { mu: 1.0, mu_s: 0.2 };
        let cs = vec![
            SpatialContact::new(Vector3::new(-1.0, 0.0, 0.0), n1, m, None).unwrap(),
            SpatialContact::new(Vector3::new(1.0, 0.0, 0.0), n2, m, None).unwrap(),
        ];
        let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        let cols = g.columns();
        assert!(internal_force_certifies(cols, theta.tan() * (1.0 + 1e-8)));
        assert!(!internal_force_certifies(cols, theta.tan() * (1.0 - 1e-8)));
        assert!(!internal_force_certifies(cols, 0.1));
    }

    /// Two point contacts in space are never force closure, whatever `μ`: no contact force
    /// makes a torque about the line through them, so the grasp matrix is not onto.
    #[test]
    fn two_point_contacts_are_never_shown() {
        let cs = vec![
            SpatialContact::pcwf(Vector3::new(-1.0, 0.0, 0.0), Vector3::x(), 1.0).unwrap(),
            SpatialContact::pcwf(Vector3::new(1.0, 0.0, 0.0), -Vector3::x(), 1.0).unwrap(),
        ];
        let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        for mu in [0.5, 10.0, 1e6] {
            assert!(!internal_force_certifies(g.columns(), mu), "μ = {mu}");
        }
    }
}
