//! Wrench-space distances and load measures (ZQ): certificates, degenerate families, the paper's
//! Example 1, rays, forces, task sets, μ*, robust quality, and their error variants.
//!
//! One test binary per area (modules inside), so that the suite links a few binaries, not one
//! per file.
mod batch_rows;
mod certificate;
mod degenerate;
mod errors;
mod forces;
mod global;
mod linearised_qhull;
mod load_range;
mod local_look;
mod min_friction;
mod properties;
mod robust_errors;
mod robust_quality;
mod task_scale;
mod threshold;
mod zq_example1;
