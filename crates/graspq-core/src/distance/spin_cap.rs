//! Soft fingers whose torsion dwarfs the rest of the grasp (`μ_s‖s‖` many orders above the
//! contact's force wrench, e.g. `μ_s = 1e12` on a grasp of size one).
//!
//! Such a set is a needle: long along the spin moments, thin elsewhere, and `d(0, W)` is set by
//! its thin directions. Every tolerance of the searches is relative to the set's extent (the
//! needle's length), so the value fell below them: at `μ_s = 1e12` a force-closure grasp
//! snapped to `d = 0` with `certified = True`, and at `1e8`–`1e11` the intervals missed the
//! truth. So a contact whose spin extent exceeds [`SPIN_CAP`] times its force extent is solved
//! with `μ_s` lowered to that cap, and the interval is carried back:
//!
//! * **upper bound**: the capped set `W'` lies in `W` (eqs. 3–4: the bicone and the ellipsoid
//!   grow with `μ_s`), so `q_W ≤ q_{W'}` everywhere and `d(0, W) ≤ d(0, W') ≤ bound'`;
//! * **lower bound**: a value attained on `W` itself: `q_W` (eq. 9) at the capped worst
//!   direction, and at that direction projected off the capped contacts' spin moments `s_i`,
//!   where their torsion terms vanish (`q_{W_i}` sees `μ_s` only through `μ_s |s_i·u|`,
//!   eqs. 44–45). The capped optimum tilts off those moments by about `1/cap`, so the two
//!   bounds close to about `1/cap` of the value (SFCl; `1/cap²` for SFCe). The projection is
//!   exact to rounding only, which a torsion beyond about 1e16 times the grasp magnifies; the
//!   direction's pure force part, which has no moment at all, is tried too. Where the spin
//!   moments span the torque space (three contacts with independent normals) it is the
//!   projection, exactly; otherwise the interval stays valid but may not certify.
//!
//! Force closure is the capped set's (a force-closure `W'` makes `W ⊃ W'` one; the reverse
//! needs torsion beyond the cap to close the grasp, and is reported as the boundary, `d = 0`).
use crate::distance::result::{Distance, DistanceOptions};
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::{axpy, dot, norm, scale};
use nalgebra::SVector;

/// Largest ratio of a contact's spin extent `μ_s‖s‖∞` to its force extent
/// `‖a‖∞ + μ(‖b‖∞ + ‖c‖∞)` solved as given (module docs).
pub const SPIN_CAP: f64 = 1e6;

/// The columns with every spin extent above [`SPIN_CAP`] lowered to it, and which were
/// lowered; `None` when none was.
pub(crate) fn spin_capped<const D: usize>(
    cols: &[ContactColumns<D>],
) -> Option<(Vec<ContactColumns<D>>, Vec<bool>)> {
    let inf = |v: &[f64; D]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut any = false;
    let mut capped = Vec::with_capacity(cols.len());
    let mut mask = Vec::with_capacity(cols.len());
    for c in cols {
        let (mu, mu_s) = (c.model.mu(), c.model.mu_s());
        let force = inf(&c.a) + mu * (inf(&c.b) + inf(&c.c));
        let spin = inf(&c.s);
        let cap = SPIN_CAP * force / spin;
        let lower = mu_s > 0.0 && spin > 0.0 && force > 0.0 && mu_s > cap && cap.is_finite();
        any |= lower;
        mask.push(lower);
        capped.push(ContactColumns {
            model: if lower {
                c.model.with_coefficients(mu, cap)
            } else {
                c.model
            },
            ..*c
        });
    }
    any.then_some((capped, mask))
}

/// The answer for the true columns `cols` from the answer `r` on their capped copy (module
/// docs). `unit` is `cols` scaled by the exact power of two `inv` (extent about one), on which
/// the objective is evaluated without overflow; values are scaled back by `size = 1/inv`.
pub(crate) fn uncapped<const D: usize>(
    unit: &[ContactColumns<D>],
    mask: &[bool],
    size: f64,
    criterion: Criterion,
    opts: &DistanceOptions,
    r: Distance<D>,
) -> Distance<D> {
    let set = WrenchSet {
        cols: unit,
        criterion,
        cone: opts.cone,
    };
    let u0: [f64; D] = r.u.into();
    let mut best = (set.q(&u0), u0);
    // u projected off the capped contacts' spin moments (Gram–Schmidt on the s_i)
    let mut basis: Vec<[f64; D]> = Vec::new();
    for (c, _) in unit.iter().zip(mask).filter(|(_, m)| **m) {
        let mut v = c.s;
        for b in &basis {
            v = axpy(&v, -dot(&v, b), b);
        }
        let n = norm(&v);
        if n > 1e-8 * norm(&c.s) {
            basis.push(scale(1.0 / n, &v));
        }
    }
    let mut p = u0;
    for b in &basis {
        p = axpy(&p, -dot(&p, b), b);
    }
    // The projection leaves `s_i·p` at rounding, which a torsion of 1e70 still magnifies;
    // the pure force part of `u` has no moment at all, so no torsion term, exactly (spatial
    // grasps: the moments are the last three rows).
    let mut force = [0.0; D];
    if D == 6 {
        force[..3].copy_from_slice(&u0[..3]);
    }
    for p in [p, force] {
        let n = norm(&p);
        if n > 0.0 && n.is_finite() {
            let p = scale(1.0 / n, &p);
            let q = set.q(&p);
            if q > best.0 {
                best = (q, p);
            }
        }
    }
    let d = best.0 * size;
    let (d, force_closure) = if r.force_closure {
        (d, d < 0.0)
    } else {
        (d.max(0.0), false)
    };
    let bound = r.bound.max(d);
    Distance {
        d,
        u: SVector::from(best.1),
        force_closure,
        bound,
        certified: bound - d <= opts.tol * d.abs(),
        iterations: r.iterations,
    }
}
