//! The one multi-start search of graspq, shared by the parametric search
//! ([`optimize_parametric`](super::optimize_parametric)) and the search on a mesh
//! ([`optimize_on_mesh`](super::optimize_on_mesh)): the options, one trial per start run in
//! parallel (one start per rayon task, checking the [`Control`] between starts), and the choice
//! of the best trial by certified values.
use super::criterion::SearchCriterion;
use crate::control::Control;
use crate::limits;
use crate::mesh::ContactFrame;
use crate::par::prelude::*;
use crate::wrench::DistanceOptions;
use crate::{GraspqError, Result};

/// Search settings.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOptions {
    /// What to optimise.
    pub criterion: SearchCriterion,
    /// Number of starts: the first is the given initial point, the others uniform in the box.
    pub starts: usize,
    /// Seed of the random starts.
    pub seed: u64,
    /// Accepted steps per start.
    pub max_iter: usize,
    /// Screening: `screen · starts` seeded uniform candidates are evaluated (value only) and
    /// the best `starts − 1` become the random starts (0 = plain uniform starts).
    pub screen: usize,
    /// Options of the distance maximiser.
    pub distance: DistanceOptions,
    /// Let the local look near the last worst direction reject line-search points and give
    /// gradient samples, so that only the other points get a certified evaluation
    /// ([`super::optimizer`]; default). `false` certifies every point, e.g. as a baseline (a
    /// hammer trial then takes several times as long).
    pub local_look: bool,
    /// Cancellation and progress: checked before each screening candidate and each start
    /// (one progress step per start); a cancelled search returns `Interrupted`.
    pub control: Control,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            criterion: SearchCriterion::w1(),
            starts: 8,
            seed: 0,
            max_iter: 40,
            screen: 16,
            distance: search_distance_options(),
            local_look: true,
            control: Control::default(),
        }
    }
}

impl SearchOptions {
    /// Checks the counts a caller chose: `1 ≤ starts ≤ MAX_SEARCH_STARTS`,
    /// `max_iter ≤ MAX_SEARCH_ITER`, `screen · (starts − 1) ≤ MAX_SCREEN_CANDIDATES`
    /// ([`crate::limits`]).
    pub fn validate(&self) -> Result<()> {
        if self.starts == 0 {
            return Err(GraspqError::OutOfRange {
                item: "starts".into(),
                index: 0,
                requirement: ">= 1".into(),
                value: 0.0,
            });
        }
        let starts = self.starts as u128;
        limits::check("starts", starts, limits::MAX_SEARCH_STARTS as u128, || {
            format!("{starts} local searches would be run and kept in the history")
        })?;
        let iter = self.max_iter as u128;
        limits::check("max_iter", iter, limits::MAX_SEARCH_ITER as u128, || {
            format!("each of {starts} starts could take {iter} steps")
        })?;
        let cands = (self.screen as u128).saturating_mul(starts - 1);
        limits::check(
            "screen",
            cands,
            limits::MAX_SCREEN_CANDIDATES as u128,
            || {
                format!(
                    "screen * (starts - 1) = {cands} candidate grasps would be evaluated and kept"
                )
            },
        )
    }
}

/// Distance options used inside searches: a loose certificate (`tol = 1e-3`) and a smaller
/// iteration cap than a one-off evaluation. The value and the worst direction that drive the
/// search are still polished to machine precision (the KKT Newton step of
/// [`crate::distance::certified`]); the best grasp is re-scored exactly by the caller if needed.
pub fn search_distance_options() -> DistanceOptions {
    DistanceOptions {
        tol: 1e-3,
        max_iter: 150,
        ..DistanceOptions::default()
    }
}

/// One start of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    /// The starting parameters (flattened over contacts).
    pub start: Vec<f64>,
    /// Value at the start (`d`, or `−Q`).
    pub start_value: f64,
    /// The local optimum's parameters.
    pub params: Vec<f64>,
    /// Value there (`d`, or `−Q`; lower is better).
    pub value: f64,
    /// Objective evaluations (certified distances, see [`search_distance_options`]).
    pub evaluations: usize,
    /// Line-search points rejected without an evaluation, by a value attained near the worst
    /// direction of the point the line search started from ([`crate::wrench::distance_exceeds`]).
    pub screened: usize,
    /// Gradient samples taken from a local look near that worst direction instead of an
    /// evaluation ([`crate::wrench::local_worst_direction`]).
    pub local_looks: usize,
    /// Accepted steps.
    pub iterations: usize,
}

/// The result of a search: the best trial, its contact frames, and every trial.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchResult {
    /// Index of the best trial in `history`.
    pub best: usize,
    /// Contact frames of the best grasp.
    pub frames: Vec<ContactFrame>,
    /// Every trial, in start order.
    pub history: Vec<Trial>,
}

impl SearchResult {
    /// The best trial.
    pub fn best_trial(&self) -> &Trial {
        &self.history[self.best]
    }
}

/// Runs one local search per start, in parallel: `local(start)` is the trial from `start`.
/// `control` is checked before each start and advanced by one step after it; a cancelled
/// search returns `Interrupted`. Trials come back in start order.
pub(crate) fn run_starts<S: Sync>(
    starts: &[S],
    control: &Control,
    local: impl Fn(&S) -> Trial + Sync,
) -> Result<Vec<Trial>> {
    control.begin(starts.len() as u64);
    starts
        .par_iter()
        .with_max_len(1) // trials differ widely in cost: one per task
        .map(|s| {
            control.check()?;
            let t = local(s);
            control.step()?;
            Ok(t)
        })
        .collect()
}

/// The index of the best trial: the lowest value, except that trials whose values lie within
/// the search's certificate width of the lowest are told apart by their distances certified
/// to the default width (`certified(trial, options)`). A search value is a local optimum of
/// `q` within `tol` of the truth (`tol = 1e-3`, [`search_distance_options`]), so near-tied trial
/// ends — several trials converging on the same corner of the hammer's box, 1e-4 apart — could
/// otherwise be ranked by the noise of the loose certificate (a hammer search picked an end
/// 2.5e-4 worse than it looked, and short of the grid optimum another trial had reached).
/// Trial values are left as they were evaluated.
pub(crate) fn best_trial(
    history: &[Trial],
    opts: &SearchOptions,
    certified: impl Fn(&Trial, &DistanceOptions) -> f64 + Sync,
) -> usize {
    let lowest = (0..history.len())
        .min_by(|&a, &b| history[a].value.total_cmp(&history[b].value))
        .unwrap_or(0);
    let SearchCriterion::Distance { .. } = opts.criterion else {
        return lowest; // `Q` is evaluated exactly
    };
    let v = history[lowest].value;
    let width = 2.0 * opts.distance.tol * v.abs();
    let audit = DistanceOptions {
        tol: crate::wrench::AUDIT_TOL,
        ..opts.distance
    };
    let near: Vec<usize> = (0..history.len())
        .filter(|&k| history[k].value <= v + width)
        .collect();
    if near.len() < 2 {
        return lowest;
    }
    let exact: Vec<f64> = near
        .par_iter()
        .map(|&k| certified(&history[k], &audit))
        .collect();
    (0..near.len())
        .min_by(|&a, &b| exact[a].total_cmp(&exact[b]).then(near[a].cmp(&near[b])))
        .map_or(lowest, |i| near[i])
}
