//! What a grasp picture shows: bodies (triangle meshes) and contacts (point, unit inward normal,
//! contact model), with the size of the scene and the friction cones' geometry shared by the SVG
//! views and the PLY export.
use crate::mesh::{ContactFrame, Mesh};
use crate::wrench::ContactModel;
use crate::{GraspqError, Result};
use nalgebra::{Point3, Vector3};

/// Half-angle `tan` of the thin "needle" drawn for a frictionless contact's normal (its cone
/// has no width).
pub const NEEDLE_TAN: f64 = 0.04;

/// A body of the scene: a triangle mesh and its name (for legends and PLY comments).
#[derive(Debug, Clone, Copy)]
pub struct Body<'a> {
    /// The body's surface.
    pub mesh: &'a Mesh,
    /// Its name, e.g. `"object"` or `"S3 (ellipsoid)"`.
    pub label: &'a str,
}

/// A contact to draw: position `r`, unit inward normal `n` (ZQ section 2.1) and its model,
/// whose `μ` sets the friction cone's half-angle `atan μ` (ZQ eq. 2).
#[derive(Debug, Clone, PartialEq)]
pub struct DrawContact {
    /// Contact position.
    pub point: Point3<f64>,
    /// Unit inward normal.
    pub normal: Vector3<f64>,
    /// Contact model (FPC draws no cone, only the normal).
    pub model: ContactModel,
    /// Label drawn beside the contact, e.g. `"C1"`.
    pub label: String,
    /// More words for the legend (e.g. `"on S4"`), empty for none.
    pub note: String,
}

impl DrawContact {
    /// A contact labelled `C{index+1}`; the normal is normalised. Errors name `contacts[index]`:
    /// a non-finite coordinate, a zero normal, a negative or non-finite `μ`.
    pub fn new(
        index: usize,
        point: Point3<f64>,
        normal: Vector3<f64>,
        model: ContactModel,
    ) -> Result<DrawContact> {
        for (k, v) in point.iter().chain(normal.iter()).enumerate() {
            if !v.is_finite() {
                return Err(GraspqError::NonFinite {
                    item: format!(
                        "contacts[{index}].{}",
                        if k < 3 { "point" } else { "normal" }
                    ),
                    index: k % 3,
                    value: *v,
                });
            }
        }
        let norm = normal.norm();
        if norm <= 1e-300 {
            return Err(GraspqError::NotUnit {
                item: format!("contacts[{index}].normal"),
                index: 0,
                value: norm,
                tolerance: 1.0,
            });
        }
        model.validate(index)?;
        Ok(DrawContact {
            point,
            normal: normal / norm,
            model,
            label: format!("C{}", index + 1),
            note: String::new(),
        })
    }

    /// Contacts from frames (e.g. a search result's `frames`) and one model each.
    pub fn from_frames(
        frames: &[ContactFrame],
        models: &[ContactModel],
    ) -> Result<Vec<DrawContact>> {
        if frames.len() != models.len() {
            return Err(GraspqError::Shape {
                item: "models".into(),
                expected: format!("({},) like frames", frames.len()),
                got: format!("({},)", models.len()),
            });
        }
        frames
            .iter()
            .zip(models)
            .enumerate()
            .map(|(i, (f, m))| DrawContact::new(i, f.r, f.n, *m))
            .collect()
    }

    /// `tan` of the drawn cone's half-angle: `μ`, or [`NEEDLE_TAN`] for a frictionless contact.
    pub fn cone_tan(&self) -> f64 {
        let mu = self.model.mu();
        if mu > 0.0 { mu } else { NEEDLE_TAN }
    }

    /// The model's short description, e.g. `"PCwF μ=0.5"`.
    pub fn model_caption(&self) -> String {
        let g = |x: f64| format!("{}", (x * 1e4).round() / 1e4);
        match self.model {
            ContactModel::Fpc => "FPC".into(),
            ContactModel::Pcwf { mu } => format!("PCwF μ={}", g(mu)),
            ContactModel::Sfcl { mu, mu_s } => format!("SFCl μ={} μs={}", g(mu), g(mu_s)),
            ContactModel::Sfce { mu, mu_s } => format!("SFCe μ={} μs'={}", g(mu), g(mu_s)),
        }
    }

    /// The drawn cone: apex at the contact, axis the *outward* normal `−n`, height `length`,
    /// half-angle `atan(cone_tan)` — the directions from which a finger may push (a force `f`
    /// on the object lies in the friction cone about `n` iff `−f` points into this one). Returns
    /// `(base centre, base radius, two unit vectors spanning the base plane)`.
    pub fn cone(&self, length: f64) -> (Point3<f64>, f64, Vector3<f64>, Vector3<f64>) {
        let (e1, e2) = crate::mesh::tangent_basis(&self.normal);
        let radius = (length * self.cone_tan()).min(2.0 * length);
        (self.point - self.normal * length, radius, e1, e2)
    }
}

/// The axis-aligned bounds of the bodies and contacts, and the diagonal (at least a tiny
/// positive number).
pub fn scene_bounds(
    bodies: &[Body<'_>],
    contacts: &[DrawContact],
) -> (Point3<f64>, Point3<f64>, f64) {
    let mut lo = Point3::from(Vector3::repeat(f64::INFINITY));
    let mut hi = Point3::from(Vector3::repeat(f64::NEG_INFINITY));
    for b in bodies {
        let (l, h) = b.mesh.bounds();
        lo = lo.inf(&l);
        hi = hi.sup(&h);
    }
    for c in contacts {
        lo = lo.inf(&c.point);
        hi = hi.sup(&c.point);
    }
    let diag = (hi - lo).norm();
    let diag = if diag.is_finite() && diag > 0.0 {
        diag
    } else if lo.coords.amax() > 0.0 {
        lo.coords.amax() // a single contact: its distance from the origin sets the scale
    } else {
        1.0
    };
    (lo, hi, diag)
}

/// Checks that there is something to draw.
pub(crate) fn check_scene(bodies: &[Body<'_>], contacts: &[DrawContact]) -> Result<()> {
    if bodies.is_empty() && contacts.is_empty() {
        return Err(GraspqError::Empty {
            item: "bodies and contacts".into(),
            min: 1,
        });
    }
    Ok(())
}

/// Checks a caller-given length (cone length, marker size): finite and positive.
pub(crate) fn check_length(item: &str, v: Option<f64>) -> Result<()> {
    match v {
        Some(x) if !x.is_finite() => Err(GraspqError::NonFinite {
            item: item.into(),
            index: 0,
            value: x,
        }),
        Some(x) if x <= 0.0 => Err(GraspqError::OutOfRange {
            item: item.into(),
            index: 0,
            requirement: "> 0".into(),
            value: x,
        }),
        _ => Ok(()),
    }
}
