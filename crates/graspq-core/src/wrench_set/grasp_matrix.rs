//! The contact maps `G_i` (ZQ eqs. 5–7 classic, eqs. 28–32 invariant) and the grasp types that
//! hold them, spatial (6-D wrench space) and planar (3-D wrench space).
//!
//! Each contact is stored as its wrench columns: `a` (unit normal force), `b`, `c` (unit
//! tangential forces along `o`, `t`) and `s` (unit spin moment, soft fingers only), so that
//! `d_i = G_iᵀ u = (a·u, b·u, c·u, s·u)` (eq. 41).
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::error::{GraspqError, Result};
use crate::wrench_set::contact::{ContactModel, PlanarContact, PlanarModel, SpatialContact};
use nalgebra::{DMatrix, SVector, Vector2, Vector3};

/// Where torques are taken and how forces and torques are made commensurate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum TorqueFrame<P> {
    /// ZQ eqs. 28–32: torque origin at the contact centroid `r0` (eq. 31), force rows multiplied
    /// by the mean distance `R` to it (eq. 32). Frame and unit invariant (Theorem 1).
    #[default]
    Invariant,
    /// ZQ eqs. 5–7 with a caller-given torque origin `o` and length scale `L`: the wrench of a
    /// force `f` at `r` is `(f, (r − o) × f / L)` (GraspIt!: `o` = centre of mass, `L` = max radius).
    Classic {
        /// Torque origin `o`.
        origin: P,
        /// Length scale `L > 0` dividing the torques.
        length: f64,
    },
}

impl<const N: usize> TorqueFrame<SVector<f64, N>> {
    /// The frame a caller means by optional `torque_origin` / `length_scale` arguments: the
    /// classic form (eqs. 5–7) when either is given — a missing origin is `0`, a missing length
    /// `1` — else the invariant form (eqs. 28–32). `origin` must have `N` entries.
    pub fn from_options(origin: Option<&[f64]>, length: Option<f64>) -> Self {
        if origin.is_none() && length.is_none() {
            return TorqueFrame::Invariant;
        }
        TorqueFrame::Classic {
            origin: origin.map_or_else(SVector::zeros, SVector::from_column_slice),
            length: length.unwrap_or(1.0),
        }
    }
}

/// The wrench columns of one contact in a `D`-dimensional wrench space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ContactColumns<const D: usize> {
    /// Wrench of a unit normal force.
    pub a: [f64; D],
    /// Wrench of a unit tangential force along the first tangent `o`.
    pub b: [f64; D],
    /// Wrench of a unit tangential force along `t = n × o` (zero in the plane).
    pub c: [f64; D],
    /// Wrench of a unit spin moment about `n` (soft fingers; not scaled by `R`, eq. 30).
    pub s: [f64; D],
    /// Friction law.
    pub model: ContactModel,
}

impl<const D: usize> ContactColumns<D> {
    /// Number of force components (columns of `G_i`): 1, 3 or 4 (planar: 1 or 2).
    pub fn ncols(&self) -> usize {
        match self.model {
            ContactModel::Fpc => 1,
            ContactModel::Pcwf { .. } if D == 3 => 2,
            ContactModel::Pcwf { .. } => 3,
            _ => 4,
        }
    }

    /// An upper bound of `‖x‖` over the primitive wrench set `W_i` (used for tolerances).
    /// Computed without squaring the entries, so it neither overflows nor underflows where
    /// the entries themselves are representable.
    pub fn radius(&self) -> f64 {
        let m = self.model;
        safe_norm(&self.a)
            + m.mu() * (safe_norm(&self.b) + safe_norm(&self.c))
            + m.mu_s() * safe_norm(&self.s)
    }

    /// A cheap upper bound of the largest entry of any point of `W_i`, with no squares:
    /// `‖a‖∞ + μ(‖b‖∞ + ‖c‖∞) + μ_s‖s‖∞`. Used to normalise a wrench set before the
    /// geometric algorithms run (see [`crate::distance::certified`]).
    pub fn extent(&self) -> f64 {
        let inf = |v: &[f64; D]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let m = self.model;
        inf(&self.a) + m.mu() * (inf(&self.b) + inf(&self.c)) + m.mu_s() * inf(&self.s)
    }

    /// The same primitive set with an extreme friction coefficient's binary exponent folded
    /// into its columns: `μ = m·2^e` outside `[1e-50, 1e50]` becomes `m` with `b, c` times `2^e`,
    /// and likewise `μ_s` with `s` (eqs. 2–4 depend on `μ b` and `μ_s s` only, so `W_i` is
    /// unchanged, and every product is the same up to an exact power of two). The support
    /// functions square the coefficients (eq. 45): `μ_s = 1e300` on a column of size `1e-300`
    /// would overflow one factor and underflow the other (a `d = −inf` the fuzzer found).
    /// Powers of two change no digit, so a change of unit by one still gives the same bits.
    ///
    /// A coefficient whose term is negligible (`μ‖b‖ < 1e-100 ‖a‖`, e.g. a subnormal `μ`) is left
    /// alone: folding it would make its columns subnormal, and its square underflows to the
    /// frictionless answer it stands for.
    pub fn folded(&self) -> Self {
        let inf = |v: &[f64; D]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let normal = inf(&self.a);
        let extreme = |k: f64, cols: f64| {
            k != 0.0 && !(1e-50..=1e50).contains(&k) && k * cols >= 1e-100 * normal
        };
        // k = m·2^e with m of order one; 2^e is exact, and so are m and the scaled columns
        let split = |k: f64| {
            let p = 2f64.powi(k.log2().floor() as i32);
            (k / p, p)
        };
        let times = |v: &[f64; D], p: f64| v.map(|x| x * p);
        let mut out = *self;
        let (mut mu, mut mu_s) = (self.model.mu(), self.model.mu_s());
        if extreme(mu, inf(&self.b).max(inf(&self.c))) {
            let (m, p) = split(mu);
            out.b = times(&self.b, p);
            out.c = times(&self.c, p);
            mu = m;
        }
        if extreme(mu_s, inf(&self.s)) {
            let (m, p) = split(mu_s);
            out.s = times(&self.s, p);
            mu_s = m;
        }
        out.model = self.model.with_coefficients(mu, mu_s);
        out
    }

    /// The columns of the primitive set `f·W_i` (every column times `f`; the friction
    /// coefficients, which are ratios, stay). With `f` a power of two this is exact.
    pub fn scaled(&self, f: f64) -> Self {
        let s = |v: &[f64; D]| v.map(|x| x * f);
        ContactColumns {
            a: s(&self.a),
            b: s(&self.b),
            c: s(&self.c),
            s: s(&self.s),
            model: self.model,
        }
    }
}

/// `‖v‖` scaled by the largest entry, so that no square overflows or underflows.
pub(crate) fn safe_norm<const D: usize>(v: &[f64; D]) -> f64 {
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * v.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}

fn check_classic(length: f64, origin: &[f64]) -> Result<()> {
    for (k, &o) in origin.iter().enumerate() {
        if !o.is_finite() {
            return Err(GraspqError::NonFinite {
                item: "torque_origin".into(),
                index: k,
                value: o,
            });
        }
    }
    if !length.is_finite() {
        return Err(GraspqError::NonFinite {
            item: "length_scale".into(),
            index: 0,
            value: length,
        });
    }
    if length <= 0.0 {
        return Err(GraspqError::OutOfRange {
            item: "length_scale".into(),
            index: 0,
            requirement: "> 0".into(),
            value: length,
        });
    }
    Ok(())
}

/// `‖v‖` of a short nalgebra vector without overflow or underflow (see [`safe_norm`]).
fn vec_norm<const N: usize>(v: &SVector<f64, N>) -> f64 {
    let a: [f64; N] = (*v).into();
    safe_norm(&a)
}

/// The torque frame of contacts at `points`, resolved: the origin, every contact's moment arm
/// `r_i − origin`, the force scale and the torque divisor. Invariant form: origin `r0`, scale
/// `R`, divisor 1 (ZQ eqs. 31, 32); classic form: `o`, 1, `L` (eqs. 5–7).
pub(crate) struct FrameScales<const N: usize> {
    /// `r0` (eq. 31) or `o`; rounded to the coordinates' precision (see [`frame_scales`]).
    pub origin: SVector<f64, N>,
    /// `r_i − origin` for every contact, computed without the rounded origin in the invariant
    /// form (see [`frame_scales`]).
    pub arms: Vec<SVector<f64, N>>,
    /// `R` (eq. 32), or 1.
    pub force_scale: f64,
    /// 1, or `L`.
    pub torque_divisor: f64,
}

/// The torque frame of `frame` for contacts at `points` ([`FrameScales`]). Shared by the
/// spatial and planar grasps and the frame sensitivities. Errors: `R = 0` (all points
/// coincide) in the invariant form, a bad `o`/`L` in the classic form.
///
/// The arms are taken as `(r_i − r_1) − mean_j(r_j − r_1)`, never as `r_i − r0` with the
/// centroid `r0` rounded to the coordinates: their rounding error is that of the differences,
/// not of the absolute positions. A grasp a long way from the origin keeps its geometry as far
/// as its coordinates do (at an offset of 2^53 the rounded centroid alone moved every arm by
/// half a unit), and `R = 0` only when every point is the same number.
pub(crate) fn frame_scales<const N: usize>(
    points: &[SVector<f64, N>],
    frame: TorqueFrame<SVector<f64, N>>,
) -> Result<FrameScales<N>> {
    match frame {
        TorqueFrame::Invariant => {
            let m = points.len() as f64;
            let p1 = points[0];
            let mean_diff = points
                .iter()
                .fold(SVector::zeros(), |s, p| s + (p - p1) / m);
            let r0 = p1 + mean_diff; // eq. 31
            let arms: Vec<SVector<f64, N>> = points.iter().map(|p| (p - p1) - mean_diff).collect();
            let r = arms.iter().map(vec_norm).sum::<f64>() / m; // eq. 32
            if points.iter().all(|p| *p == p1) || r == 0.0 {
                return Err(GraspqError::Degenerate {
                    item: "contacts".into(),
                    reason: format!(
                        "all {} contact points coincide (mean distance to their centroid R = {r:e}); \
                         the invariant G_i (ZQ eqs. 28-32) needs R > 0",
                        points.len()
                    ),
                });
            }
            if !r.is_finite() {
                return Err(GraspqError::OutOfRange {
                    item: "points".into(),
                    index: 0,
                    requirement: "a spread whose mean distance R (eq. 32) is finite".into(),
                    value: r,
                });
            }
            Ok(FrameScales {
                origin: r0,
                arms,
                force_scale: r,
                torque_divisor: 1.0,
            })
        }
        TorqueFrame::Classic { origin, length } => {
            check_classic(length, origin.as_slice())?;
            Ok(FrameScales {
                origin,
                arms: points.iter().map(|p| p - origin).collect(),
                force_scale: 1.0,
                torque_divisor: length,
            })
        }
    }
}

/// Largest ratio of a contact's friction extent (`μ(‖b‖ + ‖c‖) + μ_s‖s‖`) to its normal
/// wrench `‖a‖` accepted. The distances normalise the wrench set to extent one (see
/// [`crate::distance::certified`]), which leaves the normal wrench at `1/ratio`; squares of such numbers
/// stay far from underflow up to here (1e100 is a cone within 1e-100 rad of a half-space, or a
/// torsion coefficient 1e100 times the grasp's size). The check is unit-free.
pub const MAX_EXTENT_RATIO: f64 = 1e100;

/// Checks that every contact's wrench set is representable: the columns and their extent
/// (columns times `μ`, `μ_s`) finite, and the friction part within [`MAX_EXTENT_RATIO`] of the
/// normal wrench. Contacts far beyond the torque origin, or friction coefficients near
/// `f64::MAX`, would otherwise give infinite wrenches and a NaN distance (`μ = 1e300` gave
/// `d = −inf`, found by fuzzing).
fn check_columns<const D: usize>(cols: &[ContactColumns<D>]) -> Result<()> {
    for (i, c) in cols.iter().enumerate() {
        let e = c.extent();
        if !e.is_finite() {
            return Err(GraspqError::OutOfRange {
                item: "contacts".into(),
                index: i,
                requirement: "wrenches (force scale, torque arm, mu, mu_s) whose product is finite"
                    .into(),
                value: e,
            });
        }
        let normal = c.a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let ratio = (e - normal) / normal;
        if ratio.is_nan() || ratio > MAX_EXTENT_RATIO {
            return Err(GraspqError::OutOfRange {
                item: "contacts".into(),
                index: i,
                requirement: format!(
                    "friction (mu, and mu_s over the grasp's size) at most {MAX_EXTENT_RATIO:e} \
                     times the normal force's wrench"
                ),
                value: ratio,
            });
        }
    }
    Ok(())
}

/// A grasp of a 3-D object: its contacts and their maps `G_i` into the 6-D wrench space.
#[derive(Debug, Clone, PartialEq)]
pub struct SpatialGrasp {
    contacts: Vec<SpatialContact>,
    frame: TorqueFrame<Vector3<f64>>,
    columns: Vec<ContactColumns<6>>,
    origin: Vector3<f64>,
    force_scale: f64,
    torque_divisor: f64,
}

impl SpatialGrasp {
    /// Builds `G_i` for every contact: invariant (eqs. 28–32) or classic (eqs. 5–7) form.
    /// Errors: no contacts ([`GraspqError::Empty`]), all contacts coincident so `R = 0`
    /// ([`GraspqError::Degenerate`], invariant form), bad `o`/`L` (classic form).
    pub fn new(contacts: Vec<SpatialContact>, frame: TorqueFrame<Vector3<f64>>) -> Result<Self> {
        if contacts.is_empty() {
            return Err(GraspqError::Empty {
                item: "contacts".into(),
                min: 1,
            });
        }
        let points: Vec<Vector3<f64>> = contacts.iter().map(|c| c.point).collect();
        let FrameScales {
            origin,
            arms,
            force_scale,
            torque_divisor,
        } = frame_scales(&points, frame)?;
        let columns = contacts
            .iter()
            .zip(&arms)
            .map(|(c, arm)| {
                let col = |f: Vector3<f64>| {
                    let t = arm.cross(&f) / torque_divisor;
                    let f = f * force_scale;
                    [f.x, f.y, f.z, t.x, t.y, t.z]
                };
                let n = c.normal;
                ContactColumns {
                    a: col(n),
                    b: col(c.tangent),
                    c: col(c.tangent2()),
                    s: [0.0, 0.0, 0.0, n.x, n.y, n.z],
                    model: c.model,
                }
            })
            .collect::<Vec<_>>();
        check_columns(&columns)?;
        Ok(SpatialGrasp {
            contacts,
            frame,
            columns,
            origin,
            force_scale,
            torque_divisor,
        })
    }

    /// The contacts.
    pub fn contacts(&self) -> &[SpatialContact] {
        &self.contacts
    }

    /// The torque frame the grasp was built with.
    pub fn frame(&self) -> TorqueFrame<Vector3<f64>> {
        self.frame
    }

    /// The torque origin: `r0` (eq. 31) in the invariant form, `o` in the classic form.
    pub fn torque_origin(&self) -> Vector3<f64> {
        self.origin
    }

    /// `R` (eq. 32) in the invariant form; `L` in the classic form.
    pub fn length_scale(&self) -> f64 {
        match self.frame {
            TorqueFrame::Invariant => self.force_scale,
            TorqueFrame::Classic { .. } => self.torque_divisor,
        }
    }

    /// The wrench columns of every contact.
    pub(crate) fn columns(&self) -> &[ContactColumns<6>] {
        &self.columns
    }

    /// The grasp matrix `G = [G_1 … G_m]` (6 × Σ columns), ZQ section 2.1.
    pub fn grasp_matrix(&self) -> DMatrix<f64> {
        grasp_matrix_of(&self.columns)
    }
}

/// `G = [G_1 … G_m]` from the columns (`D × Σ ncols`).
pub(crate) fn grasp_matrix_of<const D: usize>(cols: &[ContactColumns<D>]) -> DMatrix<f64> {
    let k: usize = cols.iter().map(|c| c.ncols()).sum();
    let mut g = DMatrix::zeros(D, k);
    let mut j = 0;
    for c in cols {
        let all = [&c.a, &c.b, &c.c, &c.s];
        let pick: &[usize] = match c.ncols() {
            1 => &[0],
            2 => &[0, 1],
            3 => &[0, 1, 2],
            _ => &[0, 1, 2, 3],
        };
        for &p in pick {
            for r in 0..D {
                g[(r, j)] = all[p][r];
            }
            j += 1;
        }
    }
    g
}

/// A grasp of a planar object: its contacts and their maps into the 3-D wrench space
/// `(f_x, f_y, τ)`.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarGrasp {
    contacts: Vec<PlanarContact>,
    frame: TorqueFrame<Vector2<f64>>,
    columns: Vec<ContactColumns<3>>,
    origin: Vector2<f64>,
    force_scale: f64,
    torque_divisor: f64,
}

impl PlanarGrasp {
    /// Planar analogue of [`SpatialGrasp::new`] (same eqs. 28–32 / 5–7, torque `r × f` scalar).
    pub fn new(contacts: Vec<PlanarContact>, frame: TorqueFrame<Vector2<f64>>) -> Result<Self> {
        if contacts.is_empty() {
            return Err(GraspqError::Empty {
                item: "contacts".into(),
                min: 1,
            });
        }
        let points: Vec<Vector2<f64>> = contacts.iter().map(|c| c.point).collect();
        let FrameScales {
            origin,
            arms,
            force_scale,
            torque_divisor,
        } = frame_scales(&points, frame)?;
        let columns = contacts
            .iter()
            .zip(&arms)
            .map(|(c, arm)| {
                let col = |f: Vector2<f64>| {
                    let t = (arm.x * f.y - arm.y * f.x) / torque_divisor;
                    [f.x * force_scale, f.y * force_scale, t]
                };
                ContactColumns {
                    a: col(c.normal),
                    b: col(c.tangent()),
                    c: [0.0; 3],
                    s: [0.0; 3],
                    model: match c.model {
                        PlanarModel::Fpc => ContactModel::Fpc,
                        PlanarModel::Pcwf { mu } => ContactModel::Pcwf { mu },
                    },
                }
            })
            .collect::<Vec<_>>();
        check_columns(&columns)?;
        Ok(PlanarGrasp {
            contacts,
            frame,
            columns,
            origin,
            force_scale,
            torque_divisor,
        })
    }

    /// The contacts.
    pub fn contacts(&self) -> &[PlanarContact] {
        &self.contacts
    }

    /// The torque frame the grasp was built with.
    pub fn frame(&self) -> TorqueFrame<Vector2<f64>> {
        self.frame
    }

    /// The torque origin (`r0` or `o`).
    pub fn torque_origin(&self) -> Vector2<f64> {
        self.origin
    }

    /// `R` (invariant) or `L` (classic).
    pub fn length_scale(&self) -> f64 {
        match self.frame {
            TorqueFrame::Invariant => self.force_scale,
            TorqueFrame::Classic { .. } => self.torque_divisor,
        }
    }

    /// The wrench columns of every contact.
    pub(crate) fn columns(&self) -> &[ContactColumns<3>] {
        &self.columns
    }

    /// The grasp matrix `G` (3 × Σ columns).
    pub fn grasp_matrix(&self) -> DMatrix<f64> {
        grasp_matrix_of(&self.columns)
    }
}
