//! The ratios of the minimal friction `μ*` ([`crate::load::min_friction`]) and their derivatives.
//!
//! Contact `i`'s support function (ZQ eqs. 42–45) with `f = a_i·u`, `ψ = ‖B_iᵀu‖`
//! (`B_i = [b_i c_i]`) and `σ = s_i·u` is non-negative at friction `μ` exactly while
//! `μ ≤ ρ_i(u)`, where
//!
//! * `ρ_i = f/ψ` for PCwF, and for SFCl when `f ≥ μ_s|σ|`;
//! * `ρ_i = N/ψ`, `N = (f² − μ_s²σ²)^½`, for SFCe when `f ≥ μ_s|σ|`;
//! * `ρ_i = +∞` where `ψ = 0` (and FPC), `−∞` where the μ-free part `f ≥ μ_s|σ|` fails.
//!
//! [`ratio_model`] gives every finite ratio with its gradient and Hessian (a *piece*) and every
//! μ-free part that can bind with its gradient (a *tie*, linear in `u` on each side of
//! `σ = 0`). With `p = ∇ψ = (b·u b + c·u c)/ψ` and `∇²ψ = (bbᵀ + ccᵀ − ppᵀ)/ψ`,
//!
//! `∇ρ = ∇N/ψ − N p/ψ²`,
//! `∇²ρ = ∇²N/ψ − (∇N pᵀ + p ∇Nᵀ)/ψ² + 2N ppᵀ/ψ³ − N ∇²ψ/ψ²`,
//!
//! with `N = f`, `∇N = a`, `∇²N = 0` (PCwF, SFCl) or `∇N = (f a − μ_s²σ s)/N`,
//! `∇²N = (aaᵀ − μ_s² ssᵀ − ∇N∇Nᵀ)/N` (SFCe).
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::{dot, norm};

/// `ψ_i(u) = ‖B_iᵀu‖` (zero for FPC).
pub(crate) fn psi<const D: usize>(c: &ContactColumns<D>, u: &[f64; D]) -> f64 {
    if c.model == ContactModel::Fpc {
        return 0.0;
    }
    dot(&c.b, u).hypot(dot(&c.c, u))
}

/// How far contact `c` is from lying flat on `u⊥` (all its columns orthogonal to `u`, so that
/// its wrench set is on the hyperplane): `max(|a·u|, ψ, μ_s|s·u|)` relative to its largest
/// column, `max(‖a‖, ‖b‖, ‖c‖, μ_s‖s‖)`.
pub(crate) fn flatness<const D: usize>(c: &ContactColumns<D>, u: &[f64; D]) -> f64 {
    let mu_s = c.model.mu_s();
    let size = [norm(&c.a), norm(&c.b), norm(&c.c), mu_s * norm(&c.s)]
        .into_iter()
        .fold(0.0, f64::max);
    let spin = mu_s * dot(&c.s, u).abs();
    dot(&c.a, u).abs().max(psi(c, u)).max(spin) / size
}

/// `ρ_i(u)`: the largest `μ` with `q_i(u; μ) ≥ 0` (module docs), `−∞` where the μ-free part
/// fails.
pub(crate) fn rho<const D: usize>(c: &ContactColumns<D>, u: &[f64; D]) -> f64 {
    let f = dot(&c.a, u);
    let spin = c.model.mu_s() * dot(&c.s, u).abs();
    if f < 0.0 || f < spin {
        return f64::NEG_INFINITY;
    }
    let p = psi(c, u);
    if c.model == ContactModel::Fpc || p == 0.0 {
        return f64::INFINITY;
    }
    match c.model {
        ContactModel::Sfce { .. } => ((f - spin) * (f + spin)).sqrt() / p,
        _ => f / p,
    }
}

/// `r(u) = min_i ρ_i(u)`.
pub(crate) fn ratio<const D: usize>(cols: &[ContactColumns<D>], u: &[f64; D]) -> f64 {
    cols.iter().map(|c| rho(c, u)).fold(f64::INFINITY, f64::min)
}

/// A finite ratio `ρ_i` at `u` with its gradient and Hessian.
#[derive(Debug, Clone)]
pub(crate) struct Piece<const D: usize> {
    /// The contact.
    pub contact: usize,
    pub value: f64,
    pub grad: [f64; D],
    pub hess: [[f64; D]; D],
}

/// A μ-free part `f − μ_s|σ| ≥ 0` (linear in `u` for a fixed sign of `σ`) with its gradient.
#[derive(Debug, Clone)]
pub(crate) struct Tie<const D: usize> {
    /// The contact.
    pub contact: usize,
    pub value: f64,
    pub grad: [f64; D],
}

fn outer<const D: usize>(x: &[f64; D], y: &[f64; D]) -> [[f64; D]; D] {
    std::array::from_fn(|r| std::array::from_fn(|k| x[r] * y[k]))
}

/// Every contact's finite ratio (a [`Piece`]) and the μ-free parts that the ratio does not
/// hold by itself (a [`Tie`]: frictionless contacts, soft fingers' spin, contacts with
/// `B_iᵀu = 0`) at `u` (module docs).
pub(crate) fn ratio_model<const D: usize>(
    cols: &[ContactColumns<D>],
    u: &[f64; D],
) -> (Vec<Piece<D>>, Vec<Tie<D>>) {
    let (mut pieces, mut ties) = (Vec::new(), Vec::new());
    for (i, c) in cols.iter().enumerate() {
        let f = dot(&c.a, u);
        let mu_s = c.model.mu_s();
        let su = dot(&c.s, u);
        let tie = Tie {
            contact: i,
            value: f - mu_s * su.abs(),
            grad: std::array::from_fn(|k| c.a[k] - mu_s * su.signum() * c.s[k]),
        };
        let p = psi(c, u);
        if c.model == ContactModel::Fpc || p.is_nan() || p <= 1e-12 * f.abs().max(1e-300) {
            ties.push(tie);
            continue;
        }
        let (bu, cu) = (dot(&c.b, u), dot(&c.c, u));
        let dp: [f64; D] = std::array::from_fn(|k| (bu * c.b[k] + cu * c.c[k]) / p);
        let (bb, cc, pp) = (outer(&c.b, &c.b), outer(&c.c, &c.c), outer(&dp, &dp));
        let d2p: [[f64; D]; D] =
            std::array::from_fn(|r| std::array::from_fn(|k| (bb[r][k] + cc[r][k] - pp[r][k]) / p));
        let (num, dnum, d2num) = match c.model {
            ContactModel::Sfce { .. } => {
                let sig = mu_s * su;
                let n = ((f - sig.abs()) * (f + sig.abs())).max(0.0).sqrt();
                if n.is_nan() || n <= 0.0 {
                    ties.push(tie);
                    continue;
                }
                let g: [f64; D] = std::array::from_fn(|k| (f * c.a[k] - sig * mu_s * c.s[k]) / n);
                let (aa, ss, gg) = (outer(&c.a, &c.a), outer(&c.s, &c.s), outer(&g, &g));
                let h = std::array::from_fn(|r| {
                    std::array::from_fn(|k| (aa[r][k] - mu_s * mu_s * ss[r][k] - gg[r][k]) / n)
                });
                (n, g, h)
            }
            _ => (f, c.a, [[0.0; D]; D]),
        };
        let grad = std::array::from_fn(|k| dnum[k] / p - num * dp[k] / (p * p));
        let (np, pn) = (outer(&dnum, &dp), outer(&dp, &dnum));
        let hess = std::array::from_fn(|r| {
            std::array::from_fn(|k| {
                d2num[r][k] / p - (np[r][k] + pn[r][k]) / (p * p)
                    + 2.0 * num * pp[r][k] / (p * p * p)
                    - num * d2p[r][k] / (p * p)
            })
        });
        pieces.push(Piece {
            contact: i,
            value: num / p,
            grad,
            hess,
        });
        if c.model.is_soft() && mu_s > 0.0 {
            ties.push(tie);
        }
    }
    (pieces, ties)
}

/// The CFS weights `1/ψ_i(u)`, with `ψ_i` floored at `1e−3` of the largest (FPC contacts and
/// contacts with no tangential component along `u` get that floor).
pub(crate) fn weights<const D: usize>(cols: &[ContactColumns<D>], u: &[f64; D]) -> Vec<f64> {
    let p: Vec<f64> = cols.iter().map(|c| psi(c, u)).collect();
    let top = p.iter().copied().fold(0.0, f64::max);
    if !(top > 0.0 && top.is_finite()) {
        return vec![1.0; cols.len()];
    }
    p.iter().map(|&x| 1.0 / x.max(1e-3 * top)).collect()
}

/// [`weights`] divided by the largest, so that the largest is `1` (the SOCP subproblem's data
/// stay of order one; the maximising direction does not change).
pub(crate) fn unit_weights<const D: usize>(cols: &[ContactColumns<D>], u: &[f64; D]) -> Vec<f64> {
    let w = weights(cols, u);
    let top = w.iter().copied().fold(0.0, f64::max);
    w.iter().map(|x| x / top).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The gradients and Hessians match central differences for every frictional model.
    #[test]
    fn derivatives_match_differences() {
        let a = [0.9, 0.1, -0.2, 0.3, 0.05, 0.1];
        let b = [0.1, 0.8, 0.2, -0.1, 0.3, 0.0];
        let c = [-0.2, 0.1, 0.7, 0.2, -0.1, 0.4];
        let s = [0.1, -0.3, 0.2, 0.5, 0.1, -0.2];
        let u = [0.8, 0.2, -0.1, 0.3, 0.1, 0.2];
        for model in [
            ContactModel::Pcwf { mu: 0.5 },
            ContactModel::Sfcl { mu: 0.5, mu_s: 0.3 },
            ContactModel::Sfce { mu: 0.5, mu_s: 0.3 },
        ] {
            let cols = [ContactColumns { a, b, c, s, model }];
            let (pieces, _) = ratio_model(&cols, &u);
            let pc = &pieces[0];
            assert!((pc.value - rho(&cols[0], &u)).abs() < 1e-14);
            let h = 1e-5;
            for k in 0..6 {
                let (mut up, mut dn) = (u, u);
                up[k] += h;
                dn[k] -= h;
                let g = (rho(&cols[0], &up) - rho(&cols[0], &dn)) / (2.0 * h);
                assert!((g - pc.grad[k]).abs() < 1e-8, "{model:?} grad {k}");
                let (gu, gd) = (ratio_model(&cols, &up).0, ratio_model(&cols, &dn).0);
                for r in 0..6 {
                    let d2 = (gu[0].grad[r] - gd[0].grad[r]) / (2.0 * h);
                    assert!((d2 - pc.hess[r][k]).abs() < 1e-7, "{model:?} hess {r} {k}");
                }
            }
        }
    }
}
