//! The first simplex of the inner polytope of [`crate::convex::inscribed_radius`], or the proof that the
//! wrench set is flat (the force-closure branch of ZQ eqs. 36–37).
//!
//! Flat sets are ordinary grasps, not corner cases: two contacts (an antipodal PCwF pair spans
//! five of the six wrench dimensions), frictionless or `μ = 0` contacts, contacts on one line.
//! Their interior is empty, so `d(0, W) = 0` when the origin lies in the set (ZQ eq. 8 with the
//! ball of radius zero) and no grasp of that kind is force closure.
//!
//! Deciding flatness from a few support points is not enough: the support points of the axis
//! directions `±e_k` often repeat (a friction disc seen edge-on always answers the same rim
//! point), so they can span fewer dimensions than the set. This module therefore asks the
//! support mapping itself. It grows an affine basis greedily from candidate points, then, for
//! each direction `ν` orthogonal to everything found so far, queries `h(ν)` and `h(−ν)`: if the
//! set reaches beyond the current affine hull on either side, that support point extends the
//! simplex; if it does not (the width `h(ν) + h(−ν)` is below the set's zero), `ν` is a normal
//! of a flat set. At most `2D` extra support queries, and the answer does not depend on the
//! frame the grasp is written in.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::convex::support_map::SupportMap;
use crate::wrench_set::linalg::{dot, norm, scale, sub};

/// What [`initial_simplex`] found.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Start<const D: usize> {
    /// `D + 1` affinely independent support points.
    Simplex(Vec<[f64; D]>),
    /// The set lies within [`SupportMap::zero`] of a hyperplane with this unit normal: its
    /// interior is empty.
    Flat([f64; D]),
}

/// A candidate point stands out of the current affine hull greedily only beyond this fraction of
/// the set's radius (a well-conditioned start); thinner directions are settled by the support
/// queries of the second phase.
const PICK: f64 = 1e-9;

/// `v` minus its components along the orthonormal `dirs`.
fn residual<const D: usize>(v: &[f64; D], dirs: &[[f64; D]]) -> [f64; D] {
    let mut r = *v;
    for b in dirs {
        let t = dot(&r, b);
        for k in 0..D {
            r[k] -= t * b[k];
        }
    }
    r
}

/// A unit vector orthogonal to the orthonormal `dirs` (`dirs.len() < D`): the axis direction
/// with the largest residual, made orthogonal.
fn complement<const D: usize>(dirs: &[[f64; D]]) -> [f64; D] {
    let mut best = (0.0, [0.0; D]);
    for k in 0..D {
        let mut e = [0.0; D];
        e[k] = 1.0;
        // twice: one pass of Gram–Schmidt can leave a rounding-size component
        let r = residual(&residual(&e, dirs), dirs);
        let n = norm(&r);
        if n > best.0 {
            best = (n, scale(1.0 / n, &r));
        }
    }
    best.1
}

/// The first simplex of the inner polytope from `seeds` (e.g. the GJK corral) and the support
/// points of the axis directions, or a normal of the flat set (module docs).
pub(crate) fn initial_simplex<const D: usize>(
    set: &impl SupportMap<D>,
    seeds: &[[f64; D]],
) -> Start<D> {
    let radius = set.radius().max(f64::MIN_POSITIVE);
    let mut cands: Vec<[f64; D]> = seeds.to_vec();
    for k in 0..D {
        for s in [1.0, -1.0] {
            let mut e = [0.0; D];
            e[k] = s;
            cands.push(set.support(&e).1);
        }
    }
    let origin = cands[0];
    let mut chosen = vec![origin];
    let mut basis: Vec<[f64; D]> = Vec::with_capacity(D);
    // Phase 1: greedy, the candidate farthest from the affine hull of those chosen.
    while basis.len() < D {
        let mut best = (0.0, 0usize, [0.0; D]);
        for (i, q) in cands.iter().enumerate() {
            let r = residual(&sub(q, &origin), &basis);
            let n = norm(&r);
            if n > best.0 {
                best = (n, i, r);
            }
        }
        if best.0 <= PICK * radius {
            break;
        }
        basis.push(scale(1.0 / best.0, &best.2));
        chosen.push(cands[best.1]);
    }
    // Phase 2: ask the support mapping on both sides of every remaining direction.
    let zero = set.zero();
    let mut flat: Vec<[f64; D]> = Vec::new();
    while basis.len() + flat.len() < D {
        let mut known = basis.clone();
        known.extend_from_slice(&flat);
        let nu = complement(&known);
        let c = dot(&nu, &origin);
        let (hp, xp) = set.support(&nu);
        let (hm, xm) = set.support(&scale(-1.0, &nu));
        let (reach, x) = if hp - c >= hm + c {
            (hp - c, xp)
        } else {
            (hm + c, xm)
        };
        let r = residual(&residual(&sub(&x, &origin), &known), &known);
        let n = norm(&r);
        if reach > zero && n > zero {
            basis.push(scale(1.0 / n, &r));
            chosen.push(x);
        } else {
            flat.push(nu);
        }
    }
    match flat.first() {
        None => Start::Simplex(chosen),
        Some(nu) => Start::Flat(*nu),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench_set::aggregate::Criterion;
    use crate::wrench_set::contact::{ContactModel, SpatialContact};
    use crate::wrench_set::grasp_matrix::{SpatialGrasp, TorqueFrame};
    use crate::wrench_set::support::Cone;
    use nalgebra::{Rotation3, Vector3};

    fn grasp(model: ContactModel, rot: Rotation3<f64>) -> SpatialGrasp {
        let x = rot * Vector3::x();
        let cs = vec![
            SpatialContact::new(x, -x, model, None).unwrap(),
            SpatialContact::new(-x, x, model, None).unwrap(),
        ];
        SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
    }

    fn start(g: &SpatialGrasp, criterion: Criterion) -> Start<6> {
        let set = g.wrench_set(criterion, Cone::Exact);
        initial_simplex(&set, &[])
    }

    #[test]
    fn an_antipodal_pair_with_coulomb_friction_is_flat_in_every_frame() {
        // Two PCwF contacts cannot resist a torque about their axis: W spans five dimensions,
        // and the flat normal is that torque direction.
        for rot in [
            Rotation3::identity(),
            Rotation3::from_euler_angles(0.3, -0.7, 1.1),
            Rotation3::from_euler_angles(-2.0, 0.4, 0.9),
        ] {
            let g = grasp(ContactModel::Pcwf { mu: 0.5 }, rot);
            for crit in [Criterion::W1, Criterion::WM] {
                let Start::Flat(nu) = start(&g, crit) else {
                    panic!("{rot:?} {crit:?}: not flat")
                };
                let axis = rot * Vector3::x();
                let torque = Vector3::new(nu[3], nu[4], nu[5]);
                assert!(Vector3::new(nu[0], nu[1], nu[2]).norm() < 1e-9, "{nu:?}");
                assert!((torque.dot(&axis).abs() - 1.0).abs() < 1e-9, "{nu:?}");
            }
        }
    }

    #[test]
    fn soft_fingers_fill_the_sixth_dimension() {
        // The spin moments of two soft fingers give the torque about their axis: a thin but
        // full-dimensional set (width 2·μ_s·Σf_n), never flat, in any frame.
        for model in [
            ContactModel::Sfcl { mu: 0.5, mu_s: 0.1 },
            ContactModel::Sfce { mu: 0.5, mu_s: 0.1 },
        ] {
            for rot in [
                Rotation3::identity(),
                Rotation3::from_euler_angles(0.3, -0.7, 1.1),
            ] {
                let g = grasp(model, rot);
                for crit in [Criterion::W1, Criterion::WM] {
                    let Start::Simplex(pts) = start(&g, crit) else {
                        panic!("{model:?} {rot:?} {crit:?}: flat")
                    };
                    assert_eq!(pts.len(), 7);
                }
            }
        }
    }
}
