//! Per-row errors of the batch calls (`OnError::Skip`): a bad grasp no longer ends the batch.
//! On seeded batches with bad rows of every kind (a non-finite point, a normal that is not
//! unit, a negative `μ`, two coincident contacts), the good rows equal the calls on each grasp
//! alone bit for bit, the bad rows are listed by index with the error `OnError::Raise` gives
//! for the first of them, and every message names its own grasp.
use graspq::control::Control;
use graspq::wrench::*;
use rand::{Rng, SeedableRng, rngs::StdRng};

const M: usize = 4;

/// `b` random 4-contact grasps on the unit sphere (inward normals), flat `(b, 4, 3)`, with
/// per-contact `μ` of 0.5.
fn batch(b: usize, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut r = StdRng::seed_from_u64(seed);
    let (mut p, mut n) = (Vec::new(), Vec::new());
    for _ in 0..b * M {
        let v: [f64; 3] = std::array::from_fn(|_| r.random_range(-1.0..1.0));
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-3);
        p.extend(v.map(|x| x / l));
        n.extend(v.map(|x| -x / l));
    }
    (p, n, vec![0.5; b * M])
}

/// Spoils grasps 1, 4, 5 and 9 of a batch in four different ways; returns their indices.
fn spoil(p: &mut [f64], n: &mut [f64], mu: &mut [f64]) -> Vec<usize> {
    p[(M + 2) * 3 + 1] = f64::NAN; // grasp 1, contact 2: points[1, 2]
    n[(4 * M) * 3] *= 2.0; // grasp 4, contact 0: normals[4, 0] not unit
    mu[5 * M + 3] = -0.1; // grasp 5, contact 3: mu[5, 3]
    let c0 = 9 * M * 3; // grasp 9: every contact where contact 0 is
    for i in 1..M {
        p.copy_within(c0..c0 + 3, c0 + 3 * i);
        n.copy_within(c0..c0 + 3, c0 + 3 * i);
    }
    vec![1, 4, 5, 9]
}

fn spec<'a>(p: &'a [f64], n: &'a [f64], mu: &'a [f64], b: usize, c: Criterion) -> BatchSpec<'a> {
    BatchSpec {
        dim: 3,
        grasps: b,
        contacts: M,
        points: p,
        normals: n,
        tangents: None,
        mu,
        mu_s: &[0.0],
        contact: ContactKind::Pcwf,
        torque_origin: None,
        length_scale: None,
        criterion: c,
        options: DistanceOptions::default(),
    }
}

/// Grasp `g` of the arrays alone, as a batch of one.
fn row(x: &[f64], g: usize, per: usize) -> &[f64] {
    &x[g * per..(g + 1) * per]
}

#[test]
fn distance_batch_skips_bad_rows_and_keeps_the_others_bit_for_bit() {
    let b = 12;
    for (seed, criterion) in [(1, Criterion::W1), (2, Criterion::WM)] {
        let (mut p, mut n, mut mu) = batch(b, seed);
        let bad = spoil(&mut p, &mut n, &mut mu);
        let s = spec(&p, &n, &mu, b, criterion);
        let raise = distance_batch(&s, Some(2)).unwrap_err();
        let r = distance_batch_rows(&s, Some(2), &Control::default(), OnError::Skip).unwrap();
        assert_eq!(r.errors.iter().map(|(g, _)| *g).collect::<Vec<_>>(), bad);
        assert_eq!(r.errors[0].1.to_string(), raise.to_string());
        let names = ["points[1, 2]", "normals[4, 0]", "mu[5, 3]", "grasp 9: "];
        for ((g, e), name) in r.errors.iter().zip(names) {
            assert!(e.to_string().starts_with(name), "grasp {g}: {e}");
            assert!(r.d[*g].is_nan() && !r.force_closure[*g]);
            assert!(r.u[g * 6..(g + 1) * 6].iter().all(|x| x.is_nan()));
        }
        for g in (0..b).filter(|g| !bad.contains(g)) {
            let one = spec(
                row(&p, g, 3 * M),
                row(&n, g, 3 * M),
                row(&mu, g, M),
                1,
                criterion,
            );
            let alone = distance_batch(&one, Some(1)).unwrap();
            assert_eq!(r.d[g].to_bits(), alone.d[0].to_bits(), "grasp {g}");
            assert_eq!(&r.u[g * 6..(g + 1) * 6], &alone.u[..]);
            assert_eq!(r.force_closure[g], alone.force_closure[0]);
        }
        // Raise keeps the old contract: the same error, nothing returned
        let raised = distance_batch_rows(&s, None, &Control::default(), OnError::Raise);
        assert_eq!(raised.unwrap_err().to_string(), raise.to_string());
    }
}

#[test]
fn min_friction_and_robust_quality_batches_skip_bad_rows() {
    let b = 10;
    let (mut p, mut n, mut mu) = batch(b, 3);
    let mut bad = spoil(&mut p, &mut n, &mut mu);
    // μ* takes no μ: grasp 5's negative μ is not an error there
    let friction = FrictionBatchSpec {
        dim: 3,
        grasps: b,
        contacts: M,
        points: &p,
        normals: &n,
        tangents: None,
        contact: ContactKind::Pcwf,
        mu_s: &[0.0],
    };
    let r =
        min_friction_batch_rows(&friction, Some(2), &Control::default(), OnError::Skip).unwrap();
    let without_5: Vec<usize> = bad.iter().copied().filter(|&g| g != 5).collect();
    assert_eq!(
        r.errors.iter().map(|(g, _)| *g).collect::<Vec<_>>(),
        without_5
    );
    assert_eq!(
        r.errors[0].1.to_string(),
        min_friction_batch(&friction, None).unwrap_err().to_string()
    );
    for g in 0..b {
        let one = FrictionBatchSpec {
            grasps: 1,
            points: row(&p, g, 3 * M),
            normals: row(&n, g, 3 * M),
            ..friction
        };
        match &r.values[g] {
            None => assert!(without_5.contains(&g)),
            Some(v) => assert_eq!(*v, min_friction_batch(&one, Some(1)).unwrap()[0]),
        }
    }
    let noise = Noise {
        position_sigma: 0.01,
        normal_sigma: 0.02,
        mu_sigma: 0.0,
        samples: 8,
        seed: 7,
    };
    let s = spec(&p, &n, &mu, b, Criterion::W1);
    let r = robust_quality_batch_rows(
        &s,
        &noise,
        None,
        Some(2),
        &Control::default(),
        OnError::Skip,
    )
    .unwrap();
    bad.sort();
    assert_eq!(r.errors.iter().map(|(g, _)| *g).collect::<Vec<_>>(), bad);
    assert_eq!(
        r.errors[0].1.to_string(),
        robust_quality_batch(&s, &noise, None, None)
            .unwrap_err()
            .to_string()
    );
    for g in (0..b).filter(|g| !bad.contains(g)) {
        let one = spec(
            row(&p, g, 3 * M),
            row(&n, g, 3 * M),
            row(&mu, g, M),
            1,
            Criterion::W1,
        );
        let alone = robust_quality_batch(&one, &noise, None, Some(1)).unwrap();
        assert_eq!(r.values[g].as_ref(), Some(&alone[0]), "grasp {g}");
    }
}
