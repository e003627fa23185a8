//! The support function of a section of a grasp wrench set, as an SOCP: for the contacts'
//! columns (ZQ eq. 41's `G_i`), a matrix `T` (`D × k`) and a direction `y ∈ ℝᵏ`,
//!
//! ```text
//! h(y) = max yᵀv  subject to  Σ_i G_i x_i = T v,  x_i ∈ K_i (ZQ eqs. 1–4),
//!        Σ f_n ≤ 1 (W_c^1, eq. 38) or every f_n ≤ 1 (W_c^M, eqs. 39–40),
//! ```
//!
//! on the conic model of [`super::contact_forces`] (the same variables, unit cones and scaling
//! of the torque rows by the largest moment arm). The callers scale `W` and `T` to about unit
//! size first.
use super::contact_forces::{NormalBound, arm, contact_model, run};
use crate::wrench_set::aggregate::Criterion;
use crate::wrench_set::grasp_matrix::ContactColumns;
use clarabel::solver::SolverStatus;

/// The maximiser `v` and value `yᵀv` of the SOCP above, or `None` if clarabel stopped without
/// an answer. `t` holds the `D` rows of `T`, `force_rows` is 3 (spatial) or 2 (planar).
pub(crate) fn section_support<const D: usize>(
    cols: &[ContactColumns<D>],
    force_rows: usize,
    t: &[Vec<f64>],
    y: &[f64],
    criterion: Criterion,
) -> Option<(f64, Vec<f64>)> {
    let k = y.len();
    let l = arm(cols, force_rows);
    let (mut m, layouts) = contact_model(cols, force_rows, l, k);
    let v0 = m.n - k;
    // Σ G_i x_i − T v = 0, with the model's torque rows divided by l
    for (r, row) in t.iter().enumerate() {
        let unit = if r < force_rows { 1.0 } else { 1.0 / l };
        for (j, &x) in row.iter().enumerate() {
            if x != 0.0 {
                m.ri.push(r);
                m.ci.push(v0 + j);
                m.vals.push(-x * unit);
            }
        }
    }
    m.bound_normals(&layouts, NormalBound::of(criterion));
    let mut q = vec![0.0; m.n];
    for (qj, &yj) in q[v0..].iter_mut().zip(y) {
        *qj = -yj;
    }
    let (x, _, _, status) = run(&m, &q)?;
    match status {
        SolverStatus::Solved | SolverStatus::AlmostSolved if x.iter().all(|v| v.is_finite()) => {
            let v = x[v0..].to_vec();
            let h = v.iter().zip(y).map(|(a, b)| a * b).sum();
            Some((h, v))
        }
        _ => None,
    }
}
