#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/OrientedBox.hpp"

namespace ariadne::scan_processing {

/// Heading of the minimum-area rectangle around footprint points (rotating calipers over their
/// convex hull, OpenCV minAreaRect), rad in (-pi/2, pi/2], along the rectangle's longer side.
/// Frame of the points. 0 for fewer than two distinct points.
double MinAreaRectYaw(const std::vector<Eigen::Vector2d>& footprint_xy);

/// The box with heading yaw_rad that holds every footprint point, with the given z range, grown
/// by margin_m on every side of the footprint. Frame and units are those of the points (m).
/// Empty input gives an empty box at the origin.
geometry::OrientedBox FitBoxWithYaw(const std::vector<Eigen::Vector2d>& footprint_xy,
                                    double yaw_rad, double z_min_m, double z_max_m,
                                    double margin_m);

/// The minimum-area box of the points: FitBoxWithYaw(points, MinAreaRectYaw(points), ...).
geometry::OrientedBox FitFootprintBox(const std::vector<Eigen::Vector2d>& footprint_xy,
                                      double z_min_m, double z_max_m, double margin_m);

}  // namespace ariadne::scan_processing
