//! ZQ Example 2 (section 5, Fig. 5): the hammer as analytic surfaces, with its five contacts and
//! their parameter bounds — the search problem the paper solves with fmincon.
//!
//! `S1`, `S2`: spheres of radius 100 mm centred at z = ∓68; `S3`: ellipsoid with semi-axes
//! (20, 20, 50); `S4`: the handle `x = 8 cos β, y = α, z = 10 sin β`, α ∈ [40, 120]. C1–C3 are
//! frictionless at (23π/50, 0), (−23π/50, π), (0, 3π/2); C4, C5 are soft fingers (linear model,
//! `μ = 0.2`, `μ_s = 0.4` mm — the paper does not say which torsion model; the linear one is used)
//! with (α4, β4) ∈ [40, 120] × [0, π] and (α5, β5) ∈ [40, 120] × [π, 2π].
//!
//! The paper's best values: `d(0, W_c^1) = −3.0704`, `d(0, W_c^M) = −8.6342`.
use crate::grasp_search::ParamContact;
use crate::mesh::{Cylinder, Ellipsoid, Primitive, Sphere};
use crate::wrench::ContactModel;
use nalgebra::{Point3, Vector2, Vector3};
use std::f64::consts::PI;

/// The paper's best `d(0, W_c^1)` for the hammer (ZQ section 5).
pub const ZQ_HAMMER_PAPER_W1: f64 = -3.0704;
/// The paper's best `d(0, W_c^M)` for the hammer (ZQ section 5).
pub const ZQ_HAMMER_PAPER_WM: f64 = -8.6342;

/// The hammer's five contacts with their surfaces, contact models and parameter bounds (C1–C3
/// have degenerate bounds: they are fixed).
pub fn zq_hammer() -> Vec<ParamContact> {
    let s1 = Sphere::new(Point3::new(0.0, 0.0, -68.0), 100.0).expect("constant, valid sphere");
    let s2 = Sphere::new(Point3::new(0.0, 0.0, 68.0), 100.0).expect("constant, valid sphere");
    let s3 = Ellipsoid::new(Point3::origin(), Vector3::new(20.0, 20.0, 50.0))
        .expect("constant, valid ellipsoid");
    let s4 = Cylinder::new(Point3::origin(), Vector2::new(8.0, 10.0), (40.0, 120.0))
        .expect("constant, valid cylinder");
    let soft = ContactModel::Sfcl { mu: 0.2, mu_s: 0.4 };
    let fixed = |a: f64, b: f64| vec![(a, a), (b, b)];
    vec![
        ParamContact {
            surface: Primitive::Sphere(s1),
            model: ContactModel::Fpc,
            bounds: fixed(23.0 * PI / 50.0, 0.0),
        },
        ParamContact {
            surface: Primitive::Sphere(s2),
            model: ContactModel::Fpc,
            bounds: fixed(-23.0 * PI / 50.0, PI),
        },
        ParamContact {
            surface: Primitive::Ellipsoid(s3),
            model: ContactModel::Fpc,
            bounds: fixed(0.0, 1.5 * PI),
        },
        ParamContact {
            surface: Primitive::Cylinder(s4.clone()),
            model: soft,
            bounds: vec![(40.0, 120.0), (0.0, PI)],
        },
        ParamContact {
            surface: Primitive::Cylinder(s4),
            model: soft,
            bounds: vec![(40.0, 120.0), (PI, 2.0 * PI)],
        },
    ]
}
