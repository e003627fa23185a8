//! The vocabulary of the active set of [`super`]: a constraint `Σ_terms h(u) = rhs` (ZQ eq. 38
//! one contact per constraint, eqs. 39–40 a sum), its terms touching at a point or flat, the
//! friction laws a flat term's multipliers must obey (eqs. 1–4), and row counts.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::wrench_set::aggregate::WrenchSet;
use crate::wrench_set::contact::ContactModel;
/// Rows beyond `D` allowed in the KKT system (dependent rows of flat contacts, see [`newton`]).
pub(super) const MAX_ROWS: usize = 2;

/// A contact in a constraint, touching at a point or flat (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Term {
    pub(super) contact: usize,
    pub(super) flat: bool,
}

/// `Σ_terms h(u) = rhs` with one multiplier, plus the flat terms' tangential rows.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Con {
    pub(super) terms: Vec<Term>,
    pub(super) rhs: f64,
}

impl Con {
    /// One contact touching at a point: `h_i(u) = rhs`.
    pub(super) fn point(contact: usize, rhs: f64) -> Con {
        Con {
            terms: vec![Term {
                contact,
                flat: false,
            }],
            rhs,
        }
    }
}

/// The tangential columns of contact `i` (the directions of `W_i`'s affine hull).
pub(super) fn flat_dirs<const D: usize>(set: &WrenchSet<'_, D>, i: usize) -> Vec<[f64; D]> {
    let c = &set.cols[i];
    match c.model {
        ContactModel::Fpc => vec![],
        ContactModel::Pcwf { .. } if D == 3 => vec![c.b],
        ContactModel::Pcwf { .. } => vec![c.b, c.c],
        _ => vec![c.b, c.c, c.s],
    }
}

/// The number of [`flat_dirs`] of contact `i`, without building them (row counts are taken on
/// every Jacobian).
pub(super) fn flat_dims<const D: usize>(set: &WrenchSet<'_, D>, i: usize) -> usize {
    match set.cols[i].model {
        ContactModel::Fpc => 0,
        ContactModel::Pcwf { .. } if D == 3 => 1,
        ContactModel::Pcwf { .. } => 2,
        _ => 3,
    }
}

/// Whether `λ a + Σ α_k d_k` is `λ` times a point of `W_i` (the friction laws, eqs. 1–4).
pub(super) fn in_cone(model: ContactModel, lam: f64, alpha: &[f64]) -> bool {
    let slack = 1e-9 * lam.abs() + 1e-300;
    let t = alpha.iter().take(2).map(|a| a * a).sum::<f64>().sqrt();
    let s = alpha.get(2).copied().unwrap_or(0.0).abs();
    // `x / c` of the laws, with a zero coefficient allowing only a zero component.
    let ratio = |x: f64, c: f64| {
        if c > 0.0 {
            x / c
        } else if x <= slack {
            0.0
        } else {
            f64::INFINITY
        }
    };
    let bound = lam + slack;
    match model {
        ContactModel::Fpc => true,
        ContactModel::Pcwf { mu } => ratio(t, mu) <= bound,
        ContactModel::Sfcl { mu, mu_s } => ratio(t, mu) + ratio(s, mu_s) <= bound,
        ContactModel::Sfce { mu, mu_s } => ratio(t, mu).hypot(ratio(s, mu_s)) <= bound,
    }
}

pub(super) fn rows_of<const D: usize>(set: &WrenchSet<'_, D>, c: &Con) -> usize {
    1 + c
        .terms
        .iter()
        .filter(|t| t.flat)
        .map(|t| flat_dims(set, t.contact))
        .sum::<usize>()
}

pub(super) fn rows<const D: usize>(set: &WrenchSet<'_, D>, cons: &[Con]) -> usize {
    cons.iter().map(|c| rows_of(set, c)).sum()
}
