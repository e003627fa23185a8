//! Exact binary scaling of a user's load before a conic solve, so that every representable load
//! (`‖w‖` from the subnormals to `f64::MAX`) reaches the solver at order one, and the answer
//! goes back by the same power of two.
//!
//! Not a paper equation: floating-point hygiene. A naive `‖w‖ = (Σ w_k²)^½` overflows above
//! `‖w‖ ≈ 1e154` and underflows below `1e-154`, and a factor `2^e` built by `2f64.powi(e)` is `0`
//! or `inf` for `|e| > 1023` although `x·2^e` may be representable. Here the load is first divided
//! by the power of two nearest its largest entry (no squares), then by the one nearest its norm,
//! and every factor is applied in steps whose own value is a normal number. Multiplying by a
//! power of two changes no digit, so `ray(2^k·w).t == ray(w).t / 2^k` bit for bit and
//! `contact_forces(2^k·w).value == 2^k·contact_forces(w).value`; other factors agree to rounding.

/// The binary exponent `e` of the power of two nearest `x` (`x` positive and finite, subnormals
/// included); `0` for anything else.
pub(crate) fn exponent(x: f64) -> i32 {
    if x > 0.0 && x.is_finite() {
        x.log2().round() as i32
    } else {
        0
    }
}

/// `2^e` for `|e| ≤ 1000`, built from its bits (exact).
fn pow2_normal(e: i32) -> f64 {
    debug_assert!((-1000..=1000).contains(&e));
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// `x·2^e`, exact whenever the result is a normal number (rounded only where it is subnormal,
/// `0` or `inf` where it under- or overflows), for any `e`.
pub(crate) fn times_pow2(x: f64, e: i32) -> f64 {
    let mut x = x;
    let mut e = e;
    while e != 0 && x != 0.0 && x.is_finite() {
        let step = e.clamp(-1000, 1000);
        x *= pow2_normal(step);
        e -= step;
    }
    x
}

/// `‖v‖` without overflow or underflow: the entries are brought to order one by the power of
/// two nearest the largest first (exactly), and the norm taken back by it.
pub(crate) fn safe_norm(v: &[f64]) -> f64 {
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    let e = exponent(m);
    let sum: f64 = v.iter().map(|x| times_pow2(*x, -e).powi(2)).sum();
    times_pow2(sum.sqrt(), e)
}

/// A load brought to order one: `unit = w·2^{−exponent}` with its torque rows (index
/// `≥ force_rows`) further divided by the moment arm `l` (a power of two), and `‖unit‖` within a
/// factor `√2` of one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ScaledLoad<const D: usize> {
    pub unit: [f64; D],
    /// The binary exponent taken out of the load: a ray's `t` in the user's units is the
    /// scaled problem's `t` times `2^{−exponent}`, a force is the scaled force times
    /// `2^{exponent}`.
    pub exponent: i32,
}

/// Scales `w` (finite) as [`ScaledLoad`] describes; the zero load stays zero with exponent 0.
pub(crate) fn scale_load<const D: usize>(w: &[f64; D], force_rows: usize, l: f64) -> ScaledLoad<D> {
    // 1. by the largest entry: no squares yet, and every entry now at most about one
    let top = w.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let e1 = exponent(top);
    let mut s = w.map(|x| times_pow2(x, -e1));
    // 2. the torque rows in units of the arm, as the model's columns are
    let el = exponent(l);
    for v in s.iter_mut().skip(force_rows) {
        *v = times_pow2(*v, -el);
    }
    // 3. by the norm, now safe to square (but still computed without overflow)
    let e2 = exponent(safe_norm(&s));
    ScaledLoad {
        unit: s.map(|x| times_pow2(x, -e2)),
        exponent: e1 + e2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_of_two_are_exact_across_the_whole_range() {
        assert_eq!(times_pow2(1.0, -1074), f64::from_bits(1));
        assert_eq!(times_pow2(f64::from_bits(1), 1074), 1.0);
        assert_eq!(times_pow2(3.0, 1022), 3.0 * 2f64.powi(1022));
        assert_eq!(times_pow2(1.5, 2000), f64::INFINITY);
        assert_eq!(times_pow2(1.5, -2000), 0.0);
        assert_eq!(exponent(f64::from_bits(1)), -1074);
        assert_eq!(exponent(f64::MAX), 1024);
        assert_eq!(exponent(0.0), 0);
    }

    #[test]
    fn the_norm_neither_overflows_nor_underflows() {
        assert!((safe_norm(&[3e200, 4e200]) / 5e200 - 1.0).abs() < 1e-15);
        assert_eq!(
            safe_norm(&[3.0 * 2f64.powi(-1060), 4.0 * 2f64.powi(-1060)]),
            5.0 * 2f64.powi(-1060)
        );
        assert_eq!(safe_norm(&[f64::MAX, 0.0]), f64::MAX);
        assert!((safe_norm(&[3e-300, 4e-300]) / 5e-300 - 1.0).abs() < 1e-15);
        assert_eq!(safe_norm(&[0.0, 0.0]), 0.0);
    }

    #[test]
    fn a_load_of_any_size_is_brought_to_order_one_by_a_power_of_two() {
        let w = [0.3, -0.2, 0.1, 0.05, 0.4, -0.6];
        let base = scale_load(&w, 3, 4.0);
        for k in [-1000, -900, -500, 0, 500, 1000] {
            let wk = w.map(|x| times_pow2(x, k));
            let s = scale_load(&wk, 3, 4.0);
            assert_eq!(s.unit, base.unit, "k = {k}");
            assert_eq!(s.exponent, base.exponent + k, "k = {k}");
        }
        let n = safe_norm(&base.unit);
        assert!((0.7..=1.42).contains(&n), "{n}");
        // the largest load there is
        let s = scale_load(&[f64::MAX, -f64::MAX, 0.0], 2, 1.0);
        assert!(s.unit.iter().all(|x| x.is_finite()) && safe_norm(&s.unit) <= 1.42);
    }
}
