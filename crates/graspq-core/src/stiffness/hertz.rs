//! Normal contact stiffness from materials by Hertz theory (the compliance model behind LBR
//! section V, refs. [7], [29]), so a fixture designer can start from materials and preload.
//!
//! Two bodies touching at a point, with Young's moduli `E1, E2`, Poisson ratios `ν1, ν2` and
//! radii of curvature `R1, R2` at the contact (spherical tips; `±∞` = flat, a negative radius =
//! concave, as long as `1/R1 + 1/R2 > 0`):
//!
//! ```text
//!   1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2          1/R = 1/R1 + 1/R2
//!   F = (4/3) E* √R δ^{3/2}                      (Hertz: preload F, approach δ)
//!   k = dF/dδ = 2 E* √(R δ) = (3/2) (4/3 E* √R)^{2/3} F^{1/3} = (6 E*² R F)^{1/3}
//!   contact radius  a = √(R δ) = (3 F R / (4 E*))^{1/3}
//! ```
//!
//! The stiffness grows with the preload as `F^{1/3}` (zero at zero preload: an unloaded Hertz
//! contact has no linear stiffness). Use it as `k_n` of a linear-spring model.
//!
//! **Units.** The formulas are homogeneous: with moduli in force/length², radii in lengths and
//! the preload a force, `k` is a force/length, `δ` and `a` lengths. They are evaluated so that
//! no intermediate overflows (`E*²` of a modulus of 1e200 would): `E*` and `R` as harmonic
//! sums of inputs divided by their largest power of two, the cube roots on mantissas with
//! exponents that are multiples of three (exact). An answer too large for `f64` is `OutOfRange`.
use crate::error::{GraspqError, Result};
use crate::geometry::scale::{exponent, ldexp, max_exponent};

/// `1 / Σ a_i / x_i` computed with the `x_i` divided by the power of two of the largest finite
/// one (exact), so that no quotient overflows; `x_i` may be `±∞` (contributing nothing).
fn harmonic(terms: [(f64, f64); 2]) -> f64 {
    let m = max_exponent(terms.iter().map(|t| t.1).filter(|x| x.is_finite())).unwrap_or(0);
    let sum: f64 = terms.iter().map(|(a, x)| a / ldexp(*x, -m)).sum();
    ldexp(1.0 / sum, m)
}

/// `x = m · 2^{3i}` with `m ∈ [1, 8)`, for finite `x > 0`: `∛x = ∛m · 2^i` exactly.
fn split3(x: f64) -> (f64, i32) {
    let i = exponent(x).unwrap_or(0).div_euclid(3);
    (ldexp(x, -3 * i), i)
}

/// Elastic properties and curvature of one body at the contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzBody {
    /// Young's modulus `E > 0` (e.g. Pa).
    pub young_modulus: f64,
    /// Poisson ratio `ν ∈ (−1, 0.5]`.
    pub poisson_ratio: f64,
    /// Radius of curvature at the contact (length; `±∞` flat, negative concave).
    pub radius: f64,
}

/// The Hertz contact at a given preload.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzContact {
    /// Normal stiffness `k = dF/dδ` (force per length).
    pub stiffness: f64,
    /// Mutual approach `δ` of the two bodies under the preload.
    pub approach: f64,
    /// Radius of the contact circle.
    pub contact_radius: f64,
    /// Effective modulus `E*`.
    pub effective_modulus: f64,
    /// Effective radius `R`.
    pub effective_radius: f64,
}

fn out_of_range(item: &str, index: usize, requirement: &str, value: f64) -> GraspqError {
    GraspqError::OutOfRange {
        item: item.into(),
        index,
        requirement: requirement.into(),
        value,
    }
}

fn check_body(i: usize, b: &HertzBody) -> Result<()> {
    for (item, v) in [
        ("young_modulus", b.young_modulus),
        ("poisson_ratio", b.poisson_ratio),
    ] {
        if !v.is_finite() {
            return Err(GraspqError::NonFinite {
                item: item.into(),
                index: i,
                value: v,
            });
        }
    }
    if b.radius.is_nan() {
        return Err(GraspqError::NonFinite {
            item: "radius".into(),
            index: i,
            value: b.radius,
        });
    }
    if b.young_modulus <= 0.0 {
        return Err(out_of_range("young_modulus", i, "> 0", b.young_modulus));
    }
    if !(b.poisson_ratio > -1.0 && b.poisson_ratio <= 0.5) {
        return Err(out_of_range(
            "poisson_ratio",
            i,
            "in (-1, 0.5]",
            b.poisson_ratio,
        ));
    }
    if b.radius == 0.0 {
        return Err(out_of_range(
            "radius",
            i,
            "nonzero (±inf for flat)",
            b.radius,
        ));
    }
    Ok(())
}

/// The Hertz point contact of `body1` and `body2` under the normal `preload ≥ 0` (module docs).
///
/// Errors: `NonFinite` inputs (radii may be `±∞`), `OutOfRange` moduli, ratios, radii (zero, or
/// `1/R1 + 1/R2 ≤ 0`: no convex contact) or a negative preload.
pub fn hertz_contact(preload: f64, body1: &HertzBody, body2: &HertzBody) -> Result<HertzContact> {
    if !preload.is_finite() {
        return Err(GraspqError::NonFinite {
            item: "preload".into(),
            index: 0,
            value: preload,
        });
    }
    if preload < 0.0 {
        return Err(out_of_range("preload", 0, ">= 0", preload));
    }
    check_body(0, body1)?;
    check_body(1, body2)?;
    let e_star = harmonic([
        (1.0 - body1.poisson_ratio.powi(2), body1.young_modulus),
        (1.0 - body2.poisson_ratio.powi(2), body2.young_modulus),
    ]);
    let r = harmonic([(1.0, body1.radius), (1.0, body2.radius)]);
    if r.is_nan() || r <= 0.0 || r == f64::INFINITY {
        // Curvature 1/R1 + 1/R2 ≤ 0 (r = ∞: exactly zero).
        return Err(out_of_range(
            "radius",
            0,
            "1/R1 + 1/R2 > 0 (a convex contact)",
            1.0 / body1.radius + 1.0 / body2.radius,
        ));
    }
    if !(e_star > 0.0 && e_star.is_finite()) {
        return Err(out_of_range(
            "young_modulus",
            0,
            "of a magnitude whose effective modulus E* is a finite, nonzero f64",
            e_star,
        ));
    }
    let (stiffness, contact_radius, approach) = if preload == 0.0 {
        (0.0, 0.0, 0.0)
    } else {
        let ((em, ie), (rm, ir), (fm, i_f)) = (split3(e_star), split3(r), split3(preload));
        let stiffness = ldexp((6.0 * em * em * rm * fm).cbrt(), 2 * ie + ir + i_f);
        let am = (3.0 * fm * rm / (4.0 * em)).cbrt();
        let ia = i_f + ir - ie;
        // δ = a²/R = (a_m²/r_m) 2^{2 i_a − 3 i_r}.
        (
            stiffness,
            ldexp(am, ia),
            ldexp(am * am / rm, 2 * ia - 3 * ir),
        )
    };
    if !(stiffness.is_finite() && approach.is_finite() && contact_radius.is_finite()) {
        return Err(out_of_range(
            "preload",
            0,
            "of a magnitude whose contact stiffness and approach are finite f64",
            preload,
        ));
    }
    Ok(HertzContact {
        stiffness,
        approach,
        contact_radius,
        effective_modulus: e_star,
        effective_radius: r,
    })
}

/// Shorthand for `hertz_contact(...).stiffness`.
pub fn hertz_normal_stiffness(preload: f64, body1: &HertzBody, body2: &HertzBody) -> Result<f64> {
    Ok(hertz_contact(preload, body1, body2)?.stiffness)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steel(radius: f64) -> HertzBody {
        HertzBody {
            young_modulus: 210e9,
            poisson_ratio: 0.3,
            radius,
        }
    }

    #[test]
    fn steel_ball_on_steel_flat_by_hand() {
        // E* = 1 / (2 (1 − 0.09) / 210e9) = 115.384615…e9 Pa; R = 5 mm; F = 100 N.
        // k = (6 E*² R F)^{1/3} = (6 · 1.331360947e22 · 5e-3 · 100)^{1/3} = (3.994082840e22)^{1/3}
        //   = 3.41826…e7 N/m (3.41826³ = 39.9408). And k = (3/2) F / δ.
        let c = hertz_contact(100.0, &steel(5e-3), &steel(f64::INFINITY)).unwrap();
        assert!((c.effective_modulus - 115.384_615_384_6e9).abs() < 1e3);
        let hand = (6.0f64 * 115.384_615_384_615e9f64.powi(2) * 5e-3 * 100.0).cbrt();
        assert!((c.stiffness - hand).abs() / hand < 1e-14);
        assert!(
            (c.stiffness - 3.418_26e7).abs() / 3.418_26e7 < 1e-5,
            "{}",
            c.stiffness
        );
        assert!((c.stiffness - 1.5 * 100.0 / c.approach).abs() / c.stiffness < 1e-12);
        // Same from the (3/2)(4/3 E*√R)^{2/3} F^{1/3} form.
        let alt = 1.5
            * (4.0 / 3.0 * c.effective_modulus * (5e-3f64).sqrt()).powf(2.0 / 3.0)
            * 100f64.cbrt();
        assert!((alt - c.stiffness).abs() / alt < 1e-12);
    }

    #[test]
    fn bad_materials() {
        let e = hertz_contact(-1.0, &steel(1.0), &steel(1.0)).unwrap_err();
        assert_eq!(e.kind(), "OutOfRange");
        let mut b = steel(1.0);
        b.poisson_ratio = 0.7;
        assert_eq!(
            hertz_contact(1.0, &b, &steel(1.0)).unwrap_err().kind(),
            "OutOfRange"
        );
        // Concave seat tighter than the ball: no convex contact.
        assert_eq!(
            hertz_contact(1.0, &steel(1.0), &steel(-0.5))
                .unwrap_err()
                .kind(),
            "OutOfRange"
        );
        b = steel(f64::NAN);
        assert_eq!(
            hertz_contact(1.0, &b, &steel(1.0)).unwrap_err().kind(),
            "NonFinite"
        );
    }
}
