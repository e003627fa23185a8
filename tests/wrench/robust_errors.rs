//! The errors for unknown names, files, parse failures, resource limits,
//! interruption and batch entries, one test each, asserting the messages users read.
use graspq::GraspqError;
use graspq::control::Control;
use graspq::fixture::{FingerCount, FixtureOptions, optimal_fixture};
use graspq::geometry::Polygon;
use graspq::grasp_search::{self as gs, SearchOptions};
use graspq::limits;
use graspq::mesh::{Cuboid, Mesh, Surface};
use graspq::wrench::*;
use nalgebra::{Point2, Point3, Vector3};
use std::str::FromStr;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

fn cube() -> Mesh {
    Cuboid::new(Point3::origin(), Vector3::new(1.0, 1.0, 1.0))
        .unwrap()
        .to_mesh(2)
        .unwrap()
}

fn ngon(n: usize) -> Polygon {
    let v: Vec<Point2<f64>> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            Point2::new(a.cos(), a.sin())
        })
        .collect();
    Polygon::new(&v).unwrap()
}

/// A batch of `b` two-finger antipodal grasps along x.
fn pairs(b: usize) -> (Vec<f64>, Vec<f64>) {
    let p = [1.0, 0.0, 0.0, -1.0, 0.0, 0.0].repeat(b);
    let n = [-1.0, 0.0, 0.0, 1.0, 0.0, 0.0].repeat(b);
    (p, n)
}

fn spec<'a>(p: &'a [f64], n: &'a [f64], mu: &'a [f64], b: usize) -> BatchSpec<'a> {
    BatchSpec {
        dim: 3,
        grasps: b,
        contacts: 2,
        points: p,
        normals: n,
        tangents: None,
        mu,
        mu_s: &[0.0],
        contact: ContactKind::Pcwf,
        torque_origin: None,
        length_scale: None,
        criterion: Criterion::W1,
        options: DistanceOptions::default(),
    }
}

#[test]
fn unknown_names_quote_the_string_and_list_the_names() {
    let e = Criterion::from_str("W2").unwrap_err();
    assert_eq!(e.kind(), "UnknownName");
    assert_eq!(
        e.to_string(),
        r#"criterion "W2" is not known; expected one of "w1", "wm""#
    );
    let e = ContactKind::from_str("soft").unwrap_err();
    assert_eq!(
        e.to_string(),
        r#"contact "soft" is not known; expected one of "fpc", "pcwf", "sfcl", "sfce""#
    );
    // Known names are case-insensitive, as before.
    assert_eq!(Criterion::from_str("WM"), Ok(Criterion::WM));
}

#[test]
fn a_missing_file_is_an_io_error_with_its_path() {
    let e = Mesh::load("/nonexistent/graspq/part.obj").unwrap_err();
    match &e {
        GraspqError::Io {
            path,
            operation,
            io_kind,
            errno,
            ..
        } => {
            assert_eq!(path, "/nonexistent/graspq/part.obj");
            assert_eq!(operation, "read");
            assert_eq!(*io_kind, std::io::ErrorKind::NotFound);
            assert_eq!(*errno, Some(2));
        }
        e => panic!("{e:?}"),
    }
    // A folder is not a file either.
    let e = Mesh::load(std::env::temp_dir()).unwrap_err();
    assert_eq!(e.kind(), "Io", "{e}");
}

#[test]
fn malformed_files_are_parse_errors() {
    // A binary STL header that claims 10⁹ triangles in 84 bytes: refused before stl_io
    // allocates for them.
    let mut stl = vec![0u8; 84];
    stl[80..84].copy_from_slice(&1_000_000_000u32.to_le_bytes());
    let e = Mesh::parse_stl(&stl, "x.stl").unwrap_err();
    assert_eq!(e.kind(), "Parse");
    assert_eq!(
        e.to_string(),
        "cannot parse x.stl: a binary STL of 1000000000 triangles has 50000000084 bytes, this has 84"
    );
    let e = Mesh::parse_obj(b"v 0 0 0\nf 1 2 x\n", "x.obj").unwrap_err();
    assert_eq!(e.kind(), "Parse", "{e}");
    assert!(e.to_string().starts_with("cannot parse x.obj: "), "{e}");
    // Float face indices are not truncated to integers.
    let e = Mesh::parse_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1.5 2 3\n", "f.obj").unwrap_err();
    assert_eq!(e.kind(), "Parse", "{e}");
}

#[test]
fn requests_beyond_a_limit_say_the_limit_and_the_cost() {
    let m = cube();
    let e = m.sample_contacts(1_000_000_000, 0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "n = 1000000000 exceeds the limit of 10000000: 1000000000 samples would need 56.0 GB"
    );
    assert_eq!(m.sample_contacts(3, 0).unwrap().len(), 3);
    let e = m
        .sample_antipodal(limits::MAX_ANTIPODAL_PAIRS + 1, 0.5, 0)
        .unwrap_err();
    assert_eq!(e.kind(), "ResourceLimit");
    assert!(e.to_string().contains("ray casts"), "{e}");
    let e = Cone::linearised(1 << 32).unwrap_err();
    assert_eq!(
        e.to_string(),
        "cone_edges = 4294967296 exceeds the limit of 4096: each support evaluation would loop \
         over 4294967296 edges per contact"
    );
    assert_eq!(
        Cone::linearised(limits::MAX_CONE_EDGES),
        Ok(Cone::Linearised { edges: 4096 })
    );
    assert_eq!(Cone::linearised(2).unwrap_err().kind(), "OutOfRange");
    let e = check_threads(10_000).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("threads = 10000 exceeds the limit of 256"),
        "{e}"
    );
    assert_eq!(check_threads(limits::MAX_THREADS), Ok(()));
    assert_eq!(check_threads(0).unwrap_err().kind(), "OutOfRange");
    let e = Cuboid::new(Point3::origin(), Vector3::new(1.0, 1.0, 1.0))
        .unwrap()
        .to_mesh(limits::MAX_RESOLUTION + 1)
        .unwrap_err();
    assert!(
        e.to_string().starts_with("resolution = 1025 exceeds"),
        "{e}"
    );
}

#[test]
fn search_counts_are_limited() {
    let o = |starts, max_iter, screen| SearchOptions {
        starts,
        max_iter,
        screen,
        ..Default::default()
    };
    assert_eq!(o(8, 40, 16).validate(), Ok(()));
    let e = o(limits::MAX_SEARCH_STARTS + 1, 40, 0)
        .validate()
        .unwrap_err();
    assert!(e.to_string().starts_with("starts = 10001 exceeds"), "{e}");
    let e = o(2, limits::MAX_SEARCH_ITER + 1, 0).validate().unwrap_err();
    assert!(
        e.to_string().starts_with("max_iter = 100001 exceeds"),
        "{e}"
    );
    let e = o(10_000, 40, 1000).validate().unwrap_err();
    assert!(e.to_string().starts_with("screen = 9999000 exceeds"), "{e}");
    assert_eq!(o(0, 40, 16).validate().unwrap_err().kind(), "OutOfRange");
    let e = limits::check_contacts(limits::MAX_SEARCH_CONTACTS + 1).unwrap_err();
    assert_eq!(e.kind(), "ResourceLimit");
}

#[test]
fn fixtures_of_too_many_edges_are_refused_before_the_enumeration() {
    let o = FixtureOptions::new(FingerCount::Three);
    let e = optimal_fixture(&ngon(400), &o).unwrap_err();
    assert_eq!(e.kind(), "ResourceLimit");
    assert!(
        e.to_string().starts_with(
            "vertices = 400 exceeds the limit of 311: a 3-finger fixture over 400 edges would \
             enumerate 10586800 edge triplets"
        ),
        "{e}"
    );
    let e = optimal_fixture(&ngon(104), &FixtureOptions::new(FingerCount::Four)).unwrap_err();
    assert!(e.to_string().contains("exceeds the limit of 103"), "{e}");
}

#[test]
fn cancelled_work_is_interrupted() {
    let c = Control::default();
    c.cancel();
    let o = FixtureOptions {
        control: c.clone(),
        ..FixtureOptions::new(FingerCount::Three)
    };
    let e = optimal_fixture(&ngon(6), &o).unwrap_err();
    assert_eq!(e, GraspqError::Interrupted);
    assert_eq!(e.to_string(), "interrupted");
    let (p, n) = pairs(4);
    let e = distance_batch_with(&spec(&p, &n, &[0.5], 4), None, &c).unwrap_err();
    assert_eq!(e, GraspqError::Interrupted);
    let m = cube();
    let opts = SearchOptions {
        control: c.clone(),
        starts: 2,
        ..Default::default()
    };
    let init = [Point3::new(1.0, 0.0, 0.0), Point3::new(-1.0, 0.0, 0.0)];
    let models = [ContactModel::Pcwf { mu: 0.5 }; 2];
    let e = gs::optimize_on_mesh(&m, &models, Some(&init), &opts).unwrap_err();
    assert_eq!(e, GraspqError::Interrupted);
    let geo = gs::ObjectGeometry::of_mesh(&m);
    let grasp: Vec<SpatialContact> = init
        .iter()
        .zip([-1.0, 1.0])
        .map(|(p, s)| SpatialContact::pcwf(p.coords, Vector3::new(s, 0.0, 0.0), 0.5).unwrap())
        .collect();
    let e = gs::score_batch_checked(&geo, &[grasp], &Default::default(), &c).unwrap_err();
    assert_eq!(e, GraspqError::Interrupted);
}

#[test]
fn progress_counts_every_edge_combination() {
    let last = Arc::new(AtomicU64::new(0));
    let total = Arc::new(AtomicU64::new(0));
    let (l, t) = (last.clone(), total.clone());
    let c = Control::with_progress(move |done, of| {
        assert!(done <= of);
        l.fetch_max(done, Ordering::Relaxed);
        t.store(of, Ordering::Relaxed);
    });
    let o = FixtureOptions {
        control: c,
        ..FixtureOptions::new(FingerCount::Three)
    };
    let f = optimal_fixture(&ngon(6), &o).unwrap();
    // One step per admissible triplet, each a row of the table.
    assert_eq!(total.load(Ordering::Relaxed), f.combinations.len() as u64);
    assert_eq!(last.load(Ordering::Relaxed), f.combinations.len() as u64);
    assert!(!f.combinations.is_empty());
}

#[test]
fn batch_errors_name_entries_as_passed() {
    let b = 8;
    let (p, mut n) = pairs(b);
    // One μ per grasp: grasp 7's is named mu[7] (not the flat contact index 14).
    let mut mu = vec![0.5; b];
    mu[7] = -1.0;
    let e = distance_batch(&spec(&p, &n, &mu, b), None).unwrap_err();
    assert_eq!(e.to_string(), "mu[7] must be >= 0 (got -1)");
    // One μ per contact: mu[g, i].
    let mut mu = vec![0.5; 2 * b];
    mu[2 * 3 + 1] = f64::NAN;
    let e = distance_batch(&spec(&p, &n, &mu, b), None).unwrap_err();
    assert_eq!(e.to_string(), "mu[3, 1] is not finite (got NaN)");
    assert_eq!(e.kind(), "NonFinite");
    // A bad normal: normals[g, i]; the first bad grasp is reported whatever the schedule.
    n[6 * 6 + 3 + 2] = 3.0;
    n[2 * 6 + 2] = 3.0;
    let e = distance_batch(&spec(&p, &n, &[0.5], b), Some(2)).unwrap_err();
    assert!(e.to_string().starts_with("normals[2, 0] has norm"), "{e}");
    // A grasp that is degenerate as a whole: its index.
    let (mut p, n) = pairs(b);
    p[5 * 6..5 * 6 + 3].copy_from_slice(&[-1.0, 0.0, 0.0]);
    let e = distance_batch(&spec(&p, &n, &[0.5], b), None).unwrap_err();
    assert!(
        matches!(&e, GraspqError::InGrasp { grasp: 5, source } if source.kind() == "Degenerate"),
        "{e:?}"
    );
    assert!(
        e.to_string().starts_with("grasp 5: contacts is degenerate"),
        "{e}"
    );
    assert_eq!(e.kind(), "Degenerate");
}

#[test]
fn objectives_of_non_finite_directions_are_errors() {
    let g = SpatialGrasp::new(
        vec![
            SpatialContact::pcwf(
                Vector3::new(1.0, 0.0, 0.0),
                Vector3::new(-1.0, 0.0, 0.0),
                0.5,
            )
            .unwrap(),
            SpatialContact::pcwf(
                Vector3::new(-1.0, 0.0, 0.0),
                Vector3::new(1.0, 0.0, 0.0),
                0.5,
            )
            .unwrap(),
        ],
        TorqueFrame::Invariant,
    )
    .unwrap();
    let mut u = nalgebra::Vector6::zeros();
    u[2] = f64::NAN;
    let e = g
        .objective_checked(&u, Criterion::W1, Cone::Exact)
        .unwrap_err();
    assert_eq!(e.to_string(), "u[2] is not finite (got NaN)");
    let e = g.q_wm_enumerated_checked(&u, Cone::Exact).unwrap_err();
    assert_eq!(e.kind(), "NonFinite");
    u[2] = 1.0;
    let (q, _) = g.objective_checked(&u, Criterion::W1, Cone::Exact).unwrap();
    assert!(q.is_finite());
}
