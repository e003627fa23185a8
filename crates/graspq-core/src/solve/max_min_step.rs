//! One step of a sequential linear program for `max_u min_i φ_i(u)`: the linearised pieces
//! `φ_i + g_iᵀδ`, the linearised constraints `c_j + h_jᵀδ ≥ 0`, a step `δ` orthogonal to `u`
//! inside the box `|δ_k| ≤ Δ`:
//!
//! ```text
//! maximise t  subject to  t ≤ φ_i + g_iᵀδ (every piece),  c_j + h_jᵀδ ≥ 0,  uᵀδ = 0,  |δ| ≤ Δ.
//! ```
//!
//! Used to polish the witness of the minimal friction `μ*` (`wrench::min_friction`), whose
//! optimum is a kink where several contacts' ratios tie: the linear model is exact there to
//! first order, so the steps converge fast where a fixed-point iteration crawls.
use super::maximise::maximise;
use clarabel::solver::SupportedConeT::{NonnegativeConeT, ZeroConeT};

/// The step `δ` and the model's value `t`, or `None` if the solver gave no answer.
pub(crate) fn max_min_step(
    pieces: &[(f64, Vec<f64>)],
    constraints: &[(f64, Vec<f64>)],
    u: &[f64],
    trust: f64,
) -> Option<(Vec<f64>, f64)> {
    let d = u.len();
    let n = d + 1; // δ, then t
    let (mut ri, mut ci, mut vals, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    let put = |row: usize,
               col: usize,
               x: f64,
               ri: &mut Vec<usize>,
               ci: &mut Vec<usize>,
               vals: &mut Vec<f64>| {
        if x != 0.0 {
            ri.push(row);
            ci.push(col);
            vals.push(x);
        }
    };
    // uᵀδ = 0
    for (k, &x) in u.iter().enumerate() {
        put(row, k, x, &mut ri, &mut ci, &mut vals);
    }
    b.push(0.0);
    row += 1;
    let mut nonneg = 0;
    // t − g_iᵀδ ≤ φ_i
    for (phi, g) in pieces {
        for (k, &x) in g.iter().enumerate() {
            put(row, k, -x, &mut ri, &mut ci, &mut vals);
        }
        put(row, d, 1.0, &mut ri, &mut ci, &mut vals);
        b.push(*phi);
        row += 1;
        nonneg += 1;
    }
    // −h_jᵀδ ≤ c_j
    for (c, h) in constraints {
        for (k, &x) in h.iter().enumerate() {
            put(row, k, -x, &mut ri, &mut ci, &mut vals);
        }
        b.push(*c);
        row += 1;
        nonneg += 1;
    }
    // ±δ_k ≤ Δ
    for k in 0..d {
        for sign in [1.0, -1.0] {
            put(row, k, sign, &mut ri, &mut ci, &mut vals);
            b.push(trust);
            row += 1;
            nonneg += 1;
        }
    }
    let cones = [ZeroConeT(1), NonnegativeConeT(nonneg)];
    let x = maximise(row, n, (ri, ci, vals), &b, &cones, d)?;
    Some((x[..d].to_vec(), x[d]))
}
