#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/OrientedBox.hpp"

namespace ariadne::mission {

/// The box of least footprint area, in any heading, that holds the points (frame of the points,
/// m), with the z range [z_min_m, z_max_m]. One side of the least-area rectangle around a point
/// set lies along an edge of its convex hull, so the direction of every hull edge is tried, and
/// yaw_hint_rad first: it is kept unless another is smaller by more than 1e-6 of the area. Empty
/// input gives an empty box at the origin.
geometry::OrientedBox LeastAreaBox(const std::vector<Eigen::Vector2d>& points, double yaw_hint_rad,
                                   double z_min_m, double z_max_m);

/// The smallest box in `a`'s orientation that holds both footprints and both z ranges.
geometry::OrientedBox UnionInFrameOf(const geometry::OrientedBox& a,
                                     const geometry::OrientedBox& b);

/// The least-area box (LeastAreaBox) holding both footprints and both z ranges; ties keep `a`'s
/// heading. Growing in `a`'s own frame instead inflates a box with every view that sees the
/// object at another yaw: two 0.6 m squares 35 deg apart give 0.70 m^2 there, 0.57 m^2 here.
geometry::OrientedBox UnionBox(const geometry::OrientedBox& a, const geometry::OrientedBox& b);

}  // namespace ariadne::mission
