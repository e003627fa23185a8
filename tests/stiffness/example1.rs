//! LBR Example 1 with exact geometry (docs/design.md errata): a regular pentagon of edge `a`, three
//! frictional fingers with `k_n = k_t = k`, one at the midpoint of `CD`, two on `AB` and `AE` at
//! distance `λa` from `A`; `A` is opposite `CD`, `x ∥ CD`, origin at the centre. The object's
//! vertices are the pentagon's five vertices.
use graspq::stiffness::{
    LBR_EXAMPLE1_PAPER_Q, LBR_EXAMPLE1_PAPER_Q_ACD, Limiting, PlanarQuality, PlanarStiffness,
    lbr_example1_stiffness, lbr_example1_vertex_fingers, lbr_pentagon, planar_quality,
    planar_spring_stiffness,
};

fn grasp_k(a: f64, k: f64, lambda: f64) -> nalgebra::Matrix3<f64> {
    lbr_example1_stiffness(a, k, lambda).unwrap()
}

fn quality(a: f64, k: f64, lambda: f64) -> PlanarQuality {
    let kk = PlanarStiffness::new(grasp_k(a, k, lambda)).unwrap();
    planar_quality(&kk, &lbr_pentagon(a)).unwrap()
}

fn round2(x: f64) -> String {
    format!("{x:.2}")
}

#[test]
fn q_at_lambda_one_is_2_34k() {
    for (a, k) in [(1.0, 1.0), (0.05, 2.0e4), (3.0, 0.5)] {
        let q = quality(a, k, 1.0);
        assert_eq!(
            round2(q.q / k),
            round2(LBR_EXAMPLE1_PAPER_Q),
            "a = {a}, k = {k}: Q = {}",
            q.q
        );
        assert_eq!(q.limiting, Limiting::Rotational);
        assert_eq!(q.farthest_vertex, 0, "vertex A sets ρ_max at λ = 1");
        assert!(
            (q.sigma[0] - 3.0 * k).abs() < 1e-12 * k && (q.sigma[1] - 3.0 * k).abs() < 1e-12 * k
        );
    }
}

#[test]
fn mirtich_canny_fingers_at_a_c_d_give_1_98k_18_percent_less() {
    // Fingers at the vertices A, C, D with normals towards the centre (pairwise 120°).
    let (fingers, normals) = lbr_example1_vertex_fingers(1.0);
    for (p, n) in fingers.iter().zip(&normals) {
        assert!((p.coords.normalize() + n).norm() < 1e-15);
    }
    let k = planar_spring_stiffness(&fingers, &normals, &[1.0], &[1.0]).unwrap();
    let q_acd = planar_quality(&PlanarStiffness::new(k).unwrap(), &lbr_pentagon(1.0)).unwrap();
    assert_eq!(round2(q_acd.q), round2(LBR_EXAMPLE1_PAPER_Q_ACD));
    let q_best = quality(1.0, 1.0, 1.0).q;
    let gain = q_best / q_acd.q - 1.0;
    assert_eq!(format!("{:.0}", gain * 100.0), "18", "gain {gain}");
}

#[test]
fn q_of_lambda_rises_then_is_nearly_constant() {
    let qs: Vec<(f64, f64)> = (0..=100)
        .map(|i| {
            let l = i as f64 / 100.0;
            (l, quality(1.0, 1.0, l).q)
        })
        .collect();
    // The paper says "increases monotonically on (0, 0.86)"; exactly, Q dips by < 1 % on
    // [0, 0.1] (minimum near λ = 0.09) and then increases strictly (docs/design.md errata).
    for w in qs.windows(2) {
        if w[0].0 >= 0.1 && w[1].0 <= 0.86 {
            assert!(w[1].1 > w[0].1, "Q not increasing at λ = {}", w[1].0);
        }
    }
    let head_min = qs
        .iter()
        .take(11)
        .map(|p| p.1)
        .fold(f64::INFINITY, f64::min);
    assert!(head_min < qs[0].1 && (qs[0].1 - head_min) / qs[0].1 < 0.01);
    let tail: Vec<f64> = qs.iter().filter(|p| p.0 >= 0.87).map(|p| p.1).collect();
    let (lo, hi) = tail
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(a, b), &q| (a.min(q), b.max(q)));
    assert!((hi - lo) / hi < 0.01, "Q(λ) on [0.87, 1] spans {lo}..{hi}");
    // The maximum over the family is at λ = 1 (the paper's Q = 2.34k).
    let best = qs
        .iter()
        .fold((0.0, 0.0), |b, p| if p.1 > b.1 { *p } else { b });
    assert_eq!(best.0, 1.0);
}

#[test]
fn limiting_vertex_switches_near_lambda_0_86() {
    // Below the switch the farthest vertex from the centre of compliance is C or D (a tie by
    // symmetry), above it A. Bisection on the exact geometry.
    let far_is_a = |l: f64| quality(1.0, 1.0, l).farthest_vertex == 0;
    assert!(!far_is_a(0.5) && far_is_a(1.0));
    assert!([2, 3].contains(&quality(1.0, 1.0, 0.5).farthest_vertex));
    let (mut lo, mut hi) = (0.5, 1.0);
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if far_is_a(m) {
            hi = m;
        } else {
            lo = m;
        }
    }
    assert_eq!(round2(lo), "0.86", "switch at λ = {lo}");
    // Exact value: |c − A| = |c − C| with the centroid c of the three fingers.
    assert!((lo - 0.861_803_398_874_99).abs() < 1e-9, "{lo}");
}

#[test]
fn matrix_matches_the_papers_rounded_entries() {
    // K = k [[3, 0, a(1.18λ − 1.01)], [0, 3, 0], [a(1.18λ − 1.01), 0, a²(2λ² − 2λ + 1.92)]].
    let a = 2.0;
    let k0 = grasp_k(a, 1.0, 0.0);
    let k1 = grasp_k(a, 1.0, 1.0);
    let kh = grasp_k(a, 1.0, 0.5);
    assert_eq!(round2(k0[(0, 0)]), "3.00");
    assert_eq!(round2(k0[(1, 1)]), "3.00");
    assert_eq!(round2(k0[(0, 1)].abs()), "0.00");
    assert_eq!(round2(k0[(1, 2)].abs()), "0.00");
    assert_eq!(round2(k0[(0, 2)] / a), "-1.01");
    assert_eq!(round2((k1[(0, 2)] - k0[(0, 2)]) / a), "1.18");
    // K33/a² = αλ² + βλ + γ from three samples.
    let (f0, fh, f1) = (
        k0[(2, 2)] / (a * a),
        kh[(2, 2)] / (a * a),
        k1[(2, 2)] / (a * a),
    );
    let gamma = f0;
    let alpha = 2.0 * (f1 - 2.0 * fh + f0);
    let beta = f1 - f0 - alpha;
    assert_eq!(round2(gamma), "1.92");
    assert!((alpha - 2.0).abs() < 1e-12 && (beta + 2.0).abs() < 1e-12);
    // Linear in λ: K13 at λ = 0.5 is the mean.
    assert!((kh[(0, 2)] - 0.5 * (k0[(0, 2)] + k1[(0, 2)])).abs() < 1e-12);
    // The rounded matrix gives Q close to, but not exactly, the exact value (docs/design.md errata).
    let rounded = nalgebra::Matrix3::new(3.0, 0.0, 0.17, 0.0, 3.0, 0.0, 0.17, 0.0, 1.92);
    let qr = planar_quality(&PlanarStiffness::new(rounded).unwrap(), &lbr_pentagon(1.0)).unwrap();
    assert!((qr.q - quality(1.0, 1.0, 1.0).q).abs() < 0.02);
}
