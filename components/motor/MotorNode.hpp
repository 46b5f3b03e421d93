#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <variant>
#include <vector>

#include "control/DriveLoop.hpp"
#include "control/SimDrive.hpp"
#include "control/SimPacer.hpp"
#include "conversions/DriveConversions.hpp"
#include "dds/Participant.hpp"
#include "dds/Reader.hpp"
#include "dds/Writer.hpp"

namespace ariadne::components::motor {

/// Everything the motor node needs besides its drive (filled from the command line).
struct MotorConfig {
    control::ExecutorConfig executor;  ///< controller (and its rate), time bounds, stuck rule
    double time_scale = 1.0;           ///< simulated s per wall s; 0 = as fast as possible
    /// Longest wall-clock gap between two odometry samples, s: while the sim clock stands (no
    /// goal) or runs slowly the last state is repeated, so readers' 200 ms deadline holds.
    double odometry_max_gap_s = 0.05;
};

/// What the node saw over its life, logged at shutdown (`SHUTDOWN goals=...`).
struct MotorStats {
    std::size_t goals = 0;                  ///< goal samples received (duplicates included)
    std::size_t goals_accepted = 0;         ///< goals the drive started
    std::size_t goals_rejected = 0;         ///< goals answered MOTION_REJECTED (malformed, refused)
    std::size_t goals_duplicate = 0;        ///< the same id from the same writer again: ignored
    std::size_t stops = 0;                  ///< Stop samples (never refused)
    std::size_t corrections_applied = 0;    ///< pose corrections in force at some time
    std::size_t corrections_ignored = 0;    ///< well-formed but older than the one in force
    std::size_t corrections_malformed = 0;  ///< refused by the decoder (the reader counts them)
    std::size_t writers_lost = 0;           ///< goal writers that lost liveliness
    std::size_t watchdog_stops = 0;         ///< goals aborted because their writer was lost
};

/// The motor component: DriveLoop (common/control) behind DDS. Readers of goals, stops, pose
/// corrections and the goal writers' liveliness only queue events (Fast DDS listener threads);
/// Run() is the one thread that touches the drive: it applies the events at once, ticks the
/// DriveLoop one control period at a time on simulated time paced by SimPacer, and writes
/// odometry, goal status and (simulated drives only) the ground truth. See README.md.
class MotorNode {
  public:
    /// truth: the simulated drive inside `drive` whose true pose is published on the ground
    /// truth topic; nullptr for a real drive (nothing is published there).
    MotorNode(dds::Participant& participant, const MotorConfig& config,
              std::unique_ptr<control::DriveBackend> drive, const control::SimDrive* truth);
    ~MotorNode();
    MotorNode(const MotorNode&) = delete;
    MotorNode& operator=(const MotorNode&) = delete;

    /// Runs until a shutdown is requested (dds::Shutdown); then stops the drive and ends a
    /// running goal (aborted: the motor shuts down).
    void Run();

  private:
    struct GoalEvent {
        idl::MotionGoal goal;
        dds::WriterId writer;
    };
    struct StopEvent {
        idl::Stop stop;
    };
    struct CorrectionEvent {
        conversions::RegisteredPose pose;
    };
    struct LivelinessEvent {
        dds::LivelinessChange change;
    };
    using Event = std::variant<GoalEvent, StopEvent, CorrectionEvent, LivelinessEvent>;
    using SteadyTime = std::chrono::steady_clock::time_point;

    void Push(Event event);
    std::vector<Event> WaitForEvents(SteadyTime until);
    SteadyTime NextWake(SteadyTime now) const;

    void Handle(GoalEvent& e);
    void Handle(StopEvent& e);
    void Handle(CorrectionEvent& e);
    void Handle(LivelinessEvent& e);
    void Tick();
    void SyncClock(double stamp_s);
    void Publish(const std::vector<control::GoalStatus>& updates);
    void PublishOdometry();
    void LogStats() const;
    double DistanceRemainingM(std::uint64_t goal_id) const;
    double PacerNow() const;

    MotorConfig config_;
    MotorStats stats_;
    const control::SimDrive* truth_;
    std::unique_ptr<control::DriveLoop> loop_;
    control::SimPacer pacer_;
    // The goal being driven, who sent it, and the goal before it (for its final status).
    std::optional<dds::WriterId> active_writer_;
    std::optional<std::pair<dds::WriterId, std::uint64_t>> last_accepted_;
    std::optional<control::DriveGoal> previous_goal_;
    double last_correction_stamp_s_ = -1.0;
    std::uint64_t odometry_sequence_ = 0;
    SteadyTime last_odometry_wall_;

    dds::Writer<idl::OdometryPubSubType> odometry_writer_;
    dds::Writer<idl::MotionStatusPubSubType> status_writer_;
    std::unique_ptr<dds::Writer<idl::GroundTruthPosePubSubType>> truth_writer_;

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Event> events_;

    // Readers last: destroyed first, so no callback runs into a half-destroyed node.
    std::unique_ptr<dds::Reader<idl::MotionGoalPubSubType>> goal_reader_;
    std::unique_ptr<dds::Reader<idl::StopPubSubType>> stop_reader_;
    std::unique_ptr<dds::Reader<idl::PoseCorrectionPubSubType, conversions::RegisteredPose>>
        correction_reader_;
};

}  // namespace ariadne::components::motor
