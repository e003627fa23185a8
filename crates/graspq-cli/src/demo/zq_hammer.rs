//! ZQ Example 2 (section 5, Figs. 5–6): optimal grasp planning on a hammer made of two spheres
//! `S1`, `S2` (radius 100 mm, centres z = ∓68), an ellipsoid `S3` (20, 20, 50) and the handle
//! `S4` (x = 8 cos β, y = α, z = 10 sin β). C1–C3 are frictionless at the paper's parameters,
//! C4–C5 soft fingers (linear model, μ = 0.2, μ_s = 0.4 mm) with (α4, β4) ∈ [40,120]×[0,π] and
//! (α5, β5) ∈ [40,120]×[π,2π]. The search minimises the certified `d(0, W_c^1)`, then
//! `d(0, W_c^M)` from that optimum (the paper found the same grasp optimal for both).
use crate::error::Result;
use graspq_core::grasp_search::{
    SearchCriterion, SearchOptions, SearchResult, optimize_parametric,
};
use std::path::Path;

use graspq_core::grasp_search::{ZQ_HAMMER_PAPER_W1, ZQ_HAMMER_PAPER_WM, zq_hammer as hammer};

fn row(name: &str, paper: f64, r: &SearchResult, secs: f64) -> Result<()> {
    let b = r.best_trial();
    outln!(
        "  {name:<10} {paper:>9.4} {:>10.4}   α4={:.1} β4={:.3} α5={:.1} β5={:.3}   {} trials, {:.3} s/trial",
        b.value,
        b.params[6],
        b.params[7],
        b.params[8],
        b.params[9],
        r.history.len(),
        secs / r.history.len() as f64,
    );
    Ok(())
}

/// Runs the hammer search and prints paper vs computed.
pub fn run(_out: &Path) -> Result<()> {
    outln!("\nZQ Example 2 — hammer grasp search (certified d, minimised over C4, C5)");
    outln!("  {:<10} {:>9} {:>10}", "criterion", "paper", "graspq");
    let h = hammer();
    let w1 = SearchOptions {
        criterion: SearchCriterion::w1(),
        starts: 16,
        seed: 2009,
        max_iter: 30,
        ..Default::default()
    };
    let t = std::time::Instant::now();
    // from the centre of every contact's parameter box: C1–C3 at their fixed parameters, C4 at
    // (80, π/2), C5 at (80, 3π/2)
    let r1 = optimize_parametric(&h, None, &w1)?;
    row(
        "d(W_c^1)",
        ZQ_HAMMER_PAPER_W1,
        &r1,
        t.elapsed().as_secs_f64(),
    )?;
    // W_c^M from the W_c^1 optimum (the paper found the same grasp optimal for both) and 15
    // screened random starts of its own
    let wm = SearchOptions {
        criterion: SearchCriterion::wm(),
        ..w1
    };
    let t = std::time::Instant::now();
    let rm = optimize_parametric(&h, Some(&r1.best_trial().params), &wm)?;
    row(
        "d(W_c^M)",
        ZQ_HAMMER_PAPER_WM,
        &rm,
        t.elapsed().as_secs_f64(),
    )?;
    outln!(
        "  The paper's values are lower because its inner maximisation over u (fmincon from the 7\n  \
         simplex vertices) can stop at a local maximum, which under-estimates d; graspq's d is\n  \
         certified (GJK/EPA bounds). A 9⁴ grid of certified values gives −1.1841 / −2.3389 at\n  \
         α4 = α5 = 40, β4 = 0, β5 = π; the paper itself took 155 s per trial in Matlab."
    );
    Ok(())
}
