//! Scoring on objects and mesh search: the box mesh and the analytic box agree, the batch
//! equals one-by-one scoring, GraspIt!'s frame uses the centre of mass and max radius, the
//! stiffness Q uses the hull, and the mesh search improves a grasp along the surface.
use graspq::grasp_search::{
    ObjectGeometry, ScoreOptions, SearchCriterion, SearchOptions, contacts_of, optimize_on_mesh,
    score, score_batch,
};
use graspq::mesh::{ContactFrame, Cuboid, Mesh, Primitive, Surface};
use graspq::wrench::{ContactModel, Criterion, SpatialContact, SpatialGrasp, TorqueFrame};
use nalgebra::{Point3, Vector3};

fn zq_box() -> Cuboid {
    // ZQ Example 1's 80 × 30 × 30 mm cuboid.
    Cuboid::new(Point3::new(5.0, -3.0, 2.0), Vector3::new(40.0, 15.0, 15.0)).unwrap()
}

/// Two antipodal couples on the midlines of four long faces, moved apart by s1, s2 (ZQ Fig. 3).
fn zq_example1_frames(b: &Cuboid, s1: f64, s2: f64) -> Vec<ContactFrame> {
    // Faces +y (2), −y (3): in-face coordinates (u along z, v along x); +z (4), −z (5): (x, y).
    vec![
        b.contact(&[2.0, 0.0, s1]).unwrap(),
        b.contact(&[3.0, 0.0, s1]).unwrap(),
        b.contact(&[4.0, -s2, 0.0]).unwrap(),
        b.contact(&[5.0, -s2, 0.0]).unwrap(),
    ]
}

#[test]
fn box_mesh_and_analytic_box_give_the_same_scores() {
    let b = zq_box();
    let mesh = b.to_mesh(4).unwrap();
    let models = vec![ContactModel::Pcwf { mu: 0.2 }; 4];
    let frames = zq_example1_frames(&b, 30.0, 25.0);
    let analytic = contacts_of(&frames, &models).unwrap();
    // The same contacts found on the mesh by projection (normals from the mesh's faces).
    let on_mesh: Vec<SpatialContact> = frames
        .iter()
        .zip(&models)
        .map(|(f, m)| {
            let p = mesh.project(&f.r).unwrap();
            SpatialContact::new(p.point.coords, p.normal, *m, None).unwrap()
        })
        .collect();
    let geo_mesh = ObjectGeometry::of_mesh(&mesh);
    let geo_prim = ObjectGeometry::of_primitive(&Primitive::Cuboid(b.clone())).unwrap();
    assert!((geo_mesh.center_of_mass - b.center).norm() < 1e-9);
    assert!((geo_mesh.max_radius - b.half_extents.norm()).abs() < 1e-9);
    assert!((geo_prim.max_radius - geo_mesh.max_radius).abs() < 1e-9);
    let opts = ScoreOptions::default();
    let sa = score(&geo_prim, &analytic, &opts).unwrap();
    let sm = score(&geo_mesh, &on_mesh, &opts).unwrap();
    let (ia, im) = (sa.invariant.unwrap(), sm.invariant.unwrap());
    let (ga, gm) = (sa.graspit.unwrap(), sm.graspit.unwrap());
    for (x, y) in [
        (ia.w1, im.w1),
        (ia.wm, im.wm),
        (ga.w1, gm.w1),
        (ga.wm, gm.wm),
    ] {
        assert!(
            (x.d - y.d).abs() <= x.gap() + y.gap() + 1e-8 * (1.0 + x.d.abs()),
            "{x:?} vs {y:?}"
        );
    }
    assert!(ia.w1.force_closure && ia.w1.d < 0.0 && ia.wm.d <= ia.w1.d);
    assert!((sa.q() - sm.q()).abs() < 1e-8 * sa.q().abs());
    assert!(sa.q() > 0.0);
    // GraspIt!'s convention is the classic G_i with origin = centre of mass, scale = max radius.
    let classic = SpatialGrasp::new(
        analytic.clone(),
        TorqueFrame::Classic {
            origin: b.center.coords,
            length: b.half_extents.norm(),
        },
    )
    .unwrap();
    let dc = classic.distance(graspq::wrench::Criterion::W1);
    assert!(
        (dc.d - ga.w1.d).abs() <= dc.gap() + ga.w1.gap() + 1e-9 * dc.d.abs(),
        "{dc:?} vs {:?}",
        ga.w1
    );
}

#[test]
fn frictionless_pairs_have_zero_stiffness_and_batch_matches_single_scores() {
    let b = zq_box();
    let mesh = b.to_mesh(2).unwrap();
    let geo = ObjectGeometry::of_mesh(&mesh);
    let fpc = contacts_of(&zq_example1_frames(&b, 10.0, 5.0), &[ContactModel::Fpc; 4]).unwrap();
    let s = score(&geo, &fpc, &ScoreOptions::default()).unwrap();
    assert_eq!(
        s.stiffness,
        Some(None),
        "4 frictionless contacts cannot be stiff in 6 dof"
    );
    assert_eq!(s.q(), 0.0);
    assert!(s.invariant.unwrap().w1.d >= 0.0);

    let models = [ContactModel::Sfcl { mu: 0.3, mu_s: 0.4 }; 4];
    let pts = mesh.sample_contacts(4 * 40, 11).unwrap();
    let grasps: Vec<Vec<SpatialContact>> = pts
        .chunks_exact(4)
        .map(|c| {
            c.iter()
                .zip(&models)
                .map(|(p, m)| SpatialContact::new(p.point.coords, p.normal, *m, None).unwrap())
                .collect()
        })
        .collect();
    let opts = ScoreOptions::default();
    let batch = score_batch(&geo, &grasps, &opts);
    assert_eq!(batch.len(), 40);
    for (g, r) in grasps.iter().zip(&batch) {
        assert_eq!(r.as_ref().unwrap(), &score(&geo, g, &opts).unwrap());
    }
    assert_eq!(score(&geo, &[], &opts).unwrap_err().kind(), "Empty");
}

#[test]
fn mesh_search_moves_contacts_along_the_surface_and_improves_the_grasp() {
    let b = zq_box();
    let mesh: Mesh = b.to_mesh(3).unwrap();
    let models = vec![ContactModel::Pcwf { mu: 0.3 }; 4];
    // Start from an irregular grasp (a symmetric one can be a stationary point of the search).
    let initial: Vec<Point3<f64>> = [
        [35.0, 12.0, 5.0],
        [30.0, -18.0, -3.0],
        [20.0, 4.0, 17.0],
        [38.0, -5.0, -13.0],
    ]
    .iter()
    .map(|p| Point3::new(p[0], p[1], p[2]))
    .collect();
    let opts = SearchOptions {
        criterion: SearchCriterion::w1(),
        starts: 3,
        seed: 5,
        max_iter: 20,
        ..Default::default()
    };
    let r = optimize_on_mesh(&mesh, &models, Some(&initial), &opts).unwrap();
    let t0 = &r.history[0];
    assert!(
        t0.value < t0.start_value,
        "{} -> {}",
        t0.start_value,
        t0.value
    );
    for f in &r.frames {
        let q = mesh.project(&f.r).unwrap();
        assert!((q.point - f.r).norm() < 1e-9, "contact left the surface");
        assert!((f.n.norm() - 1.0).abs() < 1e-12);
    }
    assert_eq!(
        r,
        optimize_on_mesh(&mesh, &models, Some(&initial), &opts).unwrap()
    );
    assert_eq!(
        optimize_on_mesh(&mesh, &models, Some(&initial[..3]), &opts)
            .unwrap_err()
            .kind(),
        "Shape"
    );
}

#[test]
fn mesh_search_trials_return_the_grasps_they_scored() {
    // A trial ending with a contact on a mesh edge used to be reported with the normal of one
    // triangle and returned as a point that projects onto the other (on the mug, 3 trials of 64
    // returned grasps up to +6.0 where they reported force closure at −0.88).
    let mug = Mesh::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/objects/mug.obj"
    ))
    .unwrap();
    let models = vec![ContactModel::Pcwf { mu: 0.5 }; 4];
    let initial: Vec<Point3<f64>> = mug
        .sample_contacts(4, 5)
        .unwrap()
        .iter()
        .map(|p| p.point)
        .collect();
    let opts = SearchOptions {
        starts: 24,
        seed: 3,
        ..Default::default()
    };
    let r = optimize_on_mesh(&mug, &models, Some(&initial), &opts).unwrap();
    for (i, t) in r.history.iter().enumerate() {
        let frames: Vec<ContactFrame> = t
            .params
            .chunks_exact(3)
            .map(|c| {
                let p = mug.project(&Point3::new(c[0], c[1], c[2])).unwrap();
                ContactFrame::from_point_normal(p.point, p.normal).unwrap()
            })
            .collect();
        let v = SpatialGrasp::new(
            contacts_of(&frames, &models).unwrap(),
            TorqueFrame::Invariant,
        )
        .unwrap()
        .distance_with(Criterion::W1, &opts.distance)
        .d;
        assert!(
            (v - t.value).abs() <= 1e-6 * (1.0 + t.value.abs()),
            "trial {i}: reported {} but its grasp scores {v}",
            t.value
        );
    }
}
