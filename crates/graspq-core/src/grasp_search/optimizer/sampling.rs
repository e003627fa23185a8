//! Gradient sampling (Burke, Lewis & Overton 2005): a descent direction at a kink from the
//! minimum-norm convex combination of gradients sampled around the point.
use super::oracle::{Oracle, Point, dot};
use crate::mesh::SeededRng;

/// One gradient-sampling step (Burke, Lewis & Overton 2005) of radius `eps` from `p`: gradients
/// at `2·n_free + 2` seeded points of the `eps`-box, the negative minimum-norm combination as
/// direction, and a halving line search from length `eps`. `None` when it found no decrease.
pub(super) fn sampling_step<H>(
    oracle: &mut Oracle<'_, H>,
    p: &Point<H>,
    fixed: &[bool],
    n_free: usize,
    eps: f64,
    rng: &mut SeededRng,
) -> Option<Point<H>> {
    let n = p.s.len();
    let mut grads = vec![p.g.clone()];
    for _ in 0..2 * n_free + 2 {
        let x: Vec<f64> = (0..n)
            .map(|i| {
                if fixed[i] {
                    0.0
                } else {
                    (p.s[i] + eps * (2.0 * rng.uniform() - 1.0)).clamp(0.0, 1.0)
                }
            })
            .collect();
        if let Some(g) = oracle.sample(x, &p.hint) {
            grads.push(g);
        }
    }
    let dir = min_norm_combination(&grads);
    let dnorm = dot(&dir, &dir).sqrt();
    if dnorm <= 1e-14 {
        return None;
    }
    let mut t = eps / dnorm;
    for _ in 0..6 {
        let s: Vec<f64> = (0..n)
            .map(|i| (p.s[i] - t * dir[i]).clamp(0.0, 1.0))
            .collect();
        let threshold = p.f - 1e-6 * t * dnorm * dnorm;
        if let Some(q) = oracle
            .below(s, &p.hint, threshold)
            .filter(|q| q.f < threshold)
        {
            return Some(q);
        }
        t *= 0.5;
    }
    None
}

/// The minimum-norm point of the convex hull of `grads` (projected gradient on the simplex).
fn min_norm_combination(grads: &[Vec<f64>]) -> Vec<f64> {
    let k = grads.len();
    let n = grads[0].len();
    let mut w = vec![1.0 / k as f64; k];
    let lip: f64 = grads.iter().map(|g| dot(g, g)).sum::<f64>().max(1e-300);
    let all: Vec<usize> = (0..k).collect();
    let combo = |w: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| (0..k).map(|j| w[j] * grads[j][i]).sum())
            .collect()
    };
    for _ in 0..200 {
        let r = combo(&w);
        for j in 0..k {
            w[j] -= dot(&grads[j], &r) / lip;
        }
        crate::grasp_search::sensitivity::project_simplex(&mut w, &all);
    }
    combo(&w)
}
