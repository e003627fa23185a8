//! Heat maps of values on a regular 2-D grid, as ZQ Fig. 4 plots `d(0, W_c^1)` and `d(0, W_c^M)`
//! over `(s1, s2)`: panels in rows, each row sharing one colour scale (viridis, low = dark) drawn
//! as a bar with its values, axes labelled with the grid's parameters, and each panel's minimum
//! marked with its value and coordinates. Hovering a cell shows its value.
//!
//! Element classes, for tools and tests: `g.panel` (`data-row`, `data-col`), `rect.cell`
//! (`data-i`, `data-j`, `data-value`), `g.minimum` (`data-i`, `data-j`, `data-value`) holding
//! `text.min-label`, `g.colourbar` (`data-lo`, `data-hi`).
use super::colour::viridis;
use super::svg::{Svg, escape, hex, tick_label, ticks};
use crate::{GraspqError, Result};
use std::fmt::Write as _;

/// One axis of the grid: index `k` is at `start + k·step`.
#[derive(Debug, Clone, PartialEq)]
pub struct GridAxis {
    /// Caption, e.g. `"s1 (mm)"`.
    pub label: String,
    /// Value at index 0.
    pub start: f64,
    /// Spacing (nonzero).
    pub step: f64,
}

impl GridAxis {
    /// The value at index `k`.
    pub fn at(&self, k: usize) -> f64 {
        self.start + k as f64 * self.step
    }
}

/// One panel: `values[i][j]` at `(x.at(i), y.at(j))`.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatPanel {
    /// Caption above the panel.
    pub title: String,
    /// The grid, `values[i][j]`, `i` along x.
    pub values: Vec<Vec<f64>>,
}

/// A row of panels sharing a colour scale.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatRow {
    /// Caption of the colour scale, e.g. `"d(0, W_c^1) (N·mm)"`.
    pub label: String,
    /// The panels, left to right.
    pub panels: Vec<HeatPanel>,
}

/// A figure of heat maps (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// Title.
    pub title: String,
    /// The grid's first index.
    pub x: GridAxis,
    /// The grid's second index.
    pub y: GridAxis,
    /// Rows of panels.
    pub rows: Vec<HeatRow>,
    /// Decimals of the printed values (minimum labels).
    pub digits: usize,
    /// Size of a cell in px.
    pub cell_px: f64,
}

/// `(i, j, value)` of the smallest finite value of a grid (the first one on ties), if any.
pub fn grid_argmin(values: &[Vec<f64>]) -> Option<(usize, usize, f64)> {
    let mut best: Option<(usize, usize, f64)> = None;
    for (i, row) in values.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            if v.is_finite() && best.is_none_or(|b| v < b.2) {
                best = Some((i, j, v));
            }
        }
    }
    best
}

/// A coordinate with as few decimals as it needs (up to 6).
fn coord(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    if s == "-0" { "0".into() } else { s }
}

impl HeatMap {
    fn check(&self) -> Result<(usize, usize)> {
        if self.rows.is_empty() || self.rows.iter().any(|r| r.panels.is_empty()) {
            return Err(GraspqError::Empty {
                item: "heat map rows".into(),
                min: 1,
            });
        }
        let first = &self.rows[0].panels[0].values;
        let (nx, ny) = (first.len(), first.first().map_or(0, |r| r.len()));
        if nx == 0 || ny == 0 {
            return Err(GraspqError::Empty {
                item: "heat map grid".into(),
                min: 1,
            });
        }
        for (r, row) in self.rows.iter().enumerate() {
            for (c, p) in row.panels.iter().enumerate() {
                if p.values.len() != nx || p.values.iter().any(|col| col.len() != ny) {
                    return Err(GraspqError::Shape {
                        item: format!("rows[{r}].panels[{c}].values"),
                        expected: format!("({nx}, {ny})"),
                        got: format!(
                            "({}, {:?})",
                            p.values.len(),
                            p.values.iter().map(|c| c.len()).collect::<Vec<_>>()
                        ),
                    });
                }
            }
        }
        for (k, v) in [
            self.x.start,
            self.x.step,
            self.y.start,
            self.y.step,
            self.cell_px,
        ]
        .into_iter()
        .enumerate()
        {
            if !v.is_finite() || (k % 2 == 1 && v == 0.0) || (k == 4 && v <= 0.0) {
                return Err(GraspqError::OutOfRange {
                    item: ["x.start", "x.step", "y.start", "y.step", "cell_px"][k].into(),
                    index: 0,
                    requirement: "finite (steps nonzero, cell_px > 0)".into(),
                    value: v,
                });
            }
        }
        Ok((nx, ny))
    }

    /// The figure as an SVG document. Errors: no panels, an empty or ragged grid
    /// ([`GraspqError::Shape`] naming the panel), non-finite or zero axis steps.
    pub fn to_svg(&self) -> Result<String> {
        let (nx, ny) = self.check()?;
        let cell = self.cell_px;
        let (pw, ph) = (nx as f64 * cell, ny as f64 * cell);
        let (left, col_gap, bar_w, bar_space) = (70.0, 80.0, 16.0, 90.0);
        let (title_h, row_head, row_foot) = (46.0, 40.0, 48.0);
        let ncols = self.rows.iter().map(|r| r.panels.len()).max().unwrap_or(1) as f64;
        let width = left + ncols * pw + (ncols - 1.0) * col_gap + 30.0 + bar_w + bar_space;
        let row_h = row_head + ph + row_foot;
        let height = title_h + self.rows.len() as f64 * row_h + 10.0;
        let mut svg = Svg::new(width, height);
        svg.text(left, 28.0, "start", r#"font-size="16""#, &self.title);
        for (r, row) in self.rows.iter().enumerate() {
            let top = title_h + r as f64 * row_h + row_head;
            let finite = row
                .panels
                .iter()
                .flat_map(|p| p.values.iter().flatten())
                .copied()
                .filter(|v| v.is_finite());
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for v in finite {
                lo = lo.min(v);
                hi = hi.max(v);
            }
            let t_of = |v: f64| -> f64 {
                if !v.is_finite() {
                    f64::NAN
                } else if hi > lo {
                    (v - lo) / (hi - lo)
                } else {
                    0.5
                }
            };
            for (c, panel) in row.panels.iter().enumerate() {
                let x0 = left + c as f64 * (pw + col_gap);
                self.panel(&mut svg, panel, r, c, x0, top, &t_of);
            }
            let bx = left + ncols * pw + (ncols - 1.0) * col_gap + 30.0;
            colour_bar(&mut svg, &row.label, lo, hi, bx, top, bar_w, ph);
        }
        Ok(svg.finish())
    }

    #[allow(clippy::too_many_arguments)]
    fn panel(
        &self,
        svg: &mut Svg,
        panel: &HeatPanel,
        r: usize,
        c: usize,
        x0: f64,
        top: f64,
        t_of: &dyn Fn(f64) -> f64,
    ) {
        let cell = self.cell_px;
        let (nx, ny) = (panel.values.len(), panel.values[0].len());
        let (pw, ph) = (nx as f64 * cell, ny as f64 * cell);
        let px = |i: usize| x0 + i as f64 * cell;
        let py = |j: usize| top + (ny - 1 - j) as f64 * cell;
        svg.text(
            x0,
            top - 24.0,
            "start",
            r#"font-weight="bold""#,
            &panel.title,
        );
        let mut s = String::with_capacity(nx * ny * 160);
        let _ = writeln!(
            s,
            r#"<g class="panel" data-row="{r}" data-col="{c}" shape-rendering="crispEdges">"#
        );
        for (i, col) in panel.values.iter().enumerate() {
            for (j, &v) in col.iter().enumerate() {
                let _ = writeln!(
                    s,
                    r#"<rect class="cell" data-i="{i}" data-j="{j}" data-value="{v}" x="{:.1}" y="{:.1}" width="{cell:.1}" height="{cell:.1}" fill="{}"><title>({}, {}): {}</title></rect>"#,
                    px(i),
                    py(j),
                    hex(viridis(t_of(v))),
                    coord(self.x.at(i)),
                    coord(self.y.at(j)),
                    if v.is_finite() {
                        format!("{v:.prec$}", prec = self.digits)
                    } else {
                        "not finite".into()
                    }
                );
            }
        }
        s.push_str("</g>\n");
        svg.raw(&s);
        svg.raw(&format!(
            r#"<rect x="{x0:.1}" y="{top:.1}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="black"/>"#
        ));
        // axes: ticks at nice grid values, labels with the grid's parameters
        let (xa, xb) = (self.x.at(0), self.x.at(nx - 1));
        let xt = ticks(xa.min(xb), xa.max(xb));
        for &t in &xt {
            let x = x0 + ((t - self.x.start) / self.x.step + 0.5) * cell;
            svg.line((x, top + ph), (x, top + ph + 5.0), r#"stroke="black""#);
            svg.text(x, top + ph + 18.0, "middle", "", &tick_label(t, &xt));
        }
        svg.text(x0 + 0.5 * pw, top + ph + 36.0, "middle", "", &self.x.label);
        let (ya, yb) = (self.y.at(0), self.y.at(ny - 1));
        let yt = ticks(ya.min(yb), ya.max(yb));
        for &t in &yt {
            let y = top + ph - ((t - self.y.start) / self.y.step + 0.5) * cell;
            svg.line((x0 - 5.0, y), (x0, y), r#"stroke="black""#);
            svg.text(x0 - 8.0, y + 4.0, "end", "", &tick_label(t, &yt));
        }
        let yl = top + 0.5 * ph;
        svg.text(
            x0 - 44.0,
            yl,
            "middle",
            &format!(r#"transform="rotate(-90 {:.1} {yl:.1})""#, x0 - 44.0),
            &self.y.label,
        );
        if let Some((i, j, v)) = grid_argmin(&panel.values) {
            let (cx, cy) = (px(i) + 0.5 * cell, py(j) + 0.5 * cell);
            let label = format!(
                "min {v:.prec$} at ({}, {})",
                coord(self.x.at(i)),
                coord(self.y.at(j)),
                prec = self.digits
            );
            svg.raw(&format!(
                r##"<g class="minimum" data-i="{i}" data-j="{j}" data-value="{v}"><circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="none" stroke="white" stroke-width="3"/><circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="none" stroke="#e31a1c" stroke-width="1.5"/><text class="min-label" x="{x0:.1}" y="{:.1}">{}</text></g>"##,
                0.9 * cell,
                0.9 * cell,
                top - 8.0,
                escape(&label)
            ));
        }
    }
}

/// A vertical colour bar from `lo` (bottom) to `hi` (top) with ticks and its caption.
#[allow(clippy::too_many_arguments)]
fn colour_bar(svg: &mut Svg, label: &str, lo: f64, hi: f64, x: f64, top: f64, w: f64, h: f64) {
    let steps = 64;
    let mut s = format!(
        r#"<g class="colourbar" data-lo="{lo}" data-hi="{hi}" shape-rendering="crispEdges">"#
    );
    for k in 0..steps {
        let t0 = k as f64 / steps as f64;
        let y = top + h * (1.0 - (k + 1) as f64 / steps as f64);
        let _ = write!(
            s,
            r#"<rect x="{x:.1}" y="{y:.2}" width="{w:.1}" height="{:.2}" fill="{}"/>"#,
            h / steps as f64 + 0.05,
            hex(viridis(t0 + 0.5 / steps as f64))
        );
    }
    s.push_str("</g>");
    svg.raw(&s);
    svg.raw(&format!(
        r#"<rect x="{x:.1}" y="{top:.1}" width="{w:.1}" height="{h:.1}" fill="none" stroke="black"/>"#
    ));
    if lo.is_finite() && hi > lo {
        let t = ticks(lo, hi);
        for &v in &t {
            let y = top + h * (1.0 - (v - lo) / (hi - lo));
            svg.line((x + w, y), (x + w + 5.0, y), r#"stroke="black""#);
            svg.text(x + w + 8.0, y + 4.0, "start", "", &tick_label(v, &t));
        }
    } else if lo.is_finite() {
        svg.text(x + w + 8.0, top + 0.5 * h, "start", "", &coord(lo));
    }
    let cx = x + w + 62.0;
    let cy = top + 0.5 * h;
    svg.text(
        cx,
        cy,
        "middle",
        &format!(r#"transform="rotate(-90 {cx:.1} {cy:.1})""#),
        label,
    );
}
