//! Exact changes of unit by powers of two: the normalisation that makes graspq's answers
//! homogeneous in their units.
//!
//! Multiplying by `2^e` only changes a floating-point number's exponent, so it is exact (as long
//! as the result is a normal number). The stiffness and fixture computations therefore move
//! their inputs to units in which the data are of order one — a length unit `2^ℓ` near the
//! object's size, a force unit `2^f` near the largest stiffness — compute there, where every
//! tolerance is relative by construction and no square or product can overflow or underflow,
//! and scale the answers back. A change of the caller's units by a power of two then changes
//! only `ℓ` and `f`, and the answers are bit-identical up to the exact rescaling; any other
//! change of units is a power of two times a factor in `[1, 2)`, which the (relatively
//! accurate) computation absorbs to rounding.
use nalgebra::{Point2, Vector2};

/// `2^e` for `e ∈ [−1074, 1023]` (exact; subnormal below `−1022`). Outside that range the
/// result is `0` or `∞`; use [`ldexp`] to scale by larger exponents.
#[inline]
pub fn pow2(e: i32) -> f64 {
    if e > 1023 {
        f64::INFINITY
    } else if e >= -1022 {
        f64::from_bits(((e + 1023) as u64) << 52)
    } else if e >= -1074 {
        f64::from_bits(1u64 << (e + 1074))
    } else {
        0.0
    }
}

/// `x · 2^e`, exact whenever the result is a normal number, for any `e` (applied in steps, so
/// an intermediate never overflows or underflows before the result does).
#[inline]
pub fn ldexp(x: f64, e: i32) -> f64 {
    if (-1022..=1023).contains(&e) {
        // One multiplication by a normal power of two: exact unless the result is subnormal.
        x * f64::from_bits(((e + 1023) as u64) << 52)
    } else {
        ldexp_steps(x, e)
    }
}

fn ldexp_steps(mut x: f64, mut e: i32) -> f64 {
    while e > 1000 {
        x *= pow2(1000);
        e -= 1000;
        if x == 0.0 || !x.is_finite() {
            return x;
        }
    }
    while e < -1000 {
        x *= pow2(-1000);
        e += 1000;
        if x == 0.0 || !x.is_finite() {
            return x;
        }
    }
    x * pow2(e)
}

/// The binary exponent `⌊log₂ |x|⌋` of a finite nonzero `x`, read exactly from its bits
/// (subnormals included); `None` for zero and non-finite values.
#[inline]
pub fn exponent(x: f64) -> Option<i32> {
    if x == 0.0 || !x.is_finite() {
        return None;
    }
    let bits = x.abs().to_bits();
    let biased = (bits >> 52) as i32;
    if biased > 0 {
        Some(biased - 1023)
    } else {
        let mantissa = bits & ((1u64 << 52) - 1);
        Some(63 - mantissa.leading_zeros() as i32 - 1074)
    }
}

/// The exponent of the largest magnitude among `values` (`None` when all are zero).
#[inline]
pub fn max_exponent(values: impl IntoIterator<Item = f64>) -> Option<i32> {
    values.into_iter().filter_map(exponent).max()
}

/// A planar local frame for a point set: `local = (x − origin) · 2^−exponent`, with the origin
/// at the centre of the bounding box and `2^exponent` the bounding box's larger half-extent
/// rounded down to a power of two, so local coordinates lie in `[−2, 2]`. Differences of nearby
/// points are exact (Sterbenz), so the local shape is the caller's shape, rescaled exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalFrame2 {
    /// The origin, in the caller's coordinates.
    pub origin: Vector2<f64>,
    /// The length unit is `2^exponent` of the caller's.
    pub exponent: i32,
}

impl LocalFrame2 {
    /// The frame of the nonempty finite `points`; `None` when they all coincide.
    pub fn of_points(points: &[Point2<f64>]) -> Option<Self> {
        let first = *points.first()?;
        let (mut lo, mut hi) = (first, first);
        for p in points {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        // Halves first: neither the centre nor the half-extent can overflow.
        let origin = lo.coords * 0.5 + hi.coords * 0.5;
        let half = (hi.coords * 0.5 - lo.coords * 0.5).max();
        Some(Self {
            origin,
            exponent: exponent(half)?,
        })
    }

    /// A caller's point in local coordinates.
    pub fn to_local(&self, p: &Point2<f64>) -> Point2<f64> {
        Point2::from((p.coords - self.origin).map(|x| ldexp(x, -self.exponent)))
    }

    /// A local point in the caller's coordinates.
    pub fn to_global(&self, p: &Point2<f64>) -> Point2<f64> {
        Point2::from(p.coords.map(|x| ldexp(x, self.exponent)) + self.origin)
    }

    /// A local length in the caller's unit.
    pub fn length(&self, x: f64) -> f64 {
        ldexp(x, self.exponent)
    }

    /// A caller's length in the local unit.
    pub fn to_local_length(&self, x: f64) -> f64 {
        ldexp(x, -self.exponent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_and_powers_are_exact() {
        assert_eq!(exponent(1.0), Some(0));
        assert_eq!(exponent(-3.0), Some(1));
        assert_eq!(exponent(0.75), Some(-1));
        assert_eq!(exponent(f64::MIN_POSITIVE), Some(-1022));
        assert_eq!(exponent(f64::from_bits(1)), Some(-1074));
        assert_eq!(exponent(f64::from_bits(3)), Some(-1073));
        assert_eq!(exponent(f64::MAX), Some(1023));
        assert_eq!(exponent(0.0), None);
        assert_eq!(exponent(f64::NAN), None);
        for e in -1074..=1023 {
            assert_eq!(exponent(pow2(e)), Some(e));
        }
        assert_eq!(ldexp(f64::from_bits(1), 1074 + 1000), pow2(1000));
        assert_eq!(ldexp(1.5e300, -2000), 1.5e300 * pow2(-1000) * pow2(-1000));
        assert_eq!(ldexp(3.0, 2000), f64::INFINITY);
        assert_eq!(max_exponent([0.0, -5.0, 0.1]), Some(2));
    }

    #[test]
    fn local_frames_round_trip() {
        let pts = [Point2::new(1e6 + 0.25, -3.0), Point2::new(1e6 + 2.25, 1.0)];
        let f = LocalFrame2::of_points(&pts).unwrap();
        assert_eq!(f.exponent, 1);
        for p in &pts {
            let l = f.to_local(p);
            assert!(l.x.abs() <= 2.0 && l.y.abs() <= 2.0);
            assert_eq!(f.to_global(&l), *p);
        }
        assert!(LocalFrame2::of_points(&[pts[0], pts[0]]).is_none());
    }
}
