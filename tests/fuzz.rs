//! Fuzzing of the parsers (OBJ, STL binary and ASCII) and the numeric entry points (distances,
//! batches, stiffness, fixtures) with arbitrary bytes and floats: NaN, ±inf, subnormals, huge
//! and tiny magnitudes. Property: never a panic, an abort or a hang; an `Ok` answer is finite.
//!
//! proptest drives it (cargo-fuzz needs a nightly toolchain and libFuzzer, which CI does not
//! have). CI runs `FUZZ_CASES` cases per target (default 256, seeded by `PROPTEST_RNG_SEED`);
//! a long run is one command: `scripts/fuzz.sh MINUTES` (the README says how long it has run
//! without a finding). A failure is kept in `tests/fuzz.proptest-regressions` and re-run first.
use graspq::fixture::{FingerCount, FixtureOptions, optimal_fixture};
use graspq::geometry::Polygon;
use graspq::mesh::Mesh;
use graspq::stiffness::{PlanarStiffness, SpatialStiffness, planar_quality, spatial_quality};
use graspq::wrench::*;
use nalgebra::{Matrix3, Matrix6, Point2, Point3, Vector3};
use proptest::prelude::*;
use proptest::test_runner::Config;

fn cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256)
}

fn config() -> Config {
    Config {
        cases: cases(),
        max_shrink_iters: 256,
        ..Config::default()
    }
}

/// Any float, weighted towards the values that break numerics.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0..10.0f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(f64::MIN_POSITIVE / 4.0),
        1 => Just(1e300),
        1 => Just(-1e-300),
        1 => any::<f64>(),
    ]
}

/// Mostly sensible floats with a wild one now and then.
fn mostly_sane() -> impl Strategy<Value = f64> {
    prop_oneof![12 => -2.0..2.0f64, 1 => wild()]
}

/// One token of an OBJ line.
fn obj_token() -> impl Strategy<Value = String> {
    prop_oneof![
        (-3i64..12).prop_map(|i| i.to_string()),
        (-3i64..12, -3i64..12).prop_map(|(a, b)| format!("{a}/{b}")),
        (-3i64..12, -3i64..12).prop_map(|(a, b)| format!("{a}//{b}")),
        wild().prop_map(|x| format!("{x}")),
        "[a-z0-9./-]{0,6}",
    ]
}

/// OBJ-like text: `v`, `vn`, `f`, `o`, `mtllib` lines with arbitrary tokens.
fn obj_text() -> impl Strategy<Value = String> {
    let line = (
        prop_oneof![
            Just("v"),
            Just("vn"),
            Just("vt"),
            Just("f"),
            Just("o"),
            Just("g"),
            Just("l"),
            Just("usemtl"),
            Just("mtllib"),
            Just("#"),
        ],
        prop::collection::vec(obj_token(), 0..6),
    )
        .prop_map(|(k, t)| format!("{k} {}", t.join(" ")));
    prop::collection::vec(line, 0..40).prop_map(|l| l.join("\n"))
}

/// A binary STL: header, a triangle count that may disagree with the body, triangles.
fn binary_stl() -> impl Strategy<Value = Vec<u8>> {
    (
        prop_oneof![Just(None), any::<u32>().prop_map(Some)],
        prop::collection::vec(prop::collection::vec(any::<f32>(), 12), 0..12),
        any::<bool>(),
    )
        .prop_map(|(count, tris, solid)| {
            let mut b = vec![0u8; 80];
            if solid {
                b[..5].copy_from_slice(b"solid");
            }
            let n = count.unwrap_or(tris.len() as u32);
            b.extend(n.to_le_bytes());
            for t in &tris {
                for x in t {
                    b.extend(x.to_le_bytes());
                }
                b.extend([0u8, 0]);
            }
            b
        })
}

/// An ASCII STL with arbitrary numbers and, sometimes, missing or extra keywords.
fn ascii_stl() -> impl Strategy<Value = String> {
    let facet = (prop::collection::vec(wild(), 12), 0u8..4).prop_map(|(v, broken)| {
        let f = |i: usize| format!("{} {} {}", v[i], v[i + 1], v[i + 2]);
        let mut s = format!(
            "facet normal {}\nouter loop\nvertex {}\nvertex {}\nvertex {}\nendloop\nendfacet\n",
            f(0),
            f(3),
            f(6),
            f(9)
        );
        match broken {
            1 => s = s.replace("endloop\n", ""),
            2 => s = s.replace("vertex", "vertx"),
            _ => {}
        }
        s
    });
    prop::collection::vec(facet, 0..8).prop_map(|f| format!("solid x\n{}endsolid x\n", f.concat()))
}

fn check_mesh(r: graspq::Result<Mesh>) {
    if let Ok(m) = r {
        assert!(m.volume().is_finite() && m.area().is_finite());
        let s = m.sample_contacts(4, 1).unwrap();
        assert!(
            s.iter()
                .all(|p| p.point.coords.iter().all(|x| x.is_finite()))
        );
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn obj_text_never_panics(text in obj_text()) {
        check_mesh(Mesh::parse_obj(text.as_bytes(), "fuzz.obj"));
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        check_mesh(Mesh::parse_obj(&bytes, "fuzz.obj"));
        check_mesh(Mesh::parse_stl(&bytes, "fuzz.stl"));
    }

    #[test]
    fn binary_stl_never_panics(bytes in binary_stl()) {
        check_mesh(Mesh::parse_stl(&bytes, "fuzz.stl"));
    }

    #[test]
    fn ascii_stl_never_panics(text in ascii_stl()) {
        check_mesh(Mesh::parse_stl(text.as_bytes(), "fuzz.stl"));
    }

    #[test]
    fn distances_of_arbitrary_contacts_are_finite_or_errors(
        raw in prop::collection::vec(prop::collection::vec(mostly_sane(), 8), 1..6),
        model in 0u8..4,
        wm in any::<bool>(),
        edges in prop_oneof![Just(None), (0usize..12).prop_map(Some)],
    ) {
        let contacts: Vec<_> = raw
            .iter()
            .filter_map(|c| {
                let p = Vector3::new(c[0], c[1], c[2]);
                let n = Vector3::new(c[3], c[4], c[5]);
                let n = if n.norm().is_finite() && n.norm() > 0.0 { n.normalize() } else { n };
                let m = match model {
                    0 => ContactModel::Fpc,
                    1 => ContactModel::Pcwf { mu: c[6] },
                    2 => ContactModel::Sfcl { mu: c[6], mu_s: c[7] },
                    _ => ContactModel::Sfce { mu: c[6], mu_s: c[7] },
                };
                SpatialContact::new_indexed(0, p, n, m, None).ok()
            })
            .collect();
        let crit = if wm { Criterion::WM } else { Criterion::W1 };
        let cone = match edges.map(Cone::linearised) {
            None => Cone::Exact,
            Some(Ok(c)) => c,
            Some(Err(_)) => return Ok(()),
        };
        if let Ok(g) = SpatialGrasp::new(contacts, TorqueFrame::Invariant) {
            let d = g.distance_with(crit, &DistanceOptions { cone, ..Default::default() });
            prop_assert!(d.d.is_finite() && d.bound.is_finite(), "{d:?}");
            prop_assert!(d.u.iter().all(|x| x.is_finite()));
        }
    }

    #[test]
    fn batches_of_arbitrary_floats_are_finite_or_errors(
        b in 1usize..4,
        m in 1usize..4,
        data in prop::collection::vec(mostly_sane(), 2 * 3 * 3 * 4),
        mu in prop::collection::vec(mostly_sane(), 1..13),
        planar in any::<bool>(),
    ) {
        let dim = if planar { 2 } else { 3 };
        let k = b * m * dim;
        let (p, n) = (&data[..k], &data[k..2 * k]);
        let spec = BatchSpec {
            dim,
            grasps: b,
            contacts: m,
            points: p,
            normals: n,
            tangents: None,
            mu: &mu,
            mu_s: &[0.0],
            contact: ContactKind::Pcwf,
            torque_origin: None,
            length_scale: None,
            criterion: Criterion::W1,
            options: DistanceOptions::default(),
        };
        if let Ok(r) = distance_batch(&spec, Some(1)) {
            prop_assert_eq!(r.d.len(), b);
            prop_assert!(r.d.iter().all(|x| x.is_finite()));
        }
    }

    #[test]
    fn stiffness_of_arbitrary_matrices_is_finite_or_errors(
        a in prop::collection::vec(wild(), 36),
        v in prop::collection::vec(mostly_sane(), 3..18),
    ) {
        // Symmetrised so that the SPD checks, not only the symmetry check, are exercised.
        let m6 = Matrix6::from_fn(|i, j| a[6 * i.min(j) + i.max(j)]);
        let verts: Vec<Point3<f64>> = v.chunks_exact(3).map(|c| Point3::new(c[0], c[1], c[2])).collect();
        if let Ok(k) = SpatialStiffness::new(m6)
            && let Ok(q) = spatial_quality(&k, &verts)
        {
            prop_assert!(q.q.is_finite(), "{q:?}");
        }
        let m3 = Matrix3::from_fn(|i, j| a[3 * i.min(j) + i.max(j)]);
        let verts: Vec<Point2<f64>> = v.chunks_exact(2).map(|c| Point2::new(c[0], c[1])).collect();
        if let Ok(k) = PlanarStiffness::new(m3)
            && let Ok(q) = planar_quality(&k, &verts)
        {
            prop_assert!(q.q.is_finite(), "{q:?}");
        }
    }

    #[test]
    fn fixtures_of_arbitrary_polygons_are_finite_or_errors(
        v in prop::collection::vec((mostly_sane(), mostly_sane()), 0..7),
        k in wild(),
        f_total in wild(),
        radius in prop_oneof![Just(0.0), wild()],
        four in any::<bool>(),
    ) {
        let pts: Vec<Point2<f64>> = v.iter().map(|&(x, y)| Point2::new(x, y)).collect();
        let Ok(poly) = Polygon::new(&pts) else { return Ok(()) };
        let o = FixtureOptions {
            stiffness: vec![k],
            f_total,
            finger_radius: radius,
            ..FixtureOptions::new(if four { FingerCount::Four } else { FingerCount::Three })
        };
        if let Ok(f) = optimal_fixture(&poly, &o) {
            prop_assert!(f.q().is_finite() && f.gap.is_finite(), "q {} gap {}", f.q(), f.gap);
        }
    }
}
