//! Scoring a grasp on an object in one call: `d(0, W_c^1)` and `d(0, W_c^M)` (ZQ eqs. 36–37) in
//! the invariant frame (eqs. 28–32) and in GraspIt!'s convention (eqs. 5–7 with the torque
//! origin at the centre of mass and torques divided by the max radius), and the stiffness
//! quality `Q` (LBR Definition 2) of linear springs with `ρ_max` over the hull vertices.
use super::object::ObjectGeometry;
use crate::stiffness::{
    SpatialQuality, SpatialStiffness, spatial_quality, spatial_spring_stiffness,
};
use crate::wrench::{
    Criterion, Distance, DistanceOptions, SpatialContact, SpatialGrasp, TorqueFrame,
};
use crate::{GraspqError, Result};
use nalgebra::Point3;

/// What [`score`] computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScoreOptions {
    /// Compute the invariant-frame distances (ZQ eqs. 28–32).
    pub invariant: bool,
    /// Compute the GraspIt!-convention distances (origin = centre of mass, scale = max radius).
    pub graspit: bool,
    /// Compute the stiffness quality `Q` with these linear springs `(k_n, k_t)`; frictionless
    /// contacts get no tangential spring.
    pub springs: Option<(f64, f64)>,
    /// Options of the distance maximiser.
    pub distance: DistanceOptions,
}

impl Default for ScoreOptions {
    fn default() -> Self {
        ScoreOptions {
            invariant: true,
            graspit: true,
            springs: Some((1.0, 1.0)),
            distance: DistanceOptions::default(),
        }
    }
}

/// The two distances of one torque convention.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistancePair {
    /// `d(0, W_c^1)`.
    pub w1: Distance<6>,
    /// `d(0, W_c^M)`.
    pub wm: Distance<6>,
}

/// Every measure of one grasp.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspScore {
    /// Invariant-frame distances (if requested).
    pub invariant: Option<DistancePair>,
    /// GraspIt!-convention distances (if requested).
    pub graspit: Option<DistancePair>,
    /// The stiffness quality (if requested). `None` inside `Some` means the spring stiffness is
    /// singular (the grasp has a zero-stiffness direction): `Q = 0`.
    pub stiffness: Option<Option<SpatialQuality>>,
}

impl GraspScore {
    /// `Q`, 0 for a singular stiffness, NaN if not computed.
    pub fn q(&self) -> f64 {
        match &self.stiffness {
            Some(Some(s)) => s.q,
            Some(None) => 0.0,
            None => f64::NAN,
        }
    }
}

fn pair(grasp: &SpatialGrasp, opts: &DistanceOptions) -> DistancePair {
    DistancePair {
        w1: grasp.distance_with(Criterion::W1, opts),
        wm: grasp.distance_with(Criterion::WM, opts),
    }
}

/// Scores `contacts` on `object` (see module docs). Errors: no contacts, coincident contacts
/// (invariant frame), bad springs.
pub fn score(
    object: &ObjectGeometry,
    contacts: &[SpatialContact],
    opts: &ScoreOptions,
) -> Result<GraspScore> {
    if contacts.is_empty() {
        return Err(GraspqError::Empty {
            item: "contacts".into(),
            min: 1,
        });
    }
    let invariant = if opts.invariant {
        Some(pair(
            &SpatialGrasp::new(contacts.to_vec(), TorqueFrame::Invariant)?,
            &opts.distance,
        ))
    } else {
        None
    };
    let graspit = if opts.graspit {
        let frame = TorqueFrame::Classic {
            origin: object.center_of_mass.coords,
            length: object.max_radius,
        };
        Some(pair(
            &SpatialGrasp::new(contacts.to_vec(), frame)?,
            &opts.distance,
        ))
    } else {
        None
    };
    let stiffness = match opts.springs {
        None => None,
        Some((kn, kt)) => Some(stiffness_q(object, contacts, kn, kt)?),
    };
    Ok(GraspScore {
        invariant,
        graspit,
        stiffness,
    })
}

/// LBR's `Q` for linear springs at the contacts (`k_t = 0` at frictionless contacts), with the
/// torque-free reference at the object's centre of mass (`Q` is frame invariant, LBR eq. 3).
pub fn stiffness_q(
    object: &ObjectGeometry,
    contacts: &[SpatialContact],
    kn: f64,
    kt: f64,
) -> Result<Option<SpatialQuality>> {
    let c = object.center_of_mass.coords;
    let points: Vec<Point3<f64>> = contacts.iter().map(|x| Point3::from(x.point - c)).collect();
    let normals: Vec<_> = contacts.iter().map(|x| x.normal).collect();
    let kns = vec![kn; contacts.len()];
    let kts: Vec<f64> = contacts
        .iter()
        .map(|x| if x.model.mu() > 0.0 { kt } else { 0.0 })
        .collect();
    let k = spatial_spring_stiffness(&points, &normals, &kns, &kts)?;
    let hull: Vec<Point3<f64>> = object
        .hull_vertices
        .iter()
        .map(|v| Point3::from(v.coords - c))
        .collect();
    // A singular stiffness has Q = 0. `K` can pass its own check and yet be singular to
    // rounding: the Schur complement `K_V` of a two-finger grasp then has an eigenvalue of
    // −2e-13 (seen on antipodal pairs of the dataset generator), which is the same Q = 0.
    let quality = SpatialStiffness::new(k).and_then(|k| spatial_quality(&k, &hull));
    match quality {
        Ok(q) => Ok(Some(q)),
        Err(GraspqError::NotPositiveDefinite { .. }) => Ok(None),
        Err(e) => Err(e),
    }
}

#[cfg(test)]
mod singular_tests {
    use super::*;
    use nalgebra::Vector3;

    /// Two antipodal frictional fingers hold no rotation about their line: `K` is singular, and
    /// to rounding its Schur complement may come out slightly negative instead of zero. Either
    /// way `Q = 0` (`Ok(None)`), never an error.
    #[test]
    fn a_two_finger_pinch_has_q_zero_in_every_direction() {
        let object = ObjectGeometry {
            center_of_mass: Point3::new(0.1, -0.2, 0.05),
            max_radius: 2.0,
            hull_vertices: [-1.0f64, 1.0]
                .iter()
                .flat_map(|&x| {
                    [-1.0f64, 1.0].iter().flat_map(move |&y| {
                        [-1.0f64, 1.0].iter().map(move |&z| Point3::new(x, y, z))
                    })
                })
                .collect(),
        };
        let mut seen = 0;
        for k in 0..200 {
            let a = 0.37 * k as f64;
            let e = Vector3::new(
                a.cos() * (0.3 * a).sin(),
                a.sin() * (0.3 * a).sin(),
                (0.3 * a).cos(),
            );
            let c = Vector3::new(0.01 * (k % 7) as f64, -0.02, 0.003 * (k % 5) as f64);
            let contacts = [
                SpatialContact::pcwf(c + e, -e, 0.5).unwrap(),
                SpatialContact::pcwf(c - e, e, 0.5).unwrap(),
            ];
            let q = stiffness_q(&object, &contacts, 1.0, 0.7).unwrap();
            seen += usize::from(q.is_none());
            if let Some(q) = q {
                assert!(q.q.abs() <= 1e-9, "{k}: {}", q.q);
            }
        }
        assert!(seen > 0);
    }
}
