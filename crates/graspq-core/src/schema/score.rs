//! The document of grasps to score on an object (`graspq mesh score`): one grasp (`contacts`)
//! or many (`grasps`), every measure of [`crate::grasp_search::score()`].
use super::contact::{ContactDefaults, ContactIn};
use crate::error::{GraspqError, Result};
use crate::wrench::SpatialContact;
use serde::Deserialize;

/// Grasps to score on one object (schema in [`super`]).
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScoreDoc {
    /// One grasp (exactly one of `contacts` and `grasps`).
    #[serde(default)]
    pub contacts: Option<Vec<ContactIn>>,
    /// Many grasps of the same object.
    #[serde(default)]
    pub grasps: Option<Vec<Vec<ContactIn>>>,
    /// Every contact's model unless it gives its own (default `"pcwf"`).
    #[serde(default)]
    pub model: Option<String>,
    /// Every contact's `μ` unless it gives its own (default 0.5).
    #[serde(default)]
    pub mu: Option<f64>,
    /// Every contact's `μ_s` unless it gives its own (default 0).
    #[serde(default)]
    pub mu_s: Option<f64>,
    /// The normal spring stiffness of every contact (default 1).
    #[serde(default)]
    pub kn: Option<f64>,
    /// The tangential spring stiffness of every frictional contact (default 1).
    #[serde(default)]
    pub kt: Option<f64>,
}

impl ScoreDoc {
    /// The defaults of this document's contacts: its top-level fields, then `"pcwf"`,
    /// `μ = 0.5`, `μ_s = 0`, `k_n = k_t = 1` (those of Python's `graspq.score`).
    pub fn defaults(&self) -> ContactDefaults {
        ContactDefaults {
            model: Some("pcwf".into()),
            mu: Some(0.5),
            mu_s: Some(0.0),
            kn: Some(1.0),
            kt: Some(1.0),
        }
        .overridden_by(self.model.as_deref(), self.mu, self.mu_s, self.kn, self.kt)
    }

    /// Whether the document gives one grasp (`contacts`) rather than many (`grasps`).
    pub fn is_single(&self) -> bool {
        self.contacts.is_some()
    }

    /// The contacts of every grasp, validated. Errors name the contact as the document does:
    /// `contacts[i]` (`contacts[i].normal`) for one grasp, `grasps[g][i]` (`grasps[g][i].normal`)
    /// for many; other errors of grasp `g` are [`GraspqError::InGrasp`].
    pub fn grasps(&self) -> Result<Vec<Vec<SpatialContact>>> {
        let d = self.defaults();
        let build = |contacts: &[ContactIn], at: &dyn Fn(usize) -> String| {
            (contacts.iter().enumerate())
                .map(|(i, c)| c.spatial(i, &at(i), &d))
                .collect::<Result<Vec<_>>>()
        };
        match (&self.contacts, &self.grasps) {
            (Some(c), None) => Ok(vec![build(c, &|i| format!("contacts[{i}]"))?]),
            (None, Some(g)) => (g.iter().enumerate())
                .map(|(k, c)| {
                    build(c, &|i| format!("grasps[{k}][{i}]")).map_err(|e| match e {
                        // already named by its place in the document
                        e @ (GraspqError::Parse { .. }
                        | GraspqError::Named { .. }
                        | GraspqError::Shape { .. }
                        | GraspqError::UnknownName { .. }) => e,
                        e => e.in_grasp(k),
                    })
                })
                .collect(),
            _ => Err(GraspqError::Parse {
                item: "document".into(),
                reason: "give exactly one of \"contacts\" and \"grasps\"".into(),
            }),
        }
    }

    /// The springs `(k_n, k_t)` of every contact: one pair for the document (the score's
    /// stiffness model takes one), so a contact's own `kn` or `kt` must equal the document's.
    pub fn springs(&self) -> Result<(f64, f64)> {
        let d = self.defaults();
        let pair = (d.kn.unwrap_or(1.0), d.kt.unwrap_or(1.0));
        let one = self.contacts.iter().flatten().enumerate();
        let labelled: Vec<(String, &ContactIn)> = match &self.grasps {
            Some(g) => (g.iter().enumerate())
                .flat_map(|(k, c)| {
                    (c.iter().enumerate()).map(move |(i, c)| (format!("grasps[{k}][{i}]"), c))
                })
                .collect(),
            None => one.map(|(i, c)| (format!("contacts[{i}]"), c)).collect(),
        };
        for (at, c) in labelled {
            if c.springs(&at, &d)? != pair {
                return Err(GraspqError::Parse {
                    item: at,
                    reason: "kn and kt are one pair for the whole document; give them at the \
                             top level"
                        .into(),
                });
            }
        }
        Ok(pair)
    }
}
