//! The names users type for the wrench API's choices, parsed and printed here once: the
//! Python bindings, the CLI and the JSON schema ([`crate::schema`]) all go through these
//! `FromStr`/`Display` pairs, so a name means the same everywhere and an unknown one is the same
//! [`GraspqError::UnknownName`], quoting the string given.
//!
//! * [`ContactKind`] — `"fpc"`, `"pcwf"`, `"sfcl"`, `"sfce"`: a contact model of ZQ eqs. 1–4
//!   without its coefficients.
//! * [`Criterion`] — `"w1"`, `"wm"`: `W_c^1` or `W_c^M` (ZQ eqs. 25–26); its `FromStr` lives with
//!   the type, its `Display` here.
//! * [`Cone`] — printed `"exact"` or `"linearised-N"` (eq. 48).
//!
//! Parsing ignores ASCII case (`"PCwF"` is `pcwf`); printing gives the lowercase name.
use crate::error::{GraspqError, Result};
use crate::wrench_set::aggregate::Criterion;
use crate::wrench_set::contact::{ContactModel, PlanarModel};
use crate::wrench_set::support::Cone;
use std::fmt;

/// The kind of a contact model (ZQ eqs. 1–4) without its coefficients: what a user names with
/// `"fpc"`, `"pcwf"`, `"sfcl"` or `"sfce"`, completed into a [`ContactModel`] by
/// [`ContactKind::spatial_model`] or [`ContactKind::planar_model`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ContactKind {
    /// Frictionless point contact (eq. 1).
    Fpc,
    /// Point contact with Coulomb friction (eq. 2).
    #[default]
    Pcwf,
    /// Soft finger, linear torsion model (eq. 3; spatial only).
    Sfcl,
    /// Soft finger, elliptic torsion model (eq. 4; spatial only).
    Sfce,
}

impl ContactKind {
    /// Every kind, in the order of ZQ eqs. 1–4.
    pub const ALL: [ContactKind; 4] = [
        ContactKind::Fpc,
        ContactKind::Pcwf,
        ContactKind::Sfcl,
        ContactKind::Sfce,
    ];

    /// The name of the kind: `"fpc"`, `"pcwf"`, `"sfcl"` or `"sfce"`.
    pub fn name(self) -> &'static str {
        match self {
            ContactKind::Fpc => "fpc",
            ContactKind::Pcwf => "pcwf",
            ContactKind::Sfcl => "sfcl",
            ContactKind::Sfce => "sfce",
        }
    }

    /// Whether the model needs a friction coefficient `μ` (every kind but FPC).
    pub fn needs_mu(self) -> bool {
        self != ContactKind::Fpc
    }

    /// Whether the model needs a torsional coefficient `μ_s` (the soft fingers, eqs. 3–4).
    pub fn needs_mu_s(self) -> bool {
        matches!(self, ContactKind::Sfcl | ContactKind::Sfce)
    }

    /// The spatial contact model of this kind with friction `mu` and torsion limit `mu_s`
    /// (`mu` is ignored for FPC, `mu_s` for FPC and PCwF). Not validated here: the contact
    /// checks its model when it is built ([`ContactModel::validate`]).
    pub fn spatial_model(self, mu: f64, mu_s: f64) -> ContactModel {
        match self {
            ContactKind::Fpc => ContactModel::Fpc,
            ContactKind::Pcwf => ContactModel::Pcwf { mu },
            ContactKind::Sfcl => ContactModel::Sfcl { mu, mu_s },
            ContactKind::Sfce => ContactModel::Sfce { mu, mu_s },
        }
    }

    /// The planar contact model of this kind with friction `mu`. A planar wrench space has no
    /// spin moment, so the soft fingers are an [`GraspqError::UnknownName`] naming `contact`.
    pub fn planar_model(self, mu: f64) -> Result<PlanarModel> {
        match self {
            ContactKind::Fpc => Ok(PlanarModel::Fpc),
            ContactKind::Pcwf => Ok(PlanarModel::Pcwf { mu }),
            ContactKind::Sfcl | ContactKind::Sfce => Err(GraspqError::UnknownName {
                item: "contact".into(),
                got: self.name().into(),
                expected: "\"fpc\", \"pcwf\" (planar grasps have no soft fingers)".into(),
            }),
        }
    }
}

impl ContactModel {
    /// The kind of this model.
    pub fn kind(&self) -> ContactKind {
        match self {
            ContactModel::Fpc => ContactKind::Fpc,
            ContactModel::Pcwf { .. } => ContactKind::Pcwf,
            ContactModel::Sfcl { .. } => ContactKind::Sfcl,
            ContactModel::Sfce { .. } => ContactKind::Sfce,
        }
    }
}

impl PlanarModel {
    /// The kind of this model (FPC or PCwF).
    pub fn kind(&self) -> ContactKind {
        match self {
            PlanarModel::Fpc => ContactKind::Fpc,
            PlanarModel::Pcwf { .. } => ContactKind::Pcwf,
        }
    }
}

impl std::str::FromStr for ContactKind {
    type Err = GraspqError;

    /// `"fpc"`, `"pcwf"`, `"sfcl"` or `"sfce"`, in any ASCII case; anything else is an
    /// [`GraspqError::UnknownName`] of item `contact` quoting `s`.
    fn from_str(s: &str) -> Result<Self> {
        ContactKind::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| {
                GraspqError::unknown_name("contact", s, &ContactKind::ALL.map(ContactKind::name))
            })
    }
}

impl fmt::Display for ContactKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Criterion {
    /// The name of the criterion: `"w1"` or `"wm"`.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::W1 => "w1",
            Criterion::WM => "wm",
        }
    }
}

impl fmt::Display for Criterion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for Cone {
    /// `exact`, or `linearised-N` for N-sided pyramids (ZQ eq. 48).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Cone::Exact => f.write_str("exact"),
            Cone::Linearised { edges } => write!(f, "linearised-{edges}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_round_trips_in_any_case() {
        for k in ContactKind::ALL {
            assert_eq!(k.to_string().parse::<ContactKind>(), Ok(k));
            assert_eq!(k.name().to_uppercase().parse::<ContactKind>(), Ok(k));
            assert_eq!(k.spatial_model(0.5, 0.1).kind(), k);
        }
        for c in [Criterion::W1, Criterion::WM] {
            assert_eq!(c.to_string().parse::<Criterion>(), Ok(c));
        }
        assert_eq!(Cone::Linearised { edges: 8 }.to_string(), "linearised-8");
        assert_eq!(Cone::Exact.to_string(), "exact");
    }

    #[test]
    fn unknown_names_quote_the_string_and_list_the_names() {
        let e = "soft".parse::<ContactKind>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "contact \"soft\" is not known; expected one of \"fpc\", \"pcwf\", \"sfcl\", \"sfce\""
        );
        let e = ContactKind::Sfce.planar_model(0.5).unwrap_err();
        assert_eq!(e.kind(), "UnknownName");
        assert!(e.to_string().contains("planar grasps have no soft fingers"));
        assert_eq!(
            ContactKind::Pcwf.planar_model(0.3),
            Ok(PlanarModel::Pcwf { mu: 0.3 })
        );
    }
}
