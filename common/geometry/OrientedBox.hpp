#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

namespace ariadne::geometry {

/// A box oriented in the floor plane with a vertical extent: the shape of segmented objects,
/// of the robot's footprint and of the obstacles the planner checks against. Map/world frame, metres.
struct OrientedBox {
    Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();   ///< centre in the plane, m
    Eigen::Vector2d half_extent = Eigen::Vector2d::Zero(); ///< half sizes along the box's own x and y, m
    double yaw_rad = 0.0;                                  ///< heading of the box's x axis, rad
    double z_min_m = 0.0;                                  ///< bottom, m
    double z_max_m = 0.0;                                  ///< top, m
};

/// The four corners of the box's footprint, counter-clockwise.
std::array<Eigen::Vector2d, 4> FootprintCorners(const OrientedBox& box);

/// True when the point lies inside the box (boundary included, within tolerance_m).
bool Contains(const OrientedBox& box, const Eigen::Vector3d& p, double tolerance_m = 0.0);

/// True when the footprints overlap (separating axis test; touching counts as overlap).
bool FootprintsOverlap(const OrientedBox& a, const OrientedBox& b);

/// True when the z intervals [z_min, z_max] overlap.
bool VerticalOverlap(const OrientedBox& a, const OrientedBox& b);

/// True when the two boxes intersect in 3D.
bool Intersects(const OrientedBox& a, const OrientedBox& b);

/// True when the segment p0-p1 crosses or touches the box's footprint.
bool FootprintIntersectsSegment(const OrientedBox& box, const Eigen::Vector2d& p0,
                                const Eigen::Vector2d& p1);

/// Footprint area, m^2, and volume, m^3.
double FootprintArea(const OrientedBox& box);
double Volume(const OrientedBox& box);

}  // namespace ariadne::geometry
