//! The pictures as documents: the SVGs of `graspq::draw` parse as XML and hold the expected
//! elements at the expected places (contacts where the views project them, cones of half-angle
//! atan μ, the outline of the object, heat-map colours monotone in the value and the minimum
//! marked at the grid's argmin); the PLY's header matches its body and its markers sit on the
//! contacts.
use graspq::GraspqError;
use graspq::draw::{
    self, Body, DrawContact, GridAxis, HeatMap, HeatPanel, HeatRow, PlyOptions, View, ViewOptions,
    luminance, viridis,
};
use graspq::grasp_search::zq_hammer;
use graspq::mesh::{Cuboid, Ellipsoid, Mesh, Surface};
use graspq::wrench::ContactModel;
use nalgebra::{Point3, Vector3};
use roxmltree::{Document, Node};

fn parse(svg: &str) -> Document<'_> {
    let doc = Document::parse(svg).unwrap_or_else(|e| panic!("not XML: {e}\n{svg:.2000}"));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc
}

fn class<'a, 'i>(doc: &'a Document<'i>, name: &str, class: &str) -> Vec<Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| n.tag_name().name() == name && n.attribute("class") == Some(class))
        .collect()
}

fn attr(n: &Node, a: &str) -> f64 {
    n.attribute(a)
        .unwrap_or_else(|| panic!("no {a} in {n:?}"))
        .parse()
        .unwrap()
}

/// The `g.view` ancestor's `data-view` of a node.
fn view_of<'a>(n: &Node<'a, '_>) -> &'a str {
    n.ancestors()
        .find(|a| a.attribute("class") == Some("view"))
        .and_then(|a| a.attribute("data-view"))
        .expect("inside a view")
}

/// Points of an SVG path's `d` (M/L/H/V absolute commands only, as graspq writes them).
fn path_points(d: &str) -> Vec<(f64, f64)> {
    let mut pts = Vec::new();
    let mut cur = (0.0, 0.0);
    let toks: Vec<&str> = d.split_whitespace().collect();
    let mut k = 0;
    while k < toks.len() {
        let t = toks[k];
        let (cmd, rest) = t.split_at(1);
        match cmd {
            "M" | "L" => {
                cur = (rest.parse().unwrap(), toks[k + 1].parse().unwrap());
                k += 2;
            }
            "H" => {
                cur.0 = rest.parse().unwrap();
                k += 1;
            }
            "V" => {
                cur.1 = rest.parse().unwrap();
                k += 1;
            }
            "Z" => {
                k += 1;
                continue;
            }
            _ => panic!("unexpected path token {t}"),
        }
        pts.push(cur);
    }
    pts
}

fn polygon_points(n: &Node) -> Vec<(f64, f64)> {
    n.attribute("points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// ZQ Example 1's cuboid (80 × 30 × 30 mm) and its four PCwF contacts at s1 = s2 = 20 mm.
fn cuboid_grasp(mu: f64) -> (Mesh, Vec<DrawContact>) {
    let mesh = Cuboid::new(Point3::origin(), Vector3::new(40.0, 15.0, 15.0))
        .unwrap()
        .to_mesh(4)
        .unwrap();
    let m = ContactModel::Pcwf { mu };
    let at = [
        (Point3::new(20.0, 15.0, 0.0), -Vector3::y()),
        (Point3::new(20.0, -15.0, 0.0), Vector3::y()),
        (Point3::new(-20.0, 0.0, 15.0), -Vector3::z()),
        (Point3::new(-20.0, 0.0, -15.0), Vector3::z()),
    ];
    let contacts = at
        .iter()
        .enumerate()
        .map(|(i, (p, n))| DrawContact::new(i, *p, *n, m).unwrap())
        .collect();
    (mesh, contacts)
}

#[test]
fn views_put_each_contact_where_the_view_projects_it() {
    let (mesh, contacts) = cuboid_grasp(0.5);
    let bodies = [Body {
        mesh: &mesh,
        label: "cuboid <80 × 30 × 30>",
    }];
    let svg = draw::views_svg(&bodies, &contacts, &ViewOptions::default()).unwrap();
    let doc = parse(&svg);
    let views: Vec<&str> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("view"))
        .map(|n| n.attribute("data-view").unwrap())
        .collect();
    assert_eq!(views, ["front", "top", "side"]);
    let dots = class(&doc, "circle", "contact");
    assert_eq!(dots.len(), 4 * 3, "one dot per contact and view");
    for (name, view) in ["front", "top", "side"].iter().zip(View::STANDARD) {
        let here: Vec<&Node> = dots.iter().filter(|n| view_of(n) == *name).collect();
        let idx: Vec<f64> = here.iter().map(|n| attr(n, "data-index")).collect();
        assert_eq!(idx, [0.0, 1.0, 2.0, 3.0]);
        // px = a + s·x, py = b − s·y with one scale s for all views: fit on two contacts whose
        // projections differ in both coordinates, check all
        let proj: Vec<(f64, f64)> = contacts.iter().map(|c| view.project(&c.point)).collect();
        let px: Vec<(f64, f64)> = here
            .iter()
            .map(|n| (attr(n, "cx"), attr(n, "cy")))
            .collect();
        let (p, q) = (0..4)
            .flat_map(|a| (0..4).map(move |b| (a, b)))
            .find(|&(a, b)| {
                (proj[a].0 - proj[b].0).abs() > 1.0 && (proj[a].1 - proj[b].1).abs() > 1.0
            })
            .expect("two contacts apart in both screen axes");
        let s = (px[q].0 - px[p].0) / (proj[q].0 - proj[p].0);
        let s_y = -(px[q].1 - px[p].1) / (proj[q].1 - proj[p].1);
        assert!(
            s > 0.0 && (s - s_y).abs() < 0.01 * s,
            "{name}: {s} vs {s_y}"
        );
        for k in 0..4 {
            let want = (
                px[p].0 + s * (proj[k].0 - proj[p].0),
                px[p].1 - s * (proj[k].1 - proj[p].1),
            );
            assert!(
                (want.0 - px[k].0).abs() < 0.2 && (want.1 - px[k].1).abs() < 0.2,
                "{name} C{}: {want:?} vs {:?}",
                k + 1,
                px[k]
            );
        }
        // the cuboid's outline is its 80 × 30 rectangle in this scale (front, top) or the
        // 30 × 30 square (side)
        let sil = class(&doc, "path", "silhouette");
        let sil = sil.iter().find(|n| view_of(n) == *name).unwrap();
        let pts = path_points(sil.attribute("d").unwrap());
        let w = pts.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max)
            - pts.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let h = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max)
            - pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let (ew, eh) = if *name == "side" {
            (30.0, 30.0)
        } else {
            (80.0, 30.0)
        };
        assert!(
            (w - ew * s).abs() < 0.3 && (h - eh * s).abs() < 0.3,
            "{name}: {w} × {h}"
        );
    }
    // hidden from the viewer: the front view looks from −y, the top view from +z; in the side
    // view (from +x) all four lie on the outline, so none is hidden
    let hidden = |view: &str, i: usize| -> bool {
        let n = dots
            .iter()
            .find(|n| view_of(n) == view && attr(n, "data-index") == i as f64)
            .unwrap();
        n.attribute("data-hidden") == Some("true")
    };
    assert!(hidden("front", 0) && !hidden("front", 1));
    assert!(!hidden("top", 2) && hidden("top", 3));
    assert!((0..4).all(|i| !hidden("side", i)));
    assert!(!hidden("front", 2) && !hidden("top", 0));
    // legend and labels; the body's label is escaped
    assert_eq!(class(&doc, "text", "label").len(), 12);
    assert!(svg.contains("cuboid &lt;80 × 30 × 30&gt;"));
}

#[test]
fn cones_open_at_atan_mu_around_the_outward_normal() {
    for mu in [0.2, 0.5, 1.0] {
        let (mesh, contacts) = cuboid_grasp(mu);
        let bodies = [Body {
            mesh: &mesh,
            label: "cuboid",
        }];
        let opts = ViewOptions {
            cone_length: Some(20.0),
            ..Default::default()
        };
        let doc_text = draw::views_svg(&bodies, &contacts, &opts).unwrap();
        let doc = parse(&doc_text);
        // C3 at the top face, normal −z: in the front view its cone's axis lies in the picture
        // plane, pointing up (outward); its outline is a triangle with an apex angle 2 atan μ
        let cone = class(&doc, "polygon", "cone")
            .into_iter()
            .find(|n| view_of(n) == "front" && attr(n, "data-index") == 2.0)
            .unwrap();
        let dot = class(&doc, "circle", "contact")
            .into_iter()
            .find(|n| view_of(n) == "front" && attr(n, "data-index") == 2.0)
            .unwrap();
        let apex = (attr(&dot, "cx"), attr(&dot, "cy"));
        let pts = polygon_points(&cone);
        let mut widest: f64 = 0.0;
        let mut height: f64 = 0.0;
        for p in &pts {
            let (dx, up) = (p.0 - apex.0, apex.1 - p.1);
            assert!(up > -0.2, "the cone opens outward (up): {p:?}");
            if up > 1.0 {
                widest = widest.max(dx.abs().atan2(up));
            }
            height = height.max(up);
        }
        assert!(
            (widest - mu.atan()).abs() < 0.02,
            "μ = {mu}: half-angle {widest} vs {}",
            mu.atan()
        );
        // the normal arrow ends at the dot, from the cone's base centre
        let normal = class(&doc, "path", "normal")
            .into_iter()
            .find(|n| view_of(n) == "front" && attr(n, "data-index") == 2.0)
            .unwrap();
        let np = path_points(normal.attribute("d").unwrap());
        assert!((np[1].0 - apex.0).abs() < 0.2 && (np[1].1 - apex.1).abs() < 0.2);
        assert!((np[0].0 - apex.0).abs() < 0.2 && (apex.1 - np[0].1 - height).abs() < 0.5);
    }
}

#[test]
fn a_hundred_thousand_triangles_make_a_small_picture() {
    // a bumpy ellipsoid of ~115k triangles: the outline follows the resolution of the picture
    let e = Ellipsoid::new(Point3::origin(), Vector3::new(3.0, 2.0, 1.0)).unwrap();
    let smooth = e.to_mesh(240).unwrap();
    let bumpy: Vec<Point3<f64>> = smooth
        .vertices()
        .iter()
        .map(|p| {
            let w = 1.0 + 0.01 * (17.0 * p.x).sin() * (13.0 * p.y).cos() * (11.0 * p.z).sin();
            Point3::from(p.coords * w)
        })
        .collect();
    let faces = smooth
        .faces()
        .iter()
        .map(|f| f.map(|i| i as usize))
        .collect();
    let mesh = Mesh::new(bumpy, faces).unwrap();
    assert!(mesh.faces().len() > 100_000, "{}", mesh.faces().len());
    let c = DrawContact::new(
        0,
        Point3::new(3.0, 0.0, 0.0),
        -Vector3::x(),
        ContactModel::Fpc,
    )
    .unwrap();
    let bodies = [Body {
        mesh: &mesh,
        label: "bumpy",
    }];
    let svg = draw::views_svg(&bodies, &[c], &ViewOptions::default()).unwrap();
    parse(&svg);
    assert!(svg.len() < 400_000, "{} bytes", svg.len());
}

#[test]
fn the_hammer_head_is_the_ellipsoid_capped_by_the_spheres() {
    let h = zq_hammer();
    let parts: Vec<_> = h[..3].iter().map(|c| c.surface.clone()).collect();
    let head = draw::solid_mesh(&parts, 48).unwrap();
    let (lo, hi) = head.bounds();
    // the caps: the spheres' poles at z = ±(100 − 68); the sides: the ellipsoid's equator r = 20
    assert!(
        (hi.z - 32.0).abs() < 1e-9 && (lo.z + 32.0).abs() < 1e-9,
        "{lo} {hi}"
    );
    assert!(
        (hi.x - 20.0).abs() < 1e-9 && (lo.y + 20.0).abs() < 1e-9,
        "{lo} {hi}"
    );
    // every vertex on one of the three surfaces and inside the other two
    for v in head.vertices() {
        let s1 = (v - Point3::new(0.0, 0.0, -68.0)).norm() / 100.0;
        let s2 = (v - Point3::new(0.0, 0.0, 68.0)).norm() / 100.0;
        let s3 = v
            .coords
            .component_div(&Vector3::new(20.0, 20.0, 50.0))
            .norm();
        let m = s1.max(s2).max(s3);
        assert!((m - 1.0).abs() < 1e-9, "{v}: {s1} {s2} {s3}");
    }
}

/// The PLY's header and body: `(vertices, faces, comments)`.
#[allow(clippy::type_complexity)]
fn parse_ply(text: &str) -> (Vec<([f64; 3], [u8; 3])>, Vec<Vec<usize>>, Vec<String>) {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("ply"));
    assert_eq!(lines.next(), Some("format ascii 1.0"));
    let (mut nv, mut nf, mut comments) = (None, None, Vec::new());
    let mut props = Vec::new();
    for l in lines.by_ref() {
        if l == "end_header" {
            break;
        }
        let w: Vec<&str> = l.split_whitespace().collect();
        match w[0] {
            "comment" => comments.push(l["comment ".len()..].to_string()),
            "element" if w[1] == "vertex" => nv = Some(w[2].parse::<usize>().unwrap()),
            "element" if w[1] == "face" => nf = Some(w[2].parse::<usize>().unwrap()),
            "property" => props.push(w[1..].join(" ")),
            _ => panic!("unexpected header line {l}"),
        }
    }
    assert_eq!(
        props,
        [
            "float x",
            "float y",
            "float z",
            "uchar red",
            "uchar green",
            "uchar blue",
            "list uchar int vertex_indices"
        ]
    );
    let (nv, nf) = (nv.unwrap(), nf.unwrap());
    let body: Vec<&str> = lines.collect();
    assert_eq!(body.len(), nv + nf, "the header's counts are the body's");
    let vertices = body[..nv]
        .iter()
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(w.len(), 6, "{l}");
            let p = [0, 1, 2].map(|k| w[k].parse::<f64>().unwrap());
            assert!(p.iter().all(|x| x.is_finite()), "{l}");
            (p, [3, 4, 5].map(|k| w[k].parse::<u8>().unwrap()))
        })
        .collect();
    let faces = body[nv..]
        .iter()
        .map(|l| {
            let w: Vec<usize> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            assert_eq!(w[0], w.len() - 1, "{l}");
            assert!(w[1..].iter().all(|&i| i < nv), "index out of range: {l}");
            w[1..].to_vec()
        })
        .collect();
    (vertices, faces, comments)
}

/// `a..b` of a comment's `word a..b`.
fn range(comment: &str, word: &str) -> std::ops::Range<usize> {
    let at = comment.find(word).unwrap() + word.len() + 1;
    let r = comment[at..].split([',', ' ']).next().unwrap();
    let (a, b) = r.split_once("..").unwrap();
    a.parse().unwrap()..b.parse().unwrap()
}

#[test]
fn ply_markers_sit_on_the_contacts_and_cones_open_at_atan_mu() {
    let (mesh, mut contacts) = cuboid_grasp(0.5);
    contacts[3].model = ContactModel::Fpc;
    let bodies = [Body {
        mesh: &mesh,
        label: "cuboid",
    }];
    let opts = PlyOptions {
        cone_length: Some(10.0),
        ..Default::default()
    };
    let text = draw::ply(&bodies, &contacts, &opts).unwrap();
    let (v, f, comments) = parse_ply(&text);
    let body = comments.iter().find(|c| c.starts_with("body 0")).unwrap();
    assert_eq!(range(body, "vertices"), 0..mesh.vertices().len());
    assert_eq!(range(body, "faces"), 0..mesh.faces().len());
    for (i, c) in contacts.iter().enumerate() {
        let line = comments
            .iter()
            .find(|l| l.starts_with(&format!("contact {i} ")))
            .unwrap();
        let marker = range(line, "marker vertices");
        assert_eq!(marker.len(), 12);
        let mean = marker
            .clone()
            .map(|k| Vector3::from(v[k].0))
            .sum::<Vector3<f64>>()
            / 12.0;
        assert!((mean - c.point.coords).norm() < 1e-4, "C{}: {mean}", i + 1);
        // one colour per contact marker
        assert!(marker.clone().all(|k| v[k].1 == v[marker.start].1));
        let cone = range(line, "cone vertices");
        let apex = Vector3::from(v[cone.start].0);
        let centre = Vector3::from(v[cone.end - 1].0);
        assert!((apex - c.point.coords).norm() < 1e-4);
        // base centre 10 along the outward normal, base radius 10 μ (a needle for FPC)
        assert!((centre - (c.point.coords - c.normal * 10.0)).norm() < 1e-4);
        let want = if i == 3 { 10.0 * draw::NEEDLE_TAN } else { 5.0 };
        for (p, _) in &v[cone.start + 1..cone.end - 1] {
            let r = (Vector3::from(*p) - centre).norm();
            assert!((r - want).abs() < 1e-4, "C{}: {r}", i + 1);
        }
    }
    assert!(f.iter().all(|t| t.len() == 3));
}

/// A 9 × 7 grid with its minimum at (i, j) = (6, 2), and a shifted copy.
fn bowl(shift: f64) -> Vec<Vec<f64>> {
    (0..9)
        .map(|i| {
            (0..7)
                .map(|j| {
                    ((i as f64 - 6.0).powi(2) + 2.0 * (j as f64 - 2.0).powi(2)) / 3.0 - 7.0 + shift
                })
                .collect()
        })
        .collect()
}

#[test]
fn heat_maps_colour_by_value_and_mark_the_minimum() {
    let panel = |t: &str, shift: f64| HeatPanel {
        title: t.into(),
        values: bowl(shift),
    };
    let map = HeatMap {
        title: "bowls & co".into(),
        x: GridAxis {
            label: "s1 (mm)".into(),
            start: 0.0,
            step: 5.0,
        },
        y: GridAxis {
            label: "s2 (mm)".into(),
            start: -3.0,
            step: 0.5,
        },
        rows: vec![
            HeatRow {
                label: "a".into(),
                panels: vec![panel("a exact", 0.0), panel("a linear", 1.5)],
            },
            HeatRow {
                label: "b".into(),
                panels: vec![panel("b exact", 10.0), panel("b linear", -2.0)],
            },
        ],
        digits: 4,
        cell_px: 10.0,
    };
    let svg = map.to_svg().unwrap();
    let doc = parse(&svg);
    let panels: Vec<Node> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("panel"))
        .collect();
    assert_eq!(panels.len(), 4);
    let minima = class(&doc, "g", "minimum");
    assert_eq!(minima.len(), 4);
    for (k, p) in panels.iter().enumerate() {
        let row = attr(p, "data-row") as usize;
        let cells: Vec<Node> = p
            .descendants()
            .filter(|n| n.attribute("class") == Some("cell"))
            .collect();
        assert_eq!(cells.len(), 9 * 7);
        // the colour is viridis of the value on the row's shared scale
        let all: Vec<f64> = map.rows[row]
            .panels
            .iter()
            .flat_map(|p| p.values.iter().flatten().copied())
            .collect();
        let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut by_value: Vec<(f64, f64)> = cells
            .iter()
            .map(|c| {
                let v = attr(c, "data-value");
                let fill = c.attribute("fill").unwrap();
                let rgb = [1, 3, 5].map(|k| u8::from_str_radix(&fill[k..k + 2], 16).unwrap());
                assert_eq!(rgb, viridis((v - lo) / (hi - lo)), "{v}");
                (v, luminance(rgb))
            })
            .collect();
        by_value.sort_by(|a, b| a.0.total_cmp(&b.0));
        for w in by_value.windows(2) {
            assert!(w[1].1 >= w[0].1 - 0.5, "luminance falls from {w:?}");
        }
        // larger s2 (j) is higher up; larger s1 (i) further right
        let at = |i: usize, j: usize| {
            let c = cells
                .iter()
                .find(|c| attr(c, "data-i") == i as f64 && attr(c, "data-j") == j as f64)
                .unwrap();
            (attr(c, "x"), attr(c, "y"))
        };
        assert!(at(1, 0).0 > at(0, 0).0 && at(0, 1).1 < at(0, 0).1);
        // the panels' minimum markers, in the same order
        let min = &minima[k];
        assert_eq!((attr(min, "data-i"), attr(min, "data-j")), (6.0, 2.0));
        let v = attr(min, "data-value");
        let label = min
            .descendants()
            .find(|n| n.attribute("class") == Some("min-label"))
            .unwrap()
            .text()
            .unwrap();
        // s1 = 6·5 = 30, s2 = −3 + 2·0.5 = −2
        assert_eq!(label, format!("min {v:.4} at (30, -2)"));
    }
    assert_eq!(
        doc.descendants()
            .filter(|n| n.attribute("class") == Some("colourbar"))
            .count(),
        2
    );
    assert!(svg.contains("bowls &amp; co"));
}

#[test]
fn bad_pictures_are_errors_that_name_the_input() {
    let (mesh, contacts) = cuboid_grasp(0.5);
    let bodies = [Body {
        mesh: &mesh,
        label: "cuboid",
    }];
    let e = draw::views_svg(&[], &[], &ViewOptions::default()).unwrap_err();
    assert!(matches!(e, GraspqError::Empty { .. }), "{e}");
    let e = draw::views_svg(
        &bodies,
        &contacts,
        &ViewOptions {
            cone_length: Some(-1.0),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("cone_length"), "{e}");
    let e = DrawContact::new(
        2,
        Point3::new(0.0, f64::NAN, 0.0),
        Vector3::z(),
        ContactModel::Fpc,
    )
    .unwrap_err();
    assert!(e.to_string().contains("contacts[2].point"), "{e}");
    let e = DrawContact::new(1, Point3::origin(), Vector3::zeros(), ContactModel::Fpc).unwrap_err();
    assert!(e.to_string().contains("contacts[1].normal"), "{e}");
    let e = DrawContact::new(
        0,
        Point3::origin(),
        Vector3::z(),
        ContactModel::Pcwf { mu: -0.1 },
    )
    .unwrap_err();
    assert!(matches!(e, GraspqError::OutOfRange { .. }), "{e}");
    let e = draw::ply(
        &bodies,
        &contacts,
        &PlyOptions {
            cone_segments: 2,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("cone_segments"), "{e}");
    let mut ragged = HeatMap {
        title: String::new(),
        x: GridAxis {
            label: "x".into(),
            start: 0.0,
            step: 1.0,
        },
        y: GridAxis {
            label: "y".into(),
            start: 0.0,
            step: 1.0,
        },
        rows: vec![HeatRow {
            label: "v".into(),
            panels: vec![
                HeatPanel {
                    title: "a".into(),
                    values: bowl(0.0),
                },
                HeatPanel {
                    title: "b".into(),
                    values: bowl(0.0)[..8].to_vec(),
                },
            ],
        }],
        digits: 3,
        cell_px: 10.0,
    };
    let e = ragged.to_svg().unwrap_err();
    assert!(e.to_string().contains("rows[0].panels[1].values"), "{e}");
    ragged.rows[0].panels.pop();
    ragged.x.step = 0.0;
    assert!(ragged.to_svg().unwrap_err().to_string().contains("x.step"));
}
