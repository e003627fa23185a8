//! Ray shooting and minimum contact forces, in the user's units.
//!
//! A contact `i` at `r_i` with world force `f_i` and spin moment `s_i` about its normal `n_i`
//! exerts the wrench `(f_i, (r_i − about) × f_i + s_i n_i)` (ZQ eqs. 5–7 with origin `about`,
//! `L = 1`; planar: `(f_x, f_y, τ)`). The forces lie in the exact cones of ZQ eqs. 1–4.
//!
//! * [`SpatialGrasp::ray`] — `t(w) = max{t : t w = Σ_i (f_i, …)}` with `Σ f_n ≤ 1`
//!   ([`Criterion::W1`], ZQ eq. 25) or every `f_n ≤ 1` ([`Criterion::WM`], eq. 26). `t = 0` where the
//!   grasp cannot push along `w` at all. For a force-closure grasp `min_{‖w‖=1} t(w) = −d` in the
//!   classic frame about the same point (ZQ eqs. 36–37), since `t(w) w` is where the ray leaves
//!   the wrench set.
//! * [`SpatialGrasp::contact_forces`] — the forces balancing `w_ext`
//!   (`Σ_i (f_i, …) + w_ext = 0`) with the least `Σ f_n` ([`ForceObjective::Sum`]) or the least
//!   `max f_n` ([`ForceObjective::Max`]): `Σ f_n = 1/t_{w1}(−w_ext)` and
//!   `max f_n = 1/t_{wm}(−w_ext)`.
//!
//! Both are second-order cone programs solved by clarabel in [`crate::solve`]; `gap` is
//! `|primal − dual objective|` in the user's units, `solved` whether the solver met its full
//! (relative 1e-10) tolerance. The answers are invariant under a rigid motion of the contacts,
//! `about` and the wrench together, and scale with the units, to within `gap`.
//!
//! The tolerance is relative to the problem's scale, not to `t`: the data are scaled to order
//! one (module `solve::contact_forces`), so `t` is accurate to about `1e-10` of the `t` of a
//! load the grasp resists easily. A ray that barely leaves the origin (a load the grasp can
//! hardly push along, e.g. `t = 7e-6` on a frictionless grasp) is accurate to its `gap`
//! (`≈ 1e-11`), which is `2e-6` of itself; a change of unit that is not a power of two moves it
//! within that gap. `contact_forces` of the opposite load gives `1/t` to about `1e-11` of
//! itself there (`tests/wrench/forces.rs`).
use crate::error::{GraspqError, Result};
use crate::solve::contact_forces::{BalanceObjective, ConicAnswer, NormalBound, balance, ray};
use crate::wrench_set::aggregate::Criterion;
use crate::wrench_set::grasp_matrix::{ContactColumns, PlanarGrasp, SpatialGrasp};
use nalgebra::{SVector, Vector2, Vector3};
use std::fmt;

/// What [`SpatialGrasp::contact_forces`] minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ForceObjective {
    /// The sum of the normal forces `Σ f_n` (`"sum"`); equals `1/t_{w1}(−w_ext)`.
    #[default]
    Sum,
    /// The largest normal force `max_i f_n` (`"max"`); equals `1/t_{wm}(−w_ext)`.
    Max,
}

impl ForceObjective {
    /// `"sum"` or `"max"`.
    pub fn name(self) -> &'static str {
        match self {
            ForceObjective::Sum => "sum",
            ForceObjective::Max => "max",
        }
    }
}

impl std::str::FromStr for ForceObjective {
    type Err = GraspqError;

    /// `"sum"` or `"max"` in any ASCII case; anything else is a [`GraspqError::UnknownName`] of
    /// item `objective`.
    fn from_str(s: &str) -> Result<Self> {
        [ForceObjective::Sum, ForceObjective::Max]
            .into_iter()
            .find(|o| o.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| GraspqError::unknown_name("objective", s, &["sum", "max"]))
    }
}

impl fmt::Display for ForceObjective {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The result of a ray shot (module docs): `t w` is produced by `forces` and `spins`.
#[derive(Debug, Clone, PartialEq)]
pub struct Ray<P> {
    /// `t(w) ≥ 0`, the largest multiple of `w` the bounded contact forces produce.
    pub t: f64,
    /// World-frame contact force `f_i` of every contact (zeros where `t = 0`).
    pub forces: Vec<P>,
    /// Spin moment `s_i` of every contact about its normal (zero for non-soft contacts).
    pub spins: Vec<f64>,
    /// `|primal − dual objective|` of the cone program, in the units of `t`; `+inf` if the
    /// solver gave no interval.
    pub gap: f64,
    /// Whether the solver met its full tolerance (else `t` is its best point, `[t, t + gap]`).
    pub solved: bool,
}

/// The least contact forces balancing an external wrench (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactForces<P> {
    /// Whether admissible forces balance `w_ext` (false: certified infeasible).
    pub feasible: bool,
    /// The least `Σ f_n` or `max f_n` (of the returned forces); `+inf` if infeasible.
    pub value: f64,
    /// World-frame contact force `f_i` of every contact (zeros if infeasible).
    pub forces: Vec<P>,
    /// Spin moment `s_i` of every contact (zero for non-soft contacts and if infeasible).
    pub spins: Vec<f64>,
    /// `|primal − dual objective|` in force units: `0` for a certified infeasibility (and for
    /// `w_ext = 0`), `+inf` if the solver gave no interval.
    pub gap: f64,
    /// Whether the solver met its full tolerance or certified infeasibility.
    pub solved: bool,
}

/// `w` must be finite and nonzero (`item` names it in the error).
pub(crate) fn check_wrench(item: &str, w: &[f64], nonzero: bool) -> Result<()> {
    if let Some(i) = w.iter().position(|x| !x.is_finite()) {
        return Err(GraspqError::NonFinite {
            item: item.into(),
            index: i,
            value: w[i],
        });
    }
    if nonzero && w.iter().all(|&x| x == 0.0) {
        return Err(GraspqError::OutOfRange {
            item: item.into(),
            index: 0,
            requirement: "a nonzero wrench (the ray's direction)".into(),
            value: 0.0,
        });
    }
    Ok(())
}

/// The entry of `w` of largest magnitude, with its index (for messages about the load's size).
fn largest(w: &[f64]) -> (usize, f64) {
    w.iter().enumerate().fold(
        (0, 0.0),
        |(k, m), (i, &x)| if x.abs() > m.abs() { (i, x) } else { (k, m) },
    )
}

/// The ray's `t` must be a finite number in the user's units: the solve itself runs on the load
/// scaled to order one ([`crate::solve::load_scale`]), so only `t = t(w/‖w‖)/‖w‖` itself can
/// overflow, for a load so small that no `f64` holds the multiple (a genuine limit of `f64`).
pub(crate) fn check_ray(item: &str, w: &[f64], ans: &ConicAnswer) -> Result<()> {
    if ans.value.is_finite() {
        return Ok(());
    }
    let (index, value) = largest(w);
    Err(GraspqError::OutOfRange {
        item: item.into(),
        index,
        requirement: "large enough that the ray's multiple t = t(w/|w|)/|w| is a finite f64 \
                      (it overflows for this load)"
            .into(),
        value,
    })
}

/// The balancing forces must be finite in the user's units: they are the scaled problem's times
/// `2^e` ([`crate::solve::load_scale`]) and overflow only for a load near `f64::MAX` that needs
/// larger forces than any `f64` (a genuine limit of `f64`).
fn check_forces(w: &[f64], ans: &ConicAnswer) -> Result<()> {
    let finite = |l: &crate::solve::contact_forces::ContactLoad| {
        l.normal.is_finite() && l.spin.is_finite() && l.tangential.iter().all(|x| x.is_finite())
    };
    if ans.loads.iter().all(finite) && (ans.infeasible || !ans.solved || ans.value.is_finite()) {
        return Ok(());
    }
    let (index, value) = largest(w);
    Err(GraspqError::OutOfRange {
        item: "w_ext".into(),
        index,
        requirement: "small enough that the balancing contact forces are finite f64 numbers \
                      (they overflow for this load)"
            .into(),
        value,
    })
}

/// The world force of each contact from its normal and tangential components: the force rows
/// of the columns `a, b, c` (unit normal and tangential forces).
fn forces_of<const D: usize, const F: usize>(
    cols: &[ContactColumns<D>],
    ans: &ConicAnswer,
) -> Vec<SVector<f64, F>> {
    cols.iter()
        .zip(&ans.loads)
        .map(|(c, l)| {
            SVector::<f64, F>::from_fn(|k, _| {
                l.normal * c.a[k] + l.tangential[0] * c.b[k] + l.tangential[1] * c.c[k]
            })
        })
        .collect()
}

fn objective_of(objective: ForceObjective) -> BalanceObjective {
    match objective {
        ForceObjective::Sum => BalanceObjective::Sum,
        ForceObjective::Max => BalanceObjective::Max,
    }
}

fn ray_result<const D: usize, const F: usize>(
    cols: &[ContactColumns<D>],
    ans: ConicAnswer,
) -> Ray<SVector<f64, F>> {
    Ray {
        t: ans.value,
        forces: forces_of(cols, &ans),
        spins: ans.loads.iter().map(|l| l.spin).collect(),
        gap: ans.gap,
        solved: ans.solved,
    }
}

fn forces_result<const D: usize, const F: usize>(
    cols: &[ContactColumns<D>],
    ans: ConicAnswer,
) -> ContactForces<SVector<f64, F>> {
    ContactForces {
        feasible: !ans.infeasible,
        value: ans.value,
        forces: forces_of(cols, &ans),
        spins: ans.loads.iter().map(|l| l.spin).collect(),
        gap: ans.gap,
        solved: ans.solved,
    }
}

impl SpatialGrasp {
    /// Ray shooting (module docs): the largest `t` such that `t w` (a wrench `(F, T)`, torque
    /// about `about`, default the origin) is produced by contact forces in the cones of ZQ
    /// eqs. 1–4 with `Σ f_n ≤ 1` (`W1`) or every `f_n ≤ 1` (`WM`). Errors: `w` not finite or
    /// zero, `about` not finite.
    pub fn ray(
        &self,
        w: &[f64; 6],
        about: Option<Vector3<f64>>,
        criterion: Criterion,
    ) -> Result<Ray<Vector3<f64>>> {
        check_wrench("w", w, true)?;
        let cols = self.physical_columns(&about.unwrap_or_else(Vector3::zeros))?;
        let ans = ray(&cols, 3, w, NormalBound::of(criterion));
        check_ray("w", w, &ans)?;
        Ok(ray_result(&cols, ans))
    }

    /// The least contact forces (cones of ZQ eqs. 1–4) that balance `w_ext`:
    /// `Σ_i (f_i, (r_i − about) × f_i + s_i n_i) + w_ext = 0`, minimising `Σ f_n` or `max f_n`.
    /// A load the grasp cannot hold is `feasible = false`, not an error. Errors: `w_ext` not
    /// finite, `about` not finite.
    pub fn contact_forces(
        &self,
        w_ext: &[f64; 6],
        about: Option<Vector3<f64>>,
        objective: ForceObjective,
    ) -> Result<ContactForces<Vector3<f64>>> {
        check_wrench("w_ext", w_ext, false)?;
        let cols = self.physical_columns(&about.unwrap_or_else(Vector3::zeros))?;
        let ans = balance(&cols, 3, w_ext, objective_of(objective));
        check_forces(w_ext, &ans)?;
        Ok(forces_result(&cols, ans))
    }
}

impl PlanarGrasp {
    /// Planar [`SpatialGrasp::ray`]: `w = (f_x, f_y, τ)` with `τ = (r − about) × f`, models
    /// FPC and PCwF (`|f_t| ≤ μ f_n`).
    pub fn ray(
        &self,
        w: &[f64; 3],
        about: Option<Vector2<f64>>,
        criterion: Criterion,
    ) -> Result<Ray<Vector2<f64>>> {
        check_wrench("w", w, true)?;
        let cols = self.physical_columns(&about.unwrap_or_else(Vector2::zeros))?;
        let ans = ray(&cols, 2, w, NormalBound::of(criterion));
        check_ray("w", w, &ans)?;
        Ok(ray_result(&cols, ans))
    }

    /// Planar [`SpatialGrasp::contact_forces`].
    pub fn contact_forces(
        &self,
        w_ext: &[f64; 3],
        about: Option<Vector2<f64>>,
        objective: ForceObjective,
    ) -> Result<ContactForces<Vector2<f64>>> {
        check_wrench("w_ext", w_ext, false)?;
        let cols = self.physical_columns(&about.unwrap_or_else(Vector2::zeros))?;
        let ans = balance(&cols, 2, w_ext, objective_of(objective));
        check_forces(w_ext, &ans)?;
        Ok(forces_result(&cols, ans))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objective_names_round_trip() {
        for o in [ForceObjective::Sum, ForceObjective::Max] {
            assert_eq!(o.to_string().parse::<ForceObjective>(), Ok(o));
            assert_eq!(o.name().to_uppercase().parse::<ForceObjective>(), Ok(o));
        }
        let e = "min".parse::<ForceObjective>().unwrap_err();
        assert_eq!(e.kind(), "UnknownName");
        assert!(e.to_string().contains("objective \"min\""));
    }
}
