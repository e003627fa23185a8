//! Sensitivity of a wrench-space distance to the contact geometry, by Danskin's theorem: with
//! the worst direction `u*` held fixed, `∂d/∂x = ∂q_W(u*; x)/∂x` where `q_W` is ZQ's objective
//! (eq. 38 or 39–40) built from the closed-form `q_{W_i}` (eqs. 42–45) whose gradients in
//! `d_i = G_iᵀu` (eq. 41) are the minimising contact forces `f_i*` (the factors of eq. 46).
//! The chain rule then runs through `G_i` (eqs. 28–32 or 5–7) to `r_i, n_i, o_i, t_i`,
//! including the dependence of the centroid `r0` (eq. 31) and of `R` (eq. 32) on every contact.
use crate::error::Result;
use crate::mesh::ContactFrame;
use crate::wrench::{ContactModel, Criterion, TorqueFrame};
use crate::wrench_set::grasp_matrix::frame_scales;
use nalgebra::{SVector, Vector3, Vector4};

/// `∂d/∂r_j`, `∂d/∂n_j`, `∂d/∂o_j`, `∂d/∂t_j` of one contact (the frame's vectors treated as
/// independent; combine with a [`FrameGradient`](crate::mesh::FrameGradient) for parameters).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrameSensitivity {
    /// With respect to the position.
    pub r: Vector3<f64>,
    /// With respect to the inward normal.
    pub n: Vector3<f64>,
    /// With respect to the first tangent.
    pub o: Vector3<f64>,
    /// With respect to the second tangent.
    pub t: Vector3<f64>,
}

/// The minimising force coefficients `f* = ∂q_{U_i}/∂d_i` of eqs. 42–45 (min form) and the
/// value `q_{W_i}`: FPC `(1)`; PCwF `(1, −μ d2/τ, −μ d3/τ)`; SFCl the rim or spin tip,
/// whichever term of the `max` of eq. 44 is active; SFCe `(1, −μ²d2/e, −μ²d3/e, −μ_s²d4/e)`.
pub fn contact_forces(model: ContactModel, d: Vector4<f64>) -> (f64, Vector4<f64>) {
    let (q, f) = forces_of(model, d.into());
    (q, f.into())
}

/// [`contact_forces`] on plain arrays (the hot path of [`objective_sensitivity`]).
fn forces_of(model: ContactModel, d: [f64; 4]) -> (f64, [f64; 4]) {
    let [d1, d2, d3, d4] = d;
    let tau = (d2 * d2 + d3 * d3).sqrt();
    let rim = |mu: f64| {
        if tau > 0.0 {
            [1.0, -mu * d2 / tau, -mu * d3 / tau, 0.0]
        } else {
            [1.0, 0.0, 0.0, 0.0]
        }
    };
    match model {
        ContactModel::Fpc => (d1, [1.0, 0.0, 0.0, 0.0]),
        ContactModel::Pcwf { mu } => (d1 - mu * tau, rim(mu)),
        ContactModel::Sfcl { mu, mu_s } => {
            let spin = mu_s * d4.abs();
            if mu * tau >= spin {
                (d1 - mu * tau, rim(mu))
            } else {
                (d1 - spin, [1.0, 0.0, 0.0, -mu_s.copysign(d4)])
            }
        }
        ContactModel::Sfce { mu, mu_s } => {
            let e = (mu * mu * tau * tau + mu_s * mu_s * d4 * d4).sqrt();
            if e > 0.0 {
                (
                    d1 - e,
                    [
                        1.0,
                        -mu * mu * d2 / e,
                        -mu * mu * d3 / e,
                        -mu_s * mu_s * d4 / e,
                    ],
                )
            } else {
                (d1, [1.0, 0.0, 0.0, 0.0])
            }
        }
    }
}

/// ZQ's objective `q_W(u)` (eq. 38 for `W_c^1`, the `O(m)` form of eqs. 39–40 for `W_c^M`) at
/// a unit `u`, and the sensitivities of its value to every contact's frame (see module docs).
/// The torque frame is resolved as the grasp itself resolves it (`frame_scales`, ZQ eqs. 31–32
/// or 5–7), so errors are the grasp's: coincident contacts (`R = 0`), a bad classic `o`/`L`.
pub fn objective_sensitivity(
    frames: &[ContactFrame],
    models: &[ContactModel],
    frame: &TorqueFrame<Vector3<f64>>,
    criterion: Criterion,
    u: &SVector<f64, 6>,
) -> Result<(f64, Vec<FrameSensitivity>)> {
    let m = frames.len();
    let points: Vec<Vector3<f64>> = frames.iter().map(|f| f.r.coords).collect();
    let scales = frame_scales(&points, *frame)?;
    let (arms, kappa, l) = (&scales.arms, scales.force_scale, scales.torque_divisor);
    let uf = Vector3::new(u[0], u[1], u[2]);
    let ut = Vector3::new(u[3], u[4], u[5]);
    // Per contact: q_i, f*, and the force direction F_i = f1 n + f2 o + f3 t.
    let mut q = Vec::with_capacity(m);
    let mut forces = Vec::with_capacity(m);
    for ((f, model), p) in frames.iter().zip(models).zip(arms) {
        let d = |v: &Vector3<f64>| kappa * uf.dot(v) + ut.dot(&p.cross(v)) / l;
        let di = [d(&f.n), d(&f.o), d(&f.t), ut.dot(&f.n)];
        let (qi, fs) = forces_of(*model, di);
        q.push(qi);
        forces.push(fs);
    }
    // Supergradients g_i = ∇_u q_{W_i} = G_i f_i* (eq. 46) in wrench space.
    let g: Vec<SVector<f64, 6>> = frames
        .iter()
        .zip(&forces)
        .zip(arms)
        .map(|((f, fs), p)| {
            let force = f.n * fs[0] + f.o * fs[1] + f.t * fs[2];
            let tq = p.cross(&force) / l + f.n * fs[3];
            let fo = force * kappa;
            SVector::<f64, 6>::from([fo.x, fo.y, fo.z, tq.x, tq.y, tq.z])
        })
        .collect();
    let weights = piece_weights(&q, &g, u, criterion);
    let value: f64 = (0..m).map(|i| weights[i] * q[i]).sum();
    let mut sens = vec![FrameSensitivity::default(); m];
    let mut sum_f_cross_ut = Vector3::zeros();
    let mut sum_uf_f = 0.0;
    for i in 0..m {
        let wi = weights[i];
        if wi == 0.0 {
            continue;
        }
        let f = &frames[i];
        let [f1, f2, f3, f4] = forces[i];
        let force = f.n * f1 + f.o * f2 + f.t * f3;
        let p = arms[i];
        let w = (uf * kappa + ut.cross(&p) / l) * wi;
        sens[i].n += w * f1 + ut * (f4 * wi);
        sens[i].o += w * f2;
        sens[i].t += w * f3;
        sens[i].r += force.cross(&ut) * (wi / l);
        sum_f_cross_ut += force.cross(&ut) * (wi / l);
        sum_uf_f += wi * uf.dot(&force);
    }
    if let TorqueFrame::Invariant = frame {
        let mf = m as f64;
        let e: Vec<Vector3<f64>> = arms
            .iter()
            .map(|v| {
                let n = v.norm();
                if n > 0.0 { v / n } else { Vector3::zeros() }
            })
            .collect();
        let e_mean = e.iter().fold(Vector3::zeros(), |s, v| s + v) / mf;
        for j in 0..m {
            // r0 = mean r (eq. 31) and R = mean ‖r − r0‖ (eq. 32) move with every contact.
            sens[j].r += -sum_f_cross_ut / mf + (e[j] - e_mean) * (sum_uf_f / mf);
        }
    }
    Ok((value, sens))
}

/// Weights `w_i` of the contacts' support functions in the derivative of
/// `d = max_{‖u‖=1} q_W(u)` at a maximiser `u` where several pieces tie: the multipliers of the
/// KKT condition `Σ w_i (I − uuᵀ) g_i = 0` (Danskin's theorem for a max–min). `W_c^1` (eq. 38):
/// `w` on the simplex over the contacts with `q_i = min q`. `W_c^M` (eqs. 39–40): `w_i = 1` on the
/// negative `q_i`, `w_i ∈ [0, 1]` on those at zero (the subsets that tie). Found by projected
/// gradient on `‖(I − uuᵀ) Σ w_i g_i‖²` (a tiny convex problem).
pub fn piece_weights(
    q: &[f64],
    g: &[SVector<f64, 6>],
    u: &SVector<f64, 6>,
    criterion: Criterion,
) -> Vec<f64> {
    let m = q.len();
    let scale = q.iter().map(|x| x.abs()).fold(0.0, f64::max).max(1e-300);
    let tol = 1e-6 * scale;
    let qmin = q.iter().copied().fold(f64::INFINITY, f64::min);
    let pg: Vec<SVector<f64, 6>> = g.iter().map(|gi| gi - u * u.dot(gi)).collect();
    // fixed[i] = Some(w) for fixed weights; free ones are optimised.
    let mut w = vec![0.0; m];
    let mut free: Vec<usize> = Vec::new();
    let simplex;
    let any_negative = q.iter().any(|&x| x < -tol);
    match criterion {
        Criterion::WM if any_negative => {
            simplex = false;
            for i in 0..m {
                if q[i] < -tol {
                    w[i] = 1.0;
                } else if q[i].abs() <= tol {
                    free.push(i);
                }
            }
        }
        _ => {
            simplex = true;
            free = (0..m).filter(|&i| q[i] <= qmin + tol).collect();
            for &i in &free {
                w[i] = 1.0 / free.len() as f64;
            }
        }
    }
    if free.len() <= 1 && simplex {
        return w;
    }
    if free.is_empty() {
        return w;
    }
    let lip: f64 = free
        .iter()
        .map(|&i| pg[i].norm_squared())
        .sum::<f64>()
        .max(1e-300);
    let step = 1.0 / lip;
    for _ in 0..300 {
        let mut r = SVector::<f64, 6>::zeros();
        for i in 0..m {
            r += pg[i] * w[i];
        }
        for &i in &free {
            w[i] -= step * pg[i].dot(&r);
        }
        if simplex {
            project_simplex(&mut w, &free);
        } else {
            for &i in &free {
                w[i] = w[i].clamp(0.0, 1.0);
            }
        }
    }
    w
}

/// Euclidean projection of `w[free]` onto the probability simplex (Held, Wolfe & Crowder 1974).
pub(crate) fn project_simplex(w: &mut [f64], free: &[usize]) {
    let mut v: Vec<f64> = free.iter().map(|&i| w[i]).collect();
    v.sort_unstable_by(|a, b| b.total_cmp(a));
    let mut cum = 0.0;
    let mut theta = 0.0;
    for (k, x) in v.iter().enumerate() {
        cum += x;
        let t = (cum - 1.0) / (k + 1) as f64;
        if x - t > 0.0 {
            theta = t;
        }
    }
    for &i in free {
        w[i] = (w[i] - theta).max(0.0);
    }
}
