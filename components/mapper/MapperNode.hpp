#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "control/GoalStatus.hpp"
#include "conversions/DriveConversions.hpp"
#include "conversions/ScanConversions.hpp"
#include "dds/Participant.hpp"
#include "dds/Reader.hpp"
#include "dds/Writer.hpp"
#include "geometry/Pose2.hpp"
#include "mission/MissionRecord.hpp"
#include "PoseLog.hpp"

namespace ariadne::components::mapper {

/// Wall-clock bounds of the mapper's waits, s. No wait is unbounded.
struct MapperTimeouts {
    double startup_s = 30.0;    ///< for the sensor and the motor to match every topic
    double scan_s = 60.0;       ///< from a request to its scan (the sensor waits <= 10 s for poses)
    double goal_ack_s = 3.0;    ///< from a goal to its first status; then resent (twice at most)
    double drive_s = 600.0;     ///< from a goal to its terminal status
    double lost_grace_s = 1.0;  ///< a liveliness loss that lasts this long is an outage
    /// An outage (link cut, component restarting): the robot is stopped and the mapper waits
    /// this long for the writers to come back before it ends the run (sensor_lost/motor_lost).
    double reconnect_s = 30.0;
};

/// Empty when usable; one message per problem.
std::vector<std::string> Validate(const MapperTimeouts& timeouts);

/// A scan the sensor delivered for a request, or why not ("<kind>: <message>", kind one of
/// scan_failed, scan_timeout, sensor_lost, motor_lost, interrupted). end_of_recording: the
/// sensor (replay backend) refused the request because it has served every recorded scan
/// (failure then holds its reason).
struct ScanOutcome {
    std::optional<conversions::ScanMessage> scan;
    std::string failure;
    bool end_of_recording = false;
};

/// The end of one goal: its terminal status, or why none came (motor_lost, sensor_lost,
/// motor_timeout, drive_timeout, interrupted; status then holds the last one seen, if any).
struct GoalOutcome {
    std::optional<control::GoalStatus> status;
    std::string failure;
};

/// The mapper's DDS side: writers of scan requests, goals, stops, pose corrections, map, plan
/// and objects; readers of scans, scan and goal statuses, odometry and ground truth. Readers
/// run in callback mode and only store what arrives (under one mutex) and wake the waiting
/// thread; every Wait* runs on the caller's thread, bounded by MapperTimeouts, and returns
/// early on shutdown (dds::Shutdown). When the sensor or the motor is lost (liveliness of their
/// status writers lost for lost_grace_s, the writer unmatched, no odometry) a wait becomes an
/// outage: Stop is written (a cut link delivers it once back), the wait pauses until every
/// writer is back (up to reconnect_s; then it returns the loss), the Stop's delivery is
/// confirmed, and the interrupted wait starts again. The sim clock is the largest stamp received.
class MapperNode {
  public:
    MapperNode(dds::Participant& participant, const MapperTimeouts& timeouts);
    ~MapperNode();
    MapperNode(const MapperNode&) = delete;
    MapperNode& operator=(const MapperNode&) = delete;

    /// Waits until the sensor and (with need_motor) the motor matched every topic and odometry
    /// arrived; "" or which component did not come up and on which topics. Without need_motor
    /// (map-only mode) the motor is neither waited for nor watched.
    std::string WaitForComponents(bool need_motor = true);

    /// Requests one scan at points x slices and waits for the scan of that request id (statuses
    /// and outages handled; after an outage the same request is written again: a sensor that
    /// served it ignores it, a restarted one serves it).
    ScanOutcome RequestScan(int points_per_slice, int slices);

    /// Sends one goal (map frame) and waits for its terminal status.
    GoalOutcome DriveTo(const geometry::Pose2& T_map_goal,
                        control::DriveDirection direction = control::DriveDirection::kForward);

    /// Publishes the registration of scan `scan_sequence` and waits (<= 1 s) until the motor
    /// acknowledged it, so that the next goal is driven on the corrected pose.
    void PublishCorrection(const conversions::RegisteredPose& pose);
    void PublishMap(const idl::MapUpdate& map);
    void PublishPlan(const idl::PlanUpdate& plan);
    void PublishObjects(const idl::ObjectsUpdate& objects);
    /// Asks the motor to stop now (waits <= 0.5 s for the acknowledgment).
    void Stop(const std::string& reason);

    /// The mapper's sim clock: the largest stamp received so far, s.
    double Now() const;
    /// "" while both components are alive, else "sensor_lost: ..." or "motor_lost: ...".
    std::string Lost() const;
    /// Outages ridden out so far (each ended with every writer back).
    int Outages() const;
    /// The latest true pose (simulation only; nothing on a real robot).
    std::optional<geometry::Pose2> LatestTruePose() const;
    /// Ground-truth distance and rotation within [t0_s, t1_s] of sim time.
    TrueMotion TrueMotionBetween(double t0_s, double t1_s) const;
    /// trajectory.csv's samples: every ground-truth sample at least period_s after the previous
    /// one (and the last), each with the odometry of the same or the latest earlier stamp.
    std::vector<mission::TrajectorySample> Trajectory(double period_s) const;

  private:
    struct Liveness {
        std::string component;  ///< "ariadne-sensor"
        std::string topic;      ///< its status topic
        int alive = 0;
        bool ever_alive = false;
        std::optional<std::chrono::steady_clock::time_point> lost_since;
    };

    void OnLiveliness(Liveness& l, const dds::LivelinessChange& change);
    std::string LostLocked(std::size_t sensor_writers, std::size_t motor_writers) const;
    /// True when every watched writer is matched and alive and odometry flows; caller holds mutex_.
    bool BackLocked(std::size_t sensor_writers, std::size_t motor_writers) const;
    /// The outage after `lost`: Stop, wait up to reconnect_s for BackLocked, confirm the Stop's
    /// delivery. "" when everything is back, else the loss (or "interrupted").
    std::string RideOutLoss(const std::string& lost);
    void Advance(double stamp_s);  ///< clock_ = max(clock_, stamp); caller holds mutex_
    /// Waits until done() (called with mutex_ held) or the deadline; "" when done, else the
    /// failure (interrupted, a component lost beyond reconnect_s) or "timeout". An outage is
    /// ridden out (RideOutLoss), then on_resume runs and the timeout starts again. Without
    /// watch_faults only the timeout ends the wait (used to see a goal end after a stop).
    std::string WaitUntil(const std::function<bool()>& done, double timeout_s,
                          bool watch_faults = true, const std::function<void()>& on_resume = {});

    MapperTimeouts timeouts_;
    std::uint64_t next_request_id_;
    std::uint64_t next_goal_id_;
    std::uint64_t correction_count_ = 0;

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    double clock_s_ = 0.0;
    std::deque<conversions::ScanMessage> scans_;
    std::vector<idl::ScanStatus> scan_statuses_;
    std::vector<control::GoalStatus> goal_statuses_;
    PoseLog poses_;  ///< ground truth and odometry, for the report
    Liveness sensor_{"ariadne-sensor", "ariadne/scan_status", 0, false, std::nullopt};
    Liveness motor_{"ariadne-motor", "ariadne/motion_status", 0, false, std::nullopt};
    bool sensor_matched_ = false, motor_matched_ = false;
    bool watch_motor_ = true;  ///< false in map-only mode (no motor)
    int outages_ = 0;
    /// Wall time of the latest odometry sample: the motor repeats its state every 50 ms, so a
    /// silence longer than lost_grace_s + 0.5 s means it is gone (also before its status writer
    /// was ever seen alive).
    std::chrono::steady_clock::time_point last_odometry_wall_{};

    dds::Writer<idl::ScanRequestPubSubType> request_writer_;
    dds::Writer<idl::MotionGoalPubSubType> goal_writer_;
    dds::Writer<idl::StopPubSubType> stop_writer_;
    dds::Writer<idl::PoseCorrectionPubSubType> correction_writer_;
    dds::Writer<idl::MapUpdatePubSubType> map_writer_;
    dds::Writer<idl::PlanUpdatePubSubType> plan_writer_;
    dds::Writer<idl::ObjectsUpdatePubSubType> objects_writer_;

    // Readers last: destroyed first, so no callback runs into a half-destroyed node.
    std::unique_ptr<dds::Reader<idl::Scan3DPubSubType, conversions::ScanMessage>> scan_reader_;
    std::unique_ptr<dds::Reader<idl::ScanStatusPubSubType>> scan_status_reader_;
    std::unique_ptr<dds::Reader<idl::MotionStatusPubSubType, control::GoalStatus>> goal_status_reader_;
    std::unique_ptr<dds::Reader<idl::OdometryPubSubType, conversions::OdometrySample>> odometry_reader_;
    std::unique_ptr<dds::Reader<idl::GroundTruthPosePubSubType>> truth_reader_;
};

}  // namespace ariadne::components::mapper
