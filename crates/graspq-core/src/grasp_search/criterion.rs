//! The quality a grasp search optimises, evaluated (with its gradient in the contact frames)
//! for one set of contact frames.
use super::object::ObjectGeometry;
use super::score::stiffness_q;
use super::sensitivity::{FrameSensitivity, objective_sensitivity};
use crate::mesh::ContactFrame;
use crate::wrench::{
    ContactModel, Criterion, DistanceOptions, SpatialContact, SpatialGrasp, TorqueFrame,
    distance_exceeds, local_worst_direction,
};
use crate::{GraspqError, Result};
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

/// The measure a search optimises, by the name a user gives it: `"w1"` (`d(0, W_c^1)`, ZQ
/// eq. 36), `"wm"` (`d(0, W_c^M)`, eq. 37) or `"q"` (LBR's `Q`, Definition 2; `"stiffness"` is
/// accepted too). Completed into a [`SearchCriterion`] by [`Measure::criterion`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// Minimise `d(0, W_c^1)` or `d(0, W_c^M)` in the invariant frame.
    Distance(Criterion),
    /// Maximise the stiffness quality `Q` of linear springs.
    Stiffness,
}

impl Measure {
    /// The names [`FromStr`](std::str::FromStr) accepts, as error messages list them.
    pub const NAMES: [&'static str; 3] = ["w1", "wm", "q"];

    /// `"w1"`, `"wm"` or `"q"`.
    pub fn name(self) -> &'static str {
        match self {
            Measure::Distance(c) => c.name(),
            Measure::Stiffness => "q",
        }
    }

    /// The criterion of this measure: distances in the invariant frame (ZQ eqs. 28–32); `Q`
    /// with linear springs `kn`, `kt` on the object `object()` gives (called only for `Q`, which
    /// needs the object's centre of mass and hull for `ρ_max`, LBR eq. 9).
    pub fn criterion(
        self,
        kn: f64,
        kt: f64,
        object: impl FnOnce() -> Result<ObjectGeometry>,
    ) -> Result<SearchCriterion> {
        Ok(match self {
            Measure::Distance(criterion) => SearchCriterion::Distance {
                criterion,
                frame: TorqueFrame::Invariant,
            },
            Measure::Stiffness => SearchCriterion::Stiffness {
                kn,
                kt,
                object: object()?,
            },
        })
    }
}

impl std::str::FromStr for Measure {
    type Err = GraspqError;

    /// `"w1"`, `"wm"`, `"q"` (or `"stiffness"`), in any ASCII case; anything else is an
    /// [`GraspqError::UnknownName`] of item `criterion` quoting `s`.
    fn from_str(s: &str) -> Result<Self> {
        if s.eq_ignore_ascii_case("q") || s.eq_ignore_ascii_case("stiffness") {
            return Ok(Measure::Stiffness);
        }
        s.parse::<Criterion>()
            .map(Measure::Distance)
            .map_err(|_| GraspqError::unknown_name("criterion", s, &Measure::NAMES))
    }
}

impl std::fmt::Display for Measure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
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

    /// The measure this criterion optimises.
    pub fn measure(&self) -> Measure {
        match self {
            SearchCriterion::Distance { criterion, .. } => Measure::Distance(*criterion),
            SearchCriterion::Stiffness { .. } => Measure::Stiffness,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measures_parse_by_name_and_need_the_object_only_for_q() {
        for (name, m) in [
            ("w1", Measure::Distance(Criterion::W1)),
            ("WM", Measure::Distance(Criterion::WM)),
            ("q", Measure::Stiffness),
            ("Stiffness", Measure::Stiffness),
        ] {
            assert_eq!(name.parse::<Measure>(), Ok(m));
            assert_eq!(m.to_string().parse::<Measure>(), Ok(m));
        }
        let e = "w3".parse::<Measure>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "criterion \"w3\" is not known; expected one of \"w1\", \"wm\", \"q\""
        );
        let no_object = || -> Result<ObjectGeometry> { panic!("a distance needs no object") };
        let c = Measure::Distance(Criterion::WM)
            .criterion(1.0, 1.0, no_object)
            .unwrap();
        assert_eq!(c, SearchCriterion::wm());
        assert_eq!(c.measure(), Measure::Distance(Criterion::WM));
        let missing = || {
            Err(GraspqError::Empty {
                item: "object".into(),
                min: 1,
            })
        };
        let e = Measure::Stiffness.criterion(1.0, 1.0, missing).unwrap_err();
        assert_eq!(e.kind(), "Empty");
    }
}
