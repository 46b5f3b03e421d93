#include "MapperNode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"

// The node's DDS wiring: its writers, and readers that store what arrives and wake the waits.
// The waits and outages are in MapperNodeWaits.cpp, the requests and publications in
// MapperNodeRequests.cpp.
namespace ariadne::components::mapper {

namespace {

// Request and goal ids must differ from those of an earlier mapper on the same sensor and motor
// (the sensor serves an id once; statuses are TRANSIENT_LOCAL): start at the wall clock in ms.
std::uint64_t IdBase() {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::system_clock::now().time_since_epoch());
    return static_cast<std::uint64_t>(ms.count()) * 1000;
}

}  // namespace

std::vector<std::string> Validate(const MapperTimeouts& t) {
    std::vector<std::string> errors;
    for (const auto& [name, v] : {std::pair{"startup timeout", t.startup_s},
                                  {"scan timeout", t.scan_s},
                                  {"goal acknowledgment timeout", t.goal_ack_s},
                                  {"drive timeout", t.drive_s},
                                  {"lost grace", t.lost_grace_s},
                                  {"reconnect timeout", t.reconnect_s}}) {
        if (!(v > 0.0) || !std::isfinite(v)) errors.push_back(std::string(name) + " must be > 0 s");
    }
    return errors;
}

MapperNode::MapperNode(dds::Participant& participant, const MapperTimeouts& timeouts)
    : timeouts_(timeouts),
      next_request_id_(IdBase()),
      next_goal_id_(IdBase()),
      request_writer_(participant, dds::topics::kScanRequest),
      goal_writer_(participant, dds::topics::kMotionGoal),
      stop_writer_(participant, dds::topics::kStop),
      correction_writer_(participant, dds::topics::kPoseCorrection),
      map_writer_(participant, dds::topics::kMap),
      plan_writer_(participant, dds::topics::kPlan),
      objects_writer_(participant, dds::topics::kObjects) {
    auto wake = [this](auto&& store) {
        {
            std::lock_guard lock(mutex_);
            store();
        }
        changed_.notify_all();
    };
    dds::ReaderOptions<idl::Scan3D, conversions::ScanMessage> scan_options;
    scan_options.on_value = [this, wake](const conversions::ScanMessage& m,
                                         const dds::SampleMeta&) {
        wake([&] {
            Advance(m.scan.stamp_end_s);
            scans_.push_back(m);
        });
    };
    scan_reader_ = dds::MakeReader(
        participant, dds::topics::kScan,
        [](const idl::Scan3D& s) { return conversions::FromIdl(s); }, std::move(scan_options));

    dds::ReaderOptions<idl::ScanStatus, idl::ScanStatus> status_options;
    status_options.on_value = [this, wake](const idl::ScanStatus& s, const dds::SampleMeta&) {
        wake([&] {
            if (std::isfinite(s.stamp().sec())) Advance(s.stamp().sec());
            scan_statuses_.push_back(s);
        });
    };
    status_options.on_liveliness_change = [this](const dds::LivelinessChange& c) {
        OnLiveliness(sensor_, c);
    };
    scan_status_reader_ = std::make_unique<dds::Reader<idl::ScanStatusPubSubType>>(
        participant, dds::topics::kScanStatus, std::move(status_options));

    dds::ReaderOptions<idl::MotionStatus, control::GoalStatus> goal_options;
    goal_options.on_value = [this, wake](const control::GoalStatus& s, const dds::SampleMeta&) {
        wake([&] {
            Advance(s.stamp_s);
            goal_statuses_.push_back(s);
        });
    };
    goal_options.on_liveliness_change = [this](const dds::LivelinessChange& c) {
        OnLiveliness(motor_, c);
    };
    goal_status_reader_ = dds::MakeReader(
        participant, dds::topics::kMotionStatus,
        [](const idl::MotionStatus& s) { return conversions::FromIdl(s); },
        std::move(goal_options));

    dds::ReaderOptions<idl::Odometry, conversions::OdometrySample> odometry_options;
    odometry_options.on_value = [this, wake](const conversions::OdometrySample& o,
                                             const dds::SampleMeta&) {
        wake([&] {
            Advance(o.reading.stamp_s);
            last_odometry_wall_ = std::chrono::steady_clock::now();
            poses_.AddOdometry(o);
        });
    };
    odometry_reader_ = dds::MakeReader(
        participant, dds::topics::kOdometry,
        [](const idl::Odometry& o) { return conversions::FromIdl(o); },
        std::move(odometry_options));

    dds::ReaderOptions<idl::GroundTruthPose, idl::GroundTruthPose> truth_options;
    truth_options.decode = [](const idl::GroundTruthPose& p) { return conversions::Validated(p); };
    truth_options.on_value = [this, wake](const idl::GroundTruthPose& p, const dds::SampleMeta&) {
        wake([&] {
            const double stamp = conversions::FromIdlTime(p.stamp());
            Advance(stamp);
            poses_.AddTruth(stamp, conversions::FromIdl(p.world_pose()));
        });
    };
    truth_reader_ = std::make_unique<dds::Reader<idl::GroundTruthPosePubSubType>>(
        participant, dds::topics::kGroundTruthPose, std::move(truth_options));
}

MapperNode::~MapperNode() = default;

void MapperNode::Advance(double stamp_s) {
    if (std::isfinite(stamp_s)) clock_s_ = std::max(clock_s_, stamp_s);
}

double MapperNode::Now() const {
    std::lock_guard lock(mutex_);
    return clock_s_;
}

std::optional<geometry::Pose2> MapperNode::LatestTruePose() const {
    std::lock_guard lock(mutex_);
    return poses_.LatestTruePose();
}

TrueMotion MapperNode::TrueMotionBetween(double t0_s, double t1_s) const {
    std::lock_guard lock(mutex_);
    return poses_.TrueMotionBetween(t0_s, t1_s);
}

std::vector<mission::TrajectorySample> MapperNode::Trajectory(double period_s) const {
    std::lock_guard lock(mutex_);
    return poses_.Trajectory(period_s);
}

}  // namespace ariadne::components::mapper
