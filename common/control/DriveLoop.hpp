#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/DriveBackend.hpp"
#include "control/MapOdomCorrection.hpp"
#include "control/MotionExecutor.hpp"

namespace ariadne::control {

/// What one control period produced: what the motor component publishes.
struct TickResult {
    double stamp_s = 0.0;                  ///< drive time after the period, s
    OdometryReading odometry;              ///< raw odometry after the period (odom frame)
    geometry::Pose2 T_map_robot;           ///< corrected pose after the period (map frame)
    std::vector<GoalStatus> updates;       ///< goal transitions in this period
    std::optional<ControlOutput> control;  ///< the controller's step, while a goal runs
};

/// The whole motor side without DDS: a drive backend, the goal state machine and the map
/// correction, stepped one control period per Tick(). The motor component owns one, feeds it the
/// goals, stops, map poses and watchdog expiries it receives and publishes what Tick() returns;
/// SimulateDrive uses the same loop. Goals and corrections are in the map frame. Not
/// thread-safe: call it from the component's run thread only.
class DriveLoop {
  public:
    DriveLoop(const ExecutorConfig& config, std::unique_ptr<DriveBackend> backend,
              const MapCorrectionConfig& correction = {});

    /// A new goal (map frame) at the drive's current time; re-arms a drive halted by a collision
    /// when the goal is accepted. Returns the transitions to publish.
    std::vector<GoalStatus> Accept(const DriveGoal& goal);

    /// Stops the drive at once (not at the next tick) and ends the running goal: preempted for
    /// kStopRequested, aborted for kWriterLost (the watchdog). Returns the transitions.
    std::vector<GoalStatus> Stop(GoalReason reason = GoalReason::kStopRequested,
                                 const std::string& message = "stop requested");

    /// The mapper's registered pose of the robot at stamp_s (map frame).
    CorrectionResult ApplyMapPose(double stamp_s, const geometry::Pose2& T_map_robot);
    /// The mapper's registration of a scan taken at odometry pose T_odom_robot (a PoseCorrection
    /// names both): see MapOdomCorrection::ApplyRegistered.
    CorrectionResult ApplyRegisteredPose(const geometry::Pose2& T_odom_robot,
                                         const geometry::Pose2& T_map_robot);

    /// Sim time carried by messages: when idle, lets the drive's clock catch up with a newer
    /// stamp (the robot stands meanwhile). During a drive the drive's own clock leads and the
    /// call does nothing. Returns whether the clock moved.
    bool SyncClock(double stamp_s);

    /// One control period: read odometry, step the executor, command the drive, advance it.
    TickResult Tick();

    /// Installs the pre-check applied to new goals (see MotionExecutor::SetReachabilityCheck).
    void SetReachabilityCheck(ReachabilityCheck check);

    /// The drive's clock, s (simulated time for simulated drives).
    double Now() const { return backend_->Now(); }
    /// The control period, s: one Tick() advances the drive by this much.
    double PeriodS() const { return executor_.PeriodS(); }
    /// The robot's corrected pose now, map frame.
    geometry::Pose2 T_map_robot() const;
    /// The goal state machine, for status queries.
    const MotionExecutor& Executor() const { return executor_; }
    /// The map correction in force (T_map_odom).
    const MapOdomCorrection& Correction() const { return correction_; }
    /// The drive this loop owns (a SimDrive gives access to its ground truth).
    const DriveBackend& Backend() const { return *backend_; }
    DriveBackend& Backend() { return *backend_; }

  private:
    std::unique_ptr<DriveBackend> backend_;
    MotionExecutor executor_;
    MapOdomCorrection correction_;
};

}  // namespace ariadne::control
