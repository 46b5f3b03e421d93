#pragma once

#include <Eigen/Core>
#include <vector>

namespace ariadne::mission {

/// A convex polygon of the floor plane as counter-clockwise vertices, m (fewer than 3: empty).
using ConvexRegion = std::vector<Eigen::Vector2d>;

/// The convex hull of the points grown by margin_m (each point replaced by the 8 corners of the
/// octagon circumscribing its disc of radius margin_m), m.
ConvexRegion GrownHull(const std::vector<Eigen::Vector2d>& points, double margin_m);

/// The overlap of two convex regions (Sutherland-Hodgman clipping of `a` by each edge of `b`);
/// empty when they do not overlap.
ConvexRegion IntersectConvex(const ConvexRegion& a, const ConvexRegion& b);

/// The region with a disc (centre, radius, m; floor known free, e.g. where the robot stood)
/// cut off as far as what was measured allows: the half-plane cut perpendicular to the
/// direction from the centre to the nearest point of `hold` (the returns' hull; without any,
/// the region's nearest point, and only for a centre outside the region) removes the side
/// towards the centre up to the disc's tangent, or up to that nearest measured point if it lies
/// nearer. The region itself when the disc does not reach into it that way or the centre lies
/// inside `hold`. `hold` is a convex hull (geometry::ConvexHull; fewer than 3 points allowed).
ConvexRegion CutDisc(const ConvexRegion& region, const Eigen::Vector2d& center_m, double radius_m,
                     const ConvexRegion& hold);

/// Whether p lies inside or on the convex region.
bool ContainsPoint(const ConvexRegion& region, const Eigen::Vector2d& p);

}  // namespace ariadne::mission
