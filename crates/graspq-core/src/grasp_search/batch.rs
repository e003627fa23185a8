//! Scoring many candidate grasps of one object on all cores (rayon): each grasp independently
//! by [`score`](super::score()), results in input order.
use super::object::ObjectGeometry;
use super::score::{GraspScore, ScoreOptions, score};
use crate::Result;
use crate::wrench::SpatialContact;
use rayon::prelude::*;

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
