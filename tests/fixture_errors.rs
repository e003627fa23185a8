//! Bad input to the fixture search: one test per error it can produce, the "no admissible
//! combination" outcome (a value, not an error), non-convex polygons, and a well-formed SVG.
use graspq::GraspqError;
use graspq::fixture::{FingerCount, FixtureOptions, fixture_svg, optimal_fixture};
use graspq::geometry::Polygon;

fn square() -> Polygon {
    Polygon::from_rows(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap()
}

fn reason(e: GraspqError) -> String {
    match e {
        GraspqError::Degenerate { item, reason } => {
            assert_eq!(item, "vertices");
            reason
        }
        other => panic!("expected Degenerate, got {other:?}"),
    }
}

#[test]
fn fewer_than_three_vertices() {
    let e = Polygon::from_rows(&[[0.0, 0.0], [1.0, 0.0]]).unwrap_err();
    assert!(reason(e).contains("at least 3 vertices, got 2"));
}

#[test]
fn repeated_vertex() {
    let e = Polygon::from_rows(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.0]]).unwrap_err();
    assert!(reason(e).contains("vertices 1 and 3 coincide"));
}

#[test]
fn collinear_only_vertices() {
    let e = Polygon::from_rows(&[[0.0, 0.0], [1.0, 1.0], [3.0, 3.0], [2.0, 2.0]]).unwrap_err();
    assert!(reason(e).contains("collinear"));
}

#[test]
fn self_intersecting_polygon() {
    let e = Polygon::from_rows(&[[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]]).unwrap_err();
    let r = reason(e);
    assert!(
        r.contains("edges 0 and 2 intersect at (1.000000, 1.000000)"),
        "{r}"
    );
    assert!(r.contains("not simple"));
}

#[test]
fn non_finite_vertex() {
    let e = Polygon::from_rows(&[[0.0, 0.0], [1.0, f64::INFINITY], [0.0, 1.0]]).unwrap_err();
    assert_eq!(
        e,
        GraspqError::NonFiniteAt {
            item: "vertices".into(),
            index: vec![1, 1],
            value: f64::INFINITY
        }
    );
}

fn out_of_range(o: FixtureOptions, item: &str, requirement: &str) {
    match optimal_fixture(&square(), &o).unwrap_err() {
        GraspqError::OutOfRange {
            item: i,
            requirement: r,
            ..
        } => {
            assert_eq!(i, item);
            assert_eq!(r, requirement);
        }
        other => panic!("expected OutOfRange, got {other:?}"),
    }
}

#[test]
fn negative_finger_radius() {
    out_of_range(
        FixtureOptions {
            finger_radius: -0.1,
            ..FixtureOptions::new(FingerCount::Four)
        },
        "finger_radius",
        ">= 0",
    );
}

#[test]
fn nonpositive_stiffness() {
    for k in [0.0, -1.0] {
        out_of_range(
            FixtureOptions {
                stiffness: vec![k],
                ..FixtureOptions::new(FingerCount::Four)
            },
            "k",
            "> 0",
        );
    }
    // Per edge: the offending index is named.
    let e = optimal_fixture(
        &square(),
        &FixtureOptions {
            stiffness: vec![1.0, 1.0, -2.0, 1.0],
            ..FixtureOptions::new(FingerCount::Four)
        },
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "k[2] must be > 0 (got -2)");
}

#[test]
fn nonpositive_preload() {
    out_of_range(
        FixtureOptions {
            f_total: 0.0,
            ..FixtureOptions::new(FingerCount::Three)
        },
        "f_total",
        "> 0",
    );
}

#[test]
fn non_finite_option() {
    let e = optimal_fixture(
        &square(),
        &FixtureOptions {
            f_total: f64::NAN,
            ..FixtureOptions::new(FingerCount::Three)
        },
    )
    .unwrap_err();
    assert_eq!(e.kind(), "NonFinite");
}

#[test]
fn wrong_number_of_fingers_and_stiffnesses() {
    assert_eq!(FingerCount::from_count(5).unwrap_err().kind(), "OutOfRange");
    let e = optimal_fixture(
        &square(),
        &FixtureOptions {
            stiffness: vec![1.0, 2.0],
            ..FixtureOptions::new(FingerCount::Four)
        },
    )
    .unwrap_err();
    assert_eq!(e.kind(), "Shape");
    assert!(e.to_string().contains("(4,)"));
}

#[test]
fn no_admissible_combination_is_a_result() {
    // Three fingers on three distinct edges of a rectangle never positively span the plane.
    let f = optimal_fixture(&square(), &FixtureOptions::new(FingerCount::Three)).unwrap();
    assert!(f.best.is_none());
    assert!(f.combinations.is_empty());
    assert_eq!(f.status(), "no admissible combination");
    assert_eq!(f.q(), 0.0);
    assert!(fixture_svg(&f, "square").contains("no admissible combination"));
}

#[test]
fn clockwise_input_gives_the_same_fixture_with_input_edge_indices() {
    let ccw = [[0.0, 0.0], [1.0, 0.0], [0.7, 0.6], [0.15, 0.45]];
    // The same quadrilateral clockwise, starting at the same vertex: edge i of `cw` is
    // edge (3 − i) of `ccw`.
    let cw = [[0.0, 0.0], [0.15, 0.45], [0.7, 0.6], [1.0, 0.0]];
    let o = FixtureOptions::new(FingerCount::Four);
    let a = optimal_fixture(&Polygon::from_rows(&ccw).unwrap(), &o).unwrap();
    let b = optimal_fixture(&Polygon::from_rows(&cw).unwrap(), &o).unwrap();
    assert!((a.q() - b.q()).abs() < 1e-9);
    let mut ea: Vec<usize> = a
        .best_combination()
        .unwrap()
        .edges
        .iter()
        .map(|e| 3 - e)
        .collect();
    ea.sort_unstable();
    assert_eq!(ea, b.best_combination().unwrap().edges);
}

#[test]
fn non_convex_polygon_with_disc_fingers() {
    // A square with a V notch: fingers of radius 0.3 cannot reach the bottom of the notch.
    let v = [
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 4.0],
        [2.6, 4.0],
        [2.0, 3.0],
        [1.4, 4.0],
        [0.0, 4.0],
    ];
    let p = Polygon::from_rows(&v).unwrap();
    // Edge 3 runs (2.6, 4) → (2, 3), length √1.36; the disc cannot get to its end in the notch.
    let pieces = graspq::fixture::reachable_pieces(&p, 0.3);
    let wall: Vec<_> = pieces.iter().filter(|x| x.edge == 3).collect();
    assert_eq!(wall.len(), 1);
    assert!(wall[0].lo == 0.0 && wall[0].hi < p.edge(3).length - 0.1);
    for fingers in [FingerCount::Three, FingerCount::Four] {
        let o = FixtureOptions {
            finger_radius: 0.3,
            ..FixtureOptions::new(fingers)
        };
        let f = optimal_fixture(&p, &o).unwrap();
        let g = f.grasp().expect("the notch walls make grasps possible");
        // Every finger disc stays outside the polygon: its centre is ≥ r from every edge.
        for fi in &g.fingers {
            let c = fi.point - fi.normal * 0.3;
            for e in p.edges() {
                let t = ((c - e.start).dot(&e.direction)).clamp(0.0, e.length);
                assert!(
                    (c - e.point_at(t)).norm() >= 0.3 - 1e-7,
                    "{fi:?} vs edge {}",
                    e.index
                );
            }
        }
        assert!(g.q > 0.0);
    }
}

/// A tiny XML well-formedness checker: balanced, properly nested tags, quoted attributes, only
/// the five predefined entities.
fn well_formed(xml: &str) -> Result<usize, String> {
    let mut stack: Vec<String> = Vec::new();
    let mut elements = 0;
    let b = xml.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'<' {
            let end = xml[i..].find('>').ok_or("unterminated tag")? + i;
            let tag = &xml[i + 1..end];
            if let Some(name) = tag.strip_prefix('/') {
                let open = stack.pop().ok_or(format!("stray </{name}>"))?;
                if open != name.trim() {
                    return Err(format!("<{open}> closed by </{name}>"));
                }
            } else {
                let self_closing = tag.ends_with('/');
                let body = tag.trim_end_matches('/');
                let name: String = body.chars().take_while(|c| !c.is_whitespace()).collect();
                if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric()) {
                    return Err(format!("bad tag name in <{tag}>"));
                }
                // Attributes: name="value" pairs.
                let mut rest = body[name.len()..].trim();
                while !rest.is_empty() {
                    let eq = rest
                        .find("=\"")
                        .ok_or(format!("unquoted attribute in <{tag}>"))?;
                    let close = rest[eq + 2..].find('"').ok_or("unterminated value")? + eq + 2;
                    if rest[eq + 2..close].contains('<') {
                        return Err("'<' in attribute".into());
                    }
                    rest = rest[close + 1..].trim();
                }
                elements += 1;
                if !self_closing {
                    stack.push(name);
                }
            }
            i = end + 1;
        } else {
            if b[i] == b'&' {
                let semi = xml[i..].find(';').ok_or("bare &")? + i;
                let ent = &xml[i + 1..semi];
                if !["amp", "lt", "gt", "quot", "apos"].contains(&ent) {
                    return Err(format!("unknown entity &{ent};"));
                }
            }
            i += 1;
        }
    }
    if let Some(open) = stack.pop() {
        return Err(format!("<{open}> never closed"));
    }
    Ok(elements)
}

#[test]
fn svg_is_well_formed() {
    let quad = Polygon::from_rows(&[[0.0, 0.0], [1.0, 0.0], [0.7, 0.6], [0.15, 0.45]]).unwrap();
    for fingers in [FingerCount::Three, FingerCount::Four] {
        let f = optimal_fixture(&quad, &FixtureOptions::new(fingers)).unwrap();
        let svg = fixture_svg(&f, "quadrilateral <b> & co");
        let n = well_formed(&svg).unwrap_or_else(|e| panic!("{e}\n{svg}"));
        // polygon + fingers + normals + centre + farthest vertex + caption …
        assert!(n >= 10, "{n} elements");
        assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
        assert!(svg.contains("&lt;b&gt; &amp; co"));
        assert_eq!(svg.matches("<title>finger").count(), fingers.get());
        assert_eq!(svg.contains("region S"), fingers == FingerCount::Three);
    }
    assert!(well_formed("<a><b></a></b>").is_err());
    assert!(well_formed("<a x=1></a>").is_err());
}
