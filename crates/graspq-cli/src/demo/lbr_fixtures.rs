//! LBR section V, Examples 2–6: optimal three- and four-finger frictionless fixtures, each a
//! paper-vs-computed table row and an SVG picture (the paper's Figs. 5–8). Units: `b = 1`,
//! `k = 1`, `f_T = 1`, point fingers, except where a row says otherwise.
use crate::error::{Result, write_text};
use graspq_core::fixture::{self as fx, Fixture, lbr_example2_polygon, lbr_example4_quadrilateral};
use graspq_core::geometry::Polygon;
use nalgebra::Point2;
use std::path::Path;

fn solve(p: &Polygon, fingers: fx::FingerCount, k: f64) -> Result<Fixture> {
    let o = fx::FixtureOptions {
        stiffness: vec![k],
        ..fx::FixtureOptions::new(fingers)
    };
    Ok(fx::optimal_fixture(p, &o)?)
}

fn row(example: &str, what: &str, paper: &str, computed: String, ok: bool) -> Result<()> {
    outln!(
        "  {example:<10} {what:<44} {paper:>18} {computed:>18}  {}",
        if ok { "ok" } else { "DIFFERS" }
    );
    Ok(())
}

fn picture(out: &Path, name: &str, f: &Fixture, title: &str) -> Result<()> {
    let path = out.join(name);
    write_text(&path, &fx::fixture_svg(f, title))?;
    outln!("  {:<10} wrote {}", "", path.display());
    Ok(())
}

fn combo<'a>(f: &'a Fixture, edges: &[usize]) -> Option<&'a fx::FixtureGrasp> {
    f.combinations
        .iter()
        .find(|c| c.edges == edges)
        .and_then(|c| c.grasp.as_ref())
}

/// Prints the rows and writes `lbr_example{2..6}*.svg` into `out`.
pub fn run(out: &Path) -> Result<()> {
    let s3 = 3f64.sqrt();
    outln!();
    outln!("LBR section V — optimal frictionless fixtures of polygons (b = 1, k = 1, f_T = 1)");
    outln!(
        "  {:<10} {:<44} {:>18} {:>18}",
        "example",
        "quantity",
        "paper",
        "computed"
    );

    // Example 2 (k = 10 so that σ = 15 ≫ μ_eq and eq. 11 holds).
    let f = solve(&lbr_example2_polygon(1.0)?, fx::FingerCount::Three, 10.0)?;
    let a = combo(&f, &[0, 4, 6]).ok_or("Example 2: triplet (0, 4, 6) missing")?;
    let b = combo(&f, &[1, 5, 9]).ok_or("Example 2: triplet (1, 5, 9) missing")?;
    row(
        "Ex. 2",
        "a·ζ of both triplets (/b)",
        "√3/4 = 0.4330",
        format!(
            "{:.4}, {:.4}",
            a.circumradius * a.zeta,
            b.circumradius * b.zeta
        ),
        (a.circumradius * a.zeta - s3 / 4.0).abs() < 1e-9,
    )?;
    row(
        "Ex. 2",
        "Q, alternate edges (0,4,6)  (f_T/b)",
        "√3/2 = 0.8660",
        format!("{:.4}", a.q),
        (a.q - s3 / 2.0).abs() < 1e-6,
    )?;
    row(
        "Ex. 2",
        "ρ_max², triplet (1,5,9)  (b²)",
        "19/12 = 1.5833",
        format!("{:.4}", b.rho_max.powi(2)),
        (b.rho_max.powi(2) - 19.0 / 12.0).abs() < 1e-6,
    )?;
    row(
        "Ex. 2",
        "Q, triplet (1,5,9)  (f_T/b)",
        "6√3/19 = 0.5470",
        format!("{:.4}", b.q),
        (b.q - 6.0 * s3 / 19.0).abs() < 1e-6,
    )?;
    row(
        "Ex. 2",
        "distance of its p from the centre (b)",
        "√3/6 = 0.2887",
        format!("{:.4}", b.center.coords.norm()),
        (b.center.coords.norm() - s3 / 6.0).abs() < 1e-6,
    )?;
    picture(out, "lbr_example2.svg", &f, "LBR Example 2 (Fig. 5)")?;

    // Example 3: triangles.
    let acute = Polygon::from_rows(&[[0.0, 0.0], [4.0, 0.0], [1.5, 3.0]])?;
    let f = solve(&acute, fx::FingerCount::Three, 1.0)?;
    let (p0, _) = acute.geometric_center();
    let g = f.grasp().ok_or("Example 3a: no grasp")?;
    row(
        "Ex. 3a",
        "acute: p = centre of smallest disc p0",
        "p0 ∈ S ⇒ p = p0",
        format!("|p − p0| = {:.0e}", (g.center - p0).norm()),
        (g.center - p0).norm() < 1e-6,
    )?;
    picture(
        out,
        "lbr_example3a.svg",
        &f,
        "LBR Example 3, acute triangle (Fig. 6a)",
    )?;
    let obtuse = Polygon::from_rows(&[[0.0, 0.0], [1.0, 0.0], [0.1, 0.1]])?;
    let f = solve(&obtuse, fx::FingerCount::Three, 1.0)?;
    let g = f.grasp().ok_or("Example 3b: no grasp")?;
    row(
        "Ex. 3b",
        "obtuse C=(0.1,0.1): rule's point (0.5,−0.3)",
        "rule",
        format!("({:.4}, {:.4})", g.center.x, g.center.y),
        (g.center - Point2::new(0.5, -0.3)).norm() < 1e-6,
    )?;
    picture(
        out,
        "lbr_example3b.svg",
        &f,
        "LBR Example 3, obtuse triangle (Fig. 6b)",
    )?;
    let worse = Polygon::from_rows(&[[0.0, 0.0], [1.0, 0.0], [0.1, 0.05]])?;
    let f = solve(&worse, fx::FingerCount::Three, 1.0)?;
    let g = f.grasp().ok_or("Example 3c: no grasp")?;
    let rule = Point2::new(0.5, -0.75);
    let rho_rule = worse
        .vertices()
        .iter()
        .map(|v| (v - rule).norm())
        .fold(0.0, f64::max);
    row(
        "Ex. 3c",
        "C=(0.1,0.05): rule gives (0.5,−0.75), ρ",
        &format!("ρ = {rho_rule:.4}"),
        format!(
            "ρ = {:.4} at ({:.2}, {:.2})",
            g.rho_max, g.center.x, g.center.y
        ),
        g.rho_max < rho_rule - 1e-3,
    )?;
    outln!(
        "  {:<10} (the rule is not optimal here: the convex solve beats it — see docs/design.md)",
        ""
    );
    picture(
        out,
        "lbr_example3c.svg",
        &f,
        "LBR Example 3: where the graphical rule fails",
    )?;

    // Example 4: the quadrilateral, four fingers.
    let quad = lbr_example4_quadrilateral(1.0)?;
    let f = solve(&quad, fx::FingerCount::Four, 1.0)?;
    let g = f.grasp().ok_or("Example 4: no grasp")?;
    // The paper prints three decimals: a row is ok when the computed value rounds to them.
    for (what, paper, value) in [
        ("σ_min (k)", "1.684", g.sigma[0]),
        ("μ_eq (k)", "1.882", g.mu_eq),
        ("Q (k)", "1.684", g.q),
    ] {
        let computed = format!("{value:.3}");
        let ok = computed == paper;
        row("Ex. 4", what, paper, computed, ok)?;
    }
    row(
        "Ex. 4",
        "centre of compliance (b)",
        "(0.5, 0.125)",
        format!("({:.3}, {:.3})", g.center.x, g.center.y),
        (g.center - Point2::new(0.5, 0.125)).norm() < 1e-6,
    )?;
    row(
        "Ex. 4",
        "certified relative gap",
        "-",
        format!("{:.1e}", f.gap),
        f.gap <= 1e-6,
    )?;
    picture(out, "lbr_example4.svg", &f, "LBR Example 4 (Fig. 7)")?;

    // Example 5: rectangle 2a × 2b (a = 2, b = 1).
    let rect = Polygon::from_rows(&[[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]])?;
    let f = solve(&rect, fx::FingerCount::Four, 1.0)?;
    let g = f.grasp().ok_or("Example 5: no grasp")?;
    let at_ends = g.fingers.iter().all(|x| {
        let len = rect.edge(x.edge).length;
        x.arc_length.min(len - x.arc_length) < 1e-7
    });
    row(
        "Ex. 5",
        "Q (k)",
        "2",
        format!("{:.4}", g.q),
        (g.q - 2.0).abs() < 1e-9,
    )?;
    row(
        "Ex. 5",
        "fingers at the edges' ends",
        "yes",
        if at_ends { "yes".into() } else { "no".into() },
        at_ends,
    )?;
    picture(out, "lbr_example5.svg", &f, "LBR Example 5 (Fig. 8a)")?;

    // Example 6: equilateral triangle.
    let tri = Polygon::from_rows(&[[0.0, 0.0], [1.0, 0.0], [0.5, s3 / 2.0]])?;
    let f = solve(&tri, fx::FingerCount::Four, 1.0)?;
    let g = f.grasp().ok_or("Example 6: no grasp")?;
    let centre = Point2::new(0.5, s3 / 6.0);
    let off = g.fingers[2..]
        .iter()
        .map(|x| {
            let d = centre - x.point;
            (d.x * x.normal.y - d.y * x.normal.x).abs()
        })
        .fold(0.0, f64::max);
    let ends = g.fingers[0].arc_length.abs() < 1e-6 && (g.fingers[1].arc_length - 1.0).abs() < 1e-6;
    row(
        "Ex. 6",
        "side fingers' lines through the centre",
        "yes",
        format!("miss {off:.0e}"),
        off < 1e-6,
    )?;
    row(
        "Ex. 6",
        "base fingers at opposite ends",
        "yes",
        if ends { "yes".into() } else { "no".into() },
        ends,
    )?;
    picture(out, "lbr_example6.svg", &f, "LBR Example 6 (Fig. 8b)")?;
    Ok(())
}
