//! The distance of coaxial and nearly coaxial grasps on the slices of [`crate::distance::coaxial`]
//! (ZQ eqs. 36–37 in four or five dimensions), the nearly coaxial ones through their coaxial
//! neighbour ([`crate::distance::near_coaxial`]).
use crate::distance::active_set::active_set_newton;
use crate::distance::coaxial::{SLICE4, SLICE5, axis_frame, coaxial_axis, lift, sliced, two_ended};
use crate::distance::near_coaxial::coaxial_neighbour;
use crate::distance::result::{Distance, DistanceOptions};
use crate::distance::unit::{answer, unit_distance};
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::scale;
use nalgebra::SVector;

/// A spatial grasp whose contacts all lie on one line with their normals along it: the distance
/// on the 5-D slice of [`crate::distance::coaxial`] (its worst directions form a circle in six
/// dimensions), or on the 4-D slice when its frictional contacts sit at two ends (a parallel
/// jaw); a grasp within [`crate::distance::near_coaxial::NEAR`] of such a one through its coaxial
/// neighbour; `None` for any other grasp. With the result, whether the set was found flat.
pub(crate) fn coaxial_distance<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Option<(Distance<D>, bool)> {
    if D != 6 {
        return None;
    }
    let six = |v: &[f64; D]| -> [f64; 6] { std::array::from_fn(|k| v[k]) };
    let cols6: Vec<ContactColumns<6>> = cols
        .iter()
        .map(|c| ContactColumns {
            a: six(&c.a),
            b: six(&c.b),
            c: six(&c.c),
            s: six(&c.s),
            model: c.model,
        })
        .collect();
    if let Some(r) = exactly_coaxial(&cols6, criterion, opts) {
        return Some(r);
    }
    let r = nearly_coaxial(&cols6, criterion, opts)?;
    let r = Distance {
        d: r.d,
        u: SVector::from_fn(|k, _| r.u[k]),
        force_closure: r.force_closure,
        bound: r.bound,
        certified: r.certified,
        iterations: r.iterations,
    };
    let decided = opts.threshold.is_some_and(|t| t < r.d || t > r.bound);
    if r.certified || decided {
        return Some((r, false));
    }
    // The neighbour's interval is wider than `tol`: the general search, and the tighter of
    // the two intervals (both are valid; both values are attained on the grasp itself).
    let (g, flat) = unit_distance(cols, criterion, opts);
    let zero = WrenchSet {
        cols,
        criterion,
        cone: opts.cone,
    }
    .zero();
    let (d, u) = if g.d > r.d { (g.d, g.u) } else { (r.d, r.u) };
    let bound = g.bound.min(r.bound);
    let it = g.iterations + r.iterations;
    Some((answer(d, bound, u.into(), zero, opts.tol, it), flat))
}

/// [`coaxial_distance`] of a grasp whose axis is exact (within [`crate::distance::coaxial`]'s rounding).
fn exactly_coaxial<const D: usize>(
    cols6: &[ContactColumns<6>],
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Option<(Distance<D>, bool)> {
    let e = coaxial_axis(cols6, opts.cone)?;
    let frame = axis_frame(&e);
    Some(if two_ended(&frame, cols6) {
        on_slice(&frame, &SLICE4, cols6, criterion, opts)
    } else {
        on_slice(&frame, &SLICE5, cols6, criterion, opts)
    })
}

/// [`coaxial_distance`] of a nearly coaxial grasp through its coaxial neighbour
/// ([`crate::distance::near_coaxial`]): the neighbour's worst direction, polished on the grasp itself by
/// the KKT Newton solve, and the neighbour's bound plus the Hausdorff bound `δ` of the two sets
/// (`d(0, W) ≤ d(0, W') + δ`).
fn nearly_coaxial(
    cols6: &[ContactColumns<6>],
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Option<Distance<6>> {
    let near = coaxial_neighbour(cols6, opts.cone)?;
    let (r, _) = exactly_coaxial::<6>(&near.cols, criterion, opts)?;
    let shift = match criterion {
        Criterion::W1 => near.shift.iter().copied().fold(0.0, f64::max),
        Criterion::WM => near.shift.iter().sum(),
    };
    let set = WrenchSet {
        cols: cols6,
        criterion,
        cone: opts.cone,
    };
    let u0: [f64; 6] = r.u.into();
    let mut best = (u0, set.q(&u0));
    if best.1 < 0.0 {
        // the KKT solve from the neighbour's optimum (in max form: ν = −u, h = −q)
        let gap = (r.bound - r.d).max(0.0) + 2.0 * shift;
        let h = -best.1;
        let delta = (3.0 * (gap * h).sqrt()).clamp(1e-9 * h, h);
        let (n2, h2) = active_set_newton(&set, scale(-1.0, &u0), delta);
        if -h2 > best.1 {
            best = (scale(-1.0, &n2), -h2);
        }
    }
    let bound = (r.bound + shift).max(best.1);
    Some(answer(
        best.1,
        bound,
        best.0,
        set.zero(),
        opts.tol,
        r.iterations,
    ))
}

/// The distance on the slice of `rows` of [`crate::distance::coaxial`], lifted back to `D` dimensions.
fn on_slice<const K: usize, const D: usize>(
    frame: &[[f64; 6]; 6],
    rows: &[usize; K],
    cols6: &[ContactColumns<6>],
    criterion: Criterion,
    opts: &DistanceOptions,
) -> (Distance<D>, bool) {
    let (r, flat) = unit_distance(&sliced(frame, rows, cols6), criterion, opts);
    let u = lift(frame, rows, &r.u.into());
    let r = Distance {
        d: r.d,
        u: SVector::from_fn(|k, _| u[k]),
        force_closure: r.force_closure,
        bound: r.bound,
        certified: r.certified,
        iterations: r.iterations,
    };
    (r, flat)
}
