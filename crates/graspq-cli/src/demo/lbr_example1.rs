//! Demo section: LBR Example 1 (section IV) — three frictional fingers on a regular pentagon,
//! paper vs computed, and the plot of `Q(λ)` (the paper's Fig. 3b) as an SVG.
//!
//! Exact geometry: pentagon of edge `a = 1`, `k_n = k_t = k = 1`; `A` is opposite the edge `CD`,
//! `x ∥ CD`, the origin at the centre; one finger at the midpoint of `CD`, two on `AB`, `AE` at
//! distance `λa` from `A`. The object's vertices are the five vertices.
use crate::error::{Result, write_text};
use crate::svg::{Annotation, LinePlot, Marker, Series};
use graspq_core::stiffness::{
    LBR_EXAMPLE1_PAPER_Q, LBR_EXAMPLE1_PAPER_Q_ACD, PlanarQuality, PlanarStiffness,
    lbr_example1_stiffness, lbr_example1_vertex_fingers, lbr_pentagon, planar_quality,
    planar_spring_stiffness,
};
use nalgebra::Matrix3;
use std::path::Path;

fn family_k(lambda: f64) -> Result<Matrix3<f64>> {
    Ok(lbr_example1_stiffness(1.0, 1.0, lambda)?)
}

fn quality(k: Matrix3<f64>) -> Result<PlanarQuality> {
    let ks = PlanarStiffness::new(k)?;
    Ok(planar_quality(&ks, &lbr_pentagon(1.0))?)
}

/// The λ where the farthest vertex from the centre of compliance switches from C/D to A.
fn switch_lambda() -> Result<f64> {
    let (mut lo, mut hi) = (0.5, 1.0);
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if quality(family_k(m)?)?.farthest_vertex == 0 {
            hi = m;
        } else {
            lo = m;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Prints the paper-vs-computed table and writes `lbr_example1_q_lambda.svg` into `out`.
pub fn run(out: &Path) -> Result<()> {
    let q1 = quality(family_k(1.0)?)?;
    let (acd, acd_normals) = lbr_example1_vertex_fingers(1.0);
    let q_acd = quality(planar_spring_stiffness(&acd, &acd_normals, &[1.0], &[1.0])?)?;
    let gain = 100.0 * (q1.q / q_acd.q - 1.0);
    let lam_switch = switch_lambda()?;
    let (k0, k1) = (family_k(0.0)?, family_k(1.0)?);

    outln!();
    outln!("LBR Example 1 — regular pentagon (edge a), three frictional fingers, k_n = k_t = k");
    outln!("{:<52} {:>12} {:>12}", "quantity", "paper", "computed");
    let row = |name: &str, paper: &str, computed: String| -> Result<()> {
        outln!("{name:<52} {paper:>12} {computed:>12}");
        Ok(())
    };
    row(
        "Q at λ = 1 (fingers at mid-CD, B, E)",
        &format!("{LBR_EXAMPLE1_PAPER_Q}k"),
        format!("{:.4}k", q1.q),
    )?;
    row(
        "Q, Mirtich–Canny fingers at A, C, D",
        &format!("{LBR_EXAMPLE1_PAPER_Q_ACD}k"),
        format!("{:.4}k", q_acd.q),
    )?;
    row("Q(λ = 1) over Q(A, C, D)", "+18 %", format!("+{gain:.2} %"))?;
    row(
        "farthest vertex switches C/D → A at λ",
        "≈ 0.86",
        format!("{lam_switch:.4}"),
    )?;
    row("K13 / a at λ = 0", "−1.01", format!("{:.4}", k0[(0, 2)]))?;
    row(
        "K13 / a, slope in λ",
        "1.18",
        format!("{:.4}", k1[(0, 2)] - k0[(0, 2)]),
    )?;
    row("K33 / a² at λ = 0", "1.92", format!("{:.4}", k0[(2, 2)]))?;
    row(
        "limiting term at λ = 1",
        "μ_eq",
        q1.limiting.as_str().to_string(),
    )?;

    let mut curve = Vec::new();
    for i in 0..=200 {
        let l = i as f64 / 200.0;
        curve.push((l, quality(family_k(l)?)?.q));
    }
    let plot = LinePlot {
        title: "LBR Example 1 (Fig. 3b): stiffness quality Q(λ) of the pentagon grasp".into(),
        x_label: "λ (fingers on AB, AE at distance λa from A)".into(),
        y_label: "Q / k".into(),
        series: vec![Series {
            label: "Q(λ), exact geometry".into(),
            points: curve,
            color: "#1f5fbf".into(),
        }],
        markers: vec![Marker {
            x: lam_switch,
            label: format!("farthest vertex C/D → A, λ = {lam_switch:.3}"),
        }],
        annotations: vec![Annotation {
            x: 1.0,
            y: q1.q,
            label: format!("Q(1) = {:.2}k", q1.q),
        }],
        y_from_zero: true,
    };
    let path = out.join("lbr_example1_q_lambda.svg");
    write_text(&path, &plot.to_svg())?;
    outln!("wrote {}", path.display());
    Ok(())
}
