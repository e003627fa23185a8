//! ZQ Example 1 (section 5, Figs. 3–4): an 80 × 30 × 30 mm cuboid held by two antipodal PCwF
//! couples (`μ = 0.2`) on the midlines of its four long facets, couple 1 moved by `s1` along +x,
//! couple 2 by `s2` along −x, `s1, s2 ∈ [0, 40]` mm on a 21 × 21 grid; `d(0, W_c^1)` and
//! `d(0, W_c^M)` exact and with 4-sided linearised cones.
//!
//! With the invariant `G_i` (eqs. 28–32) the grasp depends on `s1 + s2` only: changing `s1 − s2`
//! translates all four contacts together, and Theorem 1 makes `d` invariant under that frame
//! change. The grid is therefore computed once per distinct `s1 + s2` (41 values) and filled in.
//!
//! Writes the grid as CSV and as Fig. 4's picture: four heat maps (rows: the two criteria, each
//! with one colour scale; columns: exact and 4-sided cones), every minimum marked.
use crate::error::{CliError, Result, write_text};
use graspq_core::draw::{GridAxis, HeatMap, HeatPanel, HeatRow, grid_argmin};
use graspq_core::wrench::{self as w, CuboidTangents as Tangents, zq_cuboid_grasp};

/// The grasp at `(s1, s2)` in mm.
pub fn grasp(s1: f64, s2: f64, tangents: Tangents) -> Result<w::SpatialGrasp> {
    Ok(zq_cuboid_grasp(s1, s2, tangents)?)
}

/// 21 × 21 grids (`grid[i][j]` at `s1 = 2i`, `s2 = 2j` mm) of `w1` and `wm` with the given cone,
/// computed once per distinct `s1 + s2` (module docs).
pub fn grids(tangents: Tangents, cone: w::Cone) -> Result<[Vec<Vec<f64>>; 2]> {
    let o = w::DistanceOptions {
        cone,
        ..Default::default()
    };
    let by_sum: Vec<[f64; 2]> = (0..41)
        .map(|k| {
            let g = grasp(2.0 * k as f64, 0.0, tangents)?;
            Ok([
                g.distance_with(w::Criterion::W1, &o).d,
                g.distance_with(w::Criterion::WM, &o).d,
            ])
        })
        .collect::<Result<_>>()?;
    Ok(std::array::from_fn(|v| {
        (0..21)
            .map(|i| (0..21).map(|j| by_sum[i + j][v]).collect())
            .collect()
    }))
}

/// Mean `|exact − linearised|` over the grid.
pub fn mean_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    let (mut s, mut n) = (0.0, 0);
    for (ra, rb) in a.iter().zip(b) {
        for (x, y) in ra.iter().zip(rb) {
            s += (x - y).abs();
            n += 1;
        }
    }
    s / n as f64
}

/// ZQ Fig. 4 as heat maps: `[w1, wm]` exact and `[l1, lm]` with 4-sided cones (tangent ∥ x).
pub fn fig4(exact: [&[Vec<f64>]; 2], linear: [&[Vec<f64>]; 2]) -> HeatMap {
    let axis = |s: &str| GridAxis {
        label: format!("{s} (mm)"),
        start: 0.0,
        step: 2.0,
    };
    let row = |k: usize, name: &str| HeatRow {
        label: format!("{name} (N·mm)"),
        panels: vec![
            HeatPanel {
                title: format!("{name}, exact cones"),
                values: exact[k].to_vec(),
            },
            HeatPanel {
                title: format!("{name}, 4-sided cones (edges ∥ x)"),
                values: linear[k].to_vec(),
            },
        ],
    };
    HeatMap {
        title: "ZQ Fig. 4: cuboid 80×30×30 mm, four PCwF (μ = 0.2), contacts moved by s1, s2"
            .into(),
        x: axis("s1"),
        y: axis("s2"),
        rows: vec![row(0, "d(0, W_c^1)"), row(1, "d(0, W_c^M)")],
        digits: 4,
        cell_px: 12.0,
    }
}

/// Prints the paper-vs-computed table and writes the grid as CSV and as Fig. 4's heat maps.
pub fn run(out: &std::path::Path) -> Result<()> {
    outln!("\n== ZQ Example 1: cuboid 80x30x30 mm, 4 PCwF (mu = 0.2), 21x21 grid of (s1, s2) ==");
    let [w1, wm] = grids(Tangents::Axis, w::Cone::Exact)?; // exact cones: tangents do not matter
    let lin = w::Cone::Linearised { edges: 4 };
    let [l1, lm] = grids(Tangents::Axis, lin)?;
    // the same argmin as the picture marks
    let no_min = || CliError::Message("the grid has no finite value".into());
    let (i1, j1, v1) = grid_argmin(&w1).ok_or_else(no_min)?;
    let (im, jm, vm) = grid_argmin(&wm).ok_or_else(no_min)?;
    outln!("{:<46} {:>16} {:>22}", "quantity", "paper", "computed");
    outln!(
        "{:<46} {:>16} {:>22}",
        "argmin d(0,W_c^1) (s1, s2) mm",
        "(40, 40)",
        format!("({}, {})", 2 * i1, 2 * j1)
    );
    outln!(
        "{:<46} {:>16} {:>22}",
        "argmin d(0,W_c^M) (s1, s2) mm",
        "(40, 40)",
        format!("({}, {})", 2 * im, 2 * jm)
    );
    outln!(
        "{:<46} {:>16} {:>22}",
        "min d(0,W_c^1), min d(0,W_c^M) N·mm",
        "(plot only)",
        format!("{v1:.4}, {vm:.4}")
    );
    outln!(
        "{:<46} {:>16} {:>22}",
        "|d(0,W_c^1)| < |d(0,W_c^M)| everywhere",
        "yes",
        if w1
            .iter()
            .flatten()
            .zip(wm.iter().flatten())
            .all(|(a, b)| a.abs() < b.abs())
        {
            "yes"
        } else {
            "no"
        }
    );
    let (dl1, dlm) = (mean_difference(&w1, &l1), mean_difference(&wm, &lm));
    outln!(
        "{:<46} {:>16} {:>22}",
        "mean |exact - 4-sided|, W_c^1 (tangent ∥ x)",
        "0.25 N·mm",
        format!("{dl1:.3} N·mm")
    );
    outln!(
        "{:<46} {:>16} {:>22}",
        "mean |exact - 4-sided|, W_c^M (tangent ∥ x)",
        "1.01 N·mm",
        format!("{dlm:.3} N·mm")
    );
    let [d1, dm] = grids(Tangents::Diagonal, lin)?;
    outln!(
        "{:<46} {:>16} {:>22}",
        "mean |exact - 4-sided|, W_c^1 (tangent 45°)",
        "0.25 N·mm",
        format!("{:.3} N·mm", mean_difference(&w1, &d1))
    );
    outln!(
        "{:<46} {:>16} {:>22}",
        "mean |exact - 4-sided|, W_c^M (tangent 45°)",
        "1.01 N·mm",
        format!("{:.3} N·mm", mean_difference(&wm, &dm))
    );
    let path = out.join("zq_example1_grid.csv");
    let mut csv = String::from("s1_mm,s2_mm,d_w1,d_wm,d_w1_lin4,d_wm_lin4\n");
    for i in 0..21 {
        for j in 0..21 {
            csv.push_str(&format!(
                "{},{},{},{},{},{}\n",
                2 * i,
                2 * j,
                w1[i][j],
                wm[i][j],
                l1[i][j],
                lm[i][j]
            ));
        }
    }
    write_text(&path, &csv)?;
    outln!("grid written to {}", path.display());
    let svg = fig4([&w1, &wm], [&l1, &lm]).to_svg()?;
    let path = out.join("zq_example1_fig4.svg");
    write_text(&path, &svg)?;
    outln!("wrote {}", path.display());
    Ok(())
}
