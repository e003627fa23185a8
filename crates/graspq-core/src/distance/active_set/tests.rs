//! Unit tests of the active-set Newton method.
use super::active_set_newton;
use super::terms::{flat_dims, flat_dirs, in_cone};
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::contact::{ContactModel, SpatialContact};
use crate::wrench_set::grasp_matrix::{SpatialGrasp, TorqueFrame};
use crate::wrench_set::support::Cone;
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};

fn random_unit<const D: usize>(rng: &mut impl Rng) -> [f64; D] {
    loop {
        let mut v = [0.0; D];
        for x in v.iter_mut() {
            *x = rng.random::<f64>() * 2.0 - 1.0;
        }
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 0.1 && n <= 1.0 {
            return v.map(|x| x / n);
        }
    }
}

/// Random 3–6 contact grasps on the unit sphere, normals roughly inward, mixed models.
fn random_spatial(case: usize, rng: &mut impl Rng) -> SpatialGrasp {
    let m = 3 + case % 4;
    let cs: Vec<SpatialContact> = (0..m)
        .map(|i| {
            let p = Vector3::from(random_unit::<3>(rng));
            let n = (-p + 0.3 * Vector3::from(random_unit::<3>(rng))).normalize();
            let mu = 0.2 + 0.6 * rng.random::<f64>();
            let model = match (case + i) % 4 {
                0 => ContactModel::Fpc,
                1 | 2 => ContactModel::Pcwf { mu },
                _ => ContactModel::Sfce { mu, mu_s: 0.2 },
            };
            SpatialContact::new(p, n, model, None).unwrap()
        })
        .collect();
    SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
}

#[test]
fn flat_dims_counts_flat_dirs() {
    fn check<const D: usize>() {
        for model in [
            ContactModel::Fpc,
            ContactModel::Pcwf { mu: 0.5 },
            ContactModel::Sfcl { mu: 0.5, mu_s: 0.2 },
            ContactModel::Sfce { mu: 0.5, mu_s: 0.2 },
        ] {
            let cols = [crate::wrench_set::grasp_matrix::ContactColumns::<D> {
                a: [1.0; D],
                b: [0.5; D],
                c: [0.25; D],
                s: [0.125; D],
                model,
            }];
            let set = WrenchSet {
                cols: &cols,
                criterion: Criterion::W1,
                cone: crate::wrench_set::support::Cone::Exact,
            };
            assert_eq!(
                flat_dims(&set, 0),
                flat_dirs(&set, 0).len(),
                "{model:?}, D = {D}"
            );
        }
    }
    check::<6>();
    check::<3>();
}

#[test]
fn flat_combinations_obey_each_friction_law() {
    let pcwf = ContactModel::Pcwf { mu: 0.5 };
    assert!(in_cone(pcwf, 1.0, &[0.3, 0.4]) && !in_cone(pcwf, 1.0, &[0.3, 0.41]));
    let rigid = ContactModel::Pcwf { mu: 0.0 };
    assert!(in_cone(rigid, 1.0, &[0.0, 0.0]) && !in_cone(rigid, 1.0, &[1e-3, 0.0]));
    let sfcl = ContactModel::Sfcl { mu: 0.5, mu_s: 0.2 };
    assert!(in_cone(sfcl, 2.0, &[0.5, 0.0, 0.2])); // 1 + 1 ≤ 2
    assert!(!in_cone(sfcl, 2.0, &[0.5, 0.0, 0.21]));
    // μ_s = 0: no spin moment at all, the disc law alone
    let no_spin = ContactModel::Sfcl { mu: 0.5, mu_s: 0.0 };
    assert!(in_cone(no_spin, 1.0, &[0.5, 0.0, 0.0]));
    assert!(!in_cone(no_spin, 1.0, &[0.6, 0.0, 0.0]));
    assert!(!in_cone(no_spin, 1.0, &[0.0, 0.0, 1e-3]));
    let sfce = ContactModel::Sfce { mu: 0.5, mu_s: 0.2 };
    assert!(in_cone(sfce, 1.0, &[0.3, 0.0, 0.1])); // √(0.36 + 0.25) ≤ 1
    assert!(!in_cone(sfce, 1.0, &[0.4, 0.0, 0.15])); // √(0.64 + 0.5625) > 1
    assert!(in_cone(ContactModel::Fpc, 1.0, &[]));
}

/// Newton's method on the KKT system converges from a perturbed optimum back to the certified
/// value, including faces where a whole friction disc touches (4-contact `W_c^M`).
#[test]
fn active_set_newton_recovers_the_optimum() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let (mut eligible, mut checked) = (0, 0);
    for case in 0..60 {
        let g = random_spatial(case, &mut rng);
        for crit in [Criterion::W1, Criterion::WM] {
            let d = g.distance(crit);
            if !d.force_closure || !d.certified {
                continue;
            }
            eligible += 1;
            let set = g.wrench_set(crit, Cone::Exact);
            let r = -d.d;
            let mut nu: [f64; 6] = (-d.u).into();
            let kick = random_unit::<6>(&mut rng);
            for k in 0..6 {
                nu[k] += 1e-4 * kick[k];
            }
            let (_, h) = active_set_newton(&set, nu, 1e-2 * r);
            assert!(
                h >= r * (1.0 - 1e-10),
                "case {case} {crit:?}: {h} below {r}"
            );
            if h <= r * (1.0 + 1e-12) {
                checked += 1;
            }
        }
    }
    assert!(
        eligible >= 30,
        "only {eligible} certified force-closure cases"
    );
    // 60 of 61 at the time of writing; the miss still returns a valid upper bound (asserted).
    assert!(
        checked * 100 >= eligible * 95,
        "Newton recovered only {checked} of {eligible} optima"
    );
}
