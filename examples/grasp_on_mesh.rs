//! A grasp on a primitive's mesh: ZQ Example 1's optimal grasp of the 80 × 30 × 30 cuboid
//! (Zheng & Qian 2009, section 5: two antipodal couples of point contacts with friction,
//! `μ = 0.2`, at the ends of the long faces) scored on the cuboid's triangle mesh, the same
//! grasp moved with the object, and a multi-start search for four contacts along the surface.
//! The paper's optimum: `d(0, W_c^1) = −2.8854`, `d(0, W_c^M) = −11.4535` (docs/papers.md).
//!
//! Run: `cargo run --example grasp_on_mesh`
use graspq::grasp_search::{
    ObjectGeometry, ScoreOptions, SearchCriterion, SearchOptions, contacts_of, optimize_on_mesh,
    score,
};
use graspq::mesh::{Cuboid, Primitive, Surface};
use graspq::wrench::{ContactModel, DistanceOptions, SpatialContact};
use nalgebra::{Point3, Rotation3, Unit, Vector3};

fn main() -> graspq::Result<()> {
    let cuboid = Cuboid::new(Point3::origin(), Vector3::new(40.0, 15.0, 15.0))?; // half extents
    let mesh = cuboid.to_mesh(4)?;
    let object = ObjectGeometry::of_mesh(&mesh);
    let pcwf = ContactModel::Pcwf { mu: 0.2 };
    let grasp = [
        ([40.0, 15.0, 0.0], [0.0, -1.0, 0.0]),
        ([40.0, -15.0, 0.0], [0.0, 1.0, 0.0]),
        ([-40.0, 0.0, 15.0], [0.0, 0.0, -1.0]),
        ([-40.0, 0.0, -15.0], [0.0, 0.0, 1.0]),
    ];
    // A full certificate, to reproduce the paper's digits whatever the default tolerance.
    let exact = ScoreOptions {
        distance: DistanceOptions {
            tol: 1e-10,
            ..Default::default()
        },
        ..Default::default()
    };
    let contacts = |rot: &Rotation3<f64>, shift: Vector3<f64>| -> graspq::Result<Vec<_>> {
        grasp
            .iter()
            .map(|(p, n)| {
                let (p, n) = (Vector3::from(*p), Vector3::from(*n));
                SpatialContact::new(rot * p + shift, rot * n, pcwf, None)
            })
            .collect()
    };
    let id = Rotation3::identity();
    let s = score(&object, &contacts(&id, Vector3::zeros())?, &exact)?;
    let inv = s.invariant.expect("invariant distances requested");
    println!(
        "ZQ Example 1 on the mesh: d(0, W_c^1) = {:.4}, d(0, W_c^M) = {:.4}, force closure {}, Q = {:.4}",
        inv.w1.d,
        inv.wm.d,
        inv.w1.force_closure,
        s.q()
    );
    assert_eq!(format!("{:.4}", inv.w1.d), "-2.8854");
    assert_eq!(format!("{:.4}", inv.wm.d), "-11.4535");
    assert!(inv.w1.force_closure && inv.w1.certified);

    // The object (as the analytic cuboid) and its grasp moved together: the same distances.
    let rot = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(1.0, 2.0, 3.0)), 0.7);
    let shift = Vector3::new(12.0, -5.0, 30.0);
    let moved_cuboid = Cuboid {
        center: Point3::from(shift),
        rotation: rot,
        ..cuboid.clone()
    };
    let moved_object = ObjectGeometry::of_primitive(&Primitive::Cuboid(moved_cuboid))?;
    let moved = score(&moved_object, &contacts(&rot, shift)?, &exact)?;
    let inv_moved = moved.invariant.expect("invariant distances requested");
    println!(
        "moved: d(0, W_c^1) = {:.4}, d(0, W_c^M) = {:.4}",
        inv_moved.w1.d, inv_moved.wm.d
    );
    assert!((inv_moved.w1.d - inv.w1.d).abs() <= 1e-8 * inv.w1.d.abs());
    assert!((inv_moved.wm.d - inv.wm.d).abs() <= 1e-8 * inv.wm.d.abs());

    // A search: four contacts moved along the mesh from seeded area-weighted starts.
    let models = [ContactModel::Pcwf { mu: 0.5 }; 4];
    let opts = SearchOptions {
        criterion: SearchCriterion::w1(),
        starts: 4,
        seed: 0,
        ..Default::default()
    };
    let r = optimize_on_mesh(&mesh, &models, None, &opts)?;
    let best = r.best_trial();
    let rescored = score(&object, &contacts_of(&r.frames, &models)?, &exact)?;
    let d = rescored.invariant.expect("requested").w1.d;
    println!(
        "search: best d(0, W_c^1) = {:.4} (trial {} of {}), re-scored {d:.4}",
        best.value,
        r.best,
        r.history.len()
    );
    assert!(best.value < 0.0 && d < 0.0);
    for t in &r.history {
        assert!(t.value <= t.start_value + 1e-9 && best.value <= t.value + 1e-9);
    }
    assert!((d - best.value).abs() <= 1e-2 * d.abs()); // searches certify to tol 1e-3
    Ok(())
}
