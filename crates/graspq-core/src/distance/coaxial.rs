//! Coaxial grasps: every contact on one line with its normal along it (a parallel-jaw grasp
//! squeezing along the jaw axis, soft fingers at the two ends of a rod). Their wrench set is
//! invariant under every rotation about the axis, so ZQ eqs. 36–37 are solved on a slice.
//!
//! With exact cones (eqs. 1–4) each friction disc and spin ellipse is symmetric about its normal,
//! and a contact on the axis with its normal along it is fixed by a rotation `R` about the axis;
//! in the invariant frame (the torque origin `r0`, eq. 31, lies on the axis) and in a classic
//! frame whose origin lies on it, the wrench map `(f, τ) ↦ (Rf, Rτ)` is then orthogonal and
//! maps `W` onto itself, so `q(Ru) = q(u)` for every direction `u`. Any `u` can be turned about
//! the axis until the component of its force part across the axis points along one chosen
//! perpendicular `p`: the maximum of `q` over the sphere of the 6-D wrench space equals its
//! maximum over the 5-D slice `{u : q·f = 0}` (`q = e × p`). On that slice `q` is the objective
//! of the projected set `P W` (ZQ point 4 of section 2.2: `q_{P(W)}(v) = q_W(Pᵀv)`), so the
//! certified machinery runs unchanged in five dimensions.
//!
//! Without the reduction the worst directions of such a grasp form a circle, and an inner
//! polytope must resolve the whole circle to the certificate's width: two soft fingers at the
//! ends of a rod filled half a million facets and stopped uncertified.
//!
//! **Two ends: the 4-D slice.** Across the axis, write a direction's force part as `z = u_f`
//! and its torque part as `w = −e × u_τ` (both 2-D, where a rotation about the axis turns both
//! alike). A contact at axial offset `s` (torques over the length scale) has tangential columns
//! `(t, s e × t)`, `t ⊥ e`, so its support function sees the direction only through the norm of
//! `z + s w` (its friction disc is round), besides the components along the axis, which its
//! normal and spin columns use. When every frictional contact sits at one of two offsets
//! `s1 ≠ s2`, `q` depends on `|A|` and `|B|` only, `A = z + s1 w`, `B = z + s2 w`, and not on
//! the angle `θ` between `A` and `B`; while `|u|² = |u_e|² + |z|² + |w|²` is
//! `const − 2 (1 + s1 s2) Re(A B̄)/(s2 − s1)²`, extreme at `θ = 0` or `π`. `q` is positively
//! homogeneous, so its maximum over the sphere is attained where `|u|` is extreme for the
//! `(|A|, |B|)` of the maximiser — at `A ∥ B` — and a rotation about the axis then turns both
//! onto `p`: the 4-D slice `{q·f = 0, p·τ = 0}` holds a maximiser. In the invariant frame a
//! two-fingered parallel jaw has `s1 s2 = −1` (the torque origin is the midpoint and the
//! length scale the half width, eq. 31): `|u|` does not depend on `θ` at all, and the worst
//! directions of two SFCl fingers (rim and tip tied) form a torus, of which the 5-D slice
//! still held a circle: the polytope stopped at its budget uncertified there.
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::support::Cone;

/// A contact's wrench columns are along the axis `e` within this fraction of their size.
const ALIGNED: f64 = 1e-12;

/// The common unit axis of a coaxial grasp's normals (module docs), or `None`: every contact's
/// normal column `a` has its force and its moment along one axis.
pub(crate) fn coaxial_axis(cols: &[ContactColumns<6>], cone: Cone) -> Option<[f64; 3]> {
    if cone != Cone::Exact || cols.len() < 2 {
        return None;
    }
    let force = |c: &ContactColumns<6>| [c.a[0], c.a[1], c.a[2]];
    let len = |v: &[f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let f0 = force(&cols[0]);
    let n0 = len(&f0);
    if n0 == 0.0 {
        return None;
    }
    let e = [f0[0] / n0, f0[1] / n0, f0[2] / n0];
    for c in cols {
        let f = force(c);
        let nf = len(&f);
        let t = [c.a[3], c.a[4], c.a[5]];
        let across = |v: &[f64; 3]| {
            len(&[
                v[1] * e[2] - v[2] * e[1],
                v[2] * e[0] - v[0] * e[2],
                v[0] * e[1] - v[1] * e[0],
            ])
        };
        // The normal along the axis, and no moment across it: the contact lies on the axis
        // through the torque origin (its normal force has no moment at all). A moment along
        // the axis is a spin tip of a soft finger's bicone (`a ± μ_s s`, the pieces W_c^1
        // splits SFCl contacts into), which the rotations about the axis fix too; a moment
        // `(r − r0) × n` of a real contact is never along `n`.
        if across(&f) > ALIGNED * nf || across(&t) > ALIGNED * c.radius() {
            return None;
        }
    }
    Some(e)
}

/// The orthonormal wrench coordinates of a coaxial grasp: rows `(e·f, p·f, q·f, e·τ, p·τ, q·τ)`.
pub(crate) fn axis_frame(e: &[f64; 3]) -> [[f64; 6]; 6] {
    // p: the unit vector orthogonal to e from the coordinate axis least aligned with it
    let k = (0..3)
        .min_by(|&i, &j| e[i].abs().total_cmp(&e[j].abs()))
        .unwrap_or(0);
    let mut a = [0.0; 3];
    a[k] = 1.0;
    let t = a[0] * e[0] + a[1] * e[1] + a[2] * e[2];
    let mut p = [a[0] - t * e[0], a[1] - t * e[1], a[2] - t * e[2]];
    let np = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    p = [p[0] / np, p[1] / np, p[2] / np];
    let q = [
        e[1] * p[2] - e[2] * p[1],
        e[2] * p[0] - e[0] * p[2],
        e[0] * p[1] - e[1] * p[0],
    ];
    let mut m = [[0.0; 6]; 6];
    for (r, v) in [e, &p, &q].iter().enumerate() {
        m[r][..3].copy_from_slice(&v[..]);
        m[r + 3][3..].copy_from_slice(&v[..]);
    }
    m
}

/// The rows of [`axis_frame`] kept on the 5-D slice: all but `q·f`.
pub(crate) const SLICE5: [usize; 5] = [0, 1, 3, 4, 5];

/// The rows kept on the 4-D slice of a two-ended grasp (module docs): all but `q·f` and `p·τ`.
pub(crate) const SLICE4: [usize; 4] = [0, 1, 3, 5];

/// Whether the 4-D slice of the module docs applies: every frictional contact's tangential
/// columns are `(t, s e × t)` with `s` one of two distinct offsets. `m` is [`axis_frame`].
pub(crate) fn two_ended(m: &[[f64; 6]; 6], cols: &[ContactColumns<6>]) -> bool {
    let mut offsets: Vec<f64> = Vec::new();
    for c in cols {
        if c.model.mu() == 0.0 {
            continue;
        }
        for col in [&c.b, &c.c] {
            let x = project(m, &[0, 1, 2, 3, 4, 5], col);
            let size = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let (tp, tq) = (x[1], x[2]);
            let t2 = tp * tp + tq * tq;
            if size == 0.0 || t2 == 0.0 {
                return false;
            }
            // e × (tp p + tq q) = tp q − tq p: the moment's (p, q) coordinates are s (−tq, tp)
            let s = (x[5] * tp - x[4] * tq) / t2;
            let off = [x[0], x[3], x[4] + s * tq, x[5] - s * tp];
            if off.iter().any(|v| v.abs() > ALIGNED * size) {
                return false;
            }
            if !offsets
                .iter()
                .any(|o| (o - s).abs() <= ALIGNED * (1.0 + s.abs()))
            {
                offsets.push(s);
            }
        }
    }
    offsets.len() == 2
}

/// The coordinates `rows` of `m v`.
fn project<const K: usize>(m: &[[f64; 6]; 6], rows: &[usize; K], v: &[f64; 6]) -> [f64; K] {
    std::array::from_fn(|j| (0..6).map(|c| m[rows[j]][c] * v[c]).sum())
}

/// The columns of the projected set `P W` on the slice of `rows` (module docs).
pub(crate) fn sliced<const K: usize>(
    m: &[[f64; 6]; 6],
    rows: &[usize; K],
    cols: &[ContactColumns<6>],
) -> Vec<ContactColumns<K>> {
    cols.iter()
        .map(|c| ContactColumns {
            a: project(m, rows, &c.a),
            b: project(m, rows, &c.b),
            c: project(m, rows, &c.c),
            s: project(m, rows, &c.s),
            model: c.model,
        })
        .collect()
}

/// A direction of the slice of `rows` as a direction of the wrench space (`Pᵀ` then back to
/// the world).
pub(crate) fn lift<const K: usize>(m: &[[f64; 6]; 6], rows: &[usize; K], v: &[f64; K]) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (j, &r) in rows.iter().enumerate() {
        for c in 0..6 {
            out[c] += m[r][c] * v[j];
        }
    }
    out
}
