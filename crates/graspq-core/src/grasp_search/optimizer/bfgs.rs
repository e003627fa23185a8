//! The projected BFGS update: the inverse-Hessian approximation on the coordinates free to move
//! (Nocedal & Wright eqs. 6.17, 6.20), carried across changes of the active set.
use super::oracle::{Point, dot};

/// The coordinates free to move at `p`: not fixed by `lo == hi`, and not at a bound with the
/// gradient pushing outward.
pub(super) fn free_set<H>(p: &Point<H>, fixed: &[bool]) -> Vec<bool> {
    (0..p.s.len())
        .map(|i| {
            let held = (p.s[i] <= 0.0 && p.g[i] > 0.0) || (p.s[i] >= 1.0 && p.g[i] < 0.0);
            !fixed[i] && !held
        })
        .collect()
}

/// The inverse Hessian `h` carried from the free set `old` to `new`: rows and columns of held
/// coordinates cleared, a newly freed coordinate started at the mean free diagonal.
pub(super) fn restrict(mut h: Vec<f64>, old: &[bool], new: &[bool]) -> Vec<f64> {
    let n = old.len();
    let (sum, count) = (0..n)
        .filter(|&i| old[i] && new[i])
        .fold((0.0, 0), |(s, c), i| (s + h[i * n + i], c + 1));
    let diag = if count > 0 { sum / count as f64 } else { 0.0 };
    for i in 0..n {
        if !new[i] || !old[i] {
            for j in 0..n {
                h[i * n + j] = 0.0;
                h[j * n + i] = 0.0;
            }
        }
        if new[i] && !old[i] {
            h[i * n + i] = diag;
        }
    }
    h
}

/// The BFGS update (Nocedal & Wright eq. 6.17) of the inverse Hessian `h` on the `free`
/// coordinates for the step `p → q`, the identity scaled by eq. 6.20 when `h` is `None`; `h`
/// unchanged when the curvature `sᵀy` is not positive (a step cut at the box, or across a kink).
pub(super) fn bfgs_update<H>(
    h: Option<Vec<f64>>,
    p: &Point<H>,
    q: &Point<H>,
    free: &[bool],
) -> Option<Vec<f64>> {
    let n = p.s.len();
    let ds: Vec<f64> = (0..n)
        .map(|i| if free[i] { q.s[i] - p.s[i] } else { 0.0 })
        .collect();
    let y: Vec<f64> = (0..n)
        .map(|i| if free[i] { q.g[i] - p.g[i] } else { 0.0 })
        .collect();
    let sy = dot(&ds, &y);
    let curved = sy > 1e-14 * dot(&ds, &ds).sqrt() * dot(&y, &y).sqrt();
    if !curved {
        return h;
    }
    let mut hm = h.unwrap_or_else(|| {
        let gamma = sy / dot(&y, &y);
        (0..n * n)
            .map(|k| {
                let (i, j) = (k / n, k % n);
                if i == j && free[i] { gamma } else { 0.0 }
            })
            .collect()
    });
    let hy: Vec<f64> = (0..n).map(|i| dot(&hm[i * n..(i + 1) * n], &y)).collect();
    let yhy = dot(&y, &hy);
    let rho = 1.0 / sy;
    for i in 0..n {
        for j in 0..n {
            hm[i * n + j] +=
                rho * ((1.0 + rho * yhy) * ds[i] * ds[j] - hy[i] * ds[j] - ds[i] * hy[j]);
        }
    }
    Some(hm)
}
