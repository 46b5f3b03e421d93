#pragma once

#include <vector>

#include "control/Footprint.hpp"
#include "geometry/PointCloud.hpp"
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

/// A disc of radius_m about the robot origin (T_map_robot, map frame) as a CCW 16-gon
/// (circumscribing the disc) with unseen edges.
geometry::LabeledPolygon Disc(const geometry::Pose2& T_map_robot, double radius_m);

/// The disc swept by the footprint turning about the robot origin (T_map_robot, map frame),
/// grown by margin_m, as Disc.
geometry::LabeledPolygon TurningDisc(const control::RobotFootprint& f,
                                     const geometry::Pose2& T_map_robot, double margin_m);

/// The distance in the plane from centre to the nearest point of cloud_map (map frame, z up)
/// whose height lies in (z_min_m, z_max_m]; +infinity when there is none, m.
double NearestInBand(const geometry::PointCloud& cloud_map, const Eigen::Vector2d& centre,
                     double z_min_m, double z_max_m);

/// The standing region of a scan (MissionConfig::standing_turning_disc): the turning disc
/// (TurningDisc), unless a return of the scan lies nearer than it (`nearest_return_m`, in the
/// plane; NearestInBand over the robot's height): then the footprint grown by margin_m and the
/// disc of radius nearest_return_m - margin_m. The robot stands there, but it would sweep into
/// that return turning; a door jamb beside a view taken for free floor widened the door.
std::vector<geometry::LabeledPolygon> StandingRegion(const control::RobotFootprint& f,
                                                     const geometry::Pose2& T_map_robot,
                                                     double margin_m, double nearest_return_m);

/// The footprint of the standing robot (grown by margin_m) as a CCW polygon with unseen edges,
/// map frame.
geometry::LabeledPolygon StandingFootprint(const control::RobotFootprint& f,
                                           const geometry::Pose2& T_map_robot, double margin_m);

/// Unites every slice polygon of the scan with the standing region (MissionConfig::
/// standing_footprint_margin_m): the floor under the robot is free, it stands there.
void AddStandingFootprint(mapping::ScanMapResult& scan, const geometry::LabeledPolygon& footprint,
                          const mapping::UnionConfig& config);

}  // namespace ariadne::mission
