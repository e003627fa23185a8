//! Where a ray from the origin leaves a wrench set, and the set's supporting normal there: a
//! cheap *local* look at the force-closure problem `r = min_{‖ν‖=1} h_W(ν)` (ZQ eqs. 36–37 in
//! max form) near a known direction.
//!
//! The ray `t·e` leaves `W` at `ρ(e)·e` (the radial function); a supporting hyperplane there has
//! a unit normal `n` with `h_W(n) = ρ(e)·(nᵀe) ≤ ρ(e)`. If `e` is near a minimiser `ν*` of a
//! polyhedral piece of `W` (a flat facet, as `W_c^1` of frictionless contacts has), the ray
//! meets that facet and `n = ν*` exactly; on a curved piece `n` is `O(‖e − ν*‖)` from it. Every
//! `h_W(n)` is attained, so `−h_W(n) ≤ d(0, W)` whatever happens: the value is a lower bound
//! of the distance, never an estimate of it.
//!
//! The exit point is found by conservative advancement (van den Bergen 2004, "Ray casting
//! against general convex objects"): from the ray's point `h_W(e)·e` on the supporting
//! hyperplane of `e` (on or beyond the boundary, since `ρ(e) ≤ h_W(e)`), the nearest point of
//! `W` ([`nearest_point`], GJK) gives a separating hyperplane; the ray point moves onto it, and
//! again, until the hyperplane holds the ray point. This stops in a few steps on a facet; it
//! converges linearly on a curved boundary, and the caller takes the best normal seen.
use crate::convex::nearest_point::{Nearest, SupportMap, nearest_point};
use crate::wrench_set::linalg::{dot, norm, scale, sub};

/// `W − x`, for the nearest point of `W` to `x`.
struct Shifted<'a, const D: usize, S> {
    set: &'a S,
    x: [f64; D],
    /// A point of `W` near `x` (the search's start).
    near: [f64; D],
}

impl<const D: usize, S: SupportMap<D>> SupportMap<D> for Shifted<'_, D, S> {
    fn support(&self, nu: &[f64; D]) -> (f64, [f64; D]) {
        let (h, p) = self.set.support(nu);
        (h - dot(nu, &self.x), sub(&p, &self.x))
    }
    fn radius(&self) -> f64 {
        self.set.radius() + norm(&self.x)
    }
    fn any_point(&self) -> [f64; D] {
        sub(&self.near, &self.x)
    }
}

/// Up to `steps` advancement steps along the ray in the unit direction `e` from the origin
/// (which should be inside `set`), from the ray's point on the supporting hyperplane of `e`;
/// returns the unit normal `n` with the smallest `h_W(n)` seen (`e` itself if no step improved
/// on it) and that value, or `None` where `h_W(e) ≤ 0` (the origin is not inside).
pub fn ray_exit_normal<const D: usize, S: SupportMap<D>>(
    set: &S,
    e: &[f64; D],
    steps: usize,
) -> Option<([f64; D], f64)> {
    // (near the exit point when `e` is near a worst direction)
    let (h_e, mut near) = set.support(e);
    if !(h_e.is_finite() && h_e > 0.0) {
        return None;
    }
    let mut t = h_e;
    let mut best = (*e, h_e);
    for _ in 0..steps {
        let x = scale(t, e);
        let Nearest::Separated { u, .. } = nearest_point(&Shifted { set, x, near }, 1e-9, 64)
        else {
            break; // the ray point is on the boundary (within tolerance): done
        };
        // `u` points from `x` into the set: `n = −u` separates, `h_W(n) ≤ nᵀx`.
        let n = scale(-1.0 / norm(&u), &u);
        if !n.iter().all(|v| v.is_finite()) {
            break;
        }
        let (h, p) = set.support(&n);
        near = p;
        if h < best.1 {
            best = (n, h);
        }
        let ne = dot(&n, e);
        if ne <= 0.0 {
            break;
        }
        // onto the hyperplane `nᵀy = h_W(n)`
        let t_new = h / ne;
        if t_new.is_nan() || t_new >= t * (1.0 - 1e-12) {
            break;
        }
        t = t_new;
    }
    Some(best)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convex::nearest_point::PointHull;

    #[test]
    fn finds_the_facet_a_ray_meets_on_a_cube() {
        // the cube [−1, 2]³: the ray along (1, 0.2, 0.1) leaves through the face x = 2
        let mut pts = Vec::new();
        for i in 0..8 {
            let c = |b: usize| if i >> b & 1 == 1 { 2.0 } else { -1.0 };
            pts.push([c(0), c(1), c(2)]);
        }
        let e = {
            let v = [1.0, 0.2, 0.1];
            scale(1.0 / norm(&v), &v)
        };
        let (n, h) = ray_exit_normal(&PointHull(&pts), &e, 8).expect("a normal");
        assert!((n[0] - 1.0).abs() < 1e-9 && n[1].abs() < 1e-9 && n[2].abs() < 1e-9);
        assert!((h - 2.0).abs() < 1e-9);
    }

    #[test]
    fn approaches_the_normal_of_a_ball_and_never_beats_the_radius() {
        // a fine polygon approximating the unit disc: every normal's support value is ≥ the
        // inradius, and the ray's own direction is found to within the polygon's resolution
        let pts: Vec<[f64; 2]> = (0..720)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 720.0;
                [a.cos(), a.sin()]
            })
            .collect();
        let inradius = (std::f64::consts::PI / 720.0).cos();
        let e = [0.6, 0.8];
        let (n, h) = ray_exit_normal(&PointHull(&pts), &e, 8).expect("a normal");
        assert!(h >= inradius - 1e-12 && h <= 1.0 + 1e-12);
        assert!(dot(&n, &e) > 1.0 - 1e-4, "{n:?}");
    }
}
