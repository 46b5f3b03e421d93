#pragma once

#include <vector>

#include "geometry/Polygon2.hpp"

namespace ariadne::geometry {

/// The convex hull of the points: counter-clockwise, no repeated or collinear vertices, the
/// first vertex not repeated (Andrew's monotone chain). Fewer than 3 distinct points come back
/// as they are, sorted and deduplicated.
Ring2 ConvexHull(std::vector<Eigen::Vector2d> points);

}  // namespace ariadne::geometry
