//! The load measures, in the user's units with torques about a chosen point: ray shooting and
//! the least contact forces balancing a load, task wrench sets, the minimal friction `μ*`, and
//! robust quality under contact noise.
//!
//! * [`forces`] — rays `t(w)` and least contact forces (SOCPs).
//! * [`task_scale`] — the largest multiple of a task ellipsoid or polytope inside `W`.
//! * [`min_friction`] — `μ*` for force closure; [`robust_quality`] — Monte Carlo statistics of
//!   `d` under contact noise.
pub mod forces;
mod friction_flat;
mod friction_newton;
mod friction_ratio;
mod friction_socp;
pub mod min_friction;
mod physical;
mod preimage;
pub mod robust_quality;
pub mod task_answer;
pub mod task_scale;
