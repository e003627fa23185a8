//! Frames, the frame change `T` (LBR eq. 1), vertex sets, screw axes, polygons, and the exact
//! power-of-two changes of unit behind graspq's scale-free computations.
pub mod frame;
pub mod polygon;
pub mod scale;
pub mod screw;
pub mod vertices;

pub use frame::{PlanarFrameChange, SpatialFrameChange};
pub use polygon::{Polygon, PolygonEdge};
pub use scale::LocalFrame2;
pub use screw::ScrewAxis;
pub use vertices::{PlanarVertices, SpatialVertices};
