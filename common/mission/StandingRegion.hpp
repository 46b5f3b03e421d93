#pragma once

#include <vector>

#include "control/Footprint.hpp"
#include "geometry/Polygon2.hpp"
#include "geometry/Pose2.hpp"
#include "mapping/MappingConfig.hpp"
#include "mapping/ScanMapping.hpp"

namespace ariadne::mission {

/// Radius of the disc the robot sweeps turning on the spot about its axle midpoint, grown by
/// margin_m, m.
double TurningRadius(const control::RobotFootprint& f, double margin_m);

/// Points along the polyline no farther than step_m apart, both ends and every vertex
/// included (each segment split evenly), m. Empty for an empty polyline.
std::vector<Eigen::Vector2d> PointsAlong(const std::vector<Eigen::Vector2d>& polyline,
                                         double step_m);

/// The disc swept by the footprint turning about the robot origin (T_map_robot, map frame),
/// grown by margin_m, as a CCW 16-gon (circumscribing the disc) with unseen edges.

geometry::LabeledPolygon TurningDisc(const control::RobotFootprint& f,
                                     const geometry::Pose2& T_map_robot, double margin_m);

/// The footprint of the standing robot (grown by margin_m) as a CCW polygon with unseen edges,
/// map frame.
geometry::LabeledPolygon StandingFootprint(const control::RobotFootprint& f,
                                           const geometry::Pose2& T_map_robot, double margin_m);

/// Unites every slice polygon of the scan with the standing region (MissionConfig::
/// standing_footprint_margin_m): the floor under the robot is free, it stands there.
void AddStandingFootprint(mapping::ScanMapResult& scan, const geometry::LabeledPolygon& footprint,
                          const mapping::UnionConfig& config);

}  // namespace ariadne::mission
