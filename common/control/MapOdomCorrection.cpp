#include "control/MapOdomCorrection.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

bool Finite(const geometry::Pose2& p) {
    return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

geometry::Pose2 Interpolate(const geometry::Pose2& a, const geometry::Pose2& b, double t) {
    return {a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m),
            geometry::WrapToPi(a.yaw_rad + t * geometry::AngleDiff(b.yaw_rad, a.yaw_rad))};
}

}  // namespace

std::vector<std::string> Validate(const MapCorrectionConfig& config) {
    std::vector<std::string> errors;
    if (!(config.history_s > 0.0)) errors.push_back("correction.history_s must be > 0");
    return errors;
}

MapOdomCorrection::MapOdomCorrection(const MapCorrectionConfig& config) : config_(config) {}

void MapOdomCorrection::AddOdometry(double stamp_s, const geometry::Pose2& T_odom_robot) {
    if (!std::isfinite(stamp_s) || !Finite(T_odom_robot)) return;
    if (!history_.empty() && stamp_s < history_.back().first) return;
    if (!history_.empty() && stamp_s == history_.back().first) {
        history_.back().second = T_odom_robot;
    } else {
        history_.emplace_back(stamp_s, T_odom_robot);
    }
    // Keep one entry at or before the cut so that stamps at the cut still interpolate.
    const double cut = stamp_s - config_.history_s;
    while (history_.size() > 2 && history_[1].first <= cut) history_.pop_front();
}

std::optional<geometry::Pose2> MapOdomCorrection::OdometryAt(double stamp_s) const {
    if (history_.empty() || stamp_s < history_.front().first) return std::nullopt;
    if (stamp_s >= history_.back().first) return history_.back().second;
    const auto after = std::upper_bound(
        history_.begin(), history_.end(), stamp_s,
        [](double t, const std::pair<double, geometry::Pose2>& e) { return t < e.first; });
    const auto before = after - 1;
    const double t = (stamp_s - before->first) / (after->first - before->first);
    return Interpolate(before->second, after->second, t);
}

CorrectionResult MapOdomCorrection::Apply(double stamp_s, const geometry::Pose2& T_map_robot) {
    CorrectionResult result;
    result.T_map_odom = T_map_odom_;
    if (!std::isfinite(stamp_s) || !Finite(T_map_robot)) {
        result.reason = "map pose or stamp is not finite";
        return result;
    }
    if (history_.empty()) {
        result.reason = "no odometry yet";
        return result;
    }
    const auto T_odom_robot = OdometryAt(stamp_s);
    if (!T_odom_robot) {
        result.reason = "stamp " + std::to_string(stamp_s) +
                        " s is older than the odometry history (from " +
                        std::to_string(history_.front().first) + " s)";
        return result;
    }
    result = Set(*T_odom_robot, T_map_robot);
    result.held = stamp_s > history_.back().first;
    return result;
}

CorrectionResult MapOdomCorrection::ApplyRegistered(const geometry::Pose2& T_odom_robot,
                                                    const geometry::Pose2& T_map_robot) {
    if (!Finite(T_odom_robot) || !Finite(T_map_robot)) {
        CorrectionResult result;
        result.T_map_odom = T_map_odom_;
        result.reason = "odometry or map pose is not finite";
        return result;
    }
    return Set(T_odom_robot, T_map_robot);
}

CorrectionResult MapOdomCorrection::Set(const geometry::Pose2& T_odom_robot,
                                        const geometry::Pose2& T_map_robot) {
    // The jump is measured where the robot is now (the last reading), or at the pair's odometry
    // before any reading.
    const geometry::Pose2 now = history_.empty() ? T_odom_robot : history_.back().second;
    const geometry::Pose2 before = ToMap(now);
    T_map_odom_ = geometry::Compose(T_map_robot, geometry::Inverse(T_odom_robot));
    const geometry::Pose2 after = ToMap(now);
    CorrectionResult result;
    result.applied = true;
    result.T_map_odom = T_map_odom_;
    result.jump_m = std::hypot(after.x_m - before.x_m, after.y_m - before.y_m);
    result.jump_rad = std::abs(geometry::AngleDiff(after.yaw_rad, before.yaw_rad));
    return result;
}

geometry::Pose2 MapOdomCorrection::ToMap(const geometry::Pose2& T_odom_robot) const {
    return geometry::Compose(T_map_odom_, T_odom_robot);
}

}  // namespace ariadne::control
