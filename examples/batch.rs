//! Many grasps at once: `distance_batch` (flat row-major arrays, all cores) and `score_batch`
//! give, grasp for grasp, what the one-grasp calls give. The grasps are four contacts sampled on
//! ZQ Example 1's 80 × 30 × 30 cuboid (area-weighted, inward normals).
//!
//! Run: `cargo run --example batch`
use graspq::grasp_search::{ObjectGeometry, ScoreOptions, score, score_batch};
use graspq::mesh::{Cuboid, Surface};
use graspq::wrench::{
    BatchSpec, ContactKind, ContactModel, Criterion, DistanceOptions, SpatialContact, SpatialGrasp,
    TorqueFrame, distance_batch,
};
use nalgebra::{Point3, Vector3};

fn main() -> graspq::Result<()> {
    let mesh = Cuboid::new(Point3::origin(), Vector3::new(40.0, 15.0, 15.0))?.to_mesh(4)?;
    let (b, m, mu) = (200, 4, 0.5);
    let samples = mesh.sample_contacts(b * m, 7)?;
    let points: Vec<f64> = samples
        .iter()
        .flat_map(|s| s.point.coords.iter().copied().collect::<Vec<_>>())
        .collect();
    let normals: Vec<f64> = samples
        .iter()
        .flat_map(|s| s.normal.iter().copied().collect::<Vec<_>>())
        .collect();

    // The distances alone, with a full certificate.
    let options = DistanceOptions {
        tol: 1e-10,
        ..Default::default()
    };
    let spec = BatchSpec {
        dim: 3,
        grasps: b,
        contacts: m,
        points: &points,
        normals: &normals,
        tangents: None,
        mu: &[mu],
        mu_s: &[0.0],
        contact: ContactKind::Pcwf,
        torque_origin: None,
        length_scale: None,
        criterion: Criterion::W1,
        options,
    };
    let batch = distance_batch(&spec, None)?;
    let closures = batch.force_closure.iter().filter(|&&c| c).count();
    println!(
        "distance_batch: {closures} of {b} grasps are force closure; d[0..3] = {:.4?}",
        &batch.d[..3]
    );
    assert_eq!(batch.d.len(), b);

    // Grasp for grasp, the one-grasp distance.
    let grasps: Vec<Vec<SpatialContact>> = samples
        .chunks_exact(m)
        .map(|c| {
            c.iter()
                .map(|s| {
                    SpatialContact::new(s.point.coords, s.normal, ContactModel::Pcwf { mu }, None)
                })
                .collect()
        })
        .collect::<graspq::Result<_>>()?;
    for (g, contacts) in grasps.iter().enumerate().step_by(10) {
        let one = SpatialGrasp::new(contacts.clone(), TorqueFrame::Invariant)?
            .distance_with(Criterion::W1, &options);
        assert!(
            (one.d - batch.d[g]).abs() <= 1e-9 * (1.0 + one.d.abs()),
            "grasp {g}"
        );
        assert_eq!(one.force_closure, batch.force_closure[g]);
    }

    // Every measure of each grasp (invariant and GraspIt! distances, stiffness Q), in parallel.
    let object = ObjectGeometry::of_mesh(&mesh);
    let opts = ScoreOptions::default();
    let scores = score_batch(&object, &grasps, &opts);
    for (g, s) in scores.iter().enumerate().step_by(10) {
        let s = s.as_ref().map_err(Clone::clone)?;
        assert_eq!(s, &score(&object, &grasps[g], &opts)?, "grasp {g}");
        let w1 = s.invariant.expect("requested").w1;
        assert_eq!(w1.force_closure, batch.force_closure[g]);
    }
    let best = scores
        .iter()
        .filter_map(|s| s.as_ref().ok())
        .map(|s| s.invariant.expect("requested").w1.d)
        .fold(f64::INFINITY, f64::min);
    println!(
        "score_batch: {} grasps scored, best d(0, W_c^1) = {best:.4}",
        scores.len()
    );
    Ok(())
}
