#include "conversions/PoseConversions.hpp"

#include <cmath>

namespace ariadne::conversions {

idl::SimTime ToIdlTime(double stamp_s) {
    idl::SimTime t;
    t.sec(stamp_s);
    return t;
}

double FromIdlTime(const idl::SimTime& stamp) { return stamp.sec(); }

idl::Pose2D ToIdl(const geometry::Pose2& pose) {
    idl::Pose2D p;
    p.x_m(pose.x_m);
    p.y_m(pose.y_m);
    p.yaw_rad(pose.yaw_rad);
    return p;
}

geometry::Pose2 FromIdl(const idl::Pose2D& pose) {
    return {pose.x_m(), pose.y_m(), pose.yaw_rad()};
}

std::string CheckFinite(const idl::Pose2D& pose, const std::string& field) {
    if (std::isfinite(pose.x_m()) && std::isfinite(pose.y_m()) && std::isfinite(pose.yaw_rad())) {
        return {};
    }
    return field + " is not finite";
}

std::string CheckStamp(const idl::SimTime& stamp, const std::string& field) {
    if (std::isfinite(stamp.sec()) && stamp.sec() >= 0.0) return {};
    return field + " must be a finite sim time >= 0 s, got " + std::to_string(stamp.sec());
}

}  // namespace ariadne::conversions
