#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "control/DriveBackend.hpp"
#include "control/GoalStatus.hpp"
#include "control/TrackingController.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// The goal state machine's settings.
struct ExecutorConfig {
    ControllerConfig controller;
    double timeout_base_s = 30.0;         ///< time bound of a goal: base + per_m * distance, s
    double timeout_per_m_s = 5.0;         ///< s per metre of straight-line distance to the goal
    double stuck_window_s = 3.0;          ///< progress is judged over windows this long, s
    double stuck_min_commanded_m = 0.05;  ///< windows with less commanded motion are not judged, m
    double stuck_progress_ratio = 0.2;    ///< stuck below this fraction of the commanded motion
    double stuck_turn_radius_m = 0.5;     ///< rotation counts as motion of a point this far out, m
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const ExecutorConfig& config);

/// Optional pre-check of a new goal (e.g. the planner's rollout on the current map): a reason
/// when the goal (its pose, in its direction) cannot be reached from T_map_from, nothing when
/// it can.
using ReachabilityCheck = std::function<std::optional<std::string>(
    const geometry::Pose2& T_map_from, const DriveGoal& goal)>;

/// What the executor sees each control period.
struct ExecutorInput {
    double now_s = 0.0;            ///< simulated time, s
    geometry::Pose2 T_map_robot;   ///< corrected odometry (T_map_odom * T_odom_robot)
    geometry::Pose2 T_odom_robot;  ///< raw odometry: progress is judged on it (no correction jumps)
    DriveFault fault;
};

/// What to send to the drive for the next period, and the goal's transitions.
struct ExecutorOutput {
    VelocityCommand command;               ///< hold for one period
    bool stop = false;                     ///< stop the drive at once instead (goal ended)
    std::vector<GoalStatus> updates;       ///< transitions since the last call, in order
    std::optional<ControlOutput> control;  ///< the controller's step, while a goal runs
};

/// Pure goal state machine around the tracking controller, stepped at the control rate by the
/// motor component (or by SimulateDrive). One goal at a time: a new goal preempts the running
/// one; Stop() ends it at once; the drive's collision fault, the time bound and lack of
/// progress abort it. Knows nothing of DDS or of the drive; not thread-safe.
class MotionExecutor {
  public:
    explicit MotionExecutor(const ExecutorConfig& config);

    /// Installs (or clears, with an empty function) the pre-check applied to new goals.
    void SetReachabilityCheck(ReachabilityCheck check) { reachability_ = std::move(check); }

    /// A new goal. Returns the transitions: the running goal's kPreempted (if any), then the new
    /// goal's kAccepted; or only the new goal's kAborted/kUnreachable (the running goal then
    /// goes on). The goal's speed limit (if any) holds until the next goal; its time bound grows
    /// by the ratio of the drive's limit to the goal's.
    std::vector<GoalStatus> Accept(const DriveGoal& goal, const geometry::Pose2& T_map_robot,
                                   double now_s);

    /// Ends the running goal at once: kPreempted for kStopRequested/kNewGoal, kAborted for any
    /// other reason (kWriterLost from the watchdog). The next command is zero. Empty when idle.
    std::vector<GoalStatus> Stop(double now_s, GoalReason reason, const std::string& message);

    /// One control period.
    ExecutorOutput Step(const ExecutorInput& input);

    /// True while a goal is accepted or active.
    bool Busy() const { return status_ && !IsTerminal(status_->state); }
    /// Latest status of the current (or last) goal.
    const std::optional<GoalStatus>& Current() const { return status_; }
    /// The current (or last) goal.
    const std::optional<DriveGoal>& Goal() const { return goal_; }
    /// The control period at which Step() must be called, s.
    double PeriodS() const { return controller_.PeriodS(); }

  private:
    GoalStatus End(GoalState state, GoalReason reason, std::string message, double now_s);
    std::optional<GoalStatus> CheckAbort(const ExecutorInput& input);
    bool Stuck(const ExecutorInput& input);

    ExecutorConfig config_;
    TrackingController controller_;
    ReachabilityCheck reachability_;
    std::optional<DriveGoal> goal_;
    std::optional<GoalStatus> status_;
    double accepted_s_ = 0.0;
    double deadline_s_ = 0.0;
    // Progress over the current stuck window.
    double window_start_s_ = 0.0;
    double window_commanded_m_ = 0.0;
    double window_moved_m_ = 0.0;
    std::optional<geometry::Pose2> last_odom_;
};

}  // namespace ariadne::control
