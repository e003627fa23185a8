//! The subproblem of the minimal friction `μ*` (`wrench::min_friction`) as a second-order cone
//! program: the direction `u` in the unit ball that maximises the smallest weighted support
//! value of the contacts' wrench sets at friction `μ` (ZQ eqs. 42–45),
//!
//! ```text
//! maximise s  subject to  ‖u‖ ≤ 1,  q_i(u; μ) ≥ s / w_i  (every contact i),
//! ```
//!
//! with `f = a_i·u`, `ψ = ‖B_iᵀu‖`, `σ = s_i·u` and each `q_i ≥ s/w_i` a cone:
//!
//! * FPC: `f − s/w ≥ 0`;
//! * PCwF: `‖μ B_iᵀu‖ ≤ f − s/w` (a 3-D second-order cone);
//! * SFCl: `‖μ B_iᵀu‖ ≤ f − s/w` and `f − s/w ± μ_s σ ≥ 0`;
//! * SFCe: `‖(μ B_iᵀu, μ_s σ)‖ ≤ f − s/w` (a 4-D second-order cone).
//!
//! An interior-point solve reaches the optimum to about `1e−12` of the data (of order one in the
//! invariant columns), where the GJK iteration of the distance stops about `1e−8` short near
//! `μ*`: this is what lets the fractional iteration of `μ*` close to `1e−9`.
use super::maximise::maximise;
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use clarabel::solver::SupportedConeT::{NonnegativeConeT, SecondOrderConeT, ZeroConeT};

/// One row of `A x + slack = b`: the entries `(column, value)` and `b`.
type Row = (Vec<(usize, f64)>, f64);

/// The maximising `u` (length `≤ 1`) and its value `s`, or `None` if clarabel gave no answer.
/// `weights` are the `w_i > 0`; `orthogonal` are vectors `e` with the extra conditions
/// `e·u = 0` (a contact whose whole wrench set lies on the hyperplane `u⊥`).
pub(crate) fn separating_direction<const D: usize>(
    cols: &[ContactColumns<D>],
    mu: f64,
    weights: &[f64],
    orthogonal: &[[f64; D]],
) -> Option<([f64; D], f64)> {
    let s_col = D;
    // the cone "f − s/w" row of contact i, as slack = b − A x
    let lead = |c: &ContactColumns<D>, w: f64| -> Row {
        let mut e: Vec<(usize, f64)> = (0..D).map(|k| (k, -c.a[k])).collect();
        e.push((s_col, 1.0 / w));
        (e, 0.0)
    };
    let lin =
        |v: &[f64; D], scale: f64| -> Row { ((0..D).map(|k| (k, -scale * v[k])).collect(), 0.0) };
    let mut nonneg: Vec<Row> = Vec::new();
    let mut socs: Vec<Vec<Row>> = Vec::new();
    for (c, &w) in cols.iter().zip(weights) {
        match c.model {
            ContactModel::Fpc => nonneg.push(lead(c, w)),
            ContactModel::Pcwf { .. } | ContactModel::Sfcl { .. } | ContactModel::Sfce { .. } => {
                let mut cone = vec![lead(c, w)];
                if mu > 0.0 {
                    cone.push(lin(&c.b, mu));
                    cone.push(lin(&c.c, mu));
                }
                let mu_s = c.model.mu_s();
                if mu_s > 0.0 {
                    match c.model {
                        ContactModel::Sfce { .. } => cone.push(lin(&c.s, mu_s)),
                        _ => {
                            for sign in [1.0, -1.0] {
                                let (mut e, b) = lead(c, w);
                                for (k, x) in e.iter_mut().take(D) {
                                    *x -= sign * mu_s * c.s[*k];
                                }
                                nonneg.push((e, b));
                            }
                        }
                    }
                }
                if cone.len() == 1 {
                    nonneg.extend(cone);
                } else {
                    socs.push(cone);
                }
            }
        }
    }
    // ‖u‖ ≤ 1
    let mut ball = vec![(vec![], 1.0)];
    ball.extend((0..D).map(|k| (vec![(k, -1.0)], 0.0)));
    socs.push(ball);

    let (mut ri, mut ci, mut vals, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut cones = vec![ZeroConeT(orthogonal.len()), NonnegativeConeT(nonneg.len())];
    let mut row = 0;
    let mut put = |r: &Row, row: &mut usize| {
        for &(k, x) in &r.0 {
            if x != 0.0 {
                ri.push(*row);
                ci.push(k);
                vals.push(x);
            }
        }
        b.push(r.1);
        *row += 1;
    };
    for e in orthogonal {
        put(&((0..D).map(|k| (k, e[k])).collect(), 0.0), &mut row);
    }
    for r in &nonneg {
        put(r, &mut row);
    }
    for cone in &socs {
        for r in cone {
            put(r, &mut row);
        }
        cones.push(SecondOrderConeT(cone.len()));
    }
    let x = maximise(row, D + 1, (ri, ci, vals), &b, &cones, s_col)?;
    Some((std::array::from_fn(|k| x[k]), x[s_col]))
}
