//! ZQ Example 2: the hammer. Spheres S1, S2, ellipsoid S3, cylinder S4; C1–C3 frictionless at
//! the paper's parameters, C4–C5 soft fingers (linear model, μ = 0.2, μ_s = 0.4 mm) on the
//! handle, C4 in [40,120]×[0,π], C5 in [40,120]×[π,2π]. The paper's best values (10-iteration
//! fmincon from random starts): d(0,W_c^1) = −3.0704, d(0,W_c^M) = −8.6342 (N·mm units: the
//! invariant frame scales forces by R in mm). graspq does not reproduce them: its certified
//! optimum is −1.1841 / −2.3389, and the gap is unexplained (docs/papers.md).
use graspq::grasp_search::{
    ParamContact, SearchCriterion, SearchOptions, contacts_of, evaluate, objective_sensitivity,
    optimize_parametric,
};
use graspq::mesh::Surface;
use graspq::wrench::{ContactModel, Criterion, SpatialGrasp, TorqueFrame};
use std::f64::consts::PI;

use graspq::grasp_search::{ZQ_HAMMER_PAPER_W1, ZQ_HAMMER_PAPER_WM, zq_hammer as hammer};

/// The searches' start: the centre of every contact's parameter box — C1–C3 at their fixed
/// parameters, C4 at (80, π/2), C5 at (80, 3π/2).
pub(super) fn initial() -> Vec<f64> {
    hammer()
        .iter()
        .flat_map(|c| c.bounds.iter().map(|&(lo, hi)| 0.5 * (lo + hi)))
        .collect()
}

/// The hammer grasp at the flattened parameters `x`, in the invariant frame.
fn grasp_at(contacts: &[ParamContact], x: &[f64]) -> SpatialGrasp {
    grasp_in(contacts, x, TorqueFrame::Invariant)
}

/// The hammer grasp at the flattened parameters `x`, torques in `frame`.
pub(super) fn grasp_in(
    contacts: &[ParamContact],
    x: &[f64],
    frame: TorqueFrame<nalgebra::Vector3<f64>>,
) -> SpatialGrasp {
    let frames: Vec<_> = contacts
        .iter()
        .enumerate()
        .map(|(j, pc)| pc.surface.contact(&x[2 * j..2 * j + 2]).unwrap())
        .collect();
    let models: Vec<ContactModel> = contacts.iter().map(|c| c.model).collect();
    SpatialGrasp::new(contacts_of(&frames, &models).unwrap(), frame).unwrap()
}

fn distance_at(contacts: &[ParamContact], x: &[f64], c: Criterion) -> f64 {
    grasp_at(contacts, x).distance(c).d
}

#[test]
fn chain_rule_gradient_matches_finite_differences() {
    let h = hammer();
    // C4, C5 moved off the box centre, strictly inside their boxes.
    let mut x = initial();
    x[6..].copy_from_slice(&[70.0, 1.1, 95.0, 4.4]);
    for crit in [Criterion::W1, Criterion::WM] {
        let mut frames = Vec::new();
        let mut grads = Vec::new();
        for (j, pc) in h.iter().enumerate() {
            let (f, g) = pc.surface.contact_gradient(&x[2 * j..2 * j + 2]).unwrap();
            frames.push(f);
            grads.push(g);
        }
        let models: Vec<ContactModel> = h.iter().map(|c| c.model).collect();
        let cs = contacts_of(&frames, &models).unwrap();
        let d = SpatialGrasp::new(cs, TorqueFrame::Invariant)
            .unwrap()
            .distance(crit);
        let (q, sens) =
            objective_sensitivity(&frames, &models, &TorqueFrame::Invariant, crit, &d.u).unwrap();
        assert!(
            (q - d.d).abs() < 1e-7 * (1.0 + d.d.abs()),
            "q(u*) = {q} vs d = {}",
            d.d
        );
        for i in 6..10 {
            let (j, k) = (i / 2, i % 2);
            let s = &sens[j];
            let g = &grads[j];
            let analytic =
                s.r.dot(&g.dr[k]) + s.n.dot(&g.dn[k]) + s.o.dot(&g.d_o[k]) + s.t.dot(&g.dt[k]);
            let step = 1e-5;
            let mut xp = x.clone();
            let mut xm = x.clone();
            xp[i] += step;
            xm[i] -= step;
            let fd = (distance_at(&h, &xp, crit) - distance_at(&h, &xm, crit)) / (2.0 * step);
            assert!(
                (analytic - fd).abs() < 1e-4 * (1.0 + fd.abs()),
                "{crit:?} param {i}: {analytic} vs {fd}"
            );
        }
    }
}

/// The best of a 9⁴ grid over the two soft contacts' parameters (α in steps of 10 mm, β in
/// steps of π/8): the corner `α4 = α5 = 40, β4 = 0, β5 = π`, both fingers across the handle at
/// its head end, with certified values −1.18408 and −2.33888.
const GRID_BEST_W1: f64 = -1.18408;
const GRID_BEST_WM: f64 = -2.33888;

#[test]
fn the_grid_optimum_is_the_certified_value_at_the_corner() {
    let h = hammer();
    let mut x = initial();
    x[6..].copy_from_slice(&[40.0, 0.0, 40.0, PI]);
    for (c, grid) in [(Criterion::W1, GRID_BEST_W1), (Criterion::WM, GRID_BEST_WM)] {
        let d = grasp_at(&h, &x).distance(c);
        assert!(d.certified && d.force_closure, "{c:?}: {d:?}");
        assert!((d.d - grid).abs() < 1e-5, "{c:?}: {} vs {grid}", d.d);
    }
}

#[test]
fn zq_example2_hammer_search_reaches_the_grid_optimum() {
    // The paper's values are lower than any certified value on this problem, and the gap is
    // unexplained (docs/papers.md lists what was checked: SFCl vs SFCe, the unit of μ_s, the
    // torque frame, the geometry of Fig. 5, an fmincon-like inner maximisation from the seven
    // simplex starts, which comes within 0.026 of the certified d). The search is held to the
    // certified grid optimum, not to the paper.
    let h = hammer();
    // W1 from 16 starts; WM (whose certified evaluation is costlier near force closure) from
    // the W1 optimum and 3 more starts — the paper found the same grasp optimal for both.
    let w1 = SearchOptions {
        criterion: SearchCriterion::w1(),
        starts: 16,
        seed: 2009,
        max_iter: 30,
        ..Default::default()
    };
    let r1 = optimize_parametric(&h, Some(&initial()), &w1).unwrap();
    let wm = SearchOptions {
        criterion: SearchCriterion::wm(),
        starts: 2,
        max_iter: 10,
        screen: 4,
        ..w1.clone()
    };
    let rm = optimize_parametric(&h, Some(&r1.best_trial().params), &wm).unwrap();
    for (r, c, paper, grid, n) in [
        (&r1, Criterion::W1, ZQ_HAMMER_PAPER_W1, GRID_BEST_W1, 16),
        (&rm, Criterion::WM, ZQ_HAMMER_PAPER_WM, GRID_BEST_WM, 2),
    ] {
        let best = r.best_trial();
        let exact = distance_at(&h, &best.params, c);
        assert!(
            (exact - best.value).abs() < 1e-3 * exact.abs(),
            "{exact} vs {}",
            best.value
        );
        // the search is off the grid, so it may beat it (by ~1e-4 here), never miss it by more
        assert!(
            exact <= grid * 0.9999,
            "{c:?}: search {exact} vs grid {grid}"
        );
        assert!(
            exact > paper,
            "{c:?}: certified {exact} below the paper's {paper}?"
        );
        // The fixed contacts did not move; the soft ones stay in their boxes.
        assert_eq!(&best.params[..6], &initial()[..6]);
        assert!((40.0..=120.0).contains(&best.params[6]) && (0.0..=PI).contains(&best.params[7]));
        assert!(
            (40.0..=120.0).contains(&best.params[8]) && (PI..=2.0 * PI).contains(&best.params[9])
        );
        assert_eq!(r.history.len(), n);
        assert!(r.history.iter().all(|t| t.value <= t.start_value));
    }
}

#[test]
fn screened_hammer_trials_return_the_values_of_their_grasps() {
    // Line-search points rejected by the local look and gradient samples taken from it are not
    // evaluations; what a trial returns is: its value is the search's own (certified to the
    // search tolerance) distance at its parameters, bit for bit.
    let h = hammer();
    let models: Vec<ContactModel> = h.iter().map(|c| c.model).collect();
    for criterion in [SearchCriterion::w1(), SearchCriterion::wm()] {
        let opts = SearchOptions {
            criterion: criterion.clone(),
            starts: 3,
            seed: 11,
            ..Default::default()
        };
        let r = optimize_parametric(&h, Some(&initial()), &opts).unwrap();
        for t in &r.history {
            let frames: Vec<_> = h
                .iter()
                .enumerate()
                .map(|(j, pc)| pc.surface.contact(&t.params[2 * j..2 * j + 2]).unwrap())
                .collect();
            let ev = evaluate(&frames, &models, &criterion, &opts.distance).unwrap();
            assert_eq!(ev.value, t.value, "{criterion:?}");
            assert!(t.value <= t.start_value);
        }
        let screened: usize = r.history.iter().map(|t| t.screened).sum();
        let looks: usize = r.history.iter().map(|t| t.local_looks).sum();
        let evals: usize = r.history.iter().map(|t| t.evaluations).sum();
        // (on these trials the look saves more evaluations than remain)
        assert!(screened + looks > evals, "{screened} + {looks} vs {evals}");
        // without the look every point is certified
        let plain = optimize_parametric(
            &h,
            Some(&initial()),
            &SearchOptions {
                local_look: false,
                ..opts
            },
        )
        .unwrap();
        assert!(
            plain
                .history
                .iter()
                .all(|t| t.screened == 0 && t.local_looks == 0)
        );
        let plain_evals: usize = plain.history.iter().map(|t| t.evaluations).sum();
        assert!(plain_evals > evals, "{plain_evals} vs {evals}");
    }
}

#[test]
fn hammer_search_is_reproducible_for_a_seed() {
    let h = hammer();
    let opts = SearchOptions {
        starts: 3,
        seed: 7,
        max_iter: 15,
        ..Default::default()
    };
    let a = optimize_parametric(&h, Some(&initial()), &opts).unwrap();
    let b = optimize_parametric(&h, Some(&initial()), &opts).unwrap();
    assert_eq!(a, b);
    // no initial point: the centre of the parameter box, the same search
    assert_eq!(optimize_parametric(&h, None, &opts).unwrap(), a);
    let c = optimize_parametric(
        &h,
        Some(&initial()),
        &SearchOptions {
            seed: 8,
            ..opts.clone()
        },
    )
    .unwrap();
    assert_ne!(a.history[1].start, c.history[1].start);
}

#[test]
fn search_input_errors() {
    let h = hammer();
    let opts = SearchOptions {
        starts: 1,
        max_iter: 1,
        ..Default::default()
    };
    assert_eq!(
        optimize_parametric(&h, Some(&initial()[..9]), &opts)
            .unwrap_err()
            .kind(),
        "Shape"
    );
    let mut bad = h.clone();
    bad[3].bounds[0] = (120.0, 40.0);
    assert_eq!(
        optimize_parametric(&bad, Some(&initial()), &opts)
            .unwrap_err()
            .kind(),
        "OutOfRange"
    );
    let mut nan = initial();
    nan[6] = f64::NAN;
    assert_eq!(
        optimize_parametric(&h, Some(&nan), &opts)
            .unwrap_err()
            .kind(),
        "NonFinite"
    );
    let zero = SearchOptions { starts: 0, ..opts };
    assert_eq!(
        optimize_parametric(&h, Some(&initial()), &zero)
            .unwrap_err()
            .kind(),
        "OutOfRange"
    );
}

/// A monotone projected-gradient ascent of `q_W(u)` on the sphere from the 7 vertices of the
/// regular 6-simplex (the starts of ZQ section 4.3), keeping the best. This is graspq's own
/// experiment, not the paper's `fmincon` (an SQP, which on the hammer comes within 0.026 of the
/// certified `d`): a step is kept only if it raises `q`, so the ascent stalls at the kinks of the
/// piecewise-smooth objective, below the true `d`. It does not explain the paper's values.
fn monotone_ascent_from_simplex_starts(g: &SpatialGrasp, crit: Criterion) -> f64 {
    use nalgebra::SVector;
    let s5 = 5f64.sqrt();
    let w0: [[f64; 6]; 7] = [
        [1., 1., 1., 0., 0., 0.],
        [-1., -1., 1., 0., 0., 0.],
        [-1., 1., -1., 0., 0., 0.],
        [1., -1., -1., 0., 0., 0.],
        [0., 0., 0., s5, 0., 0.],
        [0., 0., 0., s5 / 5., 2. * 30f64.sqrt() / 5., 0.],
        [0., 0., 0., s5 / 5., 2. / 30f64.sqrt(), 42f64.sqrt() / 3.],
    ];
    let mean = w0
        .iter()
        .map(|w| SVector::<f64, 6>::from(*w))
        .sum::<SVector<f64, 6>>()
        / 7.0;
    let mut best = f64::NEG_INFINITY;
    for w in &w0 {
        let mut u = (SVector::<f64, 6>::from(*w) - mean).normalize();
        let (mut q, mut gr) = g.objective(&u, crit, graspq::wrench::Cone::Exact);
        let mut step = 0.1;
        for _ in 0..2000 {
            let un = (u + (gr - u * u.dot(&gr)) * step).normalize();
            let (qn, gn) = g.objective(&un, crit, graspq::wrench::Cone::Exact);
            if qn > q {
                (u, q, gr) = (un, qn, gn);
                step *= 1.2;
            } else {
                step *= 0.5;
                if step < 1e-12 {
                    break;
                }
            }
        }
        best = best.max(q);
    }
    best
}

#[test]
fn monotone_ascent_from_the_simplex_starts_stalls_at_kinks() {
    let h = hammer();
    let grasp_at = |x4: [f64; 4]| {
        let mut x = initial();
        x[6..].copy_from_slice(&x4);
        grasp_at(&h, &x)
    };
    let g = grasp_at([80.0, PI / 2.0, 80.0, 1.5 * PI]);
    let certified = g.distance(Criterion::W1);
    let local = monotone_ascent_from_simplex_starts(&g, Criterion::W1);
    assert!((certified.d - (-0.2648)).abs() < 1e-3, "{}", certified.d);
    assert!(
        local < certified.d - 1.0,
        "local {local} vs certified {}",
        certified.d
    );
    // Here the local method even claims force closure where the grasp has none.
    let g = grasp_at([70.0, 1.1, 95.0, 4.4]);
    let certified = g.distance(Criterion::W1);
    assert!(certified.d > 1.7 && !certified.force_closure);
    assert!(monotone_ascent_from_simplex_starts(&g, Criterion::W1) < 0.0);
}
