//! A grasp in orthographic views (the picture of ZQ Fig. 5, for any object): per view each
//! body's outline ([`mesh_outline`]: silhouette and creases) over the area it covers
//! ([`mesh_fill`]),
//! every contact as a dot, its inward normal as an arrow pushing onto the surface and its
//! friction cone (half-angle `atan μ`, ZQ eq. 2) as the outline of the projected cone, drawn
//! outside the object with its apex at the contact. Contacts hidden behind a body in a view
//! (a ray toward the viewer hits one) are drawn hollow and dashed. All views share one scale.
//!
//! Element classes, for tools and tests: `g.view` (one per view, `data-view`), `path.silhouette`,
//! `path.crease`, `path.fill`, and per contact and view `circle.contact` (`data-index`,
//! `data-hidden`, `data-x/y/z`), `path.normal`, `polygon.cone`, `text.label`.
use super::colour::{palette, tint};
use super::fill::mesh_fill;
use super::outline::mesh_outline;
use super::project::{ScreenMap, View, convex_hull_2d};
use super::scene::{Body, DrawContact, check_length, check_scene, scene_bounds};
use super::svg::{Svg, escape, hex, num, path_data};
use crate::Result;
use nalgebra::{Point3, Vector3};
use std::fmt::Write as _;

/// Options of [`views_svg`].
#[derive(Debug, Clone, PartialEq)]
pub struct ViewOptions {
    /// Title line.
    pub title: String,
    /// A second line under the title (e.g. the grasp's quality), empty for none.
    pub subtitle: String,
    /// The views, left to right (default: front, top, side).
    pub views: Vec<View>,
    /// Size of each (square) view in px.
    pub panel_px: f64,
    /// Height of the drawn cones and normals in object units (default: 12 % of the scene's
    /// bounding-box diagonal).
    pub cone_length: Option<f64>,
    /// Creases sharper than this (degrees between face normals) are drawn; 180 draws none.
    pub crease_deg: f64,
    /// The length unit, for the scale bar (e.g. `"mm"`); empty for none.
    pub unit: String,
}

impl Default for ViewOptions {
    fn default() -> Self {
        ViewOptions {
            title: "grasp".into(),
            subtitle: String::new(),
            views: View::STANDARD.to_vec(),
            panel_px: 300.0,
            cone_length: None,
            crease_deg: 40.0,
            unit: String::new(),
        }
    }
}

const MARGIN: f64 = 16.0;
const GAP: f64 = 16.0;
const TOP: f64 = 70.0;

/// The bodies and contacts in orthographic views, as an SVG document (see the module docs).
/// Errors: nothing to draw ([`crate::GraspqError::Empty`]), a non-positive `cone_length`,
/// `panel_px` or `crease_deg` out of range ([`crate::GraspqError::OutOfRange`]).
pub fn views_svg(
    bodies: &[Body<'_>],
    contacts: &[DrawContact],
    opts: &ViewOptions,
) -> Result<String> {
    check_scene(bodies, contacts)?;
    check_length("cone_length", opts.cone_length)?;
    check_length("panel_px", Some(opts.panel_px))?;
    if opts.views.is_empty() {
        return Err(crate::GraspqError::Empty {
            item: "views".into(),
            min: 1,
        });
    }
    if !(0.0..=180.0).contains(&opts.crease_deg) {
        return Err(crate::GraspqError::OutOfRange {
            item: "crease_deg".into(),
            index: 0,
            requirement: "in [0, 180]".into(),
            value: opts.crease_deg,
        });
    }
    let (_, _, diag) = scene_bounds(bodies, contacts);
    let len = opts.cone_length.unwrap_or(0.12 * diag);
    // What is drawn besides the bodies' vertices and the contacts: the cones' base discs.
    let mut cone_points: Vec<Point3<f64>> = Vec::new();
    for c in contacts {
        let (base, rho, e1, e2) = c.cone(len);
        for k in 0..16 {
            let t = std::f64::consts::TAU * k as f64 / 16.0;
            cone_points.push(base + (e1 * t.cos() + e2 * t.sin()) * rho);
        }
    }
    let panel = opts.panel_px;
    let pad = 14.0;
    let mut scale = f64::INFINITY;
    let mut boxes = Vec::new();
    for v in &opts.views {
        let mut bx = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        let mut grow = |p: &Point3<f64>| {
            let (x, y) = v.project(p);
            bx = (bx.0.min(x), bx.1.max(x), bx.2.min(y), bx.3.max(y));
        };
        for b in bodies {
            b.mesh.vertices().iter().for_each(&mut grow);
        }
        contacts.iter().for_each(|c| grow(&c.point));
        cone_points.iter().for_each(&mut grow);
        let w = (bx.1 - bx.0).max(bx.3 - bx.2).max(1e-300 * diag);
        scale = scale.min((panel - 2.0 * pad) / w);
        boxes.push(bx);
    }
    if !scale.is_finite() || scale <= 0.0 {
        scale = 1.0;
    }
    let n = opts.views.len() as f64;
    let width = 2.0 * MARGIN + n * panel + (n - 1.0) * GAP;
    let legend_rows = contacts.len() + bodies.len();
    let height = TOP + 22.0 + panel + 16.0 + 18.0 * legend_rows as f64 + MARGIN;
    let mut svg = Svg::new(width, height);
    svg.text(MARGIN, 26.0, "start", r#"font-size="16""#, &opts.title);
    if !opts.subtitle.is_empty() {
        svg.text(MARGIN, 46.0, "start", "", &opts.subtitle);
    }
    let crease = opts.crease_deg.to_radians();
    for (k, (view, bx)) in opts.views.iter().zip(&boxes).enumerate() {
        let left = MARGIN + k as f64 * (panel + GAP);
        let top = TOP + 22.0;
        let (cx, cy) = (0.5 * (bx.0 + bx.1), 0.5 * (bx.2 + bx.3));
        let map = ScreenMap {
            scale,
            x0: cx - 0.5 * panel / scale,
            y1: cy + 0.5 * panel / scale,
            left,
            top,
        };
        let name = match view {
            View::Front => "front",
            View::Top => "top",
            View::Side => "side",
            View::Custom { .. } => "custom",
        };
        svg.text(left, top - 8.0, "start", "", &view.caption());
        svg.raw(&format!(
            r#"<clipPath id="clip{k}"><rect x="{left:.1}" y="{top:.1}" width="{panel:.1}" height="{panel:.1}"/></clipPath>"#
        ));
        svg.raw(&format!(
            r##"<g class="view" data-view="{name}" clip-path="url(#clip{k})"><rect x="{left:.1}" y="{top:.1}" width="{panel:.1}" height="{panel:.1}" fill="#fbfbfb" stroke="#cccccc"/>"##
        ));
        draw_bodies(&mut svg, bodies, view, &map, panel, crease);
        for (i, c) in contacts.iter().enumerate() {
            draw_contact(&mut svg, bodies, c, i, view, &map, len, diag);
        }
        if k == 0 {
            scale_bar(&mut svg, &map, panel, &opts.unit);
        }
        svg.raw("</g>");
    }
    // Legend: contacts, then bodies.
    let mut y = TOP + 22.0 + panel + 24.0;
    for (i, c) in contacts.iter().enumerate() {
        let col = hex(palette(i));
        svg.raw(&format!(
            r#"<circle cx="{:.1}" cy="{:.1}" r="5" fill="{col}"/>"#,
            MARGIN + 5.0,
            y - 4.0
        ));
        svg.text(
            MARGIN + 16.0,
            y,
            "start",
            r#"class="legend""#,
            &format!(
                "{}{}: {} at ({}), inward normal ({})",
                c.label,
                if c.note.is_empty() {
                    String::new()
                } else {
                    format!(" {}", c.note)
                },
                c.model_caption(),
                coords(&c.point.coords, diag, 3),
                coords(&c.normal, 1.0, 3)
            ),
        );
        y += 18.0;
    }
    for (b, body) in bodies.iter().enumerate() {
        svg.raw(&format!(
            r##"<rect x="{:.1}" y="{:.1}" width="10" height="10" fill="{}" stroke="#222222"/>"##,
            MARGIN,
            y - 9.0,
            hex(body_fill(b))
        ));
        svg.text(
            MARGIN + 16.0,
            y,
            "start",
            r#"class="legend""#,
            &format!("{} ({} triangles)", body.label, body.mesh.faces().len()),
        );
        y += 18.0;
    }
    Ok(svg.finish())
}

/// `x, y, z` with `digits` decimals, components below `1e-9 · scale` shown as 0.
fn coords(v: &Vector3<f64>, scale: f64, digits: usize) -> String {
    v.iter()
        .map(|&x| {
            let x = if x.abs() < 1e-9 * scale { 0.0 } else { x };
            let s = num(x, digits);
            match s.strip_prefix('-') {
                Some(r) if r.chars().all(|c| c == '0' || c == '.') => r.to_string(),
                _ => s,
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn body_fill(b: usize) -> [u8; 3] {
    tint(palette(b + 7), 0.8)
}

/// The bodies far to near (painter's order by the centre of their bounds).
fn draw_bodies(
    svg: &mut Svg,
    bodies: &[Body<'_>],
    view: &View,
    map: &ScreenMap,
    panel: f64,
    crease: f64,
) {
    let (_, _, toward) = view.axes();
    let mut order: Vec<(usize, f64)> = bodies
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let (l, h) = b.mesh.bounds();
            (i, nalgebra::center(&l, &h).coords.dot(&toward))
        })
        .collect();
    order.sort_by(|a, b| a.1.total_cmp(&b.1));
    for (b, _) in order {
        let body = &bodies[b];
        let side = panel.round() as usize;
        svg.raw(&format!(
            r#"<path class="fill" data-body="{b}" d="{}" fill="{}" stroke="none"><title>{}</title></path>"#,
            mesh_fill(body.mesh, view, map, side, side),
            hex(body_fill(b)),
            escape(body.label)
        ));
        let (sil, creases) = mesh_outline(body.mesh, view, map, crease);
        let join = |lines: &[Vec<(f64, f64)>]| -> String {
            lines
                .iter()
                .map(|l| path_data(l, false))
                .collect::<Vec<_>>()
                .join(" ")
        };
        if !creases.is_empty() {
            svg.raw(&format!(
                r##"<path class="crease" data-body="{b}" d="{}" fill="none" stroke="#808080" stroke-width="0.7" stroke-linejoin="round"/>"##,
                join(&creases)
            ));
        }
        svg.raw(&format!(
            r##"<path class="silhouette" data-body="{b}" d="{}" fill="none" stroke="#222222" stroke-width="1.3" stroke-linejoin="round"/>"##,
            join(&sil)
        ));
    }
}

/// Whether a body hides the contact from the viewer of `view`.
fn hidden(bodies: &[Body<'_>], c: &DrawContact, toward: &Vector3<f64>, diag: f64) -> bool {
    let origin = c.point - c.normal * (1e-3 * diag);
    bodies
        .iter()
        .any(|b| b.mesh.cast_ray_unchecked(&origin, toward).is_some())
}

#[allow(clippy::too_many_arguments)]
fn draw_contact(
    svg: &mut Svg,
    bodies: &[Body<'_>],
    c: &DrawContact,
    i: usize,
    view: &View,
    map: &ScreenMap,
    len: f64,
    diag: f64,
) {
    let (_, _, toward) = view.axes();
    let hide = hidden(bodies, c, &toward, diag);
    let col = hex(palette(i));
    let dash = if hide {
        r#" stroke-dasharray="4 3""#
    } else {
        ""
    };
    let px = |p: &Point3<f64>| map.px(view.project(p));
    // cone: the hull of the apex and the base circle
    let (base, rho, e1, e2) = c.cone(len);
    let mut pts = vec![px(&c.point)];
    for k in 0..48 {
        let t = std::f64::consts::TAU * k as f64 / 48.0;
        pts.push(px(&(base + (e1 * t.cos() + e2 * t.sin()) * rho)));
    }
    let hull = convex_hull_2d(&pts);
    let mut poly = String::new();
    for p in &hull {
        let _ = write!(poly, "{:.1},{:.1} ", p.0, p.1);
    }
    let opacity = if hide { 0.08 } else { 0.22 };
    svg.raw(&format!(
        r#"<polygon class="cone" data-index="{i}" points="{}" fill="{col}" fill-opacity="{opacity}" stroke="{col}" stroke-width="1"{dash}/>"#,
        poly.trim_end()
    ));
    // normal: from the cone's base centre to the contact, arrowhead at the contact
    let (tail, head) = (px(&base), px(&c.point));
    let (dx, dy) = (head.0 - tail.0, head.1 - tail.1);
    let l = dx.hypot(dy);
    let mut d = format!("M{:.1} {:.1} L{:.1} {:.1}", tail.0, tail.1, head.0, head.1);
    if l > 6.0 {
        let (ux, uy) = (dx / l, dy / l);
        let (bx, by) = (head.0 - 7.0 * ux, head.1 - 7.0 * uy);
        let _ = write!(
            d,
            " M{:.1} {:.1} L{:.1} {:.1} L{:.1} {:.1}",
            bx - 3.5 * uy,
            by + 3.5 * ux,
            head.0,
            head.1,
            bx + 3.5 * uy,
            by - 3.5 * ux
        );
    }
    svg.raw(&format!(
        r#"<path class="normal" data-index="{i}" d="{d}" fill="none" stroke="{col}" stroke-width="1.6"{dash}/>"#
    ));
    let (fill, stroke) = if hide {
        ("white".to_string(), col.clone())
    } else {
        (col.clone(), "white".to_string())
    };
    svg.raw(&format!(
        r#"<circle class="contact" data-index="{i}" data-hidden="{hide}" data-x="{}" data-y="{}" data-z="{}" cx="{:.1}" cy="{:.1}" r="4.5" fill="{fill}" stroke="{stroke}" stroke-width="1.5"{dash}><title>{}</title></circle>"#,
        c.point.x,
        c.point.y,
        c.point.z,
        head.0,
        head.1,
        escape(&format!(
            "{} {}{}",
            c.label,
            c.model_caption(),
            if hide { " (hidden in this view)" } else { "" }
        ))
    ));
    // label beyond the cone's base, or beside the dot when the normal points at the viewer
    let (lx, ly) = if l > 6.0 {
        (tail.0 - 10.0 * dx / l, tail.1 - 10.0 * dy / l)
    } else {
        (head.0 + 8.0, head.1 - 8.0)
    };
    svg.text(
        lx,
        ly + 4.0,
        "middle",
        &format!(r#"class="label" fill="{col}" font-weight="bold""#),
        &c.label,
    );
}

/// A scale bar of a round length in the panel's lower left corner.
fn scale_bar(svg: &mut Svg, map: &ScreenMap, panel: f64, unit: &str) {
    let target = 0.25 * panel / map.scale;
    let mag = 10f64.powf(target.log10().floor());
    let length = [5.0, 2.0, 1.0]
        .iter()
        .map(|m| m * mag)
        .find(|l| *l <= target)
        .unwrap_or(mag);
    let (x0, y) = (map.left + 12.0, map.top + panel - 12.0);
    let x1 = x0 + length * map.scale;
    svg.raw(&format!(
        r##"<path class="scale-bar" d="M{x0:.1} {:.1} V{y:.1} H{x1:.1} V{:.1}" fill="none" stroke="#222222" stroke-width="1.5"/>"##,
        y - 4.0,
        y - 4.0
    ));
    let decimals = (-mag.log10()).round().max(0.0) as usize;
    let mut label = format!("{length:.decimals$}");
    if !unit.is_empty() {
        label = format!("{label} {unit}");
    }
    svg.text(
        0.5 * (x0 + x1),
        y - 7.0,
        "middle",
        r#"class="scale-label""#,
        &label,
    );
}
