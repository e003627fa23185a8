//! Contact models and exact wrench sets (Zheng & Qian 2009): the layer the distance engine and
//! the load measures stand on.
//!
//! * [`contact`] — contact models and frames (ZQ eqs. 1–4).
//! * [`grasp_matrix`] — `G_i`, invariant (eqs. 28–32) and classic (eqs. 5–7) forms, and the
//!   grasp types.
//! * [`support`] — support functions `q_{W_i}` (eqs. 42–45, 48) and their gradients (46–47).
//! * [`aggregate`] — `W_c^1` (eq. 38) and `W_c^M` (eqs. 39–40, `O(m)` and by enumeration).
//! * [`classic`] — singular-value metrics; [`names`] — the names of contact kinds, criteria
//!   and cones; [`zq_cuboid`] — ZQ Example 1's cuboid grasp.
pub mod aggregate;
pub mod classic;
pub mod contact;
pub mod grasp_matrix;
pub(crate) mod linalg;
pub mod names;
pub mod support;
pub mod zq_cuboid;
