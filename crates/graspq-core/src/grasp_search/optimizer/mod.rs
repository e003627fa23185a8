//! Box-constrained local minimisation of a nonsmooth objective, in coordinates scaled to the unit
//! box so that lengths and angles are commensurate.
//!
//! The distances are max–min functions: smooth almost everywhere, with kinks where the worst
//! direction or the touching contacts change, and force-closure optima that often sit at the
//! bottom of a narrow V-shaped ridge. Two methods share the work:
//!
//! * **BFGS with the weak Wolfe line search** (Lewis & Overton 2013, "Nonsmooth optimization via
//!   quasi-Newton methods"): on such functions the inverse-Hessian approximation becomes
//!   ill-conditioned along the ridge and so walks down it, where a gradient step zig-zags.
//!   Coordinates at a bound with the gradient pushing outward are held (a projected active set:
//!   their rows and columns of the approximation are cleared), and a step is cut where it meets
//!   the box.
//! * **Gradient sampling** (Burke, Lewis & Overton 2005) where both the quasi-Newton and the
//!   steepest-descent line search fail: along the negative minimum-norm convex combination of
//!   gradients sampled in an `ε`-ball. `ε` starts no larger than a few of the last steps (the
//!   kink is nearer than that) and halves at each failure; the search stops when it is below
//!   the resolution `EPS_MIN`. BFGS resumes after each sampling step with the approximation
//!   it had.
//!
//! On the ZQ hammer this reaches the best known `W_c^1` and `W_c^M` optima from more seeded
//! starts, with fewer evaluations per start, than the projected gradient method with
//! Barzilai–Borwein steps it replaced (which reached them from none); the measurements are in
//! docs/benchmarks.md.
//!
//! Most of the evaluations of these two methods need no certified value, and
//! [`minimize_box_screened`] lets the caller skip them:
//!
//! * **Rejected line-search points.** A rejection needs no exact value: any value the objective
//!   *attains* at the point above the sufficient-decrease threshold proves it. The caller's
//!   screen looks for one near the worst direction of the point the line search starts from
//!   (for a distance: the objective there and at the normals where the rays along it leave the
//!   wrench set, [`crate::wrench::distance_exceeds`]); only points it cannot reject are
//!   evaluated. Since an attained value never exceeds the maximum, a screened point is one the
//!   exact objective rejects too (the search's own evaluations are certified only to their
//!   `tol`, so the screen can be the more accurate of the two).
//! * **Gradient samples.** Gradient sampling needs gradients at random points within `ε` of the
//!   current one, not values, so it takes them from the caller's local look near the current
//!   point's worst direction ([`crate::wrench::local_worst_direction`]). Such a gradient is that
//!   of the nearby local maximum, which is the objective's unless another maximum overtakes it
//!   within `ε`. A wrong one makes a poorer direction, not a wrong result: the direction's line
//!   search is screened and evaluated like any other, so every accepted step lowers an
//!   evaluated value, and the value the search returns is an evaluated one.
//!
//! On the ZQ hammer the two cut the certified evaluations per trial to well under half, and as
//! many seeded starts reach the best known optima as without them (docs/benchmarks.md).
//!
//! The parts, one per file: `oracle` (the evaluations, screens and looks a search makes),
//! `wolfe` (the weak Wolfe line search), `bfgs` (the projected quasi-Newton update),
//! `sampling` (the gradient-sampling step) and `minimize` (the loop that combines them).

mod bfgs;
mod minimize;
mod oracle;
mod sampling;
mod wolfe;

pub use minimize::{LocalMin, minimize_box, minimize_box_screened};

#[cfg(test)]
mod tests;
