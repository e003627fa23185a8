//! Robust quality: the zero-noise limit, determinism whatever the thread
//! count, agreement with an independent sampler written here, the Wilson interval, the batch,
//! and the errors.
use graspq::GraspqError;
use graspq::control::Control;
use graspq::wrench::*;
use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn four_finger(mu: f64) -> Vec<SpatialContact> {
    [0.0f64, 1.7, 3.1, 4.6]
        .iter()
        .map(|&a| {
            let p = Vector3::new(a.cos(), a.sin(), 0.3 * (2.0 * a).sin());
            let n = (-p + Vector3::new(0.0, 0.0, 0.1)).normalize();
            SpatialContact::pcwf(p, n, mu).unwrap()
        })
        .collect()
}

fn grasp(mu: f64) -> SpatialGrasp {
    SpatialGrasp::new(four_finger(mu), TorqueFrame::Invariant).unwrap()
}

fn noise(sp: f64, sn: f64, sm: f64, samples: usize, seed: u64) -> Noise {
    Noise {
        position_sigma: sp,
        normal_sigma: sn,
        mu_sigma: sm,
        samples,
        seed,
    }
}

fn run(g: &SpatialGrasp, n: &Noise, threads: Option<usize>) -> RobustQuality {
    g.robust_quality(
        Criterion::W1,
        &DistanceOptions::default(),
        n,
        None,
        threads,
        &Control::default(),
    )
    .unwrap()
}

#[test]
fn zero_noise_gives_the_nominal_distance_exactly() {
    for (mu, fc) in [(0.5, true), (0.0, false)] {
        let g = grasp(mu);
        let d = g.distance(Criterion::W1);
        assert_eq!(d.force_closure, fc);
        let r = run(&g, &noise(0.0, 0.0, 0.0, 20, 7), None);
        assert!(
            r.values.iter().all(|v| v.to_bits() == d.d.to_bits()),
            "{r:?}"
        );
        assert_eq!(r.p_force_closure, if fc { 1.0 } else { 0.0 });
        assert_eq!((r.std, r.samples), (0.0, 20));
        assert_eq!(r.quantiles, [d.d; 5]);
    }
    // planar too
    let cs = vec![
        PlanarContact::pcwf(
            Vector2::new(-1.0, 0.0),
            Vector2::new(1.0, 0.1).normalize(),
            0.4,
        )
        .unwrap(),
        PlanarContact::pcwf(Vector2::new(1.0, 0.0), Vector2::new(-1.0, 0.0), 0.4).unwrap(),
    ];
    let g = PlanarGrasp::new(cs, TorqueFrame::Invariant).unwrap();
    let d = g.distance(Criterion::W1).d;
    let r = g
        .robust_quality(
            Criterion::W1,
            &DistanceOptions::default(),
            &noise(0.0, 0.0, 0.0, 5, 1),
            None,
            &Control::default(),
        )
        .unwrap();
    assert!(r.values.iter().all(|v| v.to_bits() == d.to_bits()));
}

#[test]
fn same_seed_same_bits_whatever_the_threads() {
    let g = grasp(0.4);
    let n = noise(0.03, 0.1, 0.05, 40, 42);
    let a = run(&g, &n, Some(1));
    let b = run(&g, &n, Some(2));
    let c = run(&g, &n, None);
    assert_eq!(a, b);
    assert_eq!(a, c);
    let other = run(&g, &Noise { seed: 43, ..n }, Some(2));
    assert_ne!(a.values, other.values);
}

/// An independent sampler of the noise model (its own generator and normal draw).
fn reference(cs: &[SpatialContact], n: &Noise, seed: u64) -> Vec<(f64, bool)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut normal = move || {
        // Marsaglia's polar method
        loop {
            let x: f64 = rng.random_range(-1.0..1.0);
            let y: f64 = rng.random_range(-1.0..1.0);
            let s = x * x + y * y;
            if s > 0.0 && s < 1.0 {
                return x * (-2.0 * s.ln() / s).sqrt();
            }
        }
    };
    (0..n.samples)
        .map(|_| {
            let g_mu = normal();
            let perturbed: Vec<SpatialContact> = cs
                .iter()
                .map(|c| {
                    let gp = Vector3::new(normal(), normal(), normal());
                    let gn = Vector3::new(normal(), normal(), normal());
                    let p = c.point + n.position_sigma * gp;
                    let nn = (c.normal + n.normal_sigma * (gn - gn.dot(&c.normal) * c.normal))
                        .normalize();
                    let mu = (c.model.mu() + n.mu_sigma * g_mu).max(0.0);
                    SpatialContact::pcwf(p, nn, mu).unwrap()
                })
                .collect();
            let d = SpatialGrasp::new(perturbed, TorqueFrame::Invariant)
                .unwrap()
                .distance(Criterion::W1);
            (d.d, d.force_closure)
        })
        .collect()
}

#[test]
fn statistics_agree_with_an_independent_sampler() {
    let cs = four_finger(0.3);
    let g = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant).unwrap();
    let n = noise(0.08, 0.25, 0.15, 300, 5);
    let r = run(&g, &n, None);
    let refs = reference(&cs, &n, 99);
    let k = refs.len() as f64;
    let p_ref = refs.iter().filter(|x| x.1).count() as f64 / k;
    let mean_ref = refs.iter().map(|x| x.0).sum::<f64>() / k;
    let var_ref = refs.iter().map(|x| (x.0 - mean_ref).powi(2)).sum::<f64>() / (k - 1.0);
    assert!(
        0.05 < p_ref && p_ref < 0.95,
        "a grasp near its boundary: p = {p_ref}"
    );
    let p_tol = 4.0 * (2.0 * p_ref * (1.0 - p_ref) / k).sqrt();
    assert!(
        (r.p_force_closure - p_ref).abs() <= p_tol,
        "{} vs {p_ref}",
        r.p_force_closure
    );
    let m_tol = 4.0 * ((r.std * r.std + var_ref) / k).sqrt();
    assert!(
        (r.mean - mean_ref).abs() <= m_tol,
        "{} vs {mean_ref} ± {m_tol}",
        r.mean
    );
    // and the summary is that of the values
    let mut s = r.values.clone();
    s.sort_by(f64::total_cmp);
    assert_eq!(
        r.quantiles[2],
        0.5 * (s[149] + s[150]),
        "numpy's linear median of 300"
    );
    assert!(r.p_interval.0 <= r.p_force_closure && r.p_force_closure <= r.p_interval.1);
}

#[test]
fn wilson_interval_matches_known_values() {
    let close = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-4 && (a.1 - b.1).abs() < 1e-4;
    // the Wilson score interval, as statsmodels proportion_confint(k, n, method="wilson")
    assert!(close(
        wilson_interval(5, 10, WILSON_Z),
        (0.236593, 0.763407)
    ));
    assert!(close(wilson_interval(0, 10, WILSON_Z), (0.0, 0.277533)));
    assert!(close(wilson_interval(10, 10, WILSON_Z), (0.722467, 1.0)));
    assert!(close(
        wilson_interval(81, 100, WILSON_Z),
        (0.722212, 0.874852)
    ));
}

#[test]
fn wilson_interval_contains_its_estimate() {
    // at p = 1 the rounded formula gave hi = 0.9999999999999998
    for n in 1..=2000usize {
        for k in [0, 1, n / 3, n / 2, n - 1, n] {
            let (lo, hi) = wilson_interval(k, n, WILSON_Z);
            let p = k as f64 / n as f64;
            assert!(
                (0.0..=1.0).contains(&lo) && (0.0..=1.0).contains(&hi) && lo <= p && p <= hi,
                "{k}/{n}: ({lo}, {hi}) must contain {p} within [0, 1]"
            );
        }
        assert_eq!(wilson_interval(n, n, WILSON_Z).1, 1.0, "p = 1 of {n}");
        assert_eq!(wilson_interval(0, n, WILSON_Z).0, 0.0, "p = 0 of {n}");
    }
    // the clamp changes nothing away from the ends: still statsmodels' 5/10
    let (lo, hi) = wilson_interval(5, 10, WILSON_Z);
    assert!((lo - 0.236593).abs() < 1e-6 && (hi - 0.763407).abs() < 1e-6);
}

#[test]
fn batch_equals_singles() {
    let grasps = [four_finger(0.4), four_finger(0.2)];
    let (mut points, mut normals) = (vec![], vec![]);
    for g in &grasps {
        for c in g {
            points.extend(c.point.iter());
            normals.extend(c.normal.iter());
        }
    }
    let spec = BatchSpec {
        dim: 3,
        grasps: 2,
        contacts: 4,
        points: &points,
        normals: &normals,
        tangents: None,
        mu: &[0.4, 0.2],
        mu_s: &[0.0],
        contact: ContactKind::Pcwf,
        torque_origin: None,
        length_scale: None,
        criterion: Criterion::W1,
        options: DistanceOptions::default(),
    };
    let n = noise(0.02, 0.05, 0.05, 16, 3);
    let batch = robust_quality_batch(&spec, &n, None, Some(2)).unwrap();
    for (g, b) in grasps.iter().zip(&batch) {
        let single = run(
            &SpatialGrasp::new(g.clone(), TorqueFrame::Invariant).unwrap(),
            &n,
            Some(1),
        );
        assert_eq!(&single, b);
    }
}

fn error_of(n: Noise) -> GraspqError {
    grasp(0.4)
        .robust_quality(
            Criterion::W1,
            &DistanceOptions::default(),
            &n,
            None,
            None,
            &Control::default(),
        )
        .unwrap_err()
}

#[test]
fn negative_sigma_is_an_error() {
    let e = error_of(noise(-0.1, 0.0, 0.0, 10, 0));
    assert!(
        matches!(&e, GraspqError::OutOfRange { item, .. } if item == "position_sigma"),
        "{e}"
    );
}

#[test]
fn zero_samples_is_an_error() {
    let e = error_of(noise(0.1, 0.0, 0.0, 0, 0));
    assert!(
        matches!(&e, GraspqError::OutOfRange { item, .. } if item == "samples"),
        "{e}"
    );
}

#[test]
fn nan_sigma_is_an_error() {
    let e = error_of(noise(0.0, f64::NAN, 0.0, 10, 0));
    assert!(
        matches!(&e, GraspqError::NonFinite { item, .. } if item == "normal_sigma"),
        "{e}"
    );
}

/// Contacts on the unit sphere with radial inward normals.
fn on_sphere(mu: f64) -> SpatialGrasp {
    let cs = [0.0f64, 1.7, 3.1, 4.6]
        .iter()
        .map(|&a| {
            let p = Vector3::new(a.cos(), a.sin(), 0.3 * (2.0 * a).sin()).normalize();
            SpatialContact::pcwf(p, -p, mu).unwrap()
        })
        .collect();
    SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
}

/// With a primitive object every sample is re-projected exactly: each value equals the
/// distance of the sample rebuilt here from the same streams (`SeededRng::fork(seed, k)`, `g_p`
/// then `g_n` per contact), radially projected onto the sphere with its inward normal; a fine
/// mesh of the same sphere agrees to its chord error, and no object differs.
#[test]
fn a_primitive_object_reprojects_every_sample_exactly() {
    use graspq::mesh::{Primitive, SeededRng, Sphere, Surface};
    use nalgebra::Point3;
    let g = on_sphere(0.5);
    let sphere = Primitive::Sphere(Sphere::new(Point3::origin(), 1.0).unwrap());
    let n = noise(0.05, 0.0, 0.0, 40, 11);
    let with = |object: Option<&dyn graspq::mesh::Projection>| {
        g.robust_quality(
            Criterion::W1,
            &DistanceOptions::default(),
            &n,
            object,
            Some(2),
            &Control::default(),
        )
        .unwrap()
    };
    let r = with(Some(&sphere));
    for (k, v) in r.values.iter().enumerate() {
        let mut rng = SeededRng::fork(n.seed, k as u64);
        let cs: Vec<SpatialContact> = g
            .contacts()
            .iter()
            .map(|c| {
                let gp = Vector3::new(rng.normal(), rng.normal(), rng.normal());
                let _gn = (rng.normal(), rng.normal(), rng.normal());
                let p = (c.point + n.position_sigma * gp).normalize();
                SpatialContact::pcwf(p, -p, 0.5).unwrap()
            })
            .collect();
        let d = SpatialGrasp::new(cs, TorqueFrame::Invariant)
            .unwrap()
            .distance(Criterion::W1);
        assert!(
            (v - d.d).abs() <= 1e-9 * d.d.abs().max(1e-12),
            "sample {k}: {v} vs {}",
            d.d
        );
    }
    let mesh = sphere.to_mesh(256).unwrap();
    let rm = with(Some(&mesh));
    assert!(
        (rm.mean - r.mean).abs() < 2e-3 * r.mean.abs(),
        "{} vs {}",
        rm.mean,
        r.mean
    );
    let free = with(None);
    assert!(
        (free.mean - r.mean).abs() > 1e-6,
        "the object changes the samples"
    );
    // zero position noise keeps the nominal grasp exactly, object or not
    let still = g
        .robust_quality(
            Criterion::W1,
            &DistanceOptions::default(),
            &noise(0.0, 0.0, 0.0, 5, 1),
            Some(&sphere),
            None,
            &Control::default(),
        )
        .unwrap();
    let d0 = g.distance(Criterion::W1).d;
    assert!(still.values.iter().all(|v| v.to_bits() == d0.to_bits()));
}
