//! ZQ Example 1 (section 5, Figs. 3–4), built once for the demo, the tests and the benches: an
//! 80 × 30 × 30 mm cuboid centred at the origin, long axis `x`, held by two antipodal PCwF
//! couples (`μ = 0.2`, [`ZQ_CUBOID_MU`]) on the midlines of its four long facets — couple 1 on
//! the `±y` facets moved by `s1` along `+x`, couple 2 on the `±z` facets moved by `s2` along
//! `−x`; the paper's grid is `s1, s2 ∈ {0, 2, …, 40}` mm.
//!
//! With the invariant `G_i` (eqs. 28–32) the grasp depends on `s1 + s2` only: changing
//! `s1 − s2` translates the four contacts together, and Theorem 1 makes `d` invariant under
//! that frame change. Only linearised cones (eq. 48) depend on the contact tangents.
use crate::Result;
use crate::wrench_set::contact::{ContactModel, SpatialContact};
use crate::wrench_set::grasp_matrix::{SpatialGrasp, TorqueFrame};
use nalgebra::Vector3;

/// The friction coefficient of the example's contacts.
pub const ZQ_CUBOID_MU: f64 = 0.2;

/// The cuboid's half-extents in mm (`80 × 30 × 30`).
pub const ZQ_CUBOID_HALF_EXTENTS: [f64; 3] = [40.0, 15.0, 15.0];

/// The first tangent of each contact, which orients the edges of a linearised cone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CuboidTangents {
    /// Along the cuboid's long axis `x` (cone edges along `±x` and the facet's other axis).
    #[default]
    Axis,
    /// At 45° to the long axis.
    Diagonal,
}

/// The grasp at `(s1, s2)` in mm (module docs), in the invariant form.
pub fn zq_cuboid_grasp(s1: f64, s2: f64, tangents: CuboidTangents) -> Result<SpatialGrasp> {
    let [_, hy, hz] = ZQ_CUBOID_HALF_EXTENTS;
    let x = Vector3::x();
    let tangent = |n: Vector3<f64>| match tangents {
        CuboidTangents::Axis => x,
        CuboidTangents::Diagonal => (x + n.cross(&x)).normalize(),
    };
    let model = ContactModel::Pcwf { mu: ZQ_CUBOID_MU };
    let contacts = [
        (Vector3::new(s1, hy, 0.0), -Vector3::y()),
        (Vector3::new(s1, -hy, 0.0), Vector3::y()),
        (Vector3::new(-s2, 0.0, hz), -Vector3::z()),
        (Vector3::new(-s2, 0.0, -hz), Vector3::z()),
    ]
    .into_iter()
    .enumerate()
    .map(|(i, (p, n))| SpatialContact::new_indexed(i, p, n, model, Some(tangent(n))))
    .collect::<Result<Vec<_>>>()?;
    SpatialGrasp::new(contacts, TorqueFrame::Invariant)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grasp_depends_on_s1_plus_s2_only() {
        let o = crate::distance::result::DistanceOptions {
            cone: crate::wrench_set::support::Cone::Linearised { edges: 4 },
            ..Default::default()
        };
        let c = crate::wrench_set::aggregate::Criterion::W1;
        let a = zq_cuboid_grasp(10.0, 30.0, CuboidTangents::Axis).unwrap();
        let b = zq_cuboid_grasp(40.0, 0.0, CuboidTangents::Axis).unwrap();
        let (da, db) = (a.distance_with(c, &o).d, b.distance_with(c, &o).d);
        assert!((da - db).abs() < 1e-9 * da.abs(), "{da} {db}");
        assert!(zq_cuboid_grasp(f64::NAN, 0.0, CuboidTangents::Diagonal).is_err());
    }
}
