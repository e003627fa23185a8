//! Tests of [`super`]: the local minimiser on smooth, kinked and bounded problems, and its
//! line-search screen and gradient-sample looks.
use super::bfgs::restrict;
use super::{minimize_box, minimize_box_screened};

#[test]
fn minimises_a_quadratic_with_an_active_bound() {
    // min (x-3)² + 10 (y-0.5)² over [0,2]×[0,1]: x* = 2 (bound), y* = 0.5.
    let f = |x: &[f64]| {
        Some((
            (x[0] - 3.0).powi(2) + 10.0 * (x[1] - 0.5).powi(2),
            vec![2.0 * (x[0] - 3.0), 20.0 * (x[1] - 0.5)],
        ))
    };
    let r = minimize_box(f, &[0.1, 0.9], &[0.0, 0.0], &[2.0, 1.0], 100);
    assert!(
        (r.x[0] - 2.0).abs() < 1e-9 && (r.x[1] - 0.5).abs() < 1e-6,
        "{r:?}"
    );
    assert!((r.value - 1.0).abs() < 1e-9);
}

#[test]
fn follows_a_nonsmooth_diagonal_valley() {
    // f = 5|x − y| + (x + y): the minimum over [0,1]² is at the corner (0, 0), reached only
    // along the kinked diagonal valley.
    let f = |x: &[f64]| {
        let s = (x[0] - x[1]).signum();
        Some((
            5.0 * (x[0] - x[1]).abs() + x[0] + x[1],
            vec![5.0 * s + 1.0, -5.0 * s + 1.0],
        ))
    };
    let r = minimize_box(f, &[0.9, 0.7], &[0.0, 0.0], &[1.0, 1.0], 200);
    assert!(r.value < 1e-3, "{r:?}");
}

/// Lewis & Overton's (2013) nonsmooth Rosenbrock function `8|x² − y| + (1 − x)²` and its
/// gradient: the minimum (1, 1) lies at the end of a curved V-shaped ridge, where gradient
/// steps zig-zag across the kink.
fn rosenbrock(x: &[f64]) -> (f64, Vec<f64>) {
    let k = x[0] * x[0] - x[1];
    let s = if k >= 0.0 { 1.0 } else { -1.0 };
    (
        8.0 * k.abs() + (1.0 - x[0]).powi(2),
        vec![16.0 * s * x[0] - 2.0 * (1.0 - x[0]), -8.0 * s],
    )
}

#[test]
fn walks_down_the_nonsmooth_rosenbrock_ridge() {
    let f = |x: &[f64]| Some(rosenbrock(x));
    let r = minimize_box(f, &[-1.0, 1.5], &[-2.0, -2.0], &[2.0, 2.0], 200);
    assert!(r.value < 1e-6, "{r:?}");
    assert!(
        (r.x[0] - 1.0).abs() < 1e-3 && (r.x[1] - 1.0).abs() < 2e-3,
        "{r:?}"
    );
    assert_eq!(r.start_value, f(&[-1.0, 1.5]).unwrap().0);
    // (373 evaluations; the projected gradient method this replaced stopped at f = 3e-5
    // after its 200 steps and 1218 evaluations)
    assert!(r.evaluations < 600, "{} evaluations", r.evaluations);
}

#[test]
fn a_quasi_newton_step_pointing_out_of_the_box_is_held_at_the_bound() {
    // f = (x + y − 3)² + 4(x − y)² over [0, 1]²: the minimum sits at the corner (1, 1), which
    // the coupled Hessian's steps overshoot in both coordinates.
    let f = |x: &[f64]| {
        let (a, b) = (x[0] + x[1] - 3.0, x[0] - x[1]);
        Some((
            a * a + 4.0 * b * b,
            vec![2.0 * a + 8.0 * b, 2.0 * a - 8.0 * b],
        ))
    };
    let r = minimize_box(f, &[0.0, 0.3], &[0.0, 0.0], &[1.0, 1.0], 100);
    assert!(
        (r.x[0] - 1.0).abs() < 1e-9 && (r.x[1] - 1.0).abs() < 1e-9,
        "{r:?}"
    );
    assert!((r.value - 1.0).abs() < 1e-9);
}

#[test]
fn restrict_clears_held_coordinates_and_starts_freed_ones_at_the_mean_diagonal() {
    let h = vec![2.0, 0.5, 0.1, 0.5, 4.0, 0.2, 0.1, 0.2, 9.0];
    let r = restrict(h, &[true, true, false], &[true, false, true]);
    assert_eq!(r, vec![2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0]);
}

#[test]
fn undefined_start_returns_infinity_without_moving() {
    let r = minimize_box(|_| None, &[0.5], &[0.0], &[1.0], 10);
    assert_eq!(
        (r.value, r.start_value, r.evaluations),
        (f64::INFINITY, f64::INFINITY, 1)
    );
    assert_eq!(r.x, vec![0.5]);
}

#[test]
fn an_exact_screen_rejects_the_same_points_with_fewer_evaluations() {
    // The screen sees the exact value, so it rejects exactly the points the line searches
    // would have rejected after an evaluation: same iterates, fewer evaluations.
    let plain = minimize_box(
        |x| Some(rosenbrock(x)),
        &[-1.0, 1.5],
        &[-2.0; 2],
        &[2.0; 2],
        200,
    );
    let screened = minimize_box_screened(
        |x: &[f64]| {
            let (f, g) = rosenbrock(x);
            Some((f, g, ()))
        },
        |x: &[f64], _: &(), t: f64| rosenbrock(x).0 > t,
        |_: &[f64], _: &()| None,
        &[-1.0, 1.5],
        &[-2.0; 2],
        &[2.0; 2],
        200,
    );
    assert_eq!(
        (screened.x.clone(), screened.value),
        (plain.x.clone(), plain.value)
    );
    assert_eq!(screened.iterations, plain.iterations);
    assert!(screened.screened > 0, "{screened:?}");
    assert_eq!(screened.evaluations + screened.screened, plain.evaluations);
    assert_eq!(screened.local_looks, 0);
}

#[test]
fn gradient_samples_come_from_the_local_look_and_values_from_evaluations() {
    // An exact look (the true gradient at the sample): the same search as without it, with
    // every gradient sample taken from the look.
    let eval = |x: &[f64]| {
        let (f, g) = rosenbrock(x);
        Some((f, g, ()))
    };
    let none = |_: &[f64], _: &(), _: f64| false;
    let base = minimize_box_screened(
        eval,
        none,
        |_: &[f64], _: &()| None,
        &[-1.0, 1.5],
        &[-2.0; 2],
        &[2.0; 2],
        200,
    );
    let looked = minimize_box_screened(
        eval,
        none,
        |x: &[f64], _: &()| Some(rosenbrock(x).1),
        &[-1.0, 1.5],
        &[-2.0; 2],
        &[2.0; 2],
        200,
    );
    assert_eq!(
        (looked.x.clone(), looked.value),
        (base.x.clone(), base.value)
    );
    assert!(looked.local_looks > 0, "{looked:?}");
    assert_eq!(looked.evaluations + looked.local_looks, base.evaluations);
    // A look that lies (every gradient pointing uphill) cannot make the search return a value
    // that was not evaluated, nor one above the start's.
    let liar = |x: &[f64], _: &()| Some(rosenbrock(x).1.iter().map(|v| -v).collect());
    let r = minimize_box_screened(eval, none, liar, &[-1.0, 1.5], &[-2.0; 2], &[2.0; 2], 200);
    assert!(r.local_looks > 0, "{r:?}");
    assert_eq!(r.value, rosenbrock(&r.x).0);
    assert!(r.value <= r.start_value);
}
