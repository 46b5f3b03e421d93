#include "conversions/MotionConversions.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "conversions/Errors.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

template <class T>
dds::Decoded<T> Result(const T& value, const std::string& what,
                       const std::vector<std::string>& errors) {
    if (errors.empty()) return dds::Decoded<T>::Ok(value);
    return dds::Decoded<T>::Error(what + ": " + JoinErrors(errors));
}

void Add(std::vector<std::string>& errors, std::string error) {
    if (!error.empty()) errors.push_back(std::move(error));
}

}  // namespace

dds::Decoded<idl::Odometry> Validated(const idl::Odometry& o) {
    std::vector<std::string> errors;
    Add(errors, CheckStamp(o.stamp(), "stamp"));
    Add(errors, CheckFinite(o.odom_pose(), "odom_pose"));
    Add(errors, CheckFinite(o.map_pose(), "map_pose"));
    if (!std::isfinite(o.linear_mps()) || !std::isfinite(o.angular_radps())) {
        errors.push_back("velocities are not finite");
    }
    for (double c : o.pose_covariance()) {
        if (!std::isfinite(c)) {
            errors.push_back("pose_covariance is not finite");
            break;
        }
    }
    return Result(o, "Odometry " + std::to_string(o.sequence_number()), errors);
}

dds::Decoded<idl::MotionGoal> Validated(const idl::MotionGoal& g) {
    std::vector<std::string> errors;
    if (g.goal_id() == 0) errors.push_back("goal_id must not be 0");
    Add(errors, CheckStamp(g.stamp(), "stamp"));
    Add(errors, CheckFinite(g.target(), "target"));
    for (std::size_t i = 0; i < g.waypoints().size(); ++i) {
        Add(errors, CheckFinite(g.waypoints()[i], "waypoint " + std::to_string(i)));
    }
    if (!(g.max_speed_mps() > 0.0 && g.max_speed_mps() <= kMaxSpeedMps)) {
        errors.push_back("max_speed_mps " + std::to_string(g.max_speed_mps()) +
                         " is outside (0, 0.8]");
    }
    return Result(g, "MotionGoal " + std::to_string(g.goal_id()), errors);
}

dds::Decoded<idl::MotionStatus> Validated(const idl::MotionStatus& s) {
    std::vector<std::string> errors;
    if (s.state() > idl::MOTION_REJECTED) {
        errors.push_back("unknown state " + std::to_string(static_cast<unsigned>(s.state())));
    }
    Add(errors, CheckStamp(s.stamp(), "stamp"));
    Add(errors, CheckFinite(s.odom_pose(), "odom_pose"));
    if (!(s.distance_remaining_m() >= 0.0)) errors.push_back("distance_remaining_m is not >= 0");
    return Result(s, "MotionStatus of goal " + std::to_string(s.goal_id()), errors);
}

dds::Decoded<idl::Stop> Validated(const idl::Stop& s) {
    // Never refuse a Stop: a malformed stop request still stops the robot.
    return dds::Decoded<idl::Stop>::Ok(s);
}

dds::Decoded<idl::GroundTruthPose> Validated(const idl::GroundTruthPose& p) {
    std::vector<std::string> errors;
    Add(errors, CheckStamp(p.stamp(), "stamp"));
    Add(errors, CheckFinite(p.world_pose(), "world_pose"));
    return Result(p, "GroundTruthPose " + std::to_string(p.sequence_number()), errors);
}

}  // namespace ariadne::conversions
