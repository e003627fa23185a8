//! Linear-spring contact stiffness models (LBR Example 1, after Nguyen [3]) and the frictionless
//! form `Σ k_i w_i w_iᵀ` (LBR Lemma 5).
//!
//! Planar: `K = Σ_i k_n,i φ_i φ_iᵀ + k_t,i ψ_i ψ_iᵀ` with `φ_i = (n_i, r_i × n_i)`,
//! `ψ_i = (t_i, r_i × t_i)`, `t_i` the normal turned by +90°, `r × n = r_x n_y − r_y n_x`.
//! Spatial: the same with two unit tangents `t_1, t_2` orthogonal to `n_i`, both with stiffness
//! `k_t,i` (isotropic tangential compliance; since `t_1t_1ᵀ + t_2t_2ᵀ = I − nnᵀ`, the result does
//! not depend on which tangents are chosen). `φ = (n, r × n)` in 3-D.
//! Frictionless: `k_t = 0`, i.e. `K = Σ k_i w_i w_iᵀ` with `w_i = (n_i, r_i × n_i)`.
//!
//! The result is the raw symmetric positive semidefinite matrix (a single contact gives a
//! singular one); wrap it in [`crate::stiffness::PlanarStiffness`] /
//! [`crate::stiffness::SpatialStiffness`] to validate it as a grasp stiffness.
//!
//! Input checks: equal lengths (`Shape`), at least one contact (`Empty`), finite values
//! (`NonFinite`), normals within [`NORMAL_TOLERANCE`] of unit length (normalised, else
//! `NotUnit` — a zero normal included), stiffnesses `≥ 0` (`OutOfRange`). A stiffness slice may
//! have length 1 to apply one value to every contact.
//!
//! **Units.** The sum is formed with the stiffnesses divided by the power of two of the largest
//! one and the points by that of the largest coordinate (exact), and the blocks are scaled back
//! (`K11` by the stiffness unit, `K12` by it times the length unit, `K22` by it times the length
//! unit squared), so `k_i r_i²` can neither overflow nor underflow on the way, and the result is
//! exactly homogeneous under power-of-two changes of unit. A matrix too large for `f64` is
//! `OutOfRange`.
use crate::error::{GraspqError, Result};
use crate::geometry::scale::{ldexp, max_exponent};
use crate::stiffness::units::{StiffnessUnits, unrepresentable};
use nalgebra::{Matrix3, Matrix6, Point2, Point3, SMatrix, Vector2, Vector3, Vector6};

/// Accepted relative deviation of a normal's length from 1 (within it, normals are normalised).
pub const NORMAL_TOLERANCE: f64 = 1e-6;

fn check_len(item: &str, len: usize, n: usize, allow_one: bool) -> Result<()> {
    if len == n || (allow_one && len == 1) {
        Ok(())
    } else {
        Err(GraspqError::Shape {
            item: item.to_string(),
            expected: if allow_one {
                format!("(1,) or ({n},)")
            } else {
                format!("({n},)")
            },
            got: format!("({len},)"),
        })
    }
}

fn finite(item: &str, index: usize, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(GraspqError::NonFinite {
            item: item.to_string(),
            index,
            value,
        })
    }
}

/// Checks and returns the `i`-th stiffness of a broadcastable slice.
fn stiffness_at(item: &str, ks: &[f64], i: usize) -> Result<f64> {
    let j = if ks.len() == 1 { 0 } else { i };
    let k = finite(item, j, ks[j])?;
    if k < 0.0 {
        return Err(GraspqError::OutOfRange {
            item: item.to_string(),
            index: j,
            requirement: ">= 0".into(),
            value: k,
        });
    }
    Ok(k)
}

/// Normalises a normal whose length is within [`NORMAL_TOLERANCE`] of 1.
pub(crate) fn unit_normal<const D: usize>(
    item: &str,
    index: usize,
    n: &nalgebra::SVector<f64, D>,
) -> Result<nalgebra::SVector<f64, D>> {
    for (j, &x) in n.iter().enumerate() {
        finite(item, index * D + j, x)?;
    }
    let norm = n.norm();
    if norm.is_nan() || (norm - 1.0).abs() > NORMAL_TOLERANCE {
        return Err(GraspqError::NotUnit {
            item: item.to_string(),
            index,
            value: norm,
            tolerance: NORMAL_TOLERANCE,
        });
    }
    Ok(n / norm)
}

fn check_counts(n: usize, normals: usize, kn: usize, kt: Option<usize>) -> Result<()> {
    if n == 0 {
        return Err(GraspqError::Empty {
            item: "points".into(),
            min: 1,
        });
    }
    check_len("normals", normals, n, false)?;
    check_len("kn", kn, n, true)?;
    if let Some(kt) = kt {
        check_len("kt", kt, n, true)?;
    }
    Ok(())
}

/// The units in which to sum: stiffness unit `2^s` (largest stiffness used), length unit `2^l`
/// (largest coordinate), as [`StiffnessUnits`] `{force: s + l, length: l}`.
fn sum_units(ks: [&[f64]; 2], coords: impl Iterator<Item = f64>) -> StiffnessUnits {
    let s = max_exponent(ks.into_iter().flatten().copied()).unwrap_or(0);
    let l = max_exponent(coords).unwrap_or(0);
    StiffnessUnits {
        force: s + l,
        length: l,
    }
}

/// The summed `K'` back in the caller's units; `OutOfRange` if an entry overflows.
fn restored<const N: usize>(
    units: &StiffnessUnits,
    kn: &SMatrix<f64, N, N>,
    kn_name: &str,
) -> Result<SMatrix<f64, N, N>> {
    let k = units.restore(kn);
    match k.iter().find(|x| !x.is_finite()) {
        Some(&bad) => Err(unrepresentable(kn_name, "stiffness matrix", bad)),
        None => Ok(k),
    }
}

fn cross2(r: &Vector2<f64>, n: &Vector2<f64>) -> f64 {
    r.x * n.y - r.y * n.x
}

fn planar(
    points: &[Point2<f64>],
    normals: &[Vector2<f64>],
    kn: &[f64],
    kt: Option<&[f64]>,
    kn_name: &str,
) -> Result<Matrix3<f64>> {
    check_counts(points.len(), normals.len(), kn.len(), kt.map(<[f64]>::len))?;
    for (i, (p, n)) in points.iter().zip(normals).enumerate() {
        finite("points", 2 * i, p.x)?;
        finite("points", 2 * i + 1, p.y)?;
        unit_normal("normals", i, n)?;
        stiffness_at(kn_name, kn, i)?;
        if let Some(kt) = kt {
            stiffness_at("kt", kt, i)?;
        }
    }
    let units = sum_units(
        [kn, kt.unwrap_or(&[])],
        points.iter().flat_map(|p| [p.x, p.y]),
    );
    let (ks, ls) = (units.length - units.force, -units.length);
    let mut k = Matrix3::zeros();
    for (i, (p, n)) in points.iter().zip(normals).enumerate() {
        let n = unit_normal("normals", i, n)?;
        let r = p.coords.map(|x| ldexp(x, ls));
        let phi = Vector3::new(n.x, n.y, cross2(&r, &n));
        k += phi * phi.transpose() * ldexp(stiffness_at(kn_name, kn, i)?, ks);
        if let Some(kt) = kt {
            let t = Vector2::new(-n.y, n.x);
            let psi = Vector3::new(t.x, t.y, cross2(&r, &t));
            k += psi * psi.transpose() * ldexp(stiffness_at("kt", kt, i)?, ks);
        }
    }
    restored(&units, &k, kn_name)
}

/// Two unit tangents completing `n` to an orthonormal frame.
fn tangents(n: &Vector3<f64>) -> [Vector3<f64>; 2] {
    let e = if n.x.abs() <= n.y.abs() && n.x.abs() <= n.z.abs() {
        Vector3::x()
    } else if n.y.abs() <= n.z.abs() {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let t1 = n.cross(&e).normalize();
    [t1, n.cross(&t1)]
}

fn screw(r: &Vector3<f64>, d: &Vector3<f64>) -> Vector6<f64> {
    let m = r.cross(d);
    Vector6::new(d.x, d.y, d.z, m.x, m.y, m.z)
}

fn spatial(
    points: &[Point3<f64>],
    normals: &[Vector3<f64>],
    kn: &[f64],
    kt: Option<&[f64]>,
    kn_name: &str,
) -> Result<Matrix6<f64>> {
    check_counts(points.len(), normals.len(), kn.len(), kt.map(<[f64]>::len))?;
    for (i, (p, n)) in points.iter().zip(normals).enumerate() {
        for j in 0..3 {
            finite("points", 3 * i + j, p[j])?;
        }
        unit_normal("normals", i, n)?;
        stiffness_at(kn_name, kn, i)?;
        if let Some(kt) = kt {
            stiffness_at("kt", kt, i)?;
        }
    }
    let units = sum_units(
        [kn, kt.unwrap_or(&[])],
        points.iter().flat_map(|p| [p.x, p.y, p.z]),
    );
    let (ks, ls) = (units.length - units.force, -units.length);
    let mut k = Matrix6::zeros();
    for (i, (p, n)) in points.iter().zip(normals).enumerate() {
        let n = unit_normal("normals", i, n)?;
        let r = p.coords.map(|x| ldexp(x, ls));
        let phi = screw(&r, &n);
        k += phi * phi.transpose() * ldexp(stiffness_at(kn_name, kn, i)?, ks);
        if let Some(kt) = kt {
            let kti = ldexp(stiffness_at("kt", kt, i)?, ks);
            for t in tangents(&n) {
                let psi = screw(&r, &t);
                k += psi * psi.transpose() * kti;
            }
        }
    }
    restored(&units, &k, kn_name)
}

/// `Σ k_n φφᵀ + k_t ψψᵀ` for planar linear-spring contacts (LBR Example 1's formula, from [3]).
pub fn planar_spring_stiffness(
    points: &[Point2<f64>],
    normals: &[Vector2<f64>],
    kn: &[f64],
    kt: &[f64],
) -> Result<Matrix3<f64>> {
    planar(points, normals, kn, Some(kt), "kn")
}

/// `Σ k_n φφᵀ + k_t (ψ1ψ1ᵀ + ψ2ψ2ᵀ)` for spatial linear-spring contacts (two tangents).
pub fn spatial_spring_stiffness(
    points: &[Point3<f64>],
    normals: &[Vector3<f64>],
    kn: &[f64],
    kt: &[f64],
) -> Result<Matrix6<f64>> {
    spatial(points, normals, kn, Some(kt), "kn")
}

/// `Σ k_i w_i w_iᵀ`, `w_i = (n_i, r_i × n_i)`: frictionless planar contacts (LBR Lemma 5 form).
pub fn planar_frictionless_stiffness(
    points: &[Point2<f64>],
    normals: &[Vector2<f64>],
    k: &[f64],
) -> Result<Matrix3<f64>> {
    planar(points, normals, k, None, "k")
}

/// `Σ k_i w_i w_iᵀ`, `w_i = (n_i, r_i × n_i)`: frictionless spatial contacts (LBR Lemma 5 form).
pub fn spatial_frictionless_stiffness(
    points: &[Point3<f64>],
    normals: &[Vector3<f64>],
    k: &[f64],
) -> Result<Matrix6<f64>> {
    spatial(points, normals, k, None, "k")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_springs_give_the_design_note_blocks() {
        // k_n = k_t = k: K11 = nkI, K12 = kΣ(−y, x), K22 = kΣ|r|² (docs/design.md).
        let pts = [Point2::new(1.0, 2.0), Point2::new(-0.5, 0.3)];
        let ns = [Vector2::new(0.6, 0.8), Vector2::new(-1.0, 0.0)];
        let k = planar_spring_stiffness(&pts, &ns, &[2.0], &[2.0]).unwrap();
        let expect = Matrix3::new(4.0, 0.0, -4.6, 0.0, 4.0, 1.0, -4.6, 1.0, 2.0 * (5.0 + 0.34));
        assert!((k - expect).norm() < 1e-13, "{k}");
    }

    #[test]
    fn spatial_springs_do_not_depend_on_the_tangents() {
        let p = [Point3::new(0.3, -0.2, 1.0)];
        let n = [Vector3::new(1.0, 2.0, 2.0) / 3.0];
        let k = spatial_spring_stiffness(&p, &n, &[1.0], &[1.0]).unwrap();
        // kn = kt: Σ over an orthonormal frame of (d, r×d)(d, r×d)ᵀ = [[I, −[r]^], [[r]^, −[r]^²]].
        let s = crate::geometry::frame::skew(&p[0].coords);
        let mut e = Matrix6::zeros();
        e.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
        e.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s));
        e.fixed_view_mut::<3, 3>(3, 0).copy_from(&s);
        e.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-s * s));
        assert!((k - e).norm() < 1e-14, "{k}");
    }

    #[test]
    fn frictionless_is_springs_without_tangential_part() {
        let p = [Point2::new(1.0, 0.0), Point2::new(0.0, 1.0)];
        let n = [Vector2::new(-1.0, 0.0), Vector2::new(0.0, -1.0)];
        let a = planar_frictionless_stiffness(&p, &n, &[3.0, 1.0]).unwrap();
        let b = planar_spring_stiffness(&p, &n, &[3.0, 1.0], &[0.0]).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn input_errors() {
        let p = [Point2::new(1.0, 0.0)];
        let e = planar_spring_stiffness(&p, &[Vector2::new(0.0, 0.0)], &[1.0], &[1.0]).unwrap_err();
        assert_eq!(e.kind(), "NotUnit");
        let e = planar_spring_stiffness(&p, &[Vector2::new(0.0, 1.1)], &[1.0], &[1.0]).unwrap_err();
        assert_eq!(e.kind(), "NotUnit");
        let e = planar_spring_stiffness(&p, &[Vector2::y()], &[-1.0], &[1.0]).unwrap_err();
        assert_eq!(e.kind(), "OutOfRange");
        let e =
            planar_spring_stiffness(&p, &[Vector2::y(), Vector2::y()], &[1.0], &[1.0]).unwrap_err();
        assert_eq!(e.kind(), "Shape");
        let e = spatial_frictionless_stiffness(&[], &[], &[1.0]).unwrap_err();
        assert_eq!(e.kind(), "Empty");
        let e = planar_spring_stiffness(
            &[Point2::new(f64::NAN, 0.0)],
            &[Vector2::y()],
            &[1.0],
            &[1.0],
        )
        .unwrap_err();
        assert_eq!(e.kind(), "NonFinite");
        // Within tolerance: normalised silently.
        let ok =
            planar_frictionless_stiffness(&p, &[Vector2::new(0.0, 1.0 + 1e-9)], &[1.0]).unwrap();
        assert!((ok[(1, 1)] - 1.0).abs() < 1e-15);
    }
}
