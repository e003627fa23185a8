//! Small conic problems behind plain functions: the only module that imports clarabel.
pub(crate) mod contact_forces;
pub mod enclosing;
pub(crate) mod internal_force;
pub(crate) mod load_scale;
pub(crate) mod max_min_step;
mod maximise;
pub(crate) mod section_support;
pub(crate) mod separating_direction;

pub use enclosing::{EnclosingOutcome, min_enclosing_radius_in_polygon};
pub(crate) use internal_force::internal_force_certifies;
pub(crate) use max_min_step::max_min_step;
pub(crate) use section_support::section_support;
pub(crate) use separating_direction::separating_direction;
