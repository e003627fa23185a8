//! One contact of a JSON document ([`ContactIn`]) and the document-level values its missing
//! fields fall back to ([`ContactDefaults`]); their conversion into the wrench API's contacts
//! and the linear springs of LBR's stiffness model.
use crate::error::{GraspqError, Result};
use crate::wrench::{ContactKind, PlanarContact, SpatialContact};
use nalgebra::{SVector, Vector2, Vector3};
use serde::Deserialize;

/// One contact: where it is, its friction law (ZQ eqs. 1–4) and its linear springs (LBR
/// Example 1). Only `point` and `normal` are always required; a command uses the fields it
/// needs and ignores the others ([`super`] lists which).
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactIn {
    /// The contact position, `[x, y]` (planar) or `[x, y, z]` (spatial).
    pub point: Vec<f64>,
    /// The unit inward normal, as many coordinates as `point`.
    pub normal: Vec<f64>,
    /// The contact model: `"fpc"`, `"pcwf"`, `"sfcl"` or `"sfce"` (planar: `"fpc"`, `"pcwf"`).
    #[serde(default)]
    pub model: Option<String>,
    /// Friction coefficient `μ ≥ 0` (every model but `"fpc"`).
    #[serde(default)]
    pub mu: Option<f64>,
    /// Torsional friction coefficient `μ_s ≥ 0`, a length (`"sfcl"`, `"sfce"`).
    #[serde(default)]
    pub mu_s: Option<f64>,
    /// The first unit tangent, orthogonal to the normal (spatial only; default: built from the
    /// normal). Only linearised cones depend on it.
    #[serde(default)]
    pub tangent: Option<Vec<f64>>,
    /// Normal spring stiffness `k_n > 0`.
    #[serde(default)]
    pub kn: Option<f64>,
    /// Tangential spring stiffness `k_t ≥ 0` (it acts only at frictional contacts).
    #[serde(default)]
    pub kt: Option<f64>,
}

/// The values a contact's missing fields take: the document's top-level fields, then the
/// command's own defaults (`None`: required).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ContactDefaults {
    /// The model's name.
    pub model: Option<String>,
    /// `μ`.
    pub mu: Option<f64>,
    /// `μ_s`.
    pub mu_s: Option<f64>,
    /// `k_n`.
    pub kn: Option<f64>,
    /// `k_t`.
    pub kt: Option<f64>,
}

/// An error of the wrench API about contact `index` (`points[i]`, `normals[i]`,
/// `tangents[i]`) named as the document names the field: `contacts[i].normal` (`at` is the
/// contact's path).
fn in_document(e: GraspqError, index: usize, at: &str) -> GraspqError {
    let fields = [
        ("points", "point"),
        ("normals", "normal"),
        ("tangents", "tangent"),
    ];
    fields.iter().fold(e, |e, (item, field)| {
        e.named(item, index, &format!("{at}.{field}"))
    })
}

impl ContactDefaults {
    /// These values where the document gave none of its own (the document's `model`, `mu`,
    /// `mu_s`, `kn`, `kt`, in that order, each overriding `self`'s).
    pub fn overridden_by(
        self,
        model: Option<&str>,
        mu: Option<f64>,
        mu_s: Option<f64>,
        kn: Option<f64>,
        kt: Option<f64>,
    ) -> ContactDefaults {
        ContactDefaults {
            model: model.map(str::to_string).or(self.model),
            mu: mu.or(self.mu),
            mu_s: mu_s.or(self.mu_s),
            kn: kn.or(self.kn),
            kt: kt.or(self.kt),
        }
    }
}

impl ContactIn {
    /// How many coordinates `point` has (2: planar, 3: spatial).
    pub fn dim(&self) -> usize {
        self.point.len()
    }

    /// `point` and `normal` as `D`-vectors; `at` names the contact (`contacts[i]`).
    pub(super) fn position<const D: usize>(
        &self,
        at: &str,
    ) -> Result<(SVector<f64, D>, SVector<f64, D>)> {
        let read = |field: &str, v: &[f64]| {
            if v.len() != D {
                return Err(shape(&format!("{at}.{field}"), &format!("({D},)"), v.len()));
            }
            Ok(SVector::<f64, D>::from_column_slice(v))
        };
        Ok((read("point", &self.point)?, read("normal", &self.normal)?))
    }

    /// The contact's model kind (its own, else the document's, else `"pcwf"`).
    pub fn kind(&self, at: &str, d: &ContactDefaults) -> Result<ContactKind> {
        let (name, field) = match (&self.model, &d.model) {
            (Some(m), _) => (m.as_str(), format!("{at}.model")),
            (None, Some(m)) => (m.as_str(), "model".to_string()),
            (None, None) => return Ok(ContactKind::Pcwf),
        };
        name.parse().map_err(|_| {
            GraspqError::unknown_name(&field, name, &ContactKind::ALL.map(ContactKind::name))
        })
    }

    /// The coefficient `field` (`"mu"`, `"mu_s"`) a `kind` contact needs: its own, else the
    /// document's; missing is an error naming the contact, never a silent 0.
    fn coefficient(
        &self,
        at: &str,
        field: &str,
        kind: ContactKind,
        d: &ContactDefaults,
    ) -> Result<f64> {
        let (own, doc) = match field {
            "mu" => (self.mu, d.mu),
            _ => (self.mu_s, d.mu_s),
        };
        own.or(doc)
            .ok_or_else(|| missing(at, field, &format!("a {:?} contact needs it", kind.name())))
    }

    /// The spatial contact (ZQ eqs. 1–4), validated; `index` is its index within its grasp, `at`
    /// its place in the document, which names its errors (`contacts[2].normal has norm 0`).
    pub fn spatial(&self, index: usize, at: &str, d: &ContactDefaults) -> Result<SpatialContact> {
        let kind = self.kind(at, d)?;
        let (point, normal) = self.position::<3>(at)?;
        let mu = if kind.needs_mu() {
            self.coefficient(at, "mu", kind, d)?
        } else {
            0.0
        };
        let mu_s = if kind.needs_mu_s() {
            self.coefficient(at, "mu_s", kind, d)?
        } else {
            0.0
        };
        let tangent = match &self.tangent {
            Some(t) if t.len() == 3 => Some(Vector3::from_column_slice(t)),
            Some(t) => return Err(shape(&format!("{at}.tangent"), "(3,)", t.len())),
            None => None,
        };
        SpatialContact::new_indexed(index, point, normal, kind.spatial_model(mu, mu_s), tangent)
            .map_err(|e| in_document(e, index, at))
    }

    /// The planar contact (FPC or PCwF), validated (see [`ContactIn::spatial`]). A planar
    /// contact has no tangent to give (it is `J n`) and no soft-finger model.
    pub fn planar(&self, index: usize, at: &str, d: &ContactDefaults) -> Result<PlanarContact> {
        let kind = self.kind(at, d)?;
        let (point, normal): (Vector2<f64>, Vector2<f64>) = self.position::<2>(at)?;
        if let Some(t) = &self.tangent {
            return Err(GraspqError::Shape {
                item: format!("{at}.tangent"),
                expected: "none for a planar contact (its tangent is J n)".into(),
                got: format!("({},)", t.len()),
            });
        }
        let mu = if kind.needs_mu() {
            self.coefficient(at, "mu", kind, d)?
        } else {
            0.0
        };
        let model = kind.planar_model(mu).map_err(|e| match e {
            GraspqError::UnknownName { got, expected, .. } => GraspqError::UnknownName {
                item: match self.model {
                    Some(_) => format!("{at}.model"),
                    None => "model".into(),
                },
                got,
                expected,
            },
            e => e,
        })?;
        PlanarContact::new_indexed(index, point, normal, model)
            .map_err(|e| in_document(e, index, at))
    }

    /// The linear springs `(k_n, k_t)` of the contact: its own, else the document's.
    pub fn springs(&self, at: &str, d: &ContactDefaults) -> Result<(f64, f64)> {
        let kn = self
            .kn
            .or(d.kn)
            .ok_or_else(|| missing(at, "kn", "the stiffness model needs a normal spring"))?;
        let kt = self
            .kt
            .or(d.kt)
            .ok_or_else(|| missing(at, "kt", "the stiffness model needs a tangential spring"))?;
        Ok((kn, kt))
    }
}

/// The error of a value the document must give and does not: `cannot parse AT: FIELD is
/// missing: WHY`.
pub(super) fn missing(at: &str, field: &str, why: &str) -> GraspqError {
    GraspqError::Parse {
        item: at.to_string(),
        reason: format!("{field} is missing: {why}"),
    }
}

/// The error of a list of `got` numbers where `expected` (e.g. `"(3,)"`) are needed.
pub(super) fn shape(item: &str, expected: &str, got: usize) -> GraspqError {
    GraspqError::Shape {
        item: item.to_string(),
        expected: expected.to_string(),
        got: format!("({got},)"),
    }
}
