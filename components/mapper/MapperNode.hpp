#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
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

namespace ariadne::components::mapper {

/// Wall-clock bounds of the mapper's waits, s. No wait is unbounded.
struct MapperTimeouts {
    double startup_s = 30.0;    ///< for the sensor and the motor to match every topic
    double scan_s = 60.0;       ///< from a request to its scan (the sensor waits <= 10 s for poses)
    double goal_ack_s = 3.0;    ///< from a goal to its first status; then resent (twice at most)
    double drive_s = 600.0;     ///< from a goal to its terminal status
    double lost_grace_s = 1.0;  ///< a component whose liveliness stays lost this long is dead
};

/// Empty when usable; one message per problem.
std::vector<std::string> Validate(const MapperTimeouts& timeouts);

/// A scan the sensor delivered for a request, or why not ("<kind>: <message>", kind one of
/// scan_failed, scan_timeout, sensor_lost, motor_lost, interrupted).
struct ScanOutcome {
    std::optional<conversions::ScanMessage> scan;
    std::string failure;
};

/// The end of one goal: its terminal status, or why none came (motor_lost, sensor_lost,
/// motor_timeout, drive_timeout, interrupted; status then holds the last one seen, if any).
struct GoalOutcome {
    std::optional<control::GoalStatus> status;
    std::string failure;
};

/// True distance and absolute rotation of the robot between two sim times (ground truth), m/rad.
struct TrueMotion {
    double path_length_m = 0.0;
    double rotation_rad = 0.0;
};

/// The mapper's DDS side: writers of scan requests, goals, stops, pose corrections, map, plan
/// and objects; readers of scans, scan and goal statuses, odometry and ground truth. Readers
/// run in callback mode and only store what arrives (under one mutex) and wake the waiting
/// thread; every Wait* runs on the caller's thread, bounded by MapperTimeouts, and returns
/// early on shutdown (dds::Shutdown) or when the sensor or motor is lost (liveliness of their
/// status writers, or the writer unmatched). The sim clock is the largest stamp received.
class MapperNode {
  public:
    MapperNode(dds::Participant& participant, const MapperTimeouts& timeouts);
    ~MapperNode();
    MapperNode(const MapperNode&) = delete;
    MapperNode& operator=(const MapperNode&) = delete;

    /// Waits until the sensor and the motor matched every topic and odometry arrived; "" or
    /// which component did not come up and on which topics.
    std::string WaitForComponents();

    /// Requests one scan at points x slices and waits for it (statuses and losses handled).
    ScanOutcome RequestScan(int points_per_slice, int slices);

    /// Sends one goal (map frame) and waits for its terminal status.
    GoalOutcome DriveTo(const geometry::Pose2& T_map_goal);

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
    struct TruthSample {
        double stamp_s;
        geometry::Pose2 T_world_robot;
    };

    void OnLiveliness(Liveness& l, const dds::LivelinessChange& change);
    std::string LostLocked(std::size_t sensor_writers, std::size_t motor_writers) const;
    void Advance(double stamp_s);  ///< clock_ = max(clock_, stamp); caller holds mutex_
    /// Waits until done() (called with mutex_ held) or the deadline; "" when done, else the
    /// failure (interrupted, a lost component) or "timeout". Without watch_faults only the
    /// timeout ends the wait (used to see a goal end after a stop).
    template <class Done>
    std::string WaitUntil(Done done, double timeout_s, bool watch_faults = true);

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
    std::vector<TruthSample> truth_;
    std::vector<conversions::OdometrySample> odometry_;
    Liveness sensor_{"ariadne-sensor", "ariadne/scan_status", 0, false, std::nullopt};
    Liveness motor_{"ariadne-motor", "ariadne/motion_status", 0, false, std::nullopt};
    bool sensor_matched_ = false, motor_matched_ = false;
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
