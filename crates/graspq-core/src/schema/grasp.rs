//! The document of one grasp for the wrench-space distances (`graspq eval`): its contacts, the
//! form of `G_i` and which distances to compute.
use super::contact::{ContactDefaults, ContactIn, shape};
use crate::error::{GraspqError, Result};
use crate::wrench::{Cone, Criterion, PlanarGrasp, SpatialGrasp, TorqueFrame};
use serde::Deserialize;

/// One grasp and the distances wanted of it (schema in [`super`]).
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspDoc {
    /// The contacts, all planar or all spatial (the first decides).
    pub contacts: Vec<ContactIn>,
    /// Every contact's model unless it gives its own.
    #[serde(default)]
    pub model: Option<String>,
    /// Every contact's `μ` unless it gives its own.
    #[serde(default)]
    pub mu: Option<f64>,
    /// Every contact's `μ_s` unless it gives its own.
    #[serde(default)]
    pub mu_s: Option<f64>,
    /// Not used by the distances (springs), accepted as in every document.
    #[serde(default)]
    pub kn: Option<f64>,
    /// Not used by the distances (springs), accepted as in every document.
    #[serde(default)]
    pub kt: Option<f64>,
    /// Classic form (ZQ eqs. 5–7): the torque origin, as many coordinates as the points.
    #[serde(default)]
    pub torque_origin: Option<Vec<f64>>,
    /// Classic form: the length scale `L` dividing the torques.
    #[serde(default)]
    pub length_scale: Option<f64>,
    /// `"w1"` and/or `"wm"` (default both).
    #[serde(default)]
    pub criteria: Option<Vec<String>>,
    /// Also compute with linearised cones of this many edges (eq. 48).
    #[serde(default)]
    pub cone_edges: Option<usize>,
}

/// A planar or a spatial grasp, as the document's points decide.
#[derive(Debug, Clone)]
pub enum AnyGrasp {
    /// Points with 3 coordinates: a 6-D wrench space.
    Spatial(SpatialGrasp),
    /// Points with 2 coordinates: a 3-D wrench space.
    Planar(PlanarGrasp),
}

impl GraspDoc {
    /// The defaults of this document's contacts: its top-level fields, then `"pcwf"`; `μ` and
    /// `μ_s` are required.
    pub fn defaults(&self) -> ContactDefaults {
        ContactDefaults {
            model: Some("pcwf".into()),
            ..Default::default()
        }
        .overridden_by(self.model.as_deref(), self.mu, self.mu_s, self.kn, self.kt)
    }

    /// Whether the classic form of `G_i` was asked for (`torque_origin` or `length_scale`).
    pub fn is_classic(&self) -> bool {
        self.torque_origin.is_some() || self.length_scale.is_some()
    }

    /// The grasp, validated: contacts (errors name `contacts[i]` and its fields,
    /// `contacts[i].normal`), the torque origin's length, the number of contacts the form of
    /// `G_i` needs ([`crate::wrench::check_contact_count`]), the grasp as a whole.
    pub fn grasp(&self) -> Result<AnyGrasp> {
        // No contacts, then each contact, then whether their number suits the form of G_i.
        let invariant = !self.is_classic();
        let Some(first) = self.contacts.first() else {
            return Err(crate::wrench::check_contact_count(0, invariant).unwrap_err());
        };
        let dim = first.dim();
        if dim != 2 && dim != 3 {
            return Err(shape("contacts[0].point", "(2,) or (3,)", dim));
        }
        if let Some(o) = &self.torque_origin
            && o.len() != dim
        {
            return Err(shape(
                "torque_origin",
                &format!("({dim},) like contacts[0].point"),
                o.len(),
            ));
        }
        let d = self.defaults();
        let (origin, length) = (self.torque_origin.as_deref(), self.length_scale);
        let at = |i: usize| format!("contacts[{i}]");
        Ok(if dim == 3 {
            let contacts = (self.contacts.iter().enumerate())
                .map(|(i, c)| c.spatial(i, &at(i), &d))
                .collect::<Result<Vec<_>>>()?;
            crate::wrench::check_contact_count(contacts.len(), invariant)?;
            AnyGrasp::Spatial(SpatialGrasp::new(
                contacts,
                TorqueFrame::from_options(origin, length),
            )?)
        } else {
            let contacts = (self.contacts.iter().enumerate())
                .map(|(i, c)| c.planar(i, &at(i), &d))
                .collect::<Result<Vec<_>>>()?;
            crate::wrench::check_contact_count(contacts.len(), invariant)?;
            AnyGrasp::Planar(PlanarGrasp::new(
                contacts,
                TorqueFrame::from_options(origin, length),
            )?)
        })
    }

    /// The criteria asked for (default `W_c^1` and `W_c^M`); an unknown name is an error
    /// naming `criteria[k]`.
    pub fn criteria(&self) -> Result<Vec<Criterion>> {
        let Some(names) = &self.criteria else {
            return Ok(vec![Criterion::W1, Criterion::WM]);
        };
        (names.iter().enumerate())
            .map(|(k, s)| {
                s.parse::<Criterion>().map_err(|_| {
                    GraspqError::unknown_name(&format!("criteria[{k}]"), s, &["w1", "wm"])
                })
            })
            .collect()
    }

    /// The cones: exact, and linearised with `cone_edges` edges if given (checked as by
    /// [`Cone::linearised`]).
    pub fn cones(&self) -> Result<Vec<Cone>> {
        let mut cones = vec![Cone::Exact];
        if let Some(n) = self.cone_edges {
            cones.push(Cone::linearised(n)?);
        }
        Ok(cones)
    }
}
