//! The document of a polygon to fixture (`graspq fixture`, LBR section V): its vertices and the
//! options of [`crate::fixture::optimal_fixture`].
use super::contact::shape;
use crate::error::Result;
use crate::fixture::{FingerCount, FixtureOptions};
use crate::geometry::Polygon;
use crate::limits;
use nalgebra::Point2;
use serde::Deserialize;

/// `k` in a fixture document: one stiffness for every edge, or one per edge.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum FixtureStiffness {
    /// The same `k` at every edge.
    One(f64),
    /// `k` of each edge, in vertex order (edge `i` runs from vertex `i` to `i + 1`).
    PerEdge(Vec<f64>),
}

/// A polygon and the options of its optimal fixture (schema in [`super`]).
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FixtureDoc {
    /// The vertices `[x, y]` of a simple polygon, in either orientation.
    pub vertices: Vec<Vec<f64>>,
    /// 3 or 4 (default 3).
    #[serde(default)]
    pub fingers: Option<usize>,
    /// Contact stiffness `k > 0` (default 1).
    #[serde(default)]
    pub k: Option<FixtureStiffness>,
    /// Total preload `f_T > 0` (default 1; LBR Lemma 3).
    #[serde(default)]
    pub f_total: Option<f64>,
    /// Disc finger radius `r ≥ 0` (default 0: point fingers).
    #[serde(default)]
    pub finger_radius: Option<f64>,
}

impl FixtureDoc {
    /// The polygon and the options, validated; `fingers` (a command-line choice) overrides
    /// the document's. The combination count is checked against its limit
    /// ([`limits::check_fixture`]) before the polygon's quadratic simplicity check. The
    /// numbers of the options are checked by the search itself ([`FixtureOptions::validate`]).
    pub fn problem(&self, fingers: Option<usize>) -> Result<(Polygon, FixtureOptions)> {
        let count = FingerCount::from_count(fingers.or(self.fingers).unwrap_or(3))?;
        limits::check_fixture("vertices", count.get(), self.vertices.len())?;
        let vertices = (self.vertices.iter().enumerate())
            .map(|(i, v)| match v.as_slice() {
                [x, y] => Ok(Point2::new(*x, *y)),
                _ => Err(shape(&format!("vertices[{i}]"), "(2,)", v.len())),
            })
            .collect::<Result<Vec<_>>>()?;
        let polygon = Polygon::new(&vertices)?;
        let defaults = FixtureOptions::new(count);
        let options = FixtureOptions {
            stiffness: match &self.k {
                None => defaults.stiffness.clone(),
                Some(FixtureStiffness::One(k)) => vec![*k],
                Some(FixtureStiffness::PerEdge(k)) => k.clone(),
            },
            f_total: self.f_total.unwrap_or(defaults.f_total),
            finger_radius: self.finger_radius.unwrap_or(defaults.finger_radius),
            ..defaults
        };
        Ok((polygon, options))
    }
}
