//! Pictures: SVG documents and a PLY scene, written as plain text (no dependency).
//!
//! * [`views_svg`] — a grasp in orthographic views (front, top, side; ZQ Fig. 5 for any
//!   object): each body's outline (silhouette edges and creases of its mesh) over the area it
//!   covers, the contacts as dots, their inward normals as arrows and their friction
//!   cones (half-angle `atan μ`, ZQ eq. 2) as projected outlines; hidden contacts dashed.
//! * [`ply`] — the same scene for any 3-D viewer: the bodies, a marker per contact and its cone,
//!   with vertex colours (ASCII PLY).
//! * [`HeatMap`] — values on a 2-D grid as heat maps with shared colour scales and the minimum
//!   marked (ZQ Fig. 4).
//! * [`LinePlot`] — a line chart (LBR Fig. 3b).
//! * [`solid_mesh`] — the solid common to convex primitives as a mesh (ZQ Example 2's hammer
//!   head is the ellipsoid `S3` capped by the spheres `S1`, `S2`).
//! * [`svg`] — the shared SVG writing (escaping, numbers, ticks) that the fixture pictures
//!   ([`crate::fixture::fixture_svg`]) use too.
//!
//! Drawing a search result (e.g. of [`crate::grasp_search::optimize_on_mesh`]):
//!
//! ```
//! use graspq_core::draw::{self, Body, DrawContact, ViewOptions, PlyOptions};
//! use graspq_core::mesh::{Cuboid, Surface};
//! use graspq_core::wrench::ContactModel;
//! use nalgebra::{Point3, Vector3};
//!
//! let mesh = Cuboid::new(Point3::origin(), Vector3::new(40.0, 15.0, 15.0))?.to_mesh(4)?;
//! let frames = [
//!     graspq_core::mesh::ContactFrame::from_point_normal(Point3::new(0.0, 15.0, 0.0), -Vector3::y())?,
//!     graspq_core::mesh::ContactFrame::from_point_normal(Point3::new(0.0, -15.0, 0.0), Vector3::y())?,
//! ];
//! let contacts = DrawContact::from_frames(&frames, &[ContactModel::Pcwf { mu: 0.5 }; 2])?;
//! let bodies = [Body { mesh: &mesh, label: "cuboid" }];
//! let svg = draw::views_svg(&bodies, &contacts, &ViewOptions {
//!     title: "two fingers".into(),
//!     unit: "mm".into(),
//!     ..Default::default()
//! })?;
//! assert_eq!(svg.matches(r#"class="contact""#).count(), 2 * 3); // 2 contacts × 3 views
//! let ply = draw::ply(&bodies, &contacts, &PlyOptions::default())?;
//! assert!(ply.starts_with("ply\nformat ascii 1.0\n"));
//! # Ok::<(), graspq_core::GraspqError>(())
//! ```
mod colour;
mod fill;
mod heatmap;
mod lineplot;
mod outline;
mod ply;
mod project;
mod scene;
mod solid;
pub mod svg;
mod views;

pub use colour::{luminance, palette, tint, viridis};
pub use fill::mesh_fill;
pub use heatmap::{GridAxis, HeatMap, HeatPanel, HeatRow, grid_argmin};
pub use lineplot::{Annotation, LinePlot, Marker, Series};
pub use outline::{Polylines, mesh_outline, simplify};
pub use ply::{PlyOptions, ply};
pub use project::{ScreenMap, View, convex_hull_2d};
pub use scene::{Body, DrawContact, NEEDLE_TAN, scene_bounds};
pub use solid::solid_mesh;
pub use views::{ViewOptions, views_svg};
