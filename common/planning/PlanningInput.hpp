#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::planning {

/// The map cut at one height: the union of the scans' labelled polygons there (outer rings
/// counter-clockwise, holes clockwise, every edge labelled seen or unseen). Map frame, metres.
struct MapSlice {
    double height_m = 0.5;                           ///< height of the cut above the floor, m
    std::vector<geometry::LabeledPolygon> polygons;  ///< disjoint polygons of free space
};

/// What one planning step is given. The planner only reads it.
struct PlanningInput {
    std::vector<MapSlice> slices;              ///< one to PlanningConfig::max_slices heights
    std::vector<geometry::OrientedBox> boxes;  ///< segmented objects, map frame; those overlapping
                                               ///< the robot's height are obstacles
    geometry::Pose2 T_map_robot;               ///< the robot's current pose
    /// Where the scans of the map were taken (map frame, m), the current one included. Views
    /// farther than PlanningConfig::max_view_step_m from all of them are refused (the map is
    /// too sparse there to register a scan against); empty: no such limit.
    std::vector<Eigen::Vector2d> scan_positions_m;
    /// Points of unseen edges that repeated views failed to resolve (map frame, m;
    /// UnresolvedTargets::Exhausted): unseen edges within ExhaustionConfig::exhausted_radius_m
    /// of them give no gain. Empty: every unseen edge counts.
    std::vector<Eigen::Vector2d> exhausted_unseen_m;
    /// The obstacles' convex footprints over the robot's height (map frame, counter-clockwise
    /// vertices, m), tighter than their boxes. When given, the router keeps clear of these
    /// instead of the boxes' footprints (a slanted box of a door jamb can close half the door
    /// its region leaves open); the views' own checks keep the boxes.
    std::vector<std::vector<Eigen::Vector2d>> obstacle_outlines;
};

/// The first problem found in the input (a NaN, a ring whose labels do not match its vertices,
/// a box of negative size...), saying where; empty when the input is usable. An empty map or a
/// pose outside the map is not an error here: the planner reports those as its result.
std::string FindInputError(const PlanningInput& input);

/// The boxes that overlap the robot's height range [0, robot_height_m].
std::vector<geometry::OrientedBox> ObstacleBoxes(const std::vector<geometry::OrientedBox>& boxes,
                                                 double robot_height_m);

}  // namespace ariadne::planning
