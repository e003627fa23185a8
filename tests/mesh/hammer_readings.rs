//! ZQ Example 2 read other ways: the readings of the paper that might explain why its hammer
//! values (−3.0704 / −8.6342) are far below graspq's (−1.1841 / −2.3389), and what each gives.
//! None reproduces both values, so docs/papers.md calls the gap unexplained. Values here are
//! the optima of a 9⁴ grid of certified distances over (α4, β4, α5, β5), the grid of
//! `the_grid_optimum_is_the_certified_value_at_the_corner`; the fast test checks each reading
//! at its grid optimum, the ignored one re-runs the grids:
//!
//! ```sh
//! cargo test --release --test mesh hammer_readings:: -- --ignored --nocapture
//! ```
use super::hammer::{grasp_in, initial};
use graspq::grasp_search::{ParamContact, ZQ_HAMMER_PAPER_W1, ZQ_HAMMER_PAPER_WM, zq_hammer};
use graspq::wrench::{ContactModel, Criterion, SpatialGrasp, TorqueFrame};
use nalgebra::Vector3;
use std::f64::consts::PI;

type Frame = TorqueFrame<Vector3<f64>>;

/// The hammer with both soft fingers of model `m`.
fn hammer_with(m: ContactModel) -> Vec<ParamContact> {
    let mut h = zq_hammer();
    h[3].model = m;
    h[4].model = m;
    h
}

fn grasp(h: &[ParamContact], x4: [f64; 4], frame: Frame) -> SpatialGrasp {
    let mut x = initial();
    x[6..].copy_from_slice(&x4);
    grasp_in(h, &x, frame)
}

/// A grid point: `(i4, j4, i5, j5)` of 9 steps over `[40, 120] × [0, π] × [40, 120] × [π, 2π]`.
fn at(i: [usize; 4]) -> [f64; 4] {
    let a = |k: usize| 40.0 + 10.0 * k as f64;
    let b = |k: usize| PI * k as f64 / 8.0;
    [a(i[0]), b(i[1]), a(i[2]), PI + b(i[3])]
}

/// One reading of the paper: its soft-finger model and torque frame, and the grid optima
/// (point and certified value) of `W_c^1` and `W_c^M`.
struct Reading {
    name: &'static str,
    model: ContactModel,
    frame: Frame,
    w1: ([usize; 4], f64),
    wm: ([usize; 4], f64),
}

fn readings() -> Vec<Reading> {
    let sfcl = |mu_s| ContactModel::Sfcl { mu: 0.2, mu_s };
    let object = |length| TorqueFrame::Classic {
        origin: Vector3::zeros(),
        length,
    };
    let inv = TorqueFrame::Invariant;
    vec![
        Reading {
            name: "SFCl, mu_s = 0.4 mm (graspq's reading)",
            model: sfcl(0.4),
            frame: inv,
            w1: ([0, 8, 0, 8], -1.1841),
            wm: ([0, 0, 0, 0], -2.3389),
        },
        Reading {
            name: "SFCe, mu_s = 0.4 mm",
            model: ContactModel::Sfce { mu: 0.2, mu_s: 0.4 },
            frame: inv,
            w1: ([0, 8, 0, 8], -1.1855),
            wm: ([0, 0, 0, 0], -2.3404),
        },
        Reading {
            name: "SFCl, mu_s = 4 mm (0.4 times the handle's radius)",
            model: sfcl(4.0),
            frame: inv,
            w1: ([0, 3, 0, 3], -1.8174),
            wm: ([8, 3, 8, 3], -4.2347),
        },
        Reading {
            name: "SFCl, mu_s = 10 mm",
            model: sfcl(10.0),
            frame: inv,
            w1: ([8, 3, 8, 3], -3.2203),
            wm: ([8, 2, 8, 2], -6.6474),
        },
        Reading {
            name: "SFCl, mu_s = 400 mm (0.4 m; the same from 40 mm up)",
            model: sfcl(400.0),
            frame: inv,
            w1: ([8, 2, 8, 2], -3.5773),
            wm: ([8, 2, 8, 2], -7.2465),
        },
        Reading {
            name: "SFCe, mu_s = 400 mm",
            model: ContactModel::Sfce {
                mu: 0.2,
                mu_s: 400.0,
            },
            frame: inv,
            w1: ([8, 2, 8, 2], -3.5773),
            wm: ([8, 2, 8, 2], -7.2465),
        },
        Reading {
            name: "SFCl, mu_s = 0.4 mm, torques about the object's origin in N·mm",
            model: sfcl(0.4),
            frame: object(1.0),
            w1: ([0, 0, 0, 0], -0.0391),
            wm: ([0, 8, 0, 8], -0.0763),
        },
    ]
}

/// No reading gives both of the paper's values (to 1 %).
fn reproduces_the_paper(w1: f64, wm: f64) -> bool {
    (w1 / ZQ_HAMMER_PAPER_W1 - 1.0).abs() < 0.01 && (wm / ZQ_HAMMER_PAPER_WM - 1.0).abs() < 0.01
}

#[test]
fn each_reading_at_its_grid_optimum_and_none_gives_the_papers_values() {
    for r in readings() {
        let h = hammer_with(r.model);
        let mut got = [0.0; 2];
        for (k, (c, (i, want))) in [(Criterion::W1, r.w1), (Criterion::WM, r.wm)]
            .into_iter()
            .enumerate()
        {
            let d = grasp(&h, at(i), r.frame).distance(c);
            assert!(d.certified, "{}: {c:?} {d:?}", r.name);
            assert!(
                (d.d - want).abs() < 5e-5,
                "{}: {c:?} {} vs {want}",
                r.name,
                d.d
            );
            got[k] = d.d;
        }
        assert!(!reproduces_the_paper(got[0], got[1]), "{}: {got:?}", r.name);
    }
    // the largest μ_s leaves W_c^M short of the paper's value: no unit of μ_s reaches it
    let r = &readings()[4];
    assert!(r.wm.1 > ZQ_HAMMER_PAPER_WM + 1.0);
}

#[test]
#[ignore = "a 9⁴ grid per reading and criterion: run with --release (about 5 s)"]
fn each_reading_has_its_optimum_where_the_fast_test_looks() {
    for r in readings() {
        let h = hammer_with(r.model);
        for (c, (i, want)) in [(Criterion::W1, r.w1), (Criterion::WM, r.wm)] {
            let mut best = (f64::INFINITY, [0; 4]);
            for k in 0..9usize.pow(4) {
                let i = [k / 729, k / 81 % 9, k / 9 % 9, k % 9];
                let d = grasp(&h, at(i), r.frame).distance(c).d;
                if d < best.0 {
                    best = (d, i);
                }
            }
            println!("{:70} {c:?}: {:.4} at {:?}", r.name, best.0, at(best.1));
            assert!(
                (best.0 - want).abs() < 5e-5,
                "{}: {c:?} {best:?} vs {want} at {i:?}",
                r.name
            );
        }
    }
}
