//! ZQ Example 2 (section 5, Figs. 5–6): optimal grasp planning on a hammer made of two spheres
//! `S1`, `S2` (radius 100 mm, centres z = ∓68), an ellipsoid `S3` (20, 20, 50) and the handle
//! `S4` (x = 8 cos β, y = α, z = 10 sin β). C1–C3 are frictionless at the paper's parameters,
//! C4–C5 soft fingers (linear model, μ = 0.2, μ_s = 0.4 mm) with (α4, β4) ∈ [40,120]×[0,π] and
//! (α5, β5) ∈ [40,120]×[π,2π]. The search minimises the certified `d(0, W_c^1)`, then
//! `d(0, W_c^M)` from that optimum (the paper found the same grasp optimal for both).
//!
//! Draws the grasp found (Fig. 5) in front, top and side views and as a PLY scene: the head is
//! the solid common to `S1`, `S2` and `S3` (the ellipsoid capped by the spheres), the handle
//! `S4` is drawn from the head's centre plane `y = 0` to `y = 120` mm (the paper bounds only the
//! contacts' `α`, to [40, 120]).
use crate::error::{Result, write_text};
use graspq_core::draw::{self, Body, DrawContact, PlyOptions, ViewOptions};
use graspq_core::grasp_search::{
    ParamContact, SearchCriterion, SearchOptions, SearchResult, optimize_parametric,
};
use graspq_core::mesh::{Cylinder, Surface};
use nalgebra::{Point3, Vector2};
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

/// Writes `zq_hammer_grasp.svg` (three views) and `zq_hammer_grasp.ply` of the grasp `r`.
fn pictures(out: &Path, h: &[ParamContact], r: &SearchResult, caption: &str) -> Result<()> {
    let parts: Vec<_> = h[..3].iter().map(|c| c.surface.clone()).collect();
    let head = draw::solid_mesh(&parts, 48)?;
    let handle = Cylinder::new(Point3::origin(), Vector2::new(8.0, 10.0), (0.0, 120.0))
        .and_then(|c| c.to_mesh(24))?;
    let bodies = [
        Body {
            mesh: &handle,
            label: "handle S4: x = 8 cos β, y = α, z = 10 sin β",
        },
        Body {
            mesh: &head,
            label: "head: ellipsoid S3 (20, 20, 50) capped by the spheres S1, S2 (radius 100, z = ∓68)",
        },
    ];
    let models: Vec<_> = h.iter().map(|c| c.model).collect();
    let mut contacts = DrawContact::from_frames(&r.frames, &models)?;
    for (c, s) in contacts.iter_mut().zip(["S1", "S2", "S3", "S4", "S4"]) {
        c.note = format!("on {s}");
    }
    let opts = ViewOptions {
        title: "ZQ Example 2 (Fig. 5): the hammer grasp found".into(),
        subtitle: caption.into(),
        unit: "mm".into(),
        ..Default::default()
    };
    let svg = draw::views_svg(&bodies, &contacts, &opts)?;
    let path = out.join("zq_hammer_grasp.svg");
    write_text(&path, &svg)?;
    outln!("  wrote {}", path.display());
    let ply = draw::ply(&bodies, &contacts, &PlyOptions::default())?;
    let path = out.join("zq_hammer_grasp.ply");
    write_text(&path, &ply)?;
    outln!("  wrote {}", path.display());
    Ok(())
}

/// Runs the hammer search, prints paper vs computed and draws the grasp found.
pub fn run(out: &Path) -> Result<()> {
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
        "  graspq does not reproduce the paper's values, and the gap is unexplained. graspq's d is\n  \
         certified (GJK/EPA bounds): a 9⁴ grid of certified values gives −1.1841 / −2.3389 at\n  \
         α4 = α5 = 40, β4 = 0, β5 = π. Checked without closing the gap: SFCl vs SFCe, the unit\n  \
         of μ_s, the torque frame, the geometry of Fig. 5, and an SQP (fmincon-like) inner\n  \
         maximisation from the 7 simplex starts, which is within 0.026 of the certified d\n  \
         everywhere on the hammer (docs/papers.md). The paper took 155 s per trial in Matlab."
    );
    let caption = format!(
        "drawn: the optimum of d(0, W_c^1) = {:.4} (certified; paper {ZQ_HAMMER_PAPER_W1}); the d(0, W_c^M) search reaches {:.4} (paper {ZQ_HAMMER_PAPER_WM})",
        r1.best_trial().value,
        rm.best_trial().value
    );
    pictures(out, &h, &r1, &caption)
}
