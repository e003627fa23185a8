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
/// `g`), or `Interrupted` ([`score_batch_rows`] with [`OnError::Raise`] on the current pool).
pub fn score_batch_checked(
    object: &ObjectGeometry,
    grasps: &[Vec<SpatialContact>],
    opts: &ScoreOptions,
    control: &Control,
) -> Result<Vec<GraspScore>> {
    let item = "score_batch results";
    let mut all: Vec<Result<&[SpatialContact]>> = alloc::with_capacity(item, grasps.len())?;
    all.extend(grasps.iter().map(|c| Ok(c.as_slice())));
    score_batch_rows(object, &all, opts, None, control, OnError::Raise)?.into_all(item)
}

/// Scores every grasp on `threads` threads (the one batch driver, [`rows::run`]), one progress
/// step per grasp; `grasps[g]` is grasp `g`'s contacts, or the error building them gave. A bad
/// grasp (its contacts, or a grasp that cannot be scored) is either the batch's error
/// ([`OnError::Raise`]: the first by index, as [`crate::GraspqError::InGrasp`]) or left out and
/// listed by index with its error ([`OnError::Skip`]).
pub fn score_batch_rows<C: AsRef<[SpatialContact]> + Sync>(
    object: &ObjectGeometry,
    grasps: &[Result<C>],
    opts: &ScoreOptions,
    threads: Option<usize>,
    control: &Control,
    on_error: OnError,
) -> Result<Rows<GraspScore>> {
    let contacts = |g: usize| match &grasps[g] {
        Ok(c) => Ok(c.as_ref()),
        Err(e) => Err(e.clone().in_grasp(g)),
    };
    let check = |g: usize| contacts(g).map(|_| ());
    let eval = |g: usize| {
        control.check()?;
        let s = score(object, contacts(g)?, opts).map_err(|e| e.in_grasp(g));
        control.step()?;
        s
    };
    rows::run(
        "score_batch results",
        grasps.len(),
        threads,
        control,
        on_error,
        check,
        eval,
    )
}
