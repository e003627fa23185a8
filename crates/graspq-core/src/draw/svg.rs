//! The SVG text shared by every picture graspq draws (plots, heat maps, views, fixtures):
//! escaping, number formatting, "nice" axis ticks and a small document writer. Plain text, no
//! dependency; coordinates are written with one decimal (a tenth of a pixel).
use std::fmt::Write as _;

/// Escapes text for SVG content and attribute values.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `x` with `digits` decimals, or in scientific notation when fixed decimals would hide it
/// (`|x|` outside `[1e-3, 1e6)`), so that a label reads right in any unit.
pub fn num(x: f64, digits: usize) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{x:.digits$}")
    } else {
        format!("{x:.digits$e}")
    }
}

/// Up to ~6 "nice" tick values (steps of 1, 2, 2.5 or 5 times a power of ten) covering `[lo, hi]`.
pub fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).abs().max(1e-300);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * mag);
    let first = (lo.min(hi) / step).ceil();
    (0..64)
        .map(|i| (first + i as f64) * step)
        .take_while(|t| *t <= lo.max(hi) + 1e-9 * step)
        .map(|t| if t.abs() < 1e-12 * step { 0.0 } else { t })
        .collect()
}

/// A tick label with no more decimals than the step of `steps` (from [`ticks`]) needs.
pub fn tick_label(t: f64, steps: &[f64]) -> String {
    let step = if steps.len() > 1 {
        steps[1] - steps[0]
    } else {
        1.0
    };
    let decimals = (-step.log10()).ceil().max(0.0) as usize + 1;
    let s = format!("{t:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

/// An `#rrggbb` colour.
pub fn hex(rgb: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2])
}

/// An SVG document being written: [`Svg::new`] opens it with a white background,
/// [`Svg::finish`] closes it. Elements are appended as text.
#[derive(Debug, Clone)]
pub struct Svg {
    text: String,
}

impl Svg {
    /// A `width × height` px document (sans-serif, 13 px text) on a white background.
    pub fn new(width: f64, height: f64) -> Svg {
        let mut text = String::new();
        let _ = writeln!(
            text,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.1}" height="{height:.1}" viewBox="0 0 {width:.1} {height:.1}" font-family="sans-serif" font-size="13">"#
        );
        let _ = writeln!(
            text,
            r#"<rect x="0" y="0" width="{width:.1}" height="{height:.1}" fill="white"/>"#
        );
        Svg { text }
    }

    /// Appends raw SVG (one or more complete elements).
    pub fn raw(&mut self, element: &str) {
        self.text.push_str(element);
        if !element.ends_with('\n') {
            self.text.push('\n');
        }
    }

    /// A text element at `(x, y)`; `anchor` is `start`, `middle` or `end`; `attrs` are extra
    /// attributes written as given (e.g. `font-size="16"`); `content` is escaped.
    pub fn text(&mut self, x: f64, y: f64, anchor: &str, attrs: &str, content: &str) {
        let _ = writeln!(
            self.text,
            r#"<text x="{x:.1}" y="{y:.1}" text-anchor="{anchor}" {attrs}>{}</text>"#,
            escape(content)
        );
    }

    /// A line segment.
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), attrs: &str) {
        let _ = writeln!(
            self.text,
            r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" {attrs}/>"#,
            a.0, a.1, b.0, b.1
        );
    }

    /// The document so far, closed.
    pub fn finish(mut self) -> String {
        self.text.push_str("</svg>\n");
        self.text
    }
}

/// `M x y L x y …` of a polyline in px (one decimal), `Z`-closed if `closed`.
pub fn path_data(points: &[(f64, f64)], closed: bool) -> String {
    let mut d = String::with_capacity(12 * points.len());
    for (k, p) in points.iter().enumerate() {
        let _ = write!(
            d,
            "{}{:.1} {:.1}",
            if k == 0 { "M" } else { " L" },
            p.0,
            p.1
        );
    }
    if closed && !points.is_empty() {
        d.push_str(" Z");
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice() {
        let unit = ticks(0.0, 1.0);
        let labels: Vec<String> = unit.iter().map(|&t| tick_label(t, &unit)).collect();
        assert_eq!(labels, ["0", "0.2", "0.4", "0.6", "0.8", "1"]);
        let t = ticks(1.2, 2.4);
        assert!(t.len() >= 3 && t[0] >= 1.2 - 1e-12 && *t.last().unwrap() <= 2.4 + 1e-12);
        let neg = ticks(-11.5, -2.9);
        assert!(neg.iter().all(|v| (-11.5..=-2.9).contains(v)) && neg.len() >= 3);
    }

    #[test]
    fn numbers_and_escapes() {
        assert_eq!(num(1.23456, 3), "1.235");
        assert_eq!(num(1.5e-7, 2), "1.50e-7");
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
        assert_eq!(hex([255, 0, 16]), "#ff0010");
        assert_eq!(
            path_data(&[(0.0, 1.0), (2.26, 3.0)], true),
            "M0.0 1.0 L2.3 3.0 Z"
        );
    }
}
