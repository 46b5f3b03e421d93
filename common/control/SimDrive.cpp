#include "control/SimDrive.hpp"

#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

RobotSimConfig WithPerfectOdometry(RobotSimConfig config) {
    config.odometry_error = PerfectOdometry();
    return config;
}

}  // namespace

SimDrive::SimDrive(const RobotSimConfig& config, const geometry::Pose2& T_world_robot_start,
                   CollisionQuery query, double start_time_s)
    : sim_(config, T_world_robot_start, std::move(query), start_time_s) {}

void SimDrive::Advance(double dt_s) {
    const geometry::Pose2 before = OdometryPose();
    const double t0 = sim_.Now();
    sim_.Advance(dt_s);
    const double elapsed = sim_.Now() - t0;
    if (elapsed <= 0.0) return;
    // Mean velocity over the interval, measured as the odometry sees it (robot frame).
    const geometry::Pose2 delta = geometry::Compose(geometry::Inverse(before), OdometryPose());
    velocity_ = {delta.x_m / elapsed,
                 geometry::AngleDiff(OdometryPose().yaw_rad, before.yaw_rad) / elapsed};
}

OdometryReading SimDrive::Odometry() const { return {sim_.Now(), OdometryPose(), velocity_}; }

DriveFault SimDrive::Fault() const {
    if (!sim_.Halted()) return {};
    const auto& hits = sim_.Collisions();
    return {DriveFaultKind::kCollision,
            hits.empty() ? std::string("halted") : hits.back().object_name};
}

IdealDrive::IdealDrive(const RobotSimConfig& config, const geometry::Pose2& T_world_robot_start,
                       CollisionQuery query, double start_time_s)
    : SimDrive(WithPerfectOdometry(config), T_world_robot_start, std::move(query), start_time_s) {}

}  // namespace ariadne::control
