//! Tests of the inner polytope's hull: consistency after insertions of points that lie on the
//! plane of existing facets (the coplanarity rule of the EPA loop counts such facets hidden),
//! and the refusal of a seed facet that cannot see the point.
use super::*;

/// The live facets, checked for convexity (every point beneath every facet), a symmetric
/// neighbour relation and outward normals (the origin strictly inside).
fn check<const D: usize>(h: &Hull<D>) -> usize {
    let live: Vec<usize> = (0..h.facets.len()).filter(|&i| h.facets[i].alive).collect();
    for &i in &live {
        let f = &h.facets[i];
        assert!(
            (norm(&f.normal) - 1.0).abs() < 1e-12,
            "facet {i}: normal not unit"
        );
        assert!(f.low > 0.0, "facet {i}: the origin is not inside");
        for (k, p) in h.pts.iter().enumerate() {
            assert!(
                dot(&f.normal, p) <= f.beta + 1e-12,
                "point {k} above facet {i}"
            );
        }
        for a in 0..D {
            let g = f.nb[a] as usize;
            assert!(h.facets[g].alive, "facet {i}: neighbour {g} is dead");
            assert!(
                h.facets[g].nb.contains(&(i as u32)),
                "facets {i}, {g}: not mutual"
            );
        }
    }
    assert_eq!(h.live, live.len(), "the live count");
    live.len()
}

#[test]
fn coplanar_points_become_vertices_of_a_valid_triangulation() {
    // the cube [-1, 1]^3: start from a simplex of four of its corners holding the origin
    let corners: Vec<[f64; 3]> = (0..8)
        .map(|k| {
            let s = |b: usize| if k >> b & 1 == 1 { 1.0 } else { -1.0 };
            [s(0), s(1), s(2)]
        })
        .collect();
    let start = vec![corners[0], corners[3], corners[5], corners[6]];
    let mut h = Hull::simplex(start).expect("a non-degenerate tetrahedron");
    check(&h);
    let eps = 1e-12;
    // the other corners (each on the plane of facets already there: the cube's faces), then
    // face centres and edge midpoints, which lie on the faces and are never beyond the hull
    let mut extra: Vec<[f64; 3]> = vec![corners[1], corners[2], corners[4], corners[7]];
    for axis in 0..3 {
        for s in [1.0, -1.0] {
            let mut c = [0.0; 3];
            c[axis] = s;
            extra.push(c);
        }
    }
    for axis in 0..3 {
        for (s, t) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            let mut c = [s, t, 0.0];
            c.rotate_right(axis);
            extra.push(c);
        }
    }
    for (k, p) in extra.iter().enumerate() {
        // seed: a live facet the point is on or above, as the EPA loop would pass
        let seed = (0..h.facets.len())
            .filter(|&i| h.facets[i].alive)
            .max_by(|&a, &b| {
                let da = dot(&h.facets[a].normal, p) - h.facets[a].beta;
                let db = dot(&h.facets[b].normal, p) - h.facets[b].beta;
                da.total_cmp(&db)
            })
            .expect("live facets") as u32;
        let above = dot(&h.facets[seed as usize].normal, p) - h.facets[seed as usize].beta;
        if above > eps {
            // beyond the hull: hidden-first, as the EPA loop inserts
            assert!(
                h.insert(*p, seed, -eps, 0.0) || h.insert(*p, seed, eps, 0.0),
                "point {k}"
            );
        } else {
            // on a facet's plane (not beyond any): the EPA loop never inserts such a point
            assert!(above > -1e-9, "point {k} is inside");
        }
        check(&h);
    }
    // eight corners only: every other point lies on a face and was never beyond the hull
    assert_eq!(h.pts.len(), 8);
    // a triangulated sphere with V vertices has 2V − 4 triangles; every facet is at distance 1
    let live = check(&h);
    assert_eq!(live, 2 * h.pts.len() - 4);
    for f in h.facets.iter().filter(|f| f.alive) {
        assert!((f.low - 1.0).abs() < 1e-12, "facet offset {}", f.low);
    }
}

/// The tetrahedron with the face `x = 1` (vertices 0–2) and the apex `(−1, 0, 0)` (vertex 3).
fn tetrahedron() -> Hull<3> {
    Hull::simplex(vec![
        [1.0, -1.0, -1.0],
        [1.0, 1.0, -1.0],
        [1.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
    ])
    .expect("a tetrahedron")
}

/// The facet of [`tetrahedron`] on the plane `x = 1` (the one without the apex).
fn face_x(h: &Hull<3>) -> usize {
    (0..h.facets.len())
        .find(|&i| !h.facets[i].v.contains(&3))
        .expect("the face x = 1")
}

#[test]
fn a_point_on_the_plane_of_a_neighbouring_facet_keeps_that_facet() {
    // a new point beyond one facet (the face x = 1) and exactly on the plane of a neighbouring
    // one (the bottom facet): counted hidden first, the bottom facet stays and the new point
    // gets a coplanar neighbour of it
    let mut h = tetrahedron();
    let before = check(&h);
    assert_eq!(before, 4);
    // the bottom facet: through (1, −1, −1), (1, 1, −1), (−1, 0, 0)
    let f_bottom = (0..h.facets.len())
        .find(|&i| {
            let v = h.facets[i].v;
            !v.contains(&2)
        })
        .expect("the facet without the top vertex");
    let n = h.facets[f_bottom].normal;
    let beta = h.facets[f_bottom].beta;
    // a point on that plane, beyond the x = 1 face: move from (1, 0, -1) along the plane
    let base = [1.0, 0.0, -1.0];
    let mut dir = [1.0, 0.0, 0.0];
    let t = dot(&n, &dir);
    for k in 0..3 {
        dir[k] -= t * n[k];
    }
    let p = [
        base[0] + 0.5 * dir[0],
        base[1] + 0.5 * dir[1],
        base[2] + 0.5 * dir[2],
    ];
    assert!((dot(&n, &p) - beta).abs() < 1e-12, "p on the bottom plane");
    let f_x = face_x(&h);
    assert!(dot(&h.facets[f_x].normal, &p) > h.facets[f_x].beta + 1e-3);
    assert!(h.insert(p, f_x as u32, -1e-12, 0.0));
    check(&h);
    // the bottom facet survived (coplanar counts as hidden), with a coplanar new neighbour
    assert!(h.facets[f_bottom].alive);
}

#[test]
fn a_seed_facet_that_cannot_see_the_point_is_refused() {
    // forced onto a facet that cannot see it, a point would make the polytope non-convex (the
    // sliver fault of the inscribed-radius search): `insert` refuses it and changes nothing
    let mut h = tetrahedron();
    let f_x = face_x(&h) as u32;
    // inside, on the far side from the face x = 1, and a NaN: none is beyond that face
    for p in [[0.2, 0.0, 0.0], [-3.0, 0.0, 0.0], [f64::NAN, 0.0, 0.0]] {
        for eps in [-1e-12, 1e-12] {
            assert!(!h.insert(p, f_x, eps, 0.0), "{p:?} inserted at eps {eps}");
        }
    }
    assert_eq!(check(&h), 4);
    assert_eq!(h.pts.len(), 4);
    // the same facet takes a point beyond it
    assert!(h.insert([2.0, 0.0, 0.0], f_x, -1e-12, 0.0));
    check(&h);
}
