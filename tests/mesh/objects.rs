//! Meshes and primitives: mass properties, hull, sampling, projection, ray casting, antipodal
//! pairs, loading (OBJ, ASCII and binary STL), primitive frames and their gradients, and one
//! test per input error.
use graspq::GraspqError;
use graspq::mesh::{Cuboid, Cylinder, Ellipsoid, Mesh, Primitive, Sphere, Surface};
use nalgebra::{Point3, Rotation3, Vector2, Vector3};
use proptest::prelude::*;
use std::f64::consts::PI;

fn unit_box() -> Cuboid {
    Cuboid::new(Point3::new(1.0, -2.0, 0.5), Vector3::new(40.0, 15.0, 15.0)).unwrap()
}

fn tetra() -> (Vec<Point3<f64>>, Vec<[usize; 3]>) {
    (
        vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
        ],
        vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    )
}

#[test]
fn box_mesh_mass_hull_radius_and_bounding_sphere() {
    let b = unit_box();
    let m = b.to_mesh(3).unwrap();
    assert!((m.volume() - 80.0 * 30.0 * 30.0).abs() < 1e-8);
    assert!((m.area() - 2.0 * (80.0 * 30.0 * 2.0 + 30.0 * 30.0)).abs() < 1e-8);
    assert!((m.center_of_mass() - b.center).norm() < 1e-10);
    assert_eq!(m.hull_vertices().len(), 8);
    let half_diag = b.half_extents.norm();
    assert!((m.max_radius() - half_diag).abs() < 1e-10);
    let s = m.bounding_sphere();
    assert!((s.radius - half_diag).abs() < 1e-9);
    assert!((s.center - b.center).norm() < 1e-9);
}

#[test]
fn tetrahedron_centre_of_mass_and_inward_wound_input_is_flipped() {
    let (v, mut f) = tetra();
    let m = Mesh::new(v.clone(), f.clone()).unwrap();
    assert!((m.volume() - 1.0 / 6.0).abs() < 1e-15);
    assert!((m.center_of_mass() - Point3::new(0.25, 0.25, 0.25)).norm() < 1e-15);
    for t in &mut f {
        t.swap(1, 2);
    }
    let flipped = Mesh::new(v, f).unwrap();
    assert!((flipped.volume() - 1.0 / 6.0).abs() < 1e-15);
    // Normals still point inward: towards the centroid.
    for p in flipped.sample_contacts(50, 3).unwrap() {
        assert!(p.normal.dot(&(Point3::new(0.25, 0.25, 0.25) - p.point)) > 0.0);
    }
}

#[test]
fn sampled_normals_are_unit_and_inward_points_on_surface_and_seeded() {
    let s = Sphere::new(Point3::new(3.0, 0.0, -1.0), 2.0).unwrap();
    let m = s.to_mesh(24).unwrap();
    let c = m.center_of_mass();
    let a = m.sample_contacts(500, 42).unwrap();
    let b = m.sample_contacts(500, 42).unwrap();
    let other = m.sample_contacts(500, 43).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, other);
    for p in &a {
        assert!((p.normal.norm() - 1.0).abs() < 1e-12);
        assert!(p.normal.dot(&(c - p.point)) > 0.0, "normal not inward");
        let q = m.project(&p.point).unwrap();
        assert!(
            (q.point - p.point).norm() < 1e-9,
            "sample not on the surface"
        );
    }
}

#[test]
fn sampling_is_area_weighted() {
    // A long box: the two big faces (+y, −y of a 80×2×30 box... ) get their share of samples.
    let b = Cuboid::new(Point3::origin(), Vector3::new(10.0, 1.0, 1.0)).unwrap();
    let m = b.to_mesh(1).unwrap();
    let n = 20000;
    let pts = m.sample_contacts(n, 1).unwrap();
    let on_x_caps = pts.iter().filter(|p| p.point.x.abs() > 10.0 - 1e-9).count();
    // Area of the two x caps: 2·(2·2) = 8 of a total 8 + 4·(20·2) = 168.
    let expected = n as f64 * 8.0 / 168.0;
    assert!(
        (on_x_caps as f64 - expected).abs() < 4.0 * expected.sqrt(),
        "{on_x_caps}"
    );
}

#[test]
fn a_settled_point_projects_back_onto_its_own_triangle() {
    // Every vertex and edge midpoint of a box mesh lies on several triangles (with different
    // normals on the box's edges), so projecting it again may pick any of them; a settled point
    // is strictly inside the triangle it came from.
    let m = unit_box().to_mesh(2).unwrap();
    let (v, faces) = (m.vertices(), m.faces());
    let mut ambiguous = 0;
    for (fi, f) in faces.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (v[f[k] as usize], v[f[(k + 1) % 3] as usize]);
            for point in [a, Point3::from((a.coords + b.coords) / 2.0)] {
                let sp = graspq::mesh::SurfacePoint {
                    point,
                    normal: -m.face_normals()[fi],
                    face: fi as u32,
                };
                if m.project(&sp.point).unwrap().face != sp.face {
                    ambiguous += 1;
                }
                let settled = m.settle(sp);
                // 1e-7 of the way to the centroid: well below any length of the triangle
                assert!(
                    (settled.point - point).norm() < 1e-7 * 40.0,
                    "moved too far"
                );
                let again = m.project(&settled.point).unwrap();
                assert_eq!(again.face, sp.face, "face {fi}, corner {k}");
                assert_eq!(again.normal, sp.normal);
                assert!((again.point - settled.point).norm() < 1e-12);
            }
        }
    }
    // (the test means something: most corners and edge midpoints project elsewhere unsettled)
    assert!(ambiguous > faces.len(), "{ambiguous}");
}

#[test]
fn projection_returns_closest_surface_points_with_inward_normals() {
    let b = unit_box();
    let m = b.to_mesh(2).unwrap();
    // From outside the +x face.
    let q = m
        .project(&Point3::new(100.0, -2.0 + 3.0, 0.5 + 4.0))
        .unwrap();
    assert!((q.point - Point3::new(41.0, 1.0, 4.5)).norm() < 1e-10);
    assert!((q.normal - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
    // From inside, near the −z face.
    let q = m.project(&Point3::new(0.0, 0.0, -14.0 + 0.5)).unwrap();
    assert!((q.point.z - (-14.5)).abs() < 1e-10);
    assert!((q.normal - Vector3::z()).norm() < 1e-12);
    // Many random points on a sphere mesh land on the surface (distance to some face ≈ 0).
    let s = Sphere::new(Point3::origin(), 1.0)
        .unwrap()
        .to_mesh(16)
        .unwrap();
    let pts: Vec<Point3<f64>> = (0..50)
        .map(|i| {
            let a = i as f64;
            Point3::new(3.0 * a.sin(), 2.0 * (1.3 * a).cos(), 0.5 * a.cos())
        })
        .collect();
    for q in s.project_many(&pts).unwrap() {
        let r = q.point.coords.norm();
        assert!(
            r <= 1.0 + 1e-12 && r > 0.97,
            "projected point at radius {r}"
        );
        assert!((q.normal.norm() - 1.0).abs() < 1e-12);
        assert!(q.normal.dot(&q.point.coords) < 0.0);
    }
}

#[test]
fn ray_casting_finds_the_approach_contact() {
    let m = unit_box().to_mesh(1).unwrap();
    let hit = m
        .cast_ray(&Point3::new(200.0, 0.0, 1.0), &Vector3::new(-2.0, 0.0, 0.0))
        .unwrap()
        .expect("ray hits the box");
    assert!((hit.point - Point3::new(41.0, 0.0, 1.0)).norm() < 1e-10);
    assert!((hit.normal - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
    let miss = m
        .cast_ray(&Point3::new(200.0, 0.0, 1.0), &Vector3::new(1.0, 0.0, 0.0))
        .unwrap();
    assert!(miss.is_none());
    assert_eq!(
        m.cast_ray(&Point3::origin(), &Vector3::zeros())
            .unwrap_err()
            .kind(),
        "NotUnit"
    );
}

#[test]
fn antipodal_pairs_lie_in_both_friction_cones() {
    let m = Cylinder::new(Point3::origin(), Vector2::new(8.0, 10.0), (0.0, 120.0))
        .unwrap()
        .to_mesh(16)
        .unwrap();
    let mu = 0.3;
    let pairs = m.sample_antipodal(200, mu, 9).unwrap();
    assert_eq!(pairs.len(), 200);
    let cos_max = 1.0 / (1.0f64 + mu * mu).sqrt();
    for p in &pairs {
        let d = (p.b.point - p.a.point).normalize();
        assert!(p.a.normal.dot(&d) >= cos_max - 1e-9);
        assert!(p.b.normal.dot(&(-d)) >= cos_max - 1e-9);
    }
    assert_eq!(pairs, m.sample_antipodal(200, mu, 9).unwrap());
    // With no friction only exactly opposite faces qualify: almost nothing on a sphere-like
    // mesh's tilted facets, and a negative μ is an error.
    assert_eq!(
        m.sample_antipodal(3, -0.1, 1).unwrap_err().kind(),
        "OutOfRange"
    );
    assert_eq!(
        m.sample_antipodal(3, f64::NAN, 1).unwrap_err().kind(),
        "NonFinite"
    );
}

fn fd_check(s: &dyn Surface, params: &[f64]) {
    let (f, g) = s.contact_gradient(params).unwrap();
    assert!((f.n.norm() - 1.0).abs() < 1e-12);
    assert!((f.o.norm() - 1.0).abs() < 1e-12 && (f.t.norm() - 1.0).abs() < 1e-12);
    assert!(f.n.dot(&f.o).abs() < 1e-12 && f.n.dot(&f.t).abs() < 1e-12);
    assert!((f.o.cross(&f.t) - f.n).norm() < 1e-12, "n = o × t");
    let h = 1e-6;
    for k in 0..params.len() {
        // The box's face index is discrete: its derivative is declared zero.
        if s.param_count() == 3 && k == 0 {
            continue;
        }
        let mut p1 = params.to_vec();
        let mut p0 = params.to_vec();
        p1[k] += h;
        p0[k] -= h;
        let (a, b) = (s.contact(&p1).unwrap(), s.contact(&p0).unwrap());
        let fd = |x: Vector3<f64>, y: Vector3<f64>| (x - y) / (2.0 * h);
        assert!(
            (fd(a.r.coords, b.r.coords) - g.dr[k]).norm() < 1e-6,
            "dr {k}"
        );
        assert!((fd(a.n, b.n) - g.dn[k]).norm() < 1e-6, "dn {k}");
        assert!((fd(a.o, b.o) - g.d_o[k]).norm() < 1e-6, "do {k}");
        assert!((fd(a.t, b.t) - g.dt[k]).norm() < 1e-6, "dt {k}");
    }
}

#[test]
fn primitive_frames_are_orthonormal_and_gradients_match_finite_differences() {
    let rot = Rotation3::from_euler_angles(0.3, -0.7, 1.1);
    let e = Ellipsoid::new(Point3::new(1.0, 2.0, 3.0), Vector3::new(20.0, 20.0, 50.0))
        .unwrap()
        .rotated(rot);
    let c = Cylinder::new(
        Point3::new(0.0, 0.0, 0.0),
        Vector2::new(8.0, 10.0),
        (40.0, 120.0),
    )
    .unwrap()
    .rotated(rot);
    let s = Sphere::new(Point3::new(0.0, 0.0, -68.0), 100.0).unwrap();
    let b = unit_box().rotated(rot);
    for (a, bb) in [(0.3, 1.2), (-1.2, 4.0), (23.0 * PI / 50.0, 0.0), (1.4, 2.5)] {
        fd_check(&e, &[a, bb]);
        fd_check(&s, &[a, bb]);
        fd_check(&c, &[60.0 + 10.0 * a, bb]);
    }
    for face in 0..6 {
        fd_check(&b, &[face as f64, 3.0, -2.0]);
    }
    let prim = Primitive::Cylinder(c.clone());
    assert_eq!(
        prim.contact(&[50.0, 1.0]).unwrap(),
        c.contact(&[50.0, 1.0]).unwrap()
    );
}

#[test]
fn zq_example2_contact_frames_are_inward() {
    // ZQ Example 2: C1 on S1 at (23π/50, 0), C4 on the handle S4.
    let s1 = Sphere::new(Point3::new(0.0, 0.0, -68.0), 100.0).unwrap();
    let f = s1.contact(&[23.0 * PI / 50.0, 0.0]).unwrap();
    let a = 23.0 * PI / 50.0;
    assert!((f.r - Point3::new(100.0 * a.cos(), 0.0, 100.0 * a.sin() - 68.0)).norm() < 1e-12);
    assert!((f.n + Vector3::new(a.cos(), 0.0, a.sin())).norm() < 1e-12);
    let s4 = Cylinder::new(Point3::origin(), Vector2::new(8.0, 10.0), (40.0, 120.0)).unwrap();
    let f = s4.contact(&[80.0, 0.0]).unwrap();
    assert!((f.r - Point3::new(8.0, 80.0, 0.0)).norm() < 1e-12);
    assert!((f.n - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
    let f = s4.contact(&[80.0, PI / 2.0]).unwrap();
    assert!((f.r - Point3::new(0.0, 80.0, 10.0)).norm() < 1e-12);
    assert!((f.n - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
}

#[test]
fn analytic_box_contacts_lie_on_the_box_mesh_with_the_same_normals() {
    let b = unit_box();
    let m = b.to_mesh(2).unwrap();
    for face in 0..6 {
        let f = b.contact(&[face as f64, 5.0, -7.0]).unwrap();
        let q = m.project(&f.r).unwrap();
        assert!((q.point - f.r).norm() < 1e-10);
        assert!((q.normal - f.n).norm() < 1e-12);
    }
}

/// Writes `bytes` to `dir/name` and returns that path.
fn write_tmp(dir: &tempfile::TempDir, name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let p = dir.path().join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

#[test]
fn loads_obj_ascii_stl_and_binary_stl() {
    // removed, with the files, when the test ends
    let dir = tempfile::Builder::new()
        .prefix("graspq-mesh-test-")
        .tempdir()
        .unwrap();
    let m = unit_box().to_mesh(1).unwrap();
    let mut obj = String::from("# box\no box\n");
    for v in m.vertices() {
        obj += &format!("v {} {} {}\n", v.x, v.y, v.z);
    }
    for f in m.faces() {
        obj += &format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    // A quad face is triangulated by the loader: a tetrahedron with one quad is not closed, so
    // use the triangle file here and a quad file below.
    let a = Mesh::load(write_tmp(&dir, "box.obj", obj.as_bytes())).unwrap();
    assert!((a.volume() - m.volume()).abs() < 1e-6);

    let mut stl = String::from("solid box\n");
    let mut bin = vec![0u8; 80];
    bin.extend((m.faces().len() as u32).to_le_bytes());
    for (f, n) in m.faces().iter().zip(m.face_normals()) {
        stl += &format!("facet normal {} {} {}\n outer loop\n", n.x, n.y, n.z);
        bin.extend(
            [n.x as f32, n.y as f32, n.z as f32]
                .iter()
                .flat_map(|x| x.to_le_bytes()),
        );
        for &i in f {
            let v = m.vertices()[i as usize];
            stl += &format!("  vertex {} {} {}\n", v.x, v.y, v.z);
            bin.extend(
                [v.x as f32, v.y as f32, v.z as f32]
                    .iter()
                    .flat_map(|x| x.to_le_bytes()),
            );
        }
        stl += " endloop\nendfacet\n";
        bin.extend([0u8, 0u8]);
    }
    stl += "endsolid box\n";
    let s = Mesh::load(write_tmp(&dir, "box.stl", stl.as_bytes())).unwrap();
    assert!((s.volume() - m.volume()).abs() < 1e-6);
    assert_eq!(s.vertices().len(), 8, "STL vertices are merged");
    let sb = Mesh::load(write_tmp(&dir, "box_bin.stl", &bin)).unwrap();
    assert!((sb.volume() - m.volume()).abs() < 1e-6);
    assert!((sb.center_of_mass() - m.center_of_mass()).norm() < 1e-6);

    // Quads in OBJ are fan-triangulated.
    let quad_cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
        f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    let q = Mesh::load(write_tmp(&dir, "cube.obj", quad_cube.as_bytes())).unwrap();
    assert_eq!(q.faces().len(), 12);
    assert!((q.volume() - 1.0).abs() < 1e-12);

    let missing = Mesh::load("/nonexistent/graspq/x.stl").unwrap_err();
    assert_eq!(missing.kind(), "Io");
    assert!(
        matches!(&missing, GraspqError::Io { io_kind, errno: Some(2), .. } if *io_kind == std::io::ErrorKind::NotFound),
        "{missing:?}"
    );
    assert_eq!(
        missing.to_string(),
        "cannot read /nonexistent/graspq/x.stl: No such file or directory"
    );
}

#[test]
fn bad_meshes_get_clear_errors() {
    let (v, f) = tetra();
    let e = Mesh::new(vec![], vec![]).unwrap_err();
    assert_eq!(e.kind(), "Empty");
    let e = Mesh::new(v.clone(), vec![]).unwrap_err();
    assert_eq!(e.kind(), "Empty");
    assert!(e.to_string().contains("faces"));

    let mut nan = v.clone();
    nan[2].y = f64::NAN;
    let e = Mesh::new(nan, f.clone()).unwrap_err();
    assert_eq!(e.to_string(), "vertices[2, 1] is not finite (got NaN)");

    let mut oor = f.clone();
    oor[3][1] = 9;
    let e = Mesh::new(v.clone(), oor).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange");
    assert!(
        e.to_string().contains("faces[10]") && e.to_string().contains("9"),
        "{e}"
    );

    let mut deg = f.clone();
    deg[1] = [0, 1, 1];
    let e = Mesh::new(v.clone(), deg).unwrap_err();
    assert_eq!(e.kind(), "Degenerate");
    assert!(e.to_string().contains("triangle 1"), "{e}");
    let mut flat = v.clone();
    flat.push(Point3::new(0.5, 0.0, 0.0)); // collinear with 0 and 1
    let mut ff = f.clone();
    ff.push([0, 1, 4]);
    let e = Mesh::new(flat, ff).unwrap_err();
    assert!(
        e.to_string().contains("triangle 4") && e.to_string().contains("area"),
        "{e}"
    );

    let e = Mesh::new(v.clone(), f[..3].to_vec()).unwrap_err();
    assert_eq!(e.kind(), "Degenerate");
    assert!(e.to_string().contains("open"), "{e}");

    let mut inconsistent = f.clone();
    inconsistent[3].swap(1, 2);
    let e = Mesh::new(v.clone(), inconsistent).unwrap_err();
    assert!(e.to_string().contains("consistently oriented"), "{e}");

    let mut nm = f.clone();
    nm.extend([[1, 2, 3], [1, 3, 2]]);
    let e = Mesh::new(v.clone(), nm).unwrap_err();
    assert!(e.to_string().contains("not manifold"), "{e}");

    assert_eq!(
        Mesh::from_flat(&[0.0; 7], &[0, 1, 2]).unwrap_err().kind(),
        "Shape"
    );
    assert_eq!(
        Mesh::from_flat(&[0.0; 12], &[0, -1, 2]).unwrap_err().kind(),
        "OutOfRange"
    );
    assert_eq!(
        Mesh::project(
            &unit_box().to_mesh(1).unwrap(),
            &Point3::new(f64::INFINITY, 0.0, 0.0)
        )
        .unwrap_err()
        .kind(),
        "NonFinite"
    );
}

#[test]
fn bad_primitive_parameters_get_clear_errors() {
    assert_eq!(
        Sphere::new(Point3::origin(), -1.0).unwrap_err().kind(),
        "OutOfRange"
    );
    assert_eq!(
        Ellipsoid::new(Point3::origin(), Vector3::new(1.0, f64::NAN, 1.0))
            .unwrap_err()
            .kind(),
        "NonFinite"
    );
    assert_eq!(
        Cylinder::new(Point3::origin(), Vector2::new(1.0, 1.0), (5.0, 5.0))
            .unwrap_err()
            .kind(),
        "OutOfRange"
    );
    let b = unit_box();
    assert_eq!(
        b.contact(&[6.0, 0.0, 0.0]).unwrap_err().kind(),
        "OutOfRange"
    );
    assert_eq!(
        b.contact(&[0.0, 16.0, 0.0]).unwrap_err().kind(),
        "OutOfRange"
    );
    assert_eq!(b.contact(&[0.0, 0.0]).unwrap_err().kind(), "Shape");
    let s = Sphere::new(Point3::origin(), 1.0).unwrap();
    assert_eq!(s.contact(&[f64::NAN, 0.0]).unwrap_err().kind(), "NonFinite");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Mass properties and sampling are equivariant under rigid motions of the mesh.
    #[test]
    fn mass_properties_follow_rigid_motions(
        rx in -3.0..3.0f64, ry in -3.0..3.0f64, rz in -3.0..3.0f64,
        tx in -50.0..50.0f64, ty in -50.0..50.0f64, tz in -50.0..50.0f64,
    ) {
        let base = Ellipsoid::new(Point3::origin(), Vector3::new(3.0, 2.0, 1.0)).unwrap();
        let m0 = base.to_mesh(8).unwrap();
        let rot = Rotation3::from_euler_angles(rx, ry, rz);
        let t = Vector3::new(tx, ty, tz);
        let moved: Vec<Point3<f64>> = m0.vertices().iter().map(|p| rot * p + t).collect();
        let faces: Vec<[usize; 3]> = m0.faces().iter().map(|f| f.map(|i| i as usize)).collect();
        let m1 = Mesh::new(moved, faces).unwrap();
        prop_assert!((m1.volume() - m0.volume()).abs() < 1e-9 * m0.volume());
        prop_assert!((m1.center_of_mass() - (rot * m0.center_of_mass() + t)).norm() < 1e-9);
        prop_assert!((m1.max_radius() - m0.max_radius()).abs() < 1e-9);
        let (a, b) = (m0.sample_contacts(20, 5).unwrap(), m1.sample_contacts(20, 5).unwrap());
        for (p, q) in a.iter().zip(&b) {
            prop_assert!((rot * p.point + t - q.point).norm() < 1e-9);
            prop_assert!((rot * p.normal - q.normal).norm() < 1e-9);
        }
    }
}
