//! The demo's pictures end to end: `graspq demo` writes ZQ Fig. 4 as heat maps whose cells hold
//! the CSV's values in colours monotone in them, with every minimum marked at the grid's argmin;
//! and the hammer grasp found in three views and as a PLY scene whose markers sit on the
//! contacts the views draw; and `graspq mesh search --svg --ply` draws the grasp it prints.
use crate::common::{example, graspq, json, ok, scratch};
use roxmltree::{Document, Node};
use std::collections::HashMap;

fn attr(n: &Node, a: &str) -> f64 {
    n.attribute(a)
        .unwrap_or_else(|| panic!("no {a} in {n:?}"))
        .parse()
        .unwrap()
}

fn with_class<'a, 'i>(doc: &'a Document<'i>, class: &str) -> Vec<Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| n.attribute("class") == Some(class))
        .collect()
}

/// 0.2126 R + 0.7152 G + 0.0722 B of `#rrggbb`.
fn luminance(hex: &str) -> f64 {
    let c = [1, 3, 5].map(|k| u8::from_str_radix(&hex[k..k + 2], 16).unwrap() as f64);
    0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
}

#[test]
fn demo_zq_example1_draws_fig4_from_the_grid_it_writes() {
    let dir = scratch("pictures-zq1");
    let out = ok(graspq()
        .args(["demo", "--only", "zq_example1", "--out"])
        .arg(&dir));
    let svg_path = dir.join("zq_example1_fig4.svg");
    assert!(
        out.contains(&format!("wrote {}", svg_path.display())),
        "{out}"
    );
    // the CSV: s1, s2, then the four grids' columns
    let csv = std::fs::read_to_string(dir.join("zq_example1_grid.csv")).unwrap();
    let mut grid: HashMap<(usize, usize), [f64; 4]> = HashMap::new();
    for line in csv.lines().skip(1) {
        let w: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (i, j) = ((w[0] / 2.0) as usize, (w[1] / 2.0) as usize);
        grid.insert((i, j), [w[2], w[3], w[4], w[5]]);
    }
    assert_eq!(grid.len(), 21 * 21);
    let text = std::fs::read_to_string(&svg_path).unwrap();
    let doc = Document::parse(&text).expect("the SVG is XML");
    let panels = with_class(&doc, "panel");
    let minima = with_class(&doc, "minimum");
    assert_eq!((panels.len(), minima.len()), (4, 4));
    // rows: W_c^1, W_c^M; columns: exact, 4-sided — the CSV's columns d_w1, d_wm, *_lin4
    for (p, min) in panels.iter().zip(&minima) {
        let (row, col) = (attr(p, "data-row") as usize, attr(p, "data-col") as usize);
        let column = [[0, 2], [1, 3]][row][col];
        let cells: Vec<Node> = p
            .descendants()
            .filter(|n| n.attribute("class") == Some("cell"))
            .collect();
        assert_eq!(cells.len(), 21 * 21);
        let mut by_value = Vec::new();
        for c in &cells {
            let (i, j) = (attr(c, "data-i") as usize, attr(c, "data-j") as usize);
            let v = attr(c, "data-value");
            assert_eq!(
                v,
                grid[&(i, j)][column],
                "cell ({i}, {j}) of panel ({row}, {col})"
            );
            by_value.push((v, luminance(c.attribute("fill").unwrap())));
        }
        by_value.sort_by(|a, b| a.0.total_cmp(&b.0));
        for w in by_value.windows(2) {
            assert!(w[1].1 >= w[0].1 - 0.5, "colour not monotone: {w:?}");
        }
        // the marker: at the argmin of the CSV's column, labelled with its value
        let (mut best, mut at) = (f64::INFINITY, (0, 0));
        for i in 0..21 {
            for j in 0..21 {
                let v = grid[&(i, j)][column];
                if v < best {
                    (best, at) = (v, (i, j));
                }
            }
        }
        assert_eq!(
            (attr(min, "data-i") as usize, attr(min, "data-j") as usize),
            at
        );
        let label = min
            .descendants()
            .find(|n| n.attribute("class") == Some("min-label"))
            .and_then(|n| n.text())
            .unwrap();
        assert_eq!(
            label,
            format!("min {best:.4} at ({}, {})", 2 * at.0, 2 * at.1)
        );
    }
    // the exact minima the table prints (ZQ: both at s1 = s2 = 40 mm)
    assert!(text.contains("min -2.8854 at (40, 40)") && text.contains("min -11.4535 at (40, 40)"));
}

#[test]
fn demo_zq_hammer_draws_the_grasp_found_in_views_and_as_ply() {
    let dir = scratch("pictures-hammer");
    let out = ok(graspq()
        .args(["demo", "--only", "zq_hammer", "--out"])
        .arg(&dir));
    for f in ["zq_hammer_grasp.svg", "zq_hammer_grasp.ply"] {
        let p = dir.join(f);
        assert!(out.contains(&format!("wrote {}", p.display())), "{out}");
    }
    let text = std::fs::read_to_string(dir.join("zq_hammer_grasp.svg")).unwrap();
    let doc = Document::parse(&text).expect("the SVG is XML");
    let dots = with_class(&doc, "contact");
    assert_eq!(dots.len(), 5 * 3);
    let view_of = |n: &Node| -> String {
        n.ancestors()
            .find(|a| a.attribute("class") == Some("view"))
            .and_then(|a| a.attribute("data-view"))
            .unwrap()
            .to_string()
    };
    let hidden = |view: &str, i: usize| -> bool {
        dots.iter()
            .find(|n| view_of(n) == view && attr(n, "data-index") == i as f64)
            .unwrap()
            .attribute("data-hidden")
            == Some("true")
    };
    // seen from above (+z) C1 is on the head's top cap and C2 under the bottom one; seen from
    // the front (−y) the handle's C4, C5 (y = 40) are behind the head and C3 (y = −20) before it
    assert!(!hidden("top", 0) && hidden("top", 1), "{text:.3000}");
    assert!(!hidden("front", 2) && hidden("front", 3) && hidden("front", 4));
    // the handle's contacts at the search's optimum α = 40 mm (the CLI's hammer test checks
    // the values), normals onto the handle's axis
    let c4 = dots.iter().find(|n| attr(n, "data-index") == 3.0).unwrap();
    assert!((attr(c4, "data-y") - 40.0).abs() < 0.05);
    // two bodies, each with an outline in every view
    assert_eq!(with_class(&doc, "silhouette").len(), 2 * 3);
    // the PLY: header counts, indices in range, markers centred on the contacts of the SVG
    let ply = std::fs::read_to_string(dir.join("zq_hammer_grasp.ply")).unwrap();
    let (head, body) = ply.split_once("end_header\n").unwrap();
    let count = |e: &str| -> usize {
        head.lines()
            .find_map(|l| l.strip_prefix(&format!("element {e} ")))
            .unwrap()
            .parse()
            .unwrap()
    };
    let (nv, nf) = (count("vertex"), count("face"));
    let lines: Vec<&str> = body.lines().collect();
    assert_eq!(lines.len(), nv + nf);
    let v: Vec<[f64; 3]> = lines[..nv]
        .iter()
        .map(|l| {
            let w: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            assert!(w.iter().all(|x| x.is_finite()) && w.len() == 6);
            [w[0], w[1], w[2]]
        })
        .collect();
    for l in &lines[nv..] {
        let w: Vec<usize> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
        assert!(
            w[0] == 3 && w.len() == 4 && w[1..].iter().all(|&i| i < nv),
            "{l}"
        );
    }
    let markers: Vec<&str> = head
        .lines()
        .filter(|l| l.starts_with("comment contact "))
        .collect();
    assert_eq!(markers.len(), 5);
    for (i, m) in markers.iter().enumerate() {
        let r = m.split("marker vertices ").nth(1).unwrap();
        let r = r.split(',').next().unwrap();
        let (a, b) = r.split_once("..").unwrap();
        let (a, b): (usize, usize) = (a.parse().unwrap(), b.parse().unwrap());
        let mean = (a..b).fold([0.0; 3], |s, k| {
            [0, 1, 2].map(|c| s[c] + v[k][c] / (b - a) as f64)
        });
        let dot = dots
            .iter()
            .find(|n| attr(n, "data-index") == i as f64)
            .unwrap();
        let want = [
            attr(dot, "data-x"),
            attr(dot, "data-y"),
            attr(dot, "data-z"),
        ];
        for c in 0..3 {
            assert!(
                (mean[c] - want[c]).abs() < 1e-3,
                "C{}: {mean:?} vs {want:?}",
                i + 1
            );
        }
    }
}

#[test]
fn mesh_search_draws_the_grasp_it_prints() {
    let dir = scratch("pictures-search");
    let (svg, ply) = (dir.join("best.svg"), dir.join("best.ply"));
    let v = json(
        graspq()
            .args(["mesh", "search"])
            .arg(example("objects/cuboid.obj"))
            .args(["--contacts", "3", "--mu", "0.4", "--starts", "2"])
            .args(["--max-iter", "6", "--seed", "3", "--json", "--svg"])
            .arg(&svg)
            .arg("--ply")
            .arg(&ply),
    );
    let contacts = v["contacts"].as_array().unwrap();
    assert_eq!(contacts.len(), 3);
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = Document::parse(&text).expect("the SVG is XML");
    let dots = with_class(&doc, "contact");
    assert_eq!(dots.len(), 3 * 3, "three contacts in each of three views");
    assert_eq!(
        with_class(&doc, "silhouette").len(),
        3,
        "one body, three views"
    );
    // every view draws each contact where the search put it
    for dot in &dots {
        let i = attr(dot, "data-index") as usize;
        for (k, axis) in ["data-x", "data-y", "data-z"].iter().enumerate() {
            let want = contacts[i]["point"][k].as_f64().unwrap();
            assert!((attr(dot, axis) - want).abs() < 1e-3, "C{} {axis}", i + 1);
        }
    }
    // the value printed is the subtitle's
    let value = v["value"].as_f64().unwrap();
    assert!(
        text.contains(&format!("best d = {value:.6}")),
        "{text:.2000}"
    );
    let scene = std::fs::read_to_string(&ply).unwrap();
    assert!(scene.starts_with("ply\nformat ascii 1.0\n"));
    let markers = scene
        .lines()
        .filter(|l| l.starts_with("comment contact "))
        .count();
    assert_eq!(markers, 3);
}
