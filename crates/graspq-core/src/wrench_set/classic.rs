//! The classic companions of the wrench-space distances, from the singular values of the grasp
//! matrix `G = [G_1 … G_m]` (ZQ section 2.1, in whichever `G_i` form the grasp was built):
//! smallest singular value, isotropy index `σ_min/σ_max`, and the volume of the wrench ellipsoid
//! `{G f : ‖f‖ ≤ 1}`, `vol(B^n)·Π σ_i` (zero when `G` does not have full row rank).
use nalgebra::DMatrix;

/// Singular-value metrics of a grasp matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassicMetrics {
    /// Singular values of `G`, descending (as many as the wrench dimension; zeros when `G` has
    /// fewer columns than rows).
    pub singular_values: Vec<f64>,
    /// `σ_min(G)`.
    pub min_singular_value: f64,
    /// `σ_min / σ_max` (0 if `G = 0`).
    pub isotropy: f64,
    /// `vol(B^n) Π σ_i`, `n` = wrench dimension.
    pub ellipsoid_volume: f64,
}

fn unit_ball_volume(n: usize) -> f64 {
    // V_n = π^{n/2} / Γ(n/2 + 1), by the recursion V_n = 2π/n V_{n−2}.
    let mut v = if n % 2 == 0 { 1.0 } else { 2.0 };
    let mut k = if n % 2 == 0 { 2 } else { 3 };
    while k <= n {
        v *= 2.0 * std::f64::consts::PI / k as f64;
        k += 2;
    }
    v
}

impl ClassicMetrics {
    /// The metrics of `g` (`n × k`).
    pub fn of(g: &DMatrix<f64>) -> Self {
        let n = g.nrows();
        let mut s: Vec<f64> = g
            .clone()
            .svd(false, false)
            .singular_values
            .iter()
            .copied()
            .collect();
        s.sort_by(|a, b| b.total_cmp(a));
        s.resize(n, 0.0);
        let smax = s.first().copied().unwrap_or(0.0);
        let smin = s.last().copied().unwrap_or(0.0);
        ClassicMetrics {
            isotropy: if smax > 0.0 { smin / smax } else { 0.0 },
            ellipsoid_volume: unit_ball_volume(n) * s.iter().product::<f64>(),
            min_singular_value: smin,
            singular_values: s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ball_volumes() {
        assert!((unit_ball_volume(3) - 4.0 / 3.0 * std::f64::consts::PI).abs() < 1e-14);
        assert!((unit_ball_volume(6) - std::f64::consts::PI.powi(3) / 6.0).abs() < 1e-14);
        let m = ClassicMetrics::of(&DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
            1.0, 2.0, 4.0,
        ])));
        assert_eq!(m.min_singular_value, 1.0);
        assert_eq!(m.isotropy, 0.25);
        assert!((m.ellipsoid_volume - 8.0 * unit_ball_volume(3)).abs() < 1e-12);
    }
}
