#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"
#include "world/World.hpp"

namespace ariadne::world {

/// True when p lies inside the prism or on its boundary (world frame, m).
bool Contains(const PrismSolid& prism, const Eigen::Vector3d& p);

/// True when p lies inside the cylinder or on its boundary.
bool Contains(const CylinderSolid& cylinder, const Eigen::Vector3d& p);

/// True when the prism and the box share a point (closed sets; touching counts).
bool Intersects(const PrismSolid& prism, const geometry::OrientedBox& box);

/// True when the cylinder and the box share a point (closed sets; touching counts).
bool Intersects(const CylinderSolid& cylinder, const geometry::OrientedBox& box);

/// True when the triangle a-b-c and the box share a point (separating axis test).
bool TriangleIntersectsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const geometry::OrientedBox& box);

/// Number of polygon sides that approximate a circle of the radius with at most max_error_m
/// between the polygon and the circle (at least 16, at most 256).
int CircleSegments(double radius_m, double max_error_m);

/// Counter-clockwise polygon approximating the cylinder's circle. Its vertices sit slightly
/// outside the circle so that the polygon deviates from the circle by at most half the chord
/// sagitta on either side (the mean radius equals the true radius).
geometry::Ring2 CirclePolygon(const Eigen::Vector2d& center_xy, double radius_m, int segments);

/// Minimum-area rectangle (rotating calipers over the convex hull) around points in the plane,
/// with the given z extent. Degenerate inputs give a zero-size box at their centre.
geometry::OrientedBox MinAreaBox(const std::vector<Eigen::Vector2d>& points, double z_min_m,
                                 double z_max_m);


}  // namespace ariadne::world
