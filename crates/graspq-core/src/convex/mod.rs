//! Convex sets behind a support mapping: the nearest point to the origin by GJK/Wolfe, and the
//! inscribed radius by an EPA-style inner polytope grown from an initial simplex. The distance
//! engine runs them on wrench sets (ZQ eqs. 36–37); they need only [`support_map::SupportMap`].
mod initial_simplex;
mod inner_hull;
pub(crate) mod inscribed_radius;
pub(crate) mod nearest_point;
pub(crate) mod support_map;
