#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/Pose2.hpp"
#include "planning/PlanningConfig.hpp"

namespace ariadne::planning {

/// Paper, section 3: score = V * exp(-c1 * d) * exp(-c2 * rotation), with d in metres and the
/// rotation in radians (c1 per metre, c2 per radian).
double Score(int gain_rays, double distance_m, double rotation_rad, const ScoreConfig& config);

/// The paper's own terms, an upper bound of every achievable score of the view: d = the
/// straight-line distance and rotation = |theta - theta_r| (wrapped to [0, pi]); every real path
/// is at least as long and turns at least that much in total.
double BoundScore(int gain_rays, const geometry::Pose2& from, const geometry::Pose2& to,
                  const ScoreConfig& config);

/// Total absolute heading change of a robot that turns on the spot towards each next point,
/// drives straight, and finally turns to to.yaw_rad: turn-drive-turn through `via` (map frame,
/// the points between from and to). Legs shorter than 1 mm do not turn the robot.
double TurnDriveTurnRotation(const geometry::Pose2& from, const std::vector<Eigen::Vector2d>& via,
                             const geometry::Pose2& to);

/// Length of the polyline from -> via... -> to, m.
double PolylineLength(const geometry::Pose2& from, const std::vector<Eigen::Vector2d>& via,
                      const geometry::Pose2& to);

}  // namespace ariadne::planning
