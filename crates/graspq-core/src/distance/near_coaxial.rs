//! Nearly coaxial grasps: every contact within a small angle of one line with its normal along
//! it — every real soft parallel jaw, whose normals are never exactly antiparallel.
//!
//! The exact slices of [`crate::distance::coaxial`] need the rotational symmetry about the axis exactly.
//! Without it the worst directions of such a grasp still lie within a tiny distance of a circle
//! or a torus, which an inner polytope must resolve to the certificate's width: SFCl jaws
//! 3e-7 rad off antiparallel ended on their point budget 0.2–0.5 % below the optimum even at
//! `tol = 1e-10`, and SFCe `W_c^1` pairs stalled at 1e-4.
//!
//! So such a grasp is solved through its **coaxial neighbour** `W'`: every contact's columns
//! with their components across the common axis removed (the normal and spin columns keep
//! their components along it; the tangential columns keep their disc, `(t, s e × t)` with the
//! contact's own axial offset `s`, and the second tangent is the first turned a quarter about
//! the axis). The neighbour is exactly coaxial, so the slices solve it. Its distance bounds the
//! grasp's through their Hausdorff distance `δ`: every point of a primitive set `W_i` is
//! `f_1 a + f_2 b + f_3 c + f_4 s` with `f_1 ≤ 1`, `|f_2|, |f_3| ≤ μ f_1`, `|f_4| ≤ μ_s f_1`
//! (eqs. 1–4), so it lies within `δ_i = ‖a − a'‖ + μ(‖b − b'‖ + ‖c − c'‖) + μ_s‖s − s'‖` of the
//! same combination of the neighbour's columns, and back. The support functions then differ by
//! at most `δ = max_i δ_i` for `W_c^1` (a convex hull of the `W_i`, eq. 24) and `Σ_i δ_i` for
//! `W_c^M` (sums of them, eq. 26), and so do the distances (the maxima of `q`, ZQ eq. 9):
//! `d(0, W) ≤ bound' + δ`. The value reported is attained on the grasp itself: `q_W` at the
//! neighbour's worst direction, polished by the KKT Newton solve of [`crate::distance::active_set`].
use crate::distance::coaxial::axis_frame;
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::support::Cone;

/// Largest Hausdorff bound `δ`, relative to the set's radius, at which a grasp is solved
/// through its coaxial neighbour. Above it the neighbour's interval is too wide to help.
pub(crate) const NEAR: f64 = 1e-4;

/// A nearly coaxial grasp's coaxial neighbour (module docs).
pub(crate) struct CoaxialNeighbour {
    /// The neighbour's columns, one per contact, exactly coaxial.
    pub cols: Vec<ContactColumns<6>>,
    /// `δ_i` of every contact (module docs).
    pub shift: Vec<f64>,
}

/// The coaxial neighbour of a grasp whose contacts are all nearly on one axis (module docs),
/// or `None`: linearised cones (not symmetric about their normals), fewer than two contacts, a
/// contact with no normal force or no tangent across the axis, or a Hausdorff bound above
/// [`NEAR`] of the set's radius.
pub(crate) fn coaxial_neighbour(
    cols: &[ContactColumns<6>],
    cone: Cone,
) -> Option<CoaxialNeighbour> {
    if cone != Cone::Exact || cols.len() < 2 {
        return None;
    }
    let e = common_axis(cols)?;
    let m = axis_frame(&e);
    let mut out = Vec::with_capacity(cols.len());
    let mut shift = Vec::with_capacity(cols.len());
    for c in cols {
        let (a, b, cc, s) = (
            to_axis(&m, &c.a),
            to_axis(&m, &c.b),
            to_axis(&m, &c.c),
            to_axis(&m, &c.s),
        );
        let (mu, mu_s) = (c.model.mu(), c.model.mu_s());
        // normal column: its force and its moment along the axis only
        let a1 = [a[0], 0.0, 0.0, a[3], 0.0, 0.0];
        let (b1, c1) = if mu > 0.0 {
            // the disc (t, s e × t) of the first tangent; the second is it turned by 90°
            let (tp, tq) = (b[1], b[2]);
            let t2 = tp * tp + tq * tq;
            if !(t2 > 0.0 && t2.is_finite()) {
                return None;
            }
            let off = (b[5] * tp - b[4] * tq) / t2;
            let b1 = [0.0, tp, tq, 0.0, -off * tq, off * tp];
            let turned = [0.0, -tq, tp, 0.0, -off * tp, -off * tq];
            let minus = turned.map(|x| -x);
            let c1 = if dist(&cc, &turned) <= dist(&cc, &minus) {
                turned
            } else {
                minus
            };
            (b1, c1)
        } else {
            (b, cc)
        };
        let s1 = if mu_s > 0.0 {
            [0.0, 0.0, 0.0, s[3], 0.0, 0.0]
        } else {
            s
        };
        let d = dist(&a, &a1) + mu * (dist(&b, &b1) + dist(&cc, &c1)) + mu_s * dist(&s, &s1);
        if !d.is_finite() {
            return None;
        }
        shift.push(d);
        out.push(ContactColumns {
            a: from_axis(&m, &a1),
            b: from_axis(&m, &b1),
            c: from_axis(&m, &c1),
            s: from_axis(&m, &s1),
            model: c.model,
        });
    }
    let radius: f64 = cols.iter().map(|c| c.radius()).sum();
    let total: f64 = shift.iter().sum();
    (total <= NEAR * radius).then_some(CoaxialNeighbour { cols: out, shift })
}

/// The mean direction of the contacts' normal forces, each turned to agree with the first's.
fn common_axis(cols: &[ContactColumns<6>]) -> Option<[f64; 3]> {
    let f0 = [cols[0].a[0], cols[0].a[1], cols[0].a[2]];
    let mut e = [0.0; 3];
    for c in cols {
        let f = [c.a[0], c.a[1], c.a[2]];
        let n = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        if !(n > 0.0 && n.is_finite()) {
            return None;
        }
        let sign = if f[0] * f0[0] + f[1] * f0[1] + f[2] * f0[2] >= 0.0 {
            1.0
        } else {
            -1.0
        };
        for k in 0..3 {
            e[k] += sign * f[k] / n;
        }
    }
    let n = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
    (n > 0.0).then(|| e.map(|x| x / n))
}

/// `m v`: a wrench in the axis coordinates of [`axis_frame`].
fn to_axis(m: &[[f64; 6]; 6], v: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|r| (0..6).map(|k| m[r][k] * v[k]).sum())
}

/// `mᵀ x`: back to the world (`m` is orthogonal).
fn from_axis(m: &[[f64; 6]; 6], x: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|k| (0..6).map(|r| m[r][k] * x[r]).sum())
}

/// `‖x − y‖` (the frame is orthogonal, so the same in both coordinates).
fn dist(x: &[f64; 6], y: &[f64; 6]) -> f64 {
    x.iter()
        .zip(y)
        .map(|(a, b)| (a - b) * (a - b))
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::distance::coaxial::coaxial_axis;
    use crate::wrench_set::contact::SpatialContact;
    use crate::wrench_set::grasp_matrix::{SpatialGrasp, TorqueFrame};
    use nalgebra::Vector3;

    fn jaw(tilt: f64) -> SpatialGrasp {
        let n0 = Vector3::new(-1.0, tilt, 0.3 * tilt).normalize();
        let n1 = Vector3::new(1.0, -2.0 * tilt, -0.5 * tilt).normalize();
        let cs = vec![
            SpatialContact::sfcl(Vector3::new(1.3, 0.0, 0.0), n0, 0.74, 0.25).unwrap(),
            SpatialContact::sfcl(Vector3::new(-1.3, 0.0, 0.0), n1, 0.74, 0.25).unwrap(),
        ];
        SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
    }

    #[test]
    fn the_neighbour_is_coaxial_and_its_shift_is_of_the_tilt() {
        for tilt in [1e-9, 1e-7, 1e-5] {
            let g = jaw(tilt);
            let n = coaxial_neighbour(g.columns(), Cone::Exact).unwrap();
            assert!(coaxial_axis(&n.cols, Cone::Exact).is_some(), "tilt {tilt}");
            let total: f64 = n.shift.iter().sum();
            assert!(
                total > 0.1 * tilt && total < 20.0 * tilt,
                "tilt {tilt}: δ = {total}"
            );
        }
        // a grasp far from coaxial has no neighbour
        assert!(coaxial_neighbour(jaw(0.1).columns(), Cone::Exact).is_none());
        assert!(coaxial_neighbour(jaw(1e-7).columns(), Cone::Linearised { edges: 8 }).is_none());
    }
}
