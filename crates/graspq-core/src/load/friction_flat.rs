//! Witnesses of the minimal friction `μ*` ([`crate::load::min_friction`]) on which whole contacts lie
//! flat: directions `u` orthogonal to every column of a contact (`a_i·u = b_i·u = c_i·u = 0`,
//! and `s_i·u = 0` for a soft finger), so that `q_i(u; μ) = 0` for every `μ` (ZQ eqs. 42–45):
//! the contact's whole wrench set lies on the hyperplane `u⊥` and never separates `u` from the
//! origin. There `ρ_i` is `0/0`, and the fractional iteration, which moves through directions
//! where every `ρ_i` is finite, cannot reach such a `u`, yet `r` is largest there.
//!
//! * One flat contact `j`: the same fractional iteration restricted to `u ⊥ span_j`
//!   ([`flat_rounds`]).
//! * Two flat point contacts `j, k` with friction: their column spans are the forces through
//!   `p_j` and through `p_k`, which share the force along the line `p_j p_k`, so their sum has
//!   rank `D − 1` and `u` is its normal: the twist about the line through the two contacts
//!   ([`pair_witness`]). Only the other contacts resist it, and its value is
//!   `min_{i ≠ j, k} ρ_i(u)` in closed form. This is why three point contacts often need more
//!   friction than the smooth maximiser suggests.
//!
//! A flat contact's `f` and `ψ` at such a `u` are rounding noise; its value is taken as `+∞`
//! when both are below `1e−12` of its columns (the value is exact to rounding, as every lower
//! bound of `μ*`).
use crate::load::friction_newton::{flat_rows, witness};
use crate::load::friction_ratio::{flatness, rho};
use crate::load::friction_socp::socp_rounds;
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use nalgebra::DMatrix;

/// Flat to rounding: `|f|`, `ψ` and `μ_s|σ|` below this fraction of the contact's columns.
const FLAT: f64 = 1e-12;

/// Whether contact `c` lies flat on `u⊥` to rounding.
fn is_flat<const D: usize>(c: &ContactColumns<D>, u: &[f64; D]) -> bool {
    flatness(c, u) <= FLAT
}

/// `min_{i ∉ flat} ρ_i(u)` when the contacts of `flat` lie flat on `u⊥` to rounding.
fn flat_ratio<const D: usize>(
    cols: &[ContactColumns<D>],
    flat: &[usize],
    u: &[f64; D],
) -> Option<f64> {
    flat.iter().all(|&j| is_flat(&cols[j], u)).then(|| {
        cols.iter()
            .enumerate()
            .filter(|(i, _)| !flat.contains(i))
            .map(|(_, c)| rho(c, u))
            .fold(f64::INFINITY, f64::min)
    })
}

/// The best twist about the line through two flat frictional contacts (module docs): for every
/// pair whose columns span exactly `D − 1` dimensions, its unit normal `±u` and
/// `min_{i ≠ j, k} ρ_i(u)`. `None` if no pair gives a finite positive value.
pub(crate) fn pair_witness<const D: usize>(cols: &[ContactColumns<D>]) -> Option<(f64, [f64; D])> {
    let mut best: Option<(f64, [f64; D])> = None;
    for j in 0..cols.len() {
        for k in j + 1..cols.len() {
            if cols[j].model == ContactModel::Fpc || cols[k].model == ContactModel::Fpc {
                continue;
            }
            let rows: Vec<[f64; D]> = flat_rows(&cols[j])
                .into_iter()
                .chain(flat_rows(&cols[k]))
                .collect();
            if rows.len() < D - 1 {
                continue;
            }
            // the null vector of the rows, padded to a square matrix
            let n = rows.len().max(D);
            let m = DMatrix::<f64>::from_fn(n, D, |r, q| rows.get(r).map_or(0.0, |e| e[q]));
            let svd = m.svd(false, true);
            let Some(vt) = svd.v_t else { continue };
            let s = &svd.singular_values;
            let order: Vec<usize> = {
                let mut o: Vec<usize> = (0..s.len()).collect();
                o.sort_by(|&x, &y| s[x].total_cmp(&s[y]));
                o
            };
            let (small, next, top) = (s[order[0]], s[order[1]], s[order[s.len() - 1]]);
            if !(small <= 1e-13 * top && next > 1e-6 * top) {
                continue; // not of rank D − 1
            }
            let v: [f64; D] = std::array::from_fn(|q| vt[(order[0], q)]);
            for sign in [1.0, -1.0] {
                let u = v.map(|x| sign * x);
                if let Some(r) = flat_ratio(cols, &[j, k], &u)
                    && r > 0.0
                    && r.is_finite()
                    && best.is_none_or(|b| r > b.0)
                {
                    best = Some((r, u));
                }
            }
        }
    }
    best
}

/// The witnesses on which a contact lies flat (module docs, "Flat contacts"): for each
/// frictional contact `j`, the fractional iteration restricted to `u ⊥ span(a_j, b_j, c_j, s_j)`
/// on the other contacts, from `lower`; each `u` is pushed off the subspace into contact `j`'s
/// cone ([`witness`]) and judged by the closed-form `r(u)` on all contacts. The best witness
/// above `lower`, if any.
pub(crate) fn flat_rounds<const D: usize>(
    cols: &[ContactColumns<D>],
    lower: f64,
    u: &[f64; D],
    iterations: &mut usize,
) -> Option<(f64, [f64; D])> {
    let mut best: Option<(f64, [f64; D])> = None;
    for j in 0..cols.len() {
        if cols[j].model == ContactModel::Fpc {
            continue;
        }
        let rest: Vec<ContactColumns<D>> = cols
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != j)
            .map(|(_, c)| *c)
            .collect();
        let orth = flat_rows(&cols[j]);
        let (mu, v) = socp_rounds(
            &rest,
            &orth,
            lower,
            *u,
            |v| witness(cols, &[j], v),
            iterations,
        );
        if mu > lower && best.is_none_or(|b| mu > b.0) {
            best = Some((mu, v));
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench_set::contact::SpatialContact;
    use crate::wrench_set::grasp_matrix::SpatialGrasp;
    use crate::wrench_set::grasp_matrix::TorqueFrame;
    use crate::wrench_set::linalg::norm;
    use nalgebra::Vector3;

    /// Three point contacts: the twist about the line through the first two is orthogonal to
    /// both of their column spans, and its value is the third contact's ratio there.
    #[test]
    fn the_twist_about_a_line_of_two_contacts_is_a_witness() {
        let pts = [
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(-0.5, 0.8, 0.1),
            Vector3::new(-0.4, -0.9, -0.2),
        ];
        let cs: Vec<SpatialContact> = pts
            .iter()
            .map(|p| {
                SpatialContact::pcwf(*p, (-p + Vector3::new(0.1, 0.2, 0.3)).normalize(), 0.5)
                    .unwrap()
            })
            .collect();
        let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        let cols = g.columns();
        let (r, u) = pair_witness(cols).expect("a pair gives a witness");
        assert!((norm(&u) - 1.0).abs() < 1e-12);
        let flat: Vec<usize> = (0..3).filter(|&i| is_flat(&cols[i], &u)).collect();
        assert_eq!(flat.len(), 2, "two contacts lie flat on u⊥");
        let other = (0..3).find(|i| !flat.contains(i)).unwrap();
        assert_eq!(r, rho(&cols[other], &u));
        assert!(r > 0.0 && r.is_finite());
    }
}
