//! A line chart (LBR Fig. 3b's `Q(λ)`, and any curve a subcommand plots): axes, nice ticks, a
//! legend, dashed vertical markers and labelled points.
use super::svg::{escape, tick_label, ticks};
use std::fmt::Write as _;

/// One polyline of a [`LinePlot`].
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// `(x, y)` points in data coordinates, drawn in order.
    pub points: Vec<(f64, f64)>,
    /// Any SVG colour.
    pub color: String,
}

/// A vertical dashed line at `x` with a caption.
#[derive(Debug, Clone)]
pub struct Marker {
    /// Data x.
    pub x: f64,
    /// Caption drawn at the top.
    pub label: String,
}

/// A dot at `(x, y)` with a caption.
#[derive(Debug, Clone)]
pub struct Annotation {
    /// Data x.
    pub x: f64,
    /// Data y.
    pub y: f64,
    /// Caption next to the dot.
    pub label: String,
}

/// A line chart.
#[derive(Debug, Clone, Default)]
pub struct LinePlot {
    /// Title above the chart.
    pub title: String,
    /// Caption of the x axis.
    pub x_label: String,
    /// Caption of the y axis.
    pub y_label: String,
    /// The polylines.
    pub series: Vec<Series>,
    /// Vertical markers.
    pub markers: Vec<Marker>,
    /// Labelled points.
    pub annotations: Vec<Annotation>,
    /// Forces the y range to include 0.
    pub y_from_zero: bool,
}

impl LinePlot {
    /// The chart as an SVG document (800×500).
    pub fn to_svg(&self) -> String {
        let (w, h) = (800.0, 500.0);
        let (left, right, top, bottom) = (80.0, 30.0, 50.0, 60.0);
        let all = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .chain(self.annotations.iter().map(|a| (a.x, a.y)));
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for (x, y) in all.filter(|p| p.0.is_finite() && p.1.is_finite()) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !x0.is_finite() {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if self.y_from_zero {
            y0 = y0.min(0.0);
        }
        let pad = 0.05 * (y1 - y0).max(1e-9);
        y1 += pad;
        if !self.y_from_zero {
            y0 -= pad;
        }
        if x1 <= x0 {
            x1 = x0 + 1.0;
        }
        let sx = |x: f64| left + (x - x0) / (x1 - x0) * (w - left - right);
        let sy = |y: f64| h - bottom - (y - y0) / (y1 - y0) * (h - top - bottom);
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="13">"#
        );
        let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
        let _ = writeln!(
            s,
            r#"<text x="{}" y="28" text-anchor="middle" font-size="16">{}</text>"#,
            w / 2.0,
            escape(&self.title)
        );
        // Axes and ticks.
        let _ = writeln!(
            s,
            r#"<path d="M{l} {t} V{b} H{r}" fill="none" stroke="black"/>"#,
            l = left,
            t = top,
            b = h - bottom,
            r = w - right
        );
        let x_ticks = ticks(x0, x1);
        for &t in &x_ticks {
            let x = sx(t);
            let _ = writeln!(
                s,
                r#"<line x1="{x:.2}" y1="{b}" x2="{x:.2}" y2="{b2}" stroke="black"/><text x="{x:.2}" y="{ty}" text-anchor="middle">{}</text>"#,
                tick_label(t, &x_ticks),
                b = h - bottom,
                b2 = h - bottom + 5.0,
                ty = h - bottom + 20.0
            );
        }
        let y_ticks = ticks(y0, y1);
        for &t in &y_ticks {
            let y = sy(t);
            let _ = writeln!(
                s,
                r##"<line x1="{l2}" y1="{y:.2}" x2="{r}" y2="{y:.2}" stroke="#e0e0e0"/><text x="{tx}" y="{ty:.2}" text-anchor="end">{}</text>"##,
                tick_label(t, &y_ticks),
                l2 = left,
                r = w - right,
                tx = left - 8.0,
                ty = y + 4.0
            );
        }
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            (left + w - right) / 2.0,
            h - 15.0,
            escape(&self.x_label)
        );
        let _ = writeln!(
            s,
            r#"<text x="20" y="{y}" text-anchor="middle" transform="rotate(-90 20 {y})">{}</text>"#,
            escape(&self.y_label),
            y = (top + h - bottom) / 2.0
        );
        for m in &self.markers {
            let x = sx(m.x);
            let _ = writeln!(
                s,
                r##"<line x1="{x:.2}" y1="{t}" x2="{x:.2}" y2="{b}" stroke="#888" stroke-dasharray="5,4"/><text x="{tx:.2}" y="{ty}" fill="#555">{}</text>"##,
                escape(&m.label),
                t = top,
                b = h - bottom,
                tx = x + 4.0,
                ty = top + 14.0
            );
        }
        for (i, ser) in self.series.iter().enumerate() {
            let d: Vec<String> = ser
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .enumerate()
                .map(|(j, p)| {
                    format!(
                        "{}{:.2} {:.2}",
                        if j == 0 { "M" } else { "L" },
                        sx(p.0),
                        sy(p.1)
                    )
                })
                .collect();
            let _ = writeln!(
                s,
                r#"<path d="{}" fill="none" stroke="{}" stroke-width="2"/>"#,
                d.join(" "),
                escape(&ser.color)
            );
            let ly = top + 10.0 + 18.0 * i as f64;
            let lx = w - right - 220.0;
            let _ = writeln!(
                s,
                r#"<line x1="{lx}" y1="{ly}" x2="{lx2}" y2="{ly}" stroke="{c}" stroke-width="2"/><text x="{tx}" y="{ty}">{}</text>"#,
                escape(&ser.label),
                lx2 = lx + 24.0,
                c = escape(&ser.color),
                tx = lx + 30.0,
                ty = ly + 4.0
            );
        }
        for a in &self.annotations {
            let _ = writeln!(
                s,
                r#"<circle cx="{x:.2}" cy="{y:.2}" r="4" fill="black"/><text x="{tx:.2}" y="{ty:.2}">{}</text>"#,
                escape(&a.label),
                x = sx(a.x),
                y = sy(a.y),
                tx = sx(a.x) - 8.0,
                ty = sy(a.y) + 18.0
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_is_well_formed() {
        let p = LinePlot {
            title: "a < b".into(),
            series: vec![Series {
                label: "Q".into(),
                points: vec![(0.0, 1.0), (1.0, 2.0)],
                color: "blue".into(),
            }],
            markers: vec![Marker {
                x: 0.5,
                label: "m".into(),
            }],
            ..Default::default()
        };
        let s = p.to_svg();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        assert!(s.contains("a &lt; b") && s.contains("M80.00"));
    }
}
