//! The quality a grasp search optimises, evaluated (with its gradient in the contact frames)
//! for one set of contact frames.
use super::object::ObjectGeometry;
use super::score::stiffness_q;
use super::sensitivity::{FrameSensitivity, objective_sensitivity};
use crate::Result;
use crate::mesh::ContactFrame;
use crate::wrench::{
    ContactModel, Criterion, DistanceOptions, SpatialContact, SpatialGrasp, TorqueFrame,
    distance_exceeds, local_worst_direction,
};
use nalgebra::{Vector3, Vector6};

/// What to optimise.
#[derive(Debug, Clone, PartialEq)]
pub enum SearchCriterion {
    /// Minimise `d(0, W_c^1)` or `d(0, W_c^M)` (ZQ Example 2) in the given torque frame.
    Distance {
        /// `W_c^1` or `W_c^M`.
        criterion: Criterion,
        /// Invariant (ZQ eqs. 28–32) or classic/GraspIt! (eqs. 5–7) frame.
        frame: TorqueFrame<Vector3<f64>>,
    },
    /// Maximise LBR's `Q` for linear springs `(k_n, k_t)` on this object (the search minimises
    /// `−Q`; its gradient is by central differences).
    Stiffness {
        /// Normal spring stiffness.
        kn: f64,
        /// Tangential spring stiffness (0 at frictionless contacts).
        kt: f64,
        /// Centre of mass and hull vertices for `ρ_max`.
        object: ObjectGeometry,
    },
}

impl SearchCriterion {
    /// `d(0, W_c^1)` in the invariant frame, the paper's choice.
    pub fn w1() -> Self {
        SearchCriterion::Distance {
            criterion: Criterion::W1,
            frame: TorqueFrame::Invariant,
        }
    }
    /// `d(0, W_c^M)` in the invariant frame.
    pub fn wm() -> Self {
        SearchCriterion::Distance {
            criterion: Criterion::WM,
            frame: TorqueFrame::Invariant,
        }
    }
}

/// Builds the wrench API's contacts from frames.
pub fn contacts_of(
    frames: &[ContactFrame],
    models: &[ContactModel],
) -> Result<Vec<SpatialContact>> {
    frames
        .iter()
        .zip(models)
        .enumerate()
        .map(|(i, (f, m))| SpatialContact::new_indexed(i, f.r.coords, f.n, *m, Some(f.o)))
        .collect()
}

/// The quality at one grasp, as a search sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The value to *minimise*: `d`, or `−Q`.
    pub value: f64,
    /// For distances, the sensitivities to each contact frame.
    pub sensitivities: Option<Vec<FrameSensitivity>>,
    /// For distances, the worst direction `u*`.
    pub worst_direction: Option<Vector6<f64>>,
}

/// The value to minimise at `frames` (see [`Evaluation`]). `Err` for geometry the measures
/// reject (e.g. coincident contacts).
pub fn evaluate(
    frames: &[ContactFrame],
    models: &[ContactModel],
    criterion: &SearchCriterion,
    opts: &DistanceOptions,
) -> Result<Evaluation> {
    let contacts = contacts_of(frames, models)?;
    match criterion {
        SearchCriterion::Distance { criterion, frame } => {
            let grasp = SpatialGrasp::new(contacts, *frame)?;
            let d = grasp.distance_with(*criterion, opts);
            let (_, sens) = objective_sensitivity(frames, models, frame, *criterion, &d.u)?;
            Ok(Evaluation {
                value: d.d,
                sensitivities: Some(sens),
                worst_direction: Some(d.u),
            })
        }
        SearchCriterion::Stiffness { kn, kt, object } => {
            let q = stiffness_q(object, &contacts, *kn, *kt)?.map_or(0.0, |s| s.q);
            Ok(Evaluation {
                value: -q,
                sensitivities: None,
                worst_direction: None,
            })
        }
    }
}

/// Whether the distance to minimise exceeds `threshold` at `frames`, shown by a value it
/// attains near `u`, the worst direction of a grasp nearby ([`distance_exceeds`]): the screen
/// of [`super::optimizer::minimize_box_screened`]. `false` when it cannot tell, for geometry
/// the measures reject, and for `Q`.
pub fn exceeds(
    frames: &[ContactFrame],
    models: &[ContactModel],
    criterion: &SearchCriterion,
    opts: &DistanceOptions,
    u: &Vector6<f64>,
    threshold: f64,
) -> bool {
    let SearchCriterion::Distance { criterion, frame } = criterion else {
        return false;
    };
    let grasp = contacts_of(frames, models).and_then(|c| SpatialGrasp::new(c, *frame));
    grasp.is_ok_and(|g| {
        distance_exceeds(g.columns(), *criterion, opts.cone, &(*u).into(), threshold)
    })
}

/// The distance to minimise at `frames` from a local look near `u`, the worst direction of a
/// grasp nearby ([`local_worst_direction`]): not certified, the value is a lower bound of the
/// distance and the sensitivities are those of the local maximum found. `None` for `Q` (and
/// for geometry the measures reject).
pub fn evaluate_near(
    frames: &[ContactFrame],
    models: &[ContactModel],
    criterion: &SearchCriterion,
    opts: &DistanceOptions,
    u: &Vector6<f64>,
) -> Option<Evaluation> {
    let SearchCriterion::Distance { criterion, frame } = criterion else {
        return None;
    };
    let grasp = SpatialGrasp::new(contacts_of(frames, models).ok()?, *frame).ok()?;
    let (v, q) = local_worst_direction(grasp.columns(), *criterion, opts.cone, &(*u).into());
    if !q.is_finite() {
        return None;
    }
    let v = Vector6::from(v);
    let (_, sens) = objective_sensitivity(frames, models, frame, *criterion, &v).ok()?;
    Some(Evaluation {
        value: q,
        sensitivities: Some(sens),
        worst_direction: Some(v),
    })
}
