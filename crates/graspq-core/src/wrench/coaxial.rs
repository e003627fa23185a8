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
use super::grasp_matrix::ContactColumns;
use super::support::Cone;

/// A contact's wrench columns are along the axis `e` within this fraction of their size.
const ALIGNED: f64 = 1e-12;

/// The common unit axis of a coaxial grasp's normals (columns module docs), or `None`.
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
        let cross = [
            f[1] * e[2] - f[2] * e[1],
            f[2] * e[0] - f[0] * e[2],
            f[0] * e[1] - f[1] * e[0],
        ];
        // the normal along the axis, and no moment from the normal force: the contact lies on
        // the axis through the torque origin
        if len(&cross) > ALIGNED * nf || len(&t) > ALIGNED * c.radius() {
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

/// Index of the dropped coordinate `q·f` in [`axis_frame`].
const DROPPED: usize = 2;

fn project(m: &[[f64; 6]; 6], v: &[f64; 6]) -> [f64; 5] {
    let mut out = [0.0; 5];
    let mut j = 0;
    for (r, row) in m.iter().enumerate() {
        if r == DROPPED {
            continue;
        }
        out[j] = (0..6).map(|c| row[c] * v[c]).sum();
        j += 1;
    }
    out
}

/// The columns of the projected set `P W` on the slice (module docs).
pub(crate) fn sliced(m: &[[f64; 6]; 6], cols: &[ContactColumns<6>]) -> Vec<ContactColumns<5>> {
    cols.iter()
        .map(|c| ContactColumns {
            a: project(m, &c.a),
            b: project(m, &c.b),
            c: project(m, &c.c),
            s: project(m, &c.s),
            model: c.model,
        })
        .collect()
}

/// A direction of the slice as a direction of the wrench space (`Pᵀ` then back to the world).
pub(crate) fn lift(m: &[[f64; 6]; 6], v: &[f64; 5]) -> [f64; 6] {
    let mut w = [0.0; 6];
    let mut j = 0;
    for (r, x) in w.iter_mut().enumerate() {
        if r == DROPPED {
            continue;
        }
        *x = v[j];
        j += 1;
    }
    let mut out = [0.0; 6];
    for (r, row) in m.iter().enumerate() {
        for c in 0..6 {
            out[c] += row[c] * w[r];
        }
    }
    out
}
