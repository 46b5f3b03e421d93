#include "control/DriveLoop.hpp"

namespace ariadne::control {

DriveLoop::DriveLoop(const ExecutorConfig& config, std::unique_ptr<DriveBackend> backend,
                     const MapCorrectionConfig& correction)
    : backend_(std::move(backend)), executor_(config), correction_(correction) {
    const OdometryReading odo = backend_->Odometry();
    correction_.AddOdometry(odo.stamp_s, odo.T_odom_robot);
}

geometry::Pose2 DriveLoop::T_map_robot() const {
    return correction_.ToMap(backend_->Odometry().T_odom_robot);
}

std::vector<GoalStatus> DriveLoop::Accept(const DriveGoal& goal) {
    auto updates = executor_.Accept(goal, T_map_robot(), Now());
    if (!updates.empty() && updates.back().state == GoalState::kAccepted) backend_->ClearFault();
    return updates;
}

std::vector<GoalStatus> DriveLoop::Stop(GoalReason reason, const std::string& message) {
    backend_->Stop();  // at once: the drive must not wait for the next period
    return executor_.Stop(Now(), reason, message);
}

CorrectionResult DriveLoop::ApplyMapPose(double stamp_s, const geometry::Pose2& T_map_robot) {
    return correction_.Apply(stamp_s, T_map_robot);
}

CorrectionResult DriveLoop::ApplyRegisteredPose(const geometry::Pose2& T_odom_robot,
                                               const geometry::Pose2& T_map_robot) {
    return correction_.ApplyRegistered(T_odom_robot, T_map_robot);
}

bool DriveLoop::SyncClock(double stamp_s) {
    if (executor_.Busy() || !(stamp_s > Now())) return false;
    backend_->Stop();
    backend_->Advance(stamp_s - Now());
    const OdometryReading odo = backend_->Odometry();
    correction_.AddOdometry(odo.stamp_s, odo.T_odom_robot);
    return true;
}

TickResult DriveLoop::Tick() {
    TickResult result;
    const OdometryReading before = backend_->Odometry();
    correction_.AddOdometry(before.stamp_s, before.T_odom_robot);
    const ExecutorInput input{Now(), correction_.ToMap(before.T_odom_robot), before.T_odom_robot,
                              backend_->Fault()};
    ExecutorOutput out = executor_.Step(input);
    if (out.stop) {
        backend_->Stop();
    } else {
        backend_->Command(out.command);
    }
    backend_->Advance(PeriodS());
    result.odometry = backend_->Odometry();
    correction_.AddOdometry(result.odometry.stamp_s, result.odometry.T_odom_robot);
    result.stamp_s = result.odometry.stamp_s;
    result.T_map_robot = correction_.ToMap(result.odometry.T_odom_robot);
    result.updates = std::move(out.updates);
    result.control = out.control;
    return result;
}

void DriveLoop::SetReachabilityCheck(ReachabilityCheck check) {
    executor_.SetReachabilityCheck(std::move(check));
}

}  // namespace ariadne::control
