//! Small conic problems behind plain functions: the only module that imports clarabel.
pub(crate) mod contact_forces;
pub mod enclosing;
pub mod section_support;

pub use enclosing::{EnclosingOutcome, min_enclosing_radius_in_polygon};
pub use section_support::{SectionContact, section_support};
