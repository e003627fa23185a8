//! The document of a grasp for the stiffness quality (`graspq stiffness`, LBR Definition 2): a
//! stiffness matrix given directly, or linear-spring contacts (LBR Example 1's model), and the
//! object's vertices.
use super::contact::{ContactDefaults, ContactIn, shape};
use crate::error::{GraspqError, Result};
use crate::stiffness::{
    PlanarStiffness, SpatialStiffness, planar_spring_stiffness, spatial_spring_stiffness,
};
use nalgebra::{Point, Point2, Point3, SVector};
use serde::Deserialize;

/// A grasp for the stiffness quality (schema in [`super`]).
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StiffnessDoc {
    /// Free text, printed with the result.
    #[serde(default)]
    pub name: Option<String>,
    /// A 3×3 (planar) or 6×6 (spatial) stiffness matrix, row by row (exactly one of
    /// `stiffness` and `contacts`).
    #[serde(default)]
    pub stiffness: Option<Vec<Vec<f64>>>,
    /// Linear-spring contacts: `K = Σ k_n φφᵀ + k_t ψψᵀ` (LBR Example 1).
    #[serde(default)]
    pub contacts: Option<Vec<ContactIn>>,
    /// The object's (hull) vertices, in the frame of `K`: `ρ_max` is taken over them (eqs. 8–9).
    pub vertices: Vec<Vec<f64>>,
    /// Not used by the stiffness model (a friction law), accepted as in every document.
    #[serde(default)]
    pub model: Option<String>,
    /// Not used by the stiffness model, accepted as in every document.
    #[serde(default)]
    pub mu: Option<f64>,
    /// Not used by the stiffness model, accepted as in every document.
    #[serde(default)]
    pub mu_s: Option<f64>,
    /// Every contact's `k_n` unless it gives its own (required).
    #[serde(default)]
    pub kn: Option<f64>,
    /// Every contact's `k_t` unless it gives its own (default 0: no tangential spring).
    #[serde(default)]
    pub kt: Option<f64>,
}

/// A validated stiffness matrix and the object's vertices in its frame.
#[derive(Debug, Clone, PartialEq)]
pub enum StiffnessProblem {
    /// A planar grasp: `K` is 3×3 in `(v_x, v_y, ω)`.
    Planar {
        /// The stiffness matrix.
        k: PlanarStiffness,
        /// The object's vertices.
        vertices: Vec<Point2<f64>>,
    },
    /// A spatial grasp: `K` is 6×6 in `(v, ω)`.
    Spatial {
        /// The stiffness matrix.
        k: Box<SpatialStiffness>,
        /// The object's vertices.
        vertices: Vec<Point3<f64>>,
    },
}

/// `rows` as `D`-points; `item[i]` of the wrong length is an error.
fn points<const D: usize>(item: &str, rows: &[Vec<f64>]) -> Result<Vec<Point<f64, D>>> {
    (rows.iter().enumerate())
        .map(|(i, r)| {
            if r.len() != D {
                return Err(shape(&format!("{item}[{i}]"), &format!("({D},)"), r.len()));
            }
            Ok(Point::from(SVector::<f64, D>::from_column_slice(r)))
        })
        .collect()
}

/// The `N×N` matrix `rows`, row-major.
fn matrix_rows<const N: usize>(rows: &[Vec<f64>]) -> Result<Vec<f64>> {
    let cols = rows.iter().map(Vec::len).find(|&c| c != N).unwrap_or(N);
    if rows.len() != N || cols != N {
        return Err(GraspqError::Shape {
            item: "stiffness".into(),
            expected: format!("{N}×{N}"),
            got: format!("{}×{cols}", rows.len()),
        });
    }
    Ok(rows.iter().flatten().copied().collect())
}

impl StiffnessDoc {
    /// The defaults of this document's contacts: its top-level fields, then `k_t = 0`; `k_n`
    /// is required.
    pub fn defaults(&self) -> ContactDefaults {
        ContactDefaults {
            kt: Some(0.0),
            ..Default::default()
        }
        .overridden_by(self.model.as_deref(), self.mu, self.mu_s, self.kn, self.kt)
    }

    /// 2 (planar) or 3 (spatial), as the matrix's size or the first contact's point says.
    fn dim(&self) -> Result<usize> {
        match (&self.stiffness, &self.contacts) {
            (Some(_), Some(_)) => Err(GraspqError::Parse {
                item: "document".into(),
                reason: "give either \"stiffness\" or \"contacts\", not both".into(),
            }),
            (None, None) => Err(GraspqError::Parse {
                item: "document".into(),
                reason: "missing \"stiffness\" (a 3×3 or 6×6 matrix) or \"contacts\"".into(),
            }),
            (Some(k), None) => match k.len() {
                3 => Ok(2),
                6 => Ok(3),
                n => Err(GraspqError::Shape {
                    item: "stiffness".into(),
                    expected: "3×3 (planar) or 6×6 (spatial)".into(),
                    got: format!("{n}×{}", k.first().map_or(0, Vec::len)),
                }),
            },
            (None, Some(c)) => match c.first().map(ContactIn::dim) {
                None => Err(GraspqError::Empty {
                    item: "contacts".into(),
                    min: 1,
                }),
                Some(d @ (2 | 3)) => Ok(d),
                Some(d) => Err(shape("contacts[0].point", "(2,) or (3,)", d)),
            },
        }
    }

    /// Every contact's `(k_n, k_t)`, as two lists.
    fn springs(&self, contacts: &[ContactIn]) -> Result<(Vec<f64>, Vec<f64>)> {
        let d = self.defaults();
        let pairs = (contacts.iter().enumerate())
            .map(|(i, c)| c.springs(&format!("contacts[{i}]"), &d))
            .collect::<Result<Vec<_>>>()?;
        Ok(pairs.into_iter().unzip())
    }

    /// The stiffness matrix (given, or built from the contacts' springs) validated as
    /// symmetric positive definite, and the vertices.
    pub fn problem(&self) -> Result<StiffnessProblem> {
        let dim = self.dim()?;
        let at = |i: usize| format!("contacts[{i}]");
        if dim == 2 {
            let k = match (&self.stiffness, &self.contacts) {
                (Some(k), _) => PlanarStiffness::from_row_slice(&matrix_rows::<3>(k)?)?,
                (_, contacts) => {
                    let contacts = contacts.as_deref().unwrap_or_default();
                    let (p, n): (Vec<_>, Vec<_>) = (contacts.iter().enumerate())
                        .map(|(i, c)| c.position::<2>(&at(i)))
                        .collect::<Result<Vec<_>>>()?
                        .into_iter()
                        .map(|(p, n)| (Point2::from(p), n))
                        .unzip();
                    let (kn, kt) = self.springs(contacts)?;
                    PlanarStiffness::new(planar_spring_stiffness(&p, &n, &kn, &kt)?)?
                }
            };
            let vertices = points::<2>("vertices", &self.vertices)?;
            Ok(StiffnessProblem::Planar { k, vertices })
        } else {
            let k = match (&self.stiffness, &self.contacts) {
                (Some(k), _) => SpatialStiffness::from_row_slice(&matrix_rows::<6>(k)?)?,
                (_, contacts) => {
                    let contacts = contacts.as_deref().unwrap_or_default();
                    let (p, n): (Vec<_>, Vec<_>) = (contacts.iter().enumerate())
                        .map(|(i, c)| c.position::<3>(&at(i)))
                        .collect::<Result<Vec<_>>>()?
                        .into_iter()
                        .map(|(p, n)| (Point3::from(p), n))
                        .unzip();
                    let (kn, kt) = self.springs(contacts)?;
                    SpatialStiffness::new(spatial_spring_stiffness(&p, &n, &kn, &kt)?)?
                }
            };
            let vertices = points::<3>("vertices", &self.vertices)?;
            Ok(StiffnessProblem::Spatial {
                k: Box::new(k),
                vertices,
            })
        }
    }
}
