#include "PoseLog.hpp"

#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::components::mapper {

void PoseLog::AddTruth(double stamp_s, const geometry::Pose2& T_world_robot) {
    if (truth_.empty() || stamp_s > truth_.back().stamp_s) {
        truth_.push_back({stamp_s, T_world_robot});
    } else if (stamp_s == truth_.back().stamp_s) {
        truth_.back().T_world_robot = T_world_robot;
    }
}

void PoseLog::AddOdometry(const conversions::OdometrySample& o) {
    if (odometry_.empty() || o.reading.stamp_s > odometry_.back().reading.stamp_s) {
        odometry_.push_back(o);
    }
}

std::optional<geometry::Pose2> PoseLog::LatestTruePose() const {
    if (truth_.empty()) return std::nullopt;
    return truth_.back().T_world_robot;
}

TrueMotion PoseLog::TrueMotionBetween(double t0_s, double t1_s) const {
    TrueMotion m;
    const TruthSample* previous = nullptr;
    for (const TruthSample& s : truth_) {
        if (s.stamp_s > t1_s) break;
        if (s.stamp_s >= t0_s && previous != nullptr) {
            m.path_length_m +=
                (s.T_world_robot.Translation() - previous->T_world_robot.Translation()).norm();
            m.rotation_rad += std::abs(
                geometry::AngleDiff(s.T_world_robot.yaw_rad, previous->T_world_robot.yaw_rad));
        }
        previous = &s;
    }
    return m;
}

std::vector<mission::TrajectorySample> PoseLog::Trajectory(double period_s) const {
    std::vector<mission::TrajectorySample> out;
    std::size_t k = 0;  // odometry_[k] is the latest with stamp <= the truth sample's
    for (std::size_t i = 0; i < truth_.size(); ++i) {
        const TruthSample& s = truth_[i];
        const bool last = i + 1 == truth_.size();
        if (!out.empty() && s.stamp_s < out.back().stamp_s + period_s && !last) continue;
        while (k + 1 < odometry_.size() && odometry_[k + 1].reading.stamp_s <= s.stamp_s + 1e-9)
            ++k;
        mission::TrajectorySample t;
        t.stamp_s = s.stamp_s;
        t.T_world_robot = s.T_world_robot;
        if (!odometry_.empty()) {
            t.T_odom_robot = odometry_[k].reading.T_odom_robot;
            t.T_map_robot = odometry_[k].T_map_robot;
        }
        out.push_back(t);
    }
    return out;
}

}  // namespace ariadne::components::mapper
