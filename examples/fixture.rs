//! LBR Example 4 (Lin, Burdick & Rimon 2000, section V, Fig. 7): the optimal four-finger
//! frictionless fixture of the quadrilateral (0, 0), (1, 0), (0.7, 0.6), (0.15, 0.45). The paper
//! gives `σ_min = 1.684k`, `μ_eq = 1.882k`, `Q = 1.684k` and the centre of compliance
//! (0.5, 0.125); graspq certifies the global optimum over every edge combination.
//!
//! Run: `cargo run --example fixture`
use graspq::fixture::{
    CombinationStatus, FingerCount, FixtureOptions, lbr_example4_quadrilateral, optimal_fixture,
};
use graspq::stiffness::Limiting;

fn main() -> graspq::Result<()> {
    let quad = lbr_example4_quadrilateral(1.0)?;
    let f = optimal_fixture(&quad, &FixtureOptions::new(FingerCount::Four))?; // k = 1
    let g = f.grasp().expect("Example 4 has an optimal grasp");
    println!(
        "Q = {:.4}k, sigma_min = {:.4}k, mu_eq = {:.4}k, centre ({:.4}, {:.4}), gap {:.1e}",
        g.q, g.sigma[0], g.mu_eq, g.center.x, g.center.y, f.gap
    );
    assert_eq!(format!("{:.3}", g.q), "1.684");
    assert_eq!(format!("{:.4}", g.q), "1.6838");
    assert_eq!(format!("{:.3}", g.sigma[0]), "1.684");
    assert_eq!(format!("{:.3}", g.mu_eq), "1.882");
    assert_eq!(g.limiting, Limiting::Translational);
    assert!((g.center.x - 0.5).abs() < 1e-6 && (g.center.y - 0.125).abs() < 1e-6);
    assert!(f.gap <= 1e-6);

    let best = f.best_combination().expect("a best combination");
    println!(
        "fingers on edges {:?} ({} admissible combinations), at:",
        best.edges,
        f.combinations.len()
    );
    for finger in &g.fingers {
        println!(
            "  edge {}: ({:.4}, {:.4}), preload {:.4}",
            finger.edge, finger.point.x, finger.point.y, finger.preload
        );
    }
    assert_eq!(best.edges, vec![0, 0, 1, 3]);
    assert_eq!(best.status, CombinationStatus::Optimal);

    // Q is in units of k, and the four-finger model is scale-free in the polygon's size b.
    let stiff = FixtureOptions {
        stiffness: vec![3.0],
        ..FixtureOptions::new(FingerCount::Four)
    };
    let q3 = optimal_fixture(&quad, &stiff)?.q();
    let q_big = optimal_fixture(
        &lbr_example4_quadrilateral(2.5)?,
        &FixtureOptions::new(FingerCount::Four),
    )?
    .q();
    println!("k = 3: Q = {q3:.4}; b = 2.5: Q = {q_big:.4}");
    assert!((q3 - 3.0 * g.q).abs() <= 1e-6 * q3);
    assert!((q_big - g.q).abs() <= 1e-6 * g.q);
    Ok(())
}
