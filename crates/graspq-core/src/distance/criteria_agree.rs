//! Force closure is a property of the grasp, not of the criterion: `W_c^1` and `W_c^M` hold the
//! origin in their interiors together (`W_c^1 ⊂ W_c^M ⊂ m·W_c^1` when the origin lies in
//! `W_c^1`, eqs. 25–26), so `d(0, W_c^1)` and `d(0, W_c^M)` are negative together, and zero
//! together. Their values bracket each other: `m·d(0, W_c^1) ≤ d(0, W_c^M) ≤ d(0, W_c^1)` for a
//! force-closure grasp of `m` contacts.
//!
//! The two searches decide near the boundary each by its own rounding: a rotated and scaled
//! SFCe pair once gave `d = −2.4e-5` ("force closure") for `W_c^1` and `d = 0` for `W_c^M`. So a
//! `W_c^M` answer that is not clearly force closure — `bound ≥ −m·ζ`, with `ζ` the zero of
//! `W_c^1` ([`WrenchSet::zero`]) — defers to the `W_c^1` answer of the same columns: beyond that
//! bound `d(0, W_c^1) ≤ bound/m < −ζ`, and the `W_c^1` search (whose `d` is attained, so a lower
//! bound) reports force closure too. Flat sets (no interior, `d = 0` for both) and separated
//! ones (`d > 0`, the same value for both, [`crate::distance::certified`]) need no second search.
use crate::distance::result::Distance;
use crate::wrench_set::aggregate::WrenchSet;
use nalgebra::SVector;

/// Whether a `W_c^M` answer `r` of a set of `m` contacts must be checked against `W_c^1`
/// (module docs): it is not clearly force closure, nor flat, nor separated.
pub(crate) fn needs_w1<const D: usize>(r: &Distance<D>, flat: bool, m: usize, zero1: f64) -> bool {
    !flat && r.d <= 0.0 && r.bound >= -(m as f64) * zero1
}

/// The `W_c^M` answer `r` made to agree with the `W_c^1` answer `r1` of the same grasp (module
/// docs). `set` is the `W_c^M` set; every value returned is attained on it.
///
/// * `W_c^1` force closure: `W_c^M` is too, and `d(0, W_c^M) ≤ d(0, W_c^1) ≤ r1.bound`; its `d`
///   is the best negative value attained among `r`'s and `q_{W_c^M}(u1) ≤ q_{W_c^1}(u1) < 0`
///   (eqs. 38–40), never snapped to zero.
/// * `W_c^1` separated (`d > 0`): `d(0, W_c^M) = d(0, W_c^1)`, attained at `u1`.
/// * `W_c^1` zero (the origin on its boundary): so on `W_c^M`'s, `q_{W_c^M}(u1) = 0` attained.
pub(crate) fn agree_with_w1<const D: usize>(
    set: &WrenchSet<'_, D>,
    r: Distance<D>,
    r1: &Distance<D>,
    tol: f64,
) -> Distance<D> {
    let iterations = r.iterations + r1.iterations;
    let u1: [f64; D] = r1.u.into();
    let q1 = set.q(&u1);
    if r1.force_closure {
        let mut best = (f64::NEG_INFINITY, r.u);
        for (q, u) in [(r.d, r.u), (set.q(&r.u.into()), r.u), (q1, r1.u)] {
            if q < 0.0 && q > best.0 {
                best = (q, u);
            }
        }
        if best.0 == f64::NEG_INFINITY {
            // rounding only (`q_{W_c^M}(u1) ≤ q_{W_c^1}(u1) < −ζ` in exact arithmetic)
            best = (r1.d, r1.u);
        }
        let d = best.0;
        let bound = r.bound.min(r1.bound).max(d);
        return Distance {
            d,
            u: best.1,
            force_closure: true,
            bound,
            certified: bound - d <= tol * d.abs(),
            iterations,
        };
    }
    if r.d >= 0.0 && (r.d > 0.0) == (r1.d > 0.0) {
        return Distance { iterations, ..r };
    }
    let (d, bound) = if r1.d > 0.0 {
        (q1.max(0.0), r1.bound.max(q1))
    } else {
        (0.0, 0.0)
    };
    Distance {
        d,
        u: SVector::from(u1),
        force_closure: false,
        bound,
        certified: bound - d <= tol * d.abs(),
        iterations,
    }
}
