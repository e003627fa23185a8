//! The support function of a section of a grasp wrench set, as an SOCP: for the columns
//! `a_i, b_i, c_i, s_i` of the contacts (ZQ eq. 41's `G_i`), a matrix `T` (`D × k`) and a
//! direction `y ∈ ℝᵏ`,
//!
//! ```text
//! h(y) = max yᵀv  subject to  Σ_i (a_i f_i + μ_i b_i g_i1 + μ_i c_i g_i2 + μ_si s_i σ_i) = T v,
//!        (f_i, g_i, σ_i) in contact i's cone (ZQ eqs. 1–4, scaled by μ and μ_s),
//!        Σ f_i ≤ 1 (W_c^1, eq. 38) or every f_i ≤ 1 (W_c^M, eqs. 39–40).
//! ```
//!
//! The cones in the scaled variables are `f ≥ 0` (FPC), `‖g‖ ≤ f` (PCwF; in the plane
//! `|g| ≤ f`), `‖g‖ + |σ| ≤ f` (SFCl, with `ρ ≥ ‖g‖`, `ρ ± σ ≤ f`) and `‖(g, σ)‖ ≤ f` (SFCe).
//! Solved by clarabel; the callers scale the data to about unit size first.
#![allow(clippy::needless_range_loop)] // row and column loops read like the model
use crate::wrench::{ContactModel, Criterion};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT, SupportedConeT::*,
};

/// One contact's columns and law, as [`section_support`] takes them.
#[derive(Debug, Clone, Copy)]
pub struct SectionContact<'a> {
    /// Wrench of a unit normal force, tangential forces, spin (`D` entries each).
    pub a: &'a [f64],
    /// First tangential column.
    pub b: &'a [f64],
    /// Second tangential column (zero in the plane).
    pub c: &'a [f64],
    /// Spin column (soft fingers).
    pub s: &'a [f64],
    /// Friction law.
    pub model: ContactModel,
}

/// The maximiser `v` and value `yᵀv` of the SOCP above, or `None` if clarabel stopped without
/// an answer. `planar` says the wrench space is 3-D (PCwF has one tangential force).
pub fn section_support(
    contacts: &[SectionContact<'_>],
    t: &[Vec<f64>],
    y: &[f64],
    criterion: Criterion,
    planar: bool,
) -> Option<(f64, Vec<f64>)> {
    let d = t.len();
    let k = y.len();
    // variable layout: per contact [f, g1, (g2), (σ), (ρ)], then v (k)
    let mut offsets = Vec::with_capacity(contacts.len());
    let mut n = 0;
    for c in contacts {
        offsets.push(n);
        n += match c.model {
            ContactModel::Fpc => 1,
            ContactModel::Pcwf { .. } if planar => 2,
            ContactModel::Pcwf { .. } => 3,
            ContactModel::Sfce { .. } => 4,
            ContactModel::Sfcl { .. } => 5,
        };
    }
    let v0 = n;
    n += k;
    // rows, grouped by cone: equality, nonnegative, then second-order blocks
    let mut trip: Vec<(usize, usize, f64)> = Vec::new();
    let mut b: Vec<f64> = Vec::new();
    let mut cones: Vec<SupportedConeT<f64>> = Vec::new();
    // Σ G x − T v = 0  (s = b − A x = 0 with A = [G, −T])
    for r in 0..d {
        for (c, &o) in contacts.iter().zip(&offsets) {
            let (mu, mu_s) = (c.model.mu(), c.model.mu_s());
            let mut put = |j: usize, x: f64| {
                if x != 0.0 {
                    trip.push((r, j, x));
                }
            };
            put(o, c.a[r]);
            match c.model {
                ContactModel::Fpc => {}
                ContactModel::Pcwf { .. } if planar => put(o + 1, mu * c.b[r]),
                _ => {
                    put(o + 1, mu * c.b[r]);
                    put(o + 2, mu * c.c[r]);
                    if c.model.is_soft() {
                        put(o + 3, mu_s * c.s[r]);
                    }
                }
            }
        }
        for j in 0..k {
            if t[r][j] != 0.0 {
                trip.push((r, v0 + j, -t[r][j]));
            }
        }
        b.push(0.0);
    }
    cones.push(ZeroConeT(d));
    let mut row = d;
    let mut nonneg = 0;
    let mut lin = |trip: &mut Vec<(usize, usize, f64)>,
                   b: &mut Vec<f64>,
                   terms: &[(usize, f64)],
                   rhs: f64| {
        // s = rhs − Σ coef·x ≥ 0
        for &(j, x) in terms {
            trip.push((row, j, x));
        }
        b.push(rhs);
        row += 1;
        nonneg += 1;
    };
    match criterion {
        Criterion::W1 => {
            let terms: Vec<(usize, f64)> = offsets.iter().map(|&o| (o, 1.0)).collect();
            lin(&mut trip, &mut b, &terms, 1.0);
        }
        Criterion::WM => {
            for &o in &offsets {
                lin(&mut trip, &mut b, &[(o, 1.0)], 1.0);
            }
        }
    }
    let mut socs: Vec<Vec<usize>> = Vec::new();
    for (c, &o) in contacts.iter().zip(&offsets) {
        match c.model {
            ContactModel::Fpc => lin(&mut trip, &mut b, &[(o, -1.0)], 0.0),
            ContactModel::Pcwf { .. } if planar => {
                lin(&mut trip, &mut b, &[(o, -1.0), (o + 1, 1.0)], 0.0);
                lin(&mut trip, &mut b, &[(o, -1.0), (o + 1, -1.0)], 0.0);
            }
            ContactModel::Pcwf { .. } => socs.push(vec![o, o + 1, o + 2]),
            ContactModel::Sfce { .. } => socs.push(vec![o, o + 1, o + 2, o + 3]),
            ContactModel::Sfcl { .. } => {
                // ρ ± σ ≤ f, ‖g‖ ≤ ρ
                lin(
                    &mut trip,
                    &mut b,
                    &[(o, -1.0), (o + 4, 1.0), (o + 3, 1.0)],
                    0.0,
                );
                lin(
                    &mut trip,
                    &mut b,
                    &[(o, -1.0), (o + 4, 1.0), (o + 3, -1.0)],
                    0.0,
                );
                socs.push(vec![o + 4, o + 1, o + 2]);
            }
        }
    }
    cones.push(NonnegativeConeT(nonneg));
    for s in &socs {
        for &j in s {
            trip.push((row, j, -1.0));
            b.push(0.0);
            row += 1;
        }
        cones.push(SecondOrderConeT(s.len()));
    }
    let (ri, (ci, vals)): (Vec<usize>, (Vec<usize>, Vec<f64>)) =
        trip.into_iter().map(|(r, c, x)| (r, (c, x))).unzip();
    let a = CscMatrix::new_from_triplets(row, n, ri, ci, vals);
    let p = CscMatrix::zeros((n, n));
    let mut q = vec![0.0; n];
    for j in 0..k {
        q[v0 + j] = -y[j];
    }
    let settings = DefaultSettings {
        verbose: false,
        max_threads: 1,
        tol_gap_abs: 1e-11,
        tol_gap_rel: 1e-11,
        tol_feas: 1e-11,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).ok()?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let v = solver.solution.x[v0..].to_vec();
            let h = v.iter().zip(y).map(|(a, b)| a * b).sum();
            Some((h, v))
        }
        _ => None,
    }
}
