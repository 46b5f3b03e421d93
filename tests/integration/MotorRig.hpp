#pragma once

// The motor's loopback rig: the real ariadne-motor as a process, and this test process as its
// mapper and observer over DDS (odometry, goal status, ground truth in; goals, stops, pose
// corrections out), on a leased domain.

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "conversions/DriveConversions.hpp"
#include "dds/Reader.hpp"
#include "dds/Writer.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {

/// One goal status as received.
struct StatusRecord {
    control::GoalStatus status;
    idl::MotionState state = idl::MOTION_ACCEPTED;
    std::string reason;
    double distance_remaining_m = 0.0;
    dds::SampleMeta meta;
};

/// One odometry sample as received.
struct OdometryRecord {
    conversions::OdometrySample odometry;
    dds::SampleMeta meta;
};

/// Wall-clock seconds since the epoch (the clock SampleMeta times and the motor's log use).
inline double EpochNow() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}
inline double EpochOf(std::chrono::system_clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

/// The test's side: a participant with readers of everything the motor writes and writers of
/// everything it reads. Received samples are kept in arrival order.
///
/// with_goal_writer = false for the watchdog tests: Fast DDS 2.9.1 asserts the liveliness of
/// every remote AUTOMATIC writer when any participant's AUTOMATIC assertion arrives
/// (eProsima/Fast-DDS#4373, fixed upstream in PR #4501, not in Debian 12), so a second live goal
/// writer here would hide the loss of the killed one.
class MotorObserver {
  public:
    explicit MotorObserver(const DomainLease& domain, bool with_goal_writer = true)
        : participant_(dds::ParticipantConfig{
              domain.id(), "default",
              (SourceDir() / "deploy" / "dds" / "ariadne_profiles.xml").string(), "motor-test"}),
          stops(participant_, dds::topics::kStop),
          corrections(participant_, dds::topics::kPoseCorrection) {
        if (with_goal_writer) {
            goals_ = std::make_unique<dds::Writer<idl::MotionGoalPubSubType>>(
                participant_, dds::topics::kMotionGoal);
        }
        dds::ReaderOptions<idl::Odometry, idl::Odometry> odo;
        odo.on_value = [this](const idl::Odometry& o, const dds::SampleMeta& m) {
            auto d = conversions::FromIdl(o);
            std::lock_guard lock(mutex_);
            if (d.ok()) odometry_.push_back({*d.value, m});
            changed_.notify_all();
        };
        odometry_reader_ = std::make_unique<dds::Reader<idl::OdometryPubSubType>>(
            participant_, dds::topics::kOdometry, odo);
        dds::ReaderOptions<idl::MotionStatus, idl::MotionStatus> st;
        st.on_value = [this](const idl::MotionStatus& s, const dds::SampleMeta& m) {
            auto d = conversions::FromIdl(s);
            std::lock_guard lock(mutex_);
            if (d.ok()) {
                statuses_.push_back({*d.value, s.state(), s.reason(), s.distance_remaining_m(), m});
            } else {
                bad_statuses_.push_back(d.error);
            }
            changed_.notify_all();
        };
        status_reader_ = std::make_unique<dds::Reader<idl::MotionStatusPubSubType>>(
            participant_, dds::topics::kMotionStatus, st);
        dds::ReaderOptions<idl::GroundTruthPose, idl::GroundTruthPose> gt;
        gt.on_value = [this](const idl::GroundTruthPose& p, const dds::SampleMeta&) {
            std::lock_guard lock(mutex_);
            truth_.push_back(p);
            changed_.notify_all();
        };
        truth_reader_ = std::make_unique<dds::Reader<idl::GroundTruthPosePubSubType>>(
            participant_, dds::topics::kGroundTruthPose, gt);
    }

    /// Waits until pred() holds (called under the lock, with the records so far).
    bool WaitFor(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        return changed_.wait_for(lock, timeout, pred);
    }

    /// The first status of goal `id` in `state`, waiting up to `timeout`.
    std::optional<StatusRecord> WaitForStatus(std::uint64_t id, idl::MotionState state,
                                              std::chrono::milliseconds timeout) {
        std::optional<StatusRecord> found;
        WaitFor(
            [&] {
                for (const auto& s : statuses_) {
                    if (s.status.goal_id == id && s.state == state) {
                        found = s;
                        return true;
                    }
                }
                return false;
            },
            timeout);
        return found;
    }

    /// Waits until at least one ground-truth pose arrived.
    bool WaitForTruth(std::chrono::milliseconds timeout) {
        return WaitFor([&] { return !truth_.empty(); }, timeout);
    }

    /// This participant's goal writer (only when constructed with one).
    dds::Writer<idl::MotionGoalPubSubType>& goals() {
        if (!goals_) throw std::logic_error("MotorObserver made without a goal writer");
        return *goals_;
    }

    /// The first odometry sample (after `from_index`) for which pred holds.
    std::optional<OdometryRecord> WaitForOdometry(
        const std::function<bool(const conversions::OdometrySample&)>& pred,
        std::chrono::milliseconds timeout, std::size_t from_index = 0) {
        std::optional<OdometryRecord> found;
        WaitFor(
            [&] {
                for (std::size_t i = from_index; i < odometry_.size(); ++i) {
                    if (pred(odometry_[i].odometry)) {
                        found = odometry_[i];
                        return true;
                    }
                }
                return false;
            },
            timeout);
        return found;
    }

    std::vector<StatusRecord> Statuses() {
        std::lock_guard lock(mutex_);
        return statuses_;
    }
    std::vector<OdometryRecord> Odometry() {
        std::lock_guard lock(mutex_);
        return odometry_;
    }
    std::vector<idl::GroundTruthPose> Truth() {
        std::lock_guard lock(mutex_);
        return truth_;
    }
    std::vector<std::string> BadStatuses() {
        std::lock_guard lock(mutex_);
        return bad_statuses_;
    }
    std::size_t NumOdometry() {
        std::lock_guard lock(mutex_);
        return odometry_.size();
    }

  private:
    dds::Participant participant_;

    std::unique_ptr<dds::Writer<idl::MotionGoalPubSubType>> goals_;

  public:
    dds::Writer<idl::StopPubSubType> stops;
    dds::Writer<idl::PoseCorrectionPubSubType> corrections;

  private:
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<OdometryRecord> odometry_;
    std::vector<StatusRecord> statuses_;
    std::vector<std::string> bad_statuses_;
    std::vector<idl::GroundTruthPose> truth_;
    std::unique_ptr<dds::Reader<idl::OdometryPubSubType>> odometry_reader_;
    std::unique_ptr<dds::Reader<idl::MotionStatusPubSubType>> status_reader_;
    std::unique_ptr<dds::Reader<idl::GroundTruthPosePubSubType>> truth_reader_;
};

/// Starts ariadne-motor with `args` on the lease's domain.
inline ProcessSpec MotorSpec(std::vector<std::string> args, const DomainLease& domain,
                             const std::filesystem::path& log_dir) {
    args.push_back("--domain");
    args.push_back(std::to_string(domain.id()));
    return ProcessSpec{
        "motor", BinaryDir() / "bin" / "ariadne-motor", std::move(args), {}, log_dir};
}

/// Starts the killable goal writer.
inline ProcessSpec GoalWriterSpec(const std::string& name, std::vector<std::string> args,
                                  const DomainLease& domain, const std::filesystem::path& log_dir) {
    args.push_back("--domain");
    args.push_back(std::to_string(domain.id()));
    return ProcessSpec{
        name, BinaryDir() / "tests" / "ariadne-test-goal-writer", std::move(args), {}, log_dir};
}

}  // namespace ariadne::test
