#include "MotorNode.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "SimSetup.hpp"
#include "dds/Shutdown.hpp"
#include "dds/Topics.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::components::motor {
namespace {

using Clock = std::chrono::steady_clock;
using control::GoalReason;
using control::GoalState;

double EpochS(std::chrono::system_clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

double SecondsOf(Clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

Clock::time_point TimeOf(double seconds) {
    return Clock::time_point(
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
}

// The GUID as DDS tools print it: participant prefix (12 bytes), '|', entity id (4 bytes).
std::string WriterText(const dds::WriterId& id) {
    char text[48];
    char* out = text;
    for (std::size_t i = 0; i < id.size(); ++i) {
        if (i == 12)
            *out++ = '|';
        else if (i > 0 && i % 4 == 0)
            *out++ = '.';
        out += std::snprintf(out, 3, "%02x", id[i]);
    }
    return std::string(text, out);
}

}  // namespace

MotorNode::MotorNode(dds::Participant& participant, const MotorConfig& config,
                     std::unique_ptr<control::DriveBackend> drive, const control::SimDrive* truth)
    : config_(config),
      truth_(truth),
      loop_(std::make_unique<control::DriveLoop>(config.executor, std::move(drive))),
      pacer_(config.time_scale),
      odometry_writer_(participant, dds::topics::kOdometry),
      status_writer_(participant, dds::topics::kMotionStatus) {
    if (truth_ != nullptr) {
        truth_writer_ = std::make_unique<dds::Writer<idl::GroundTruthPosePubSubType>>(
            participant, dds::topics::kGroundTruthPose);
    }
    // Listener threads only queue; Run() applies everything on its own thread.
    dds::ReaderOptions<idl::MotionGoal, idl::MotionGoal> goals;
    goals.on_value = [this](const idl::MotionGoal& g, const dds::SampleMeta& meta) {
        Push(GoalEvent{g, meta.writer});
    };
    goals.on_liveliness_change = [this](const dds::LivelinessChange& c) {
        Push(LivelinessEvent{c});
    };
    goal_reader_ = std::make_unique<dds::Reader<idl::MotionGoalPubSubType>>(
        participant, dds::topics::kMotionGoal, std::move(goals));
    dds::ReaderOptions<idl::Stop, idl::Stop> stops;
    stops.on_value = [this](const idl::Stop& s, const dds::SampleMeta&) { Push(StopEvent{s}); };
    stop_reader_ = std::make_unique<dds::Reader<idl::StopPubSubType>>(
        participant, dds::topics::kStop, std::move(stops));
    dds::ReaderOptions<idl::PoseCorrection, conversions::RegisteredPose> corrections;
    corrections.on_value = [this](const conversions::RegisteredPose& p, const dds::SampleMeta&) {
        Push(CorrectionEvent{p});
    };
    correction_reader_ = dds::MakeReader(
        participant, dds::topics::kPoseCorrection,
        [](const idl::PoseCorrection& c) { return conversions::FromIdl(c); },
        std::move(corrections));
}

MotorNode::~MotorNode() = default;

void MotorNode::Push(Event event) {
    {
        std::lock_guard lock(mutex_);
        events_.push_back(std::move(event));
    }
    wake_.notify_one();
}

std::vector<MotorNode::Event> MotorNode::WaitForEvents(SteadyTime until) {
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, until, [this] { return !events_.empty(); });
    std::vector<Event> out(std::make_move_iterator(events_.begin()),
                           std::make_move_iterator(events_.end()));
    events_.clear();
    return out;
}

double MotorNode::PacerNow() const { return SecondsOf(Clock::now()); }

MotorNode::SteadyTime MotorNode::NextWake(SteadyTime now) const {
    const auto gap = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(config_.odometry_max_gap_s));
    SteadyTime wake = std::min(last_odometry_wall_ + gap, now + std::chrono::milliseconds(50));
    if (loop_->Executor().Busy()) {
        wake = std::min(wake, TimeOf(pacer_.WallTimeFor(loop_->Now() + loop_->PeriodS())));
    }
    return wake;
}

void MotorNode::Run() {
    pacer_.Anchor(loop_->Now(), PacerNow());
    PublishOdometry();
    const auto gap = std::chrono::duration<double>(config_.odometry_max_gap_s);
    while (!dds::ShutdownRequested()) {
        for (Event& event : WaitForEvents(NextWake(Clock::now()))) {
            std::visit([this](auto& e) { Handle(e); }, event);
        }
        // A tick simulates the next period once its end is due on the paced wall clock, so a
        // stop that arrives meanwhile acts at the last published state.
        if (loop_->Executor().Busy() &&
            PacerNow() >= pacer_.WallTimeFor(loop_->Now() + loop_->PeriodS())) {
            Tick();
        } else if (Clock::now() - last_odometry_wall_ >= gap) {
            PublishOdometry();  // the clock stands or runs slowly: repeat the state
        }
    }
    Publish(loop_->Stop(GoalReason::kDriveFault, "ariadne-motor is shutting down"));
    PublishOdometry();
    (void)status_writer_.WaitForAcknowledgments(std::chrono::milliseconds(500));
    LogStats();
}

void MotorNode::LogStats() const {
    const std::size_t malformed = correction_reader_->Counters().rejected;
    spdlog::info(
        "SHUTDOWN goals={} accepted={} rejected={} duplicates={} stops={} corrections={} "
        "corrections_ignored={} corrections_malformed={} writers_lost={} watchdog_stops={}",
        stats_.goals, stats_.goals_accepted, stats_.goals_rejected, stats_.goals_duplicate,
        stats_.stops, stats_.corrections_applied, stats_.corrections_ignored, malformed,
        stats_.writers_lost, stats_.watchdog_stops);
}

void MotorNode::Tick() {
    const control::TickResult tick = loop_->Tick();
    Publish(tick.updates);
    PublishOdometry();
}

void MotorNode::SyncClock(double stamp_s) {
    if (!std::isfinite(stamp_s) || stamp_s < 0.0) return;
    // Idle: the clock catches up with the sender's (max of the stamps received).
    if (loop_->SyncClock(stamp_s)) pacer_.Anchor(loop_->Now(), PacerNow());
}

void MotorNode::Handle(GoalEvent& e) {
    const std::uint64_t id = e.goal.goal_id();
    ++stats_.goals;
    if (last_accepted_ && last_accepted_->first == e.writer && last_accepted_->second == id) {
        ++stats_.goals_duplicate;
        spdlog::debug("goal {} received again from the same writer: ignored", id);
        return;
    }
    SyncClock(e.goal.stamp().sec());
    const auto decoded = conversions::FromIdl(e.goal);
    if (!decoded.ok()) {
        ++stats_.goals_rejected;
        spdlog::warn("goal {} rejected: {}", id, decoded.error);
        Publish({{id, GoalState::kAborted, GoalReason::kUnreachable, decoded.error, loop_->Now()}});
        return;
    }
    const bool was_busy = loop_->Executor().Busy();
    const std::optional<control::DriveGoal> before = loop_->Executor().Goal();
    const auto updates = loop_->Accept(*decoded.value);
    if (!updates.empty() && updates.back().state == GoalState::kAccepted) {
        ++stats_.goals_accepted;
        previous_goal_ = before;
        active_writer_ = e.writer;
        last_accepted_ = {e.writer, id};
        // Idle time is not simulated: the drive starts now on the wall clock.
        if (!was_busy) pacer_.Anchor(loop_->Now(), PacerNow());
        spdlog::info("goal {} to {} (map) from writer {}", id, PoseText(decoded.value->T_map_goal),
                     WriterText(e.writer));
    } else {
        ++stats_.goals_rejected;  // refused by the executor (e.g. no collision-free trajectory)
    }
    Publish(updates);
}

void MotorNode::Handle(StopEvent& e) {
    ++stats_.stops;
    const std::string why = e.stop.reason().empty() ? "stop requested" : e.stop.reason();
    const auto updates = loop_->Stop(GoalReason::kStopRequested, why);
    spdlog::info("stop ({}): {}", why,
                 updates.empty() ? "no goal was running; the robot stands" : "goal preempted");
    Publish(updates);
    PublishOdometry();
    SyncClock(e.stop.stamp().sec());
}

void MotorNode::Handle(CorrectionEvent& e) {
    const conversions::RegisteredPose& c = e.pose;
    if (c.stamp_s < last_correction_stamp_s_) {
        spdlog::warn(
            "pose correction for scan {} at {:.3f} s is older than the one in force "
            "({:.3f} s): ignored",
            c.scan_sequence, c.stamp_s, last_correction_stamp_s_);
        ++stats_.corrections_ignored;
        return;
    }
    SyncClock(c.stamp_s);
    const control::CorrectionResult r = loop_->ApplyRegisteredPose(c.T_odom_robot, c.T_map_robot);
    if (!r.applied) {
        spdlog::warn("pose correction for scan {} not applied: {}", c.scan_sequence, r.reason);
        ++stats_.corrections_ignored;
        return;
    }
    last_correction_stamp_s_ = c.stamp_s;
    ++stats_.corrections_applied;
    spdlog::info(
        "pose correction for scan {} applied: T_map_odom {}, map pose moved {:.3f} m, "
        "{:.2f} deg",
        c.scan_sequence, PoseText(r.T_map_odom), r.jump_m, geometry::RadToDeg(r.jump_rad));
    PublishOdometry();  // observers see the corrected map pose at once
}

void MotorNode::Handle(LivelinessEvent& e) {
    const dds::LivelinessChange& c = e.change;
    if (c.alive_change > 0) {
        spdlog::info("goal writer {} alive ({} alive)", WriterText(c.writer), c.alive_writers);
        return;
    }
    if (c.alive_change == 0) return;  // e.g. a writer that was already not alive went away
    ++stats_.writers_lost;
    const bool busy = loop_->Executor().Busy();
    // The active goal's writer, or (whatever the handle says) no goal writer alive at all.
    if (busy && active_writer_ && (*active_writer_ == c.writer || c.alive_writers == 0)) {
        const std::uint64_t id = loop_->Executor().Goal()->id;
        ++stats_.watchdog_stops;
        const auto updates =
            loop_->Stop(GoalReason::kWriterLost,
                        "liveliness of the goal's writer lost (no sign of life within its lease)");
        const double stopped = EpochS(std::chrono::system_clock::now());
        const double told = EpochS(c.wall_time);
        spdlog::warn(
            "watchdog: goal {} aborted, its writer {} lost liveliness; lost_wall={:.6f} "
            "stopped_wall={:.6f} ({:.2f} ms from notice to stop)",
            id, WriterText(c.writer), told, stopped, 1e3 * (stopped - told));
        Publish(updates);
        PublishOdometry();
        return;
    }
    if (!busy) loop_->Stop(GoalReason::kWriterLost, "goal writer lost");  // stands, and holds
    spdlog::info("goal writer {} lost liveliness ({} alive) while {}", WriterText(c.writer),
                 c.alive_writers,
                 busy ? "a goal of another writer runs: that goal goes on"
                      : "no goal runs: the drive stays stopped until the next goal");
}

void MotorNode::Publish(const std::vector<control::GoalStatus>& updates) {
    const geometry::Pose2 T_odom_robot = loop_->Backend().Odometry().T_odom_robot;
    for (const control::GoalStatus& u : updates) {
        // A goal refused on arrival never had a path: nothing remains of it.
        const double remaining =
            u.reason == GoalReason::kUnreachable ? 0.0 : DistanceRemainingM(u.goal_id);
        const idl::MotionStatus status = conversions::ToIdl(u, T_odom_robot, remaining);
        (void)status_writer_.Write(status);  // a failure is logged once by the writer
        if (control::IsTerminal(u.state)) {
            spdlog::info("goal {} {}{}{} at {:.3f} s", u.goal_id, control::ToString(u.state),
                         status.reason().empty() ? "" : ": ", status.reason(), u.stamp_s);
        }
    }
    if (!loop_->Executor().Busy()) active_writer_.reset();
}

double MotorNode::DistanceRemainingM(std::uint64_t goal_id) const {
    const auto& current = loop_->Executor().Goal();
    const control::DriveGoal* goal = nullptr;
    if (current && current->id == goal_id) goal = &*current;
    if (!goal && previous_goal_ && previous_goal_->id == goal_id) goal = &*previous_goal_;
    if (goal == nullptr) return 0.0;
    const geometry::Pose2 p = loop_->T_map_robot();
    return std::hypot(p.x_m - goal->T_map_goal.x_m, p.y_m - goal->T_map_goal.y_m);
}

void MotorNode::PublishOdometry() {
    const conversions::OdometrySample sample{odometry_sequence_++, loop_->Backend().Odometry(),
                                             loop_->T_map_robot()};
    (void)odometry_writer_.Write(conversions::ToIdl(sample));
    if (truth_writer_) {
        (void)truth_writer_->Write(conversions::ToIdlGroundTruth(
            sample.sequence, sample.reading.stamp_s, truth_->Simulator().TruePose()));
    }
    last_odometry_wall_ = Clock::now();
}

}  // namespace ariadne::components::motor
