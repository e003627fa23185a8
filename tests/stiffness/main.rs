//! Stiffness (LBR): the paper's Example 1, properties, units and frames, the error variants.
//!
//! One test binary per area (modules inside), so that the suite links a few binaries, not one
//! per file.
mod errors;
mod example1;
mod props;
mod units;
