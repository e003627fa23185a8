//! Scoring many candidate grasps of one object on all cores (rayon): each grasp independently
//! by [`score`](super::score()), results in input order.
use super::object::ObjectGeometry;
use super::score::{GraspScore, ScoreOptions, score};
use crate::Result;
use crate::alloc;
use crate::control::Control;
use crate::par::prelude::*;
use crate::rows::{self, OnError, Rows};
use crate::wrench::SpatialContact;

/// Scores every grasp; a grasp whose contacts are invalid gives its error in its slot.
pub fn score_batch(
    object: &ObjectGeometry,
    grasps: &[Vec<SpatialContact>],
    opts: &ScoreOptions,
) -> Vec<Result<GraspScore>> {
    grasps
        .par_iter()
        .with_max_len(1) // heavy-tailed per-grasp cost: one grasp per task
        .map(|contacts| score(object, contacts, opts))
        .collect()
}

/// Scores every grasp, checking `control` between grasps (one progress step each): all the
/// scores, or the error of the first bad grasp as [`crate::GraspqError::InGrasp`] (its index
/// `g`), or `Interrupted`.
pub fn score_batch_checked(
    object: &ObjectGeometry,
    grasps: &[Vec<SpatialContact>],
    opts: &ScoreOptions,
    control: &Control,
) -> Result<Vec<GraspScore>> {
    control.begin(grasps.len() as u64);
    let item = "score_batch results";
    let scores = alloc::par_map(item, grasps.len(), |g| {
        control.check()?;
        let s = score(object, &grasps[g], opts);
        control.step()?;
        Ok(s)
    })?;
    control.check()?;
    let mut out = alloc::with_capacity(item, scores.len())?;
    for (g, s) in scores.into_iter().enumerate() {
        out.push(s.map_err(|e| e.in_grasp(g))?);
    }
    Ok(out)
}

/// [`score_batch_checked`] on `threads` threads, with a bad grasp (its contacts, or a grasp that
/// cannot be scored) either the batch's error ([`OnError::Raise`]: the first by index, as
/// [`crate::GraspqError::InGrasp`]) or left out and listed by index with its error
/// ([`OnError::Skip`]). `contacts(g)` builds grasp `g`'s contacts (from the caller's arrays).
pub fn score_batch_rows(
    object: &ObjectGeometry,
    grasps: usize,
    contacts: impl Fn(usize) -> Result<Vec<SpatialContact>> + Sync,
    opts: &ScoreOptions,
    threads: Option<usize>,
    control: &Control,
    on_error: OnError,
) -> Result<Rows<GraspScore>> {
    let check = |g: usize| contacts(g).map(|_| ()).map_err(|e| e.in_grasp(g));
    let eval = |g: usize| {
        control.check()?;
        let s = score(object, &contacts(g).map_err(|e| e.in_grasp(g))?, opts)
            .map_err(|e| e.in_grasp(g));
        control.step()?;
        s
    };
    rows::run(
        "score_batch results",
        grasps,
        threads,
        control,
        on_error,
        check,
        eval,
    )
}
