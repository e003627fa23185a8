//! Demo section: LBR Example 1 (section IV) — three frictional fingers on a regular pentagon,
//! paper vs computed, and the plot of `Q(λ)` (the paper's Fig. 3b) as an SVG.
//!
//! Exact geometry: pentagon of edge `a = 1`, `k_n = k_t = k = 1`; `A` is opposite the edge `CD`,
//! `x ∥ CD`, the origin at the centre; one finger at the midpoint of `CD`, two on `AB`, `AE` at
//! distance `λa` from `A`. The object's vertices are the five vertices.
use crate::svg::{Annotation, LinePlot, Marker, Series};
use graspq_core::stiffness::{
    PlanarQuality, PlanarStiffness, planar_quality, planar_spring_stiffness,
};
use nalgebra::{Matrix3, Point2, Vector2};
use std::f64::consts::PI;
use std::path::Path;

/// Vertices A, B, C, D, E (clockwise from the top) of the regular pentagon of edge 1.
fn pentagon() -> Vec<Point2<f64>> {
    let r = 0.5 / (PI / 5.0).sin();
    (0..5)
        .map(|i| {
            let t = PI / 2.0 - 2.0 * PI / 5.0 * i as f64;
            Point2::new(r * t.cos(), r * t.sin())
        })
        .collect()
}

fn inward(p: &Point2<f64>, q: &Point2<f64>) -> Vector2<f64> {
    Vector2::new(q.y - p.y, p.x - q.x).normalize()
}

fn stiffness(fingers: &[Point2<f64>], normals: &[Vector2<f64>]) -> Result<Matrix3<f64>, String> {
    planar_spring_stiffness(fingers, normals, &[1.0], &[1.0]).map_err(|e| e.to_string())
}

fn family_k(lambda: f64) -> Result<Matrix3<f64>, String> {
    let v = pentagon();
    let at = |p: &Point2<f64>, q: &Point2<f64>, t: f64| Point2::from(p.coords + (q - p) * t);
    let fingers = [
        at(&v[2], &v[3], 0.5),
        at(&v[0], &v[1], lambda),
        at(&v[0], &v[4], lambda),
    ];
    let normals = [
        inward(&v[2], &v[3]),
        inward(&v[0], &v[1]),
        inward(&v[4], &v[0]),
    ];
    stiffness(&fingers, &normals)
}

fn quality(k: Matrix3<f64>) -> Result<PlanarQuality, String> {
    let ks = PlanarStiffness::new(k).map_err(|e| e.to_string())?;
    planar_quality(&ks, &pentagon()).map_err(|e| e.to_string())
}

/// The λ where the farthest vertex from the centre of compliance switches from C/D to A.
fn switch_lambda() -> Result<f64, String> {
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
pub fn run(out: &Path) -> Result<(), String> {
    let q1 = quality(family_k(1.0)?)?;
    let v = pentagon();
    let acd = [v[0], v[2], v[3]];
    let acd_normals = acd.map(|p| -p.coords.normalize());
    let q_acd = quality(stiffness(&acd, &acd_normals)?)?;
    let gain = 100.0 * (q1.q / q_acd.q - 1.0);
    let lam_switch = switch_lambda()?;
    let (k0, k1) = (family_k(0.0)?, family_k(1.0)?);

    outln!();
    outln!("LBR Example 1 — regular pentagon (edge a), three frictional fingers, k_n = k_t = k");
    outln!("{:<52} {:>12} {:>12}", "quantity", "paper", "computed");
    let row = |name: &str, paper: &str, computed: String| -> Result<(), String> {
        outln!("{name:<52} {paper:>12} {computed:>12}");
        Ok(())
    };
    row(
        "Q at λ = 1 (fingers at mid-CD, B, E)",
        "2.34k",
        format!("{:.4}k", q1.q),
    )?;
    row(
        "Q, Mirtich–Canny fingers at A, C, D",
        "1.98k",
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
    crate::svg::write(&path, &plot.to_svg())?;
    outln!("wrote {}", path.display());
    Ok(())
}
