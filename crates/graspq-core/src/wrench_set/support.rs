//! Support functions of the primitive contact wrench sets `W_i` (ZQ eqs. 41–45, 48) and their
//! minimisers, which are the gradients of eqs. 46–47.
//!
//! ZQ's `q_{W_i}(u) = min_{x∈W_i} uᵀx` (eq. 9) is concave; its (super)gradient at `u` is the
//! minimising wrench `x*(u)` itself (Danskin), which is what eqs. 46–47 compute entry by entry:
//! `∂q/∂u_l = Σ_h ∂q/∂d_h · G_{lh}`. The geometric algorithms use the max form
//! `h_i(ν) = max_{x∈W_i} νᵀx = −q_{W_i}(−ν)` and its maximiser (the *support mapping*).
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::{axpy, dot, scale};

/// How each friction cone is represented.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Cone {
    /// The exact cones of eqs. (1)–(4), support functions in closed form (eqs. 42–45).
    #[default]
    Exact,
    /// N-sided pyramids (eq. 48), built as GraspIt! and Dex-Net build them: edge `j` is
    /// `n + μ(cos θ_j o + sin θ_j t)`, `θ_j = 2πj/N`. Soft fingers add the two spin tips
    /// `n ± μ_s s` (the linearised bicone; for SFCe an inner approximation of the ellipsoid).
    /// Planar PCwF cones are exactly two edges whatever `N`.
    Linearised {
        /// Number of edges `N ≥ 3`.
        edges: usize,
    },
}

impl Cone {
    /// A linearised cone of `edges` edges, checked: `3 ≤ edges ≤`
    /// [`MAX_CONE_EDGES`](crate::limits::MAX_CONE_EDGES) (`OutOfRange` below,
    /// `ResourceLimit` above).
    pub fn linearised(edges: usize) -> crate::Result<Cone> {
        if edges < 3 {
            return Err(crate::GraspqError::OutOfRange {
                item: "cone_edges".into(),
                index: 0,
                requirement: ">= 3".into(),
                value: edges as f64,
            });
        }
        crate::limits::check(
            "cone_edges",
            edges as u128,
            crate::limits::MAX_CONE_EDGES as u128,
            || format!("each support evaluation would loop over {edges} edges per contact"),
        )?;
        Ok(Cone::Linearised { edges })
    }
}

/// `h_i(ν) = max_{x∈W_i} νᵀx` and a maximiser, in closed form for the exact cones (the max-form
/// of ZQ eqs. 42–45) or by eq. 48 for linearised ones.
#[inline]
pub(crate) fn contact_support<const D: usize>(
    c: &ContactColumns<D>,
    nu: &[f64; D],
    cone: Cone,
) -> (f64, [f64; D]) {
    let d1 = dot(&c.a, nu);
    match c.model {
        ContactModel::Fpc => (d1, c.a), // eq. 42
        model => {
            let mu = model.mu();
            let d2 = dot(&c.b, nu);
            let d3 = if D == 3 { 0.0 } else { dot(&c.c, nu) };
            match cone {
                Cone::Linearised { edges } if D != 3 => linearised(c, model, d1, d2, d3, nu, edges),
                _ => exact(c, model, mu, d1, d2, d3, nu),
            }
        }
    }
}

#[inline]
fn exact<const D: usize>(
    c: &ContactColumns<D>,
    model: ContactModel,
    mu: f64,
    d1: f64,
    d2: f64,
    d3: f64,
    nu: &[f64; D],
) -> (f64, [f64; D]) {
    let tau = (d2 * d2 + d3 * d3).sqrt();
    // Rim point of the tangential circle in the direction of (d2, d3) (any rim point at a tie).
    let rim = |x0: [f64; D]| -> [f64; D] {
        if tau > 0.0 {
            let x = axpy(&x0, mu * d2 / tau, &c.b);
            axpy(&x, mu * d3 / tau, &c.c)
        } else {
            axpy(&x0, mu, &c.b)
        }
    };
    match model {
        ContactModel::Fpc => (d1, c.a),
        ContactModel::Pcwf { .. } => (d1 + mu * tau, rim(c.a)), // eq. 43
        ContactModel::Sfcl { mu_s, .. } => {
            // eq. 44: the bicone's support is on the rim or at a spin tip.
            let d4 = dot(&c.s, nu);
            let spin = mu_s * d4.abs();
            if mu * tau >= spin {
                (d1 + mu * tau, rim(c.a))
            } else {
                (d1 + spin, axpy(&c.a, mu_s.copysign(d4), &c.s))
            }
        }
        ContactModel::Sfce { mu_s, .. } => {
            // eq. 45: ellipsoid support.
            let d4 = dot(&c.s, nu);
            let e = (mu * mu * tau * tau + mu_s * mu_s * d4 * d4).sqrt();
            if e > 0.0 {
                let x = axpy(&c.a, mu * mu * d2 / e, &c.b);
                let x = axpy(&x, mu * mu * d3 / e, &c.c);
                (d1 + e, axpy(&x, mu_s * mu_s * d4 / e, &c.s))
            } else {
                (d1, rim(c.a))
            }
        }
    }
}

#[inline]
fn linearised<const D: usize>(
    c: &ContactColumns<D>,
    model: ContactModel,
    d1: f64,
    d2: f64,
    d3: f64,
    nu: &[f64; D],
    edges: usize,
) -> (f64, [f64; D]) {
    let mu = model.mu();
    let n = edges.max(1);
    let (ds, dc) = (std::f64::consts::TAU / n as f64).sin_cos();
    let (mut s, mut co) = (0.0f64, 1.0f64);
    let mut best = (f64::NEG_INFINITY, 0.0, 0.0);
    for j in 0..n {
        let v = mu * (co * d2 + s * d3);
        if v > best.0 {
            best = (v, co, s);
        }
        // rotate by 2π/N (exact values are re-anchored every quarter turn would be overkill)
        let (s2, c2) = (s * dc + co * ds, co * dc - s * ds);
        s = s2;
        co = c2;
        if 4 * (j + 1) % n == 0 {
            // snap to the exact value on the axes when N is a multiple of 4
            let q = 4 * (j + 1) / n;
            let (sq, cq) = [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (0.0, 1.0)][q.min(4)];
            s = sq;
            co = cq;
        }
    }
    let rim = axpy(&axpy(&c.a, mu * best.1, &c.b), mu * best.2, &c.c);
    let mut out = (d1 + best.0, rim);
    if model.is_soft() {
        let mu_s = model.mu_s();
        let d4 = dot(&c.s, nu);
        if mu_s * d4.abs() > best.0 {
            out = (d1 + mu_s * d4.abs(), axpy(&c.a, mu_s.copysign(d4), &c.s));
        }
    }
    out
}

/// The derivative `∂x*/∂ν` of the support point of [`contact_support`] (the Hessian of
/// `h_i`, ZQ eqs. 46–47 differentiated once more), in closed form for the exact cones; `ν`
/// need not be unit (`x*` is homogeneous of degree 0, so this is the derivative at `ν` itself).
///
/// * FPC, planar PCwF, a soft finger at its spin tip, linearised cones: `0` (piecewise constant);
/// * PCwF on the rim: `(μ/τ) w wᵀ`, `τ = ‖(bᵀν, cᵀν)‖`, `w = (−cᵀν b + bᵀν c)/τ`;
/// * SFCe: `N (Q/e − Q y yᵀ Q/e³) Nᵀ`, `N = [b c s]`, `Q = diag(μ², μ², μ_s²)`, `y = Nᵀν`,
///   `e = √(yᵀQy)`.
///
/// `None` where `h_i` is not twice differentiable (`τ = 0`, `e = 0`, a rim/tip tie).
pub(crate) fn support_hessian<const D: usize>(
    c: &ContactColumns<D>,
    nu: &[f64; D],
    cone: Cone,
) -> Option<[[f64; D]; D]> {
    let zero = [[0.0; D]; D];
    let model = c.model;
    if model == ContactModel::Fpc || D == 3 && !model.is_soft() {
        return Some(zero);
    }
    if let Cone::Linearised { .. } = cone {
        return Some(zero);
    }
    let mu = model.mu();
    let d2 = dot(&c.b, nu);
    let d3 = if D == 3 { 0.0 } else { dot(&c.c, nu) };
    let tau = (d2 * d2 + d3 * d3).sqrt();
    let rim = |h: &mut [[f64; D]; D]| -> Option<()> {
        if tau.is_nan() || tau <= 0.0 {
            return None;
        }
        let mut w = [0.0; D];
        for r in 0..D {
            w[r] = (-d3 * c.b[r] + d2 * c.c[r]) / tau;
        }
        let k = mu / tau;
        for r in 0..D {
            for q in 0..D {
                h[r][q] = k * w[r] * w[q];
            }
        }
        Some(())
    };
    let mut h = zero;
    match model {
        ContactModel::Fpc => {}
        ContactModel::Pcwf { .. } => rim(&mut h)?,
        ContactModel::Sfcl { mu_s, .. } => {
            let spin = mu_s * dot(&c.s, nu).abs();
            let rimv = mu * tau;
            if rimv == spin {
                return None;
            }
            if rimv > spin {
                rim(&mut h)?;
            }
        }
        ContactModel::Sfce { mu_s, .. } => {
            let d4 = dot(&c.s, nu);
            let q = [mu * mu, mu * mu, mu_s * mu_s];
            let y = [d2, d3, d4];
            let e = (q[0] * d2 * d2 + q[1] * d3 * d3 + q[2] * d4 * d4).sqrt();
            if e.is_nan() || e <= 0.0 {
                return None;
            }
            let cols = [&c.b, &c.c, &c.s];
            // N Q/e Nᵀ − (N Q y)(N Q y)ᵀ/e³
            let mut nqy = [0.0; D];
            for j in 0..3 {
                for r in 0..D {
                    nqy[r] += cols[j][r] * q[j] * y[j];
                }
            }
            for r in 0..D {
                for s2 in 0..D {
                    let mut v = 0.0;
                    for j in 0..3 {
                        v += cols[j][r] * q[j] * cols[j][s2];
                    }
                    h[r][s2] = v / e - nqy[r] * nqy[s2] / (e * e * e);
                }
            }
        }
    }
    Some(h)
}

/// ZQ's `q_{W_i}(u)` (eqs. 42–45, or 48 linearised) and its gradient (eqs. 46–47: the minimising
/// wrench).
#[inline]
pub(crate) fn contact_q<const D: usize>(
    c: &ContactColumns<D>,
    u: &[f64; D],
    cone: Cone,
) -> (f64, [f64; D]) {
    let (h, x) = contact_support(c, &scale(-1.0, u), cone);
    (-h, x)
}

/// The `N` (plus spin tips) generators of a linearised primitive wrench set (eq. 48).
pub(crate) fn linearised_generators<const D: usize>(
    c: &ContactColumns<D>,
    edges: usize,
) -> Vec<[f64; D]> {
    let m = c.model;
    match m {
        ContactModel::Fpc => vec![c.a],
        _ if D == 3 => vec![axpy(&c.a, m.mu(), &c.b), axpy(&c.a, -m.mu(), &c.b)],
        _ => {
            let mut v: Vec<[f64; D]> = (0..edges)
                .map(|j| {
                    let th = std::f64::consts::TAU * j as f64 / edges as f64;
                    axpy(
                        &axpy(&c.a, m.mu() * th.cos(), &c.b),
                        m.mu() * th.sin(),
                        &c.c,
                    )
                })
                .collect();
            if m.is_soft() {
                v.push(axpy(&c.a, m.mu_s(), &c.s));
                v.push(axpy(&c.a, -m.mu_s(), &c.s));
            }
            v
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `∂x*/∂ν` by central differences of the closed-form support points.
    fn numeric<const D: usize>(c: &ContactColumns<D>, nu: &[f64; D]) -> [[f64; D]; D] {
        let mut h = [[0.0; D]; D];
        let step = 1e-6;
        for k in 0..D {
            let (mut p, mut m) = (*nu, *nu);
            p[k] += step;
            m[k] -= step;
            let (xp, xm) = (
                contact_support(c, &p, Cone::Exact).1,
                contact_support(c, &m, Cone::Exact).1,
            );
            for r in 0..D {
                h[r][k] = (xp[r] - xm[r]) / (2.0 * step);
            }
        }
        h
    }

    fn columns<const D: usize>(model: ContactModel, seed: u64) -> ContactColumns<D> {
        // a deterministic pseudo-random column set (no geometry needed for the identity)
        let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut v = || std::array::from_fn(|_| next());
        ContactColumns {
            a: v(),
            b: v(),
            c: if D == 3 { [0.0; D] } else { v() },
            s: v(),
            model,
        }
    }

    #[test]
    fn support_hessian_matches_differences_of_the_support_points() {
        let models = [
            ContactModel::Fpc,
            ContactModel::Pcwf { mu: 0.5 },
            ContactModel::Sfcl { mu: 0.4, mu_s: 0.3 },
            ContactModel::Sfce { mu: 0.6, mu_s: 0.2 },
        ];
        let mut checked = 0;
        for (i, &model) in models.iter().enumerate() {
            for seed in 0..20u64 {
                let c6: ContactColumns<6> = columns(model, seed * 7 + i as u64);
                let nu6: [f64; 6] = columns::<6>(model, seed + 1000).a;
                let c3: ContactColumns<3> = columns(model, seed * 5 + i as u64);
                let nu3: [f64; 3] = columns::<3>(model, seed + 2000).a;
                if let Some(h) = support_hessian(&c6, &nu6, Cone::Exact) {
                    let n = numeric(&c6, &nu6);
                    for r in 0..6 {
                        for k in 0..6 {
                            assert!(
                                (h[r][k] - n[r][k]).abs() < 1e-5 * (1.0 + n[r][k].abs()),
                                "{model:?} seed {seed}: H[{r}][{k}] = {} vs {}",
                                h[r][k],
                                n[r][k]
                            );
                        }
                    }
                    checked += 1;
                }
                if let Some(h) = support_hessian(&c3, &nu3, Cone::Exact) {
                    let n = numeric(&c3, &nu3);
                    for r in 0..3 {
                        for k in 0..3 {
                            assert!((h[r][k] - n[r][k]).abs() < 1e-5 * (1.0 + n[r][k].abs()));
                        }
                    }
                    checked += 1;
                }
            }
        }
        // every model and both dimensions are differentiable at generic directions
        assert_eq!(checked, 160);
        // the rim of a friction disc has curvature, a frictionless contact none
        let c: ContactColumns<6> = columns(ContactModel::Pcwf { mu: 0.5 }, 3);
        let h = support_hessian(&c, &[1.0, 0.2, -0.3, 0.4, 0.1, 0.5], Cone::Exact).unwrap();
        assert!(h.iter().flatten().any(|v| v.abs() > 1e-3));
        let lin = Cone::Linearised { edges: 8 };
        assert_eq!(support_hessian(&c, &[1.0; 6], lin), Some([[0.0; 6]; 6]));
        // at the apex of the polar cone (ν normal to the disc) there is no Hessian
        let mut apex: ContactColumns<6> = columns(ContactModel::Pcwf { mu: 0.5 }, 4);
        apex.b = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        apex.c = [0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(
            support_hessian(&apex, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0], Cone::Exact),
            None
        );
    }
}
