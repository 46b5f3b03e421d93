#include "planning/ViewScore.hpp"

#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::planning {
namespace {

std::vector<Eigen::Vector2d> Points(const geometry::Pose2& from,
                                    const std::vector<Eigen::Vector2d>& via,
                                    const geometry::Pose2& to) {
    std::vector<Eigen::Vector2d> points;
    points.reserve(via.size() + 2);
    points.push_back(from.Translation());
    points.insert(points.end(), via.begin(), via.end());
    points.push_back(to.Translation());
    return points;
}

}  // namespace

double Score(int gain_rays, double distance_m, double rotation_rad, const ScoreConfig& config) {
    return gain_rays * std::exp(-config.c1_per_m * distance_m) *
           std::exp(-config.c2_per_rad * rotation_rad);
}

double BoundScore(int gain_rays, const geometry::Pose2& from, const geometry::Pose2& to,
                  const ScoreConfig& config) {
    const double d = (to.Translation() - from.Translation()).norm();
    const double rotation = std::abs(geometry::AngleDiff(to.yaw_rad, from.yaw_rad));
    return Score(gain_rays, d, rotation, config);
}

double TurnDriveTurnRotation(const geometry::Pose2& from, const std::vector<Eigen::Vector2d>& via,
                             const geometry::Pose2& to) {
    const std::vector<Eigen::Vector2d> points = Points(from, via, to);
    double heading = from.yaw_rad;
    double rotation = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const Eigen::Vector2d leg = points[i + 1] - points[i];
        if (leg.norm() < 1e-3) continue;
        const double leg_heading = std::atan2(leg.y(), leg.x());
        rotation += std::abs(geometry::AngleDiff(leg_heading, heading));
        heading = leg_heading;
    }
    return rotation + std::abs(geometry::AngleDiff(to.yaw_rad, heading));
}

double PolylineLength(const geometry::Pose2& from, const std::vector<Eigen::Vector2d>& via,
                      const geometry::Pose2& to) {
    const std::vector<Eigen::Vector2d> points = Points(from, via, to);
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        length += (points[i + 1] - points[i]).norm();
    return length;
}

}  // namespace ariadne::planning
