//! LBR Example 1 (Lin, Burdick & Rimon 2000, section IV): the principal stiffnesses and the
//! stiffness quality `Q` of three frictional fingers (`k_n = k_t = k = 1`) on a regular pentagon
//! of edge 1, one at the midpoint of `CD`, two at `B` and `E` (`λ = 1`). The paper gives
//! `Q = 2.34k`, limited by the rotational stiffness, and 1.98k for Mirtich and Canny's fingers at
//! `A`, `C`, `D` (18 % less).
//!
//! Run: `cargo run --example stiffness`
use graspq::stiffness::{
    LBR_EXAMPLE1_PAPER_Q, Limiting, PlanarStiffness, lbr_example1_fingers,
    lbr_example1_vertex_fingers, lbr_pentagon, planar_principal, planar_quality,
    planar_spring_stiffness,
};

fn main() -> graspq::Result<()> {
    let vertices = lbr_pentagon(1.0); // A (top), B, C, D, E clockwise, centred at the origin
    let (fingers, normals) = lbr_example1_fingers(1.0, 1.0);
    let k = PlanarStiffness::new(planar_spring_stiffness(&fingers, &normals, &[1.0], &[1.0])?)?;

    // LBR Definition 1: principal translational stiffnesses, rotational stiffness, centre.
    let p = planar_principal(&k)?;
    println!(
        "sigma = [{:.4}, {:.4}], mu = {:.4}, centre of compliance ({:.4}, {:.4})",
        p.sigma[0], p.sigma[1], p.mu, p.center.x, p.center.y
    );
    assert!((p.sigma[0] - 3.0).abs() < 1e-12 && (p.sigma[1] - 3.0).abs() < 1e-12);
    assert!(p.center.x.abs() < 1e-12); // on the axis of symmetry

    // LBR Definition 2: Q = min(σ_min, μ / ρ_max²).
    let q = planar_quality(&k, &vertices)?;
    println!(
        "Q = {:.4}k (paper {LBR_EXAMPLE1_PAPER_Q}k), {:?}, rho_max = {:.4} at vertex {}",
        q.q, q.limiting, q.rho_max, q.farthest_vertex
    );
    assert_eq!(format!("{:.2}", q.q), "2.34");
    assert_eq!(format!("{:.4}", q.q), "2.3355");
    assert_eq!(q.limiting, Limiting::Rotational);
    assert_eq!(q.farthest_vertex, 0); // vertex A
    assert!(
        (q.mu - p.mu).abs() < 1e-12 && (q.mu_eq - q.mu / (q.rho_max * q.rho_max)).abs() < 1e-12
    );

    // Mirtich and Canny's grasp: fingers at A, C and D, normals towards the centre.
    let (f_acd, n_acd) = lbr_example1_vertex_fingers(1.0);
    let k_acd = PlanarStiffness::new(planar_spring_stiffness(&f_acd, &n_acd, &[1.0], &[1.0])?)?;
    let q_acd = planar_quality(&k_acd, &vertices)?.q;
    let gain = 100.0 * (q.q / q_acd - 1.0);
    println!(
        "Q(A, C, D) = {q_acd:.4}k (paper 1.98k): lambda = 1 is {gain:.2} % stiffer (paper 18 %)"
    );
    assert_eq!(format!("{q_acd:.2}"), "1.98");
    assert_eq!(format!("{gain:.0}"), "18");
    Ok(())
}
