#include "MapperNode.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <cmath>
#include <thread>

#include "conversions/MapConversions.hpp"
#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"
#include "dds/Shutdown.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::components::mapper {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::chrono::milliseconds Ms(double seconds) {
    return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}

// Request and goal ids must differ from those of an earlier mapper on the same sensor and motor
// (the sensor serves an id once; statuses are TRANSIENT_LOCAL): start at the wall clock in ms.
std::uint64_t IdBase() {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::system_clock::now().time_since_epoch());
    return static_cast<std::uint64_t>(ms.count()) * 1000;
}

const char* ScanStateName(idl::ScanState s) {
    switch (s) {
        case idl::SCAN_ACCEPTED: return "accepted";
        case idl::SCAN_COMPLETED: return "completed";
        case idl::SCAN_REJECTED: return "rejected";
        case idl::SCAN_FAILED: return "failed";
    }
    return "unknown";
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
    scan_options.on_value = [this, wake](const conversions::ScanMessage& m, const dds::SampleMeta&) {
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
        [](const idl::MotionStatus& s) { return conversions::FromIdl(s); }, std::move(goal_options));

    dds::ReaderOptions<idl::Odometry, conversions::OdometrySample> odometry_options;
    odometry_options.on_value = [this, wake](const conversions::OdometrySample& o,
                                             const dds::SampleMeta&) {
        wake([&] {
            Advance(o.reading.stamp_s);
            last_odometry_wall_ = Clock::now();
            // The motor repeats its last state while the clock stands: keep one per stamp.
            if (odometry_.empty() || o.reading.stamp_s > odometry_.back().reading.stamp_s) {
                odometry_.push_back(o);
            }
        });
    };
    odometry_reader_ = dds::MakeReader(
        participant, dds::topics::kOdometry,
        [](const idl::Odometry& o) { return conversions::FromIdl(o); }, std::move(odometry_options));

    dds::ReaderOptions<idl::GroundTruthPose, idl::GroundTruthPose> truth_options;
    truth_options.decode = [](const idl::GroundTruthPose& p) { return conversions::Validated(p); };
    truth_options.on_value = [this, wake](const idl::GroundTruthPose& p, const dds::SampleMeta&) {
        wake([&] {
            const double stamp = conversions::FromIdlTime(p.stamp());
            Advance(stamp);
            if (truth_.empty() || stamp > truth_.back().stamp_s) {
                truth_.push_back({stamp, conversions::FromIdl(p.world_pose())});
            } else if (stamp == truth_.back().stamp_s) {
                truth_.back().T_world_robot = conversions::FromIdl(p.world_pose());
            }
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

void MapperNode::OnLiveliness(Liveness& l, const dds::LivelinessChange& change) {
    {
        std::lock_guard lock(mutex_);
        l.alive = change.alive_writers;
        if (l.alive > 0) {
            l.ever_alive = true;
            l.lost_since.reset();
        } else if (l.ever_alive && !l.lost_since) {
            l.lost_since = Clock::now();
            spdlog::warn("{}: liveliness of its {} writer lost", l.component, l.topic);
        }
    }
    changed_.notify_all();
}

std::string MapperNode::LostLocked(std::size_t sensor_writers, std::size_t motor_writers) const {
    const auto check = [&](const Liveness& l, bool matched, std::size_t writers,
                           const char* kind) -> std::string {
        if (matched && writers == 0) {
            return std::string(kind) + ": " + l.component + " is gone (its " + l.topic +
                   " writer unmatched)";
        }
        if (l.lost_since) {
            const double s = std::chrono::duration<double>(Clock::now() - *l.lost_since).count();
            if (s >= timeouts_.lost_grace_s) {
                char text[64];
                std::snprintf(text, sizeof(text), "%.1f", s);
                return std::string(kind) + ": " + l.component + " is gone (liveliness of its " +
                       l.topic + " writer lost " + text + " s ago)";
            }
        }
        return {};
    };
    std::string lost = check(sensor_, sensor_matched_, sensor_writers, "sensor_lost");
    if (!watch_motor_) return lost;
    if (lost.empty()) lost = check(motor_, motor_matched_, motor_writers, "motor_lost");
    const double silent_s =
        std::chrono::duration<double>(Clock::now() - last_odometry_wall_).count();
    if (lost.empty() && motor_matched_ && silent_s > timeouts_.lost_grace_s + 0.5) {
        char text[64];
        std::snprintf(text, sizeof(text), "%.1f", silent_s);
        lost = "motor_lost: ariadne-motor is gone (no sample on ariadne/odometry for " +
               std::string(text) + " s)";
    }
    return lost;
}

bool MapperNode::BackLocked(std::size_t sensor_writers, std::size_t motor_writers) const {
    if (sensor_writers == 0 || sensor_.alive == 0) return false;
    if (!watch_motor_) return true;
    // The motor repeats its state every 50 ms: odometry within the last 0.5 s means it flows.
    const double silent_s =
        std::chrono::duration<double>(Clock::now() - last_odometry_wall_).count();
    return motor_writers > 0 && motor_.alive > 0 && silent_s < 0.5;
}

int MapperNode::Outages() const {
    std::lock_guard lock(mutex_);
    return outages_;
}

std::string MapperNode::RideOutLoss(const std::string& lost) {
    const auto t0 = Clock::now();
    spdlog::warn("OUTAGE {}; robot stopped, waiting up to {:.1f} s for it to come back", lost,
                 timeouts_.reconnect_s);
    // The motor's own watchdog has stopped a drive of ours already if the link is cut; this
    // Stop covers a lost sensor (the robot must not drive on without its scanner) and reaches
    // the motor as soon as the link is back (RELIABLE: it waits in the writer's history).
    Stop(lost);
    const auto deadline = t0 + Ms(timeouts_.reconnect_s);
    while (true) {
        if (dds::ShutdownRequested()) return "interrupted";
        const std::size_t sensor_writers = scan_status_reader_->MatchedWriters();
        const std::size_t motor_writers = goal_status_reader_->MatchedWriters();
        std::unique_lock lock(mutex_);
        if (BackLocked(sensor_writers, motor_writers)) break;
        if (Clock::now() >= deadline) {
            std::string still = LostLocked(sensor_writers, motor_writers);
            if (still.empty()) still = lost;
            char text[96];
            std::snprintf(text, sizeof(text), "; not back within the reconnect timeout of %.1f s",
                          timeouts_.reconnect_s);
            return still + text;
        }
        changed_.wait_for(lock, 50ms);
    }
    // Topics are not ordered with each other: the Stop must have reached the motor before a
    // later goal can, or it would preempt that goal. A Stop lost in the cut is repaired at the
    // writer's next heartbeat (Fast DDS's 3 s period for the small topics): wait up to 5 s.
    const bool stop_delivered = stop_writer_.WaitForAcknowledgments(5000ms);
    {
        std::lock_guard lock(mutex_);
        ++outages_;
    }
    spdlog::info("RESUMED after {:.3f} s (stop {}acknowledged by ariadne-motor)",
                 std::chrono::duration<double>(Clock::now() - t0).count(),
                 stop_delivered ? "" : "NOT ");
    return {};
}

std::string MapperNode::Lost() const {
    const std::size_t sensor_writers = scan_status_reader_->MatchedWriters();
    const std::size_t motor_writers = goal_status_reader_->MatchedWriters();
    std::lock_guard lock(mutex_);
    return LostLocked(sensor_writers, motor_writers);
}

template <class Done>
std::string MapperNode::WaitUntil(Done done, double timeout_s, bool watch_faults,
                                  const std::function<void()>& on_resume) {
    auto deadline = Clock::now() + Ms(timeout_s);
    while (true) {
        if (watch_faults && dds::ShutdownRequested()) return "interrupted";
        const std::size_t sensor_writers = scan_status_reader_->MatchedWriters();
        const std::size_t motor_writers = goal_status_reader_->MatchedWriters();
        std::string lost;
        {
            std::unique_lock lock(mutex_);
            if (done()) return {};
            if (watch_faults) lost = LostLocked(sensor_writers, motor_writers);
            if (lost.empty()) {
                if (Clock::now() >= deadline) return "timeout";
                changed_.wait_for(lock, 50ms);
                if (done()) return {};
                continue;
            }
        }
        if (std::string failure = RideOutLoss(lost); !failure.empty()) return failure;
        if (on_resume) on_resume();
        deadline = Clock::now() + Ms(timeout_s);  // the interrupted wait starts again
    }
}

std::string MapperNode::WaitForComponents(bool need_motor) {
    struct Need {
        const char* component;
        const char* topic;
        std::function<bool()> ok;
    };
    const std::vector<Need> needs = {
        {"ariadne-sensor", "ariadne/scan_request", [&] { return request_writer_.MatchedReaders() > 0; }},
        {"ariadne-sensor", "ariadne/scan", [&] { return scan_reader_->MatchedWriters() > 0; }},
        {"ariadne-sensor", "ariadne/scan_status",
         [&] { return scan_status_reader_->MatchedWriters() > 0; }},
        {"ariadne-motor", "ariadne/motion_goal", [&] { return goal_writer_.MatchedReaders() > 0; }},
        {"ariadne-motor", "ariadne/stop", [&] { return stop_writer_.MatchedReaders() > 0; }},
        {"ariadne-motor", "ariadne/pose_correction",
         [&] { return correction_writer_.MatchedReaders() > 0; }},
        {"ariadne-motor", "ariadne/motion_status",
         [&] { return goal_status_reader_->MatchedWriters() > 0; }},
        {"ariadne-motor", "ariadne/odometry (no sample yet)", [&] {
             std::lock_guard lock(mutex_);
             return !odometry_.empty();
         }}};
    {
        std::lock_guard lock(mutex_);
        watch_motor_ = need_motor;
    }
    const auto deadline = Clock::now() + Ms(timeouts_.startup_s);
    while (true) {
        std::string missing;
        for (const Need& n : needs) {
            if (!need_motor && std::string(n.component) == "ariadne-motor") continue;
            if (!n.ok()) missing += std::string(missing.empty() ? "" : ", ") + n.component + " on " + n.topic;
        }
        if (missing.empty()) break;
        if (dds::ShutdownRequested()) return "interrupted";
        if (Clock::now() >= deadline) {
            char text[32];
            std::snprintf(text, sizeof(text), "%.0f", timeouts_.startup_s);
            return "components did not come up within " + std::string(text) +
                   " s: nothing matched from " + missing;
        }
        std::this_thread::sleep_for(20ms);
    }
    {
        std::lock_guard lock(mutex_);
        sensor_matched_ = true;
        motor_matched_ = need_motor;
    }
    if (!need_motor) return {};
    // The simulated motor publishes ground truth with every odometry sample; a real one none.
    const std::string truth =
        WaitUntil([&] { return !truth_.empty(); }, std::min(2.0, timeouts_.startup_s));
    if (truth == "interrupted") return truth;
    if (!truth.empty()) spdlog::info("no ground truth on ariadne/ground_truth_pose: true poses unknown");
    return {};
}

ScanOutcome MapperNode::RequestScan(int points_per_slice, int slices) {
    const std::uint64_t id = next_request_id_++;
    idl::ScanRequest request;
    request.request_id(id);
    request.stamp(conversions::ToIdlTime(Now()));
    request.points_per_slice(points_per_slice);
    request.slices(slices);
    if (const dds::WriteResult w = request_writer_.Write(request); !w) {
        return {std::nullopt, "scan_failed: writing ariadne/scan_request failed: " + w.error};
    }
    ScanOutcome out;
    std::string refused;
    // After an outage: the same request again. A sensor that served it ignores a repeated id;
    // a restarted one (its TRANSIENT_LOCAL copy may not have reached it) serves it. The reply
    // is matched by id below, so a scan is never taken twice.
    const auto rewrite = [&] {
        if (const dds::WriteResult w = request_writer_.Write(request); !w) {
            spdlog::warn("rewriting request {} failed: {}", id, w.error);
        }
    };
    const std::string wait = WaitUntil(
        [&] {
            while (!scans_.empty()) {
                conversions::ScanMessage m = std::move(scans_.front());
                scans_.pop_front();
                if (m.request_id == id) {
                    out.scan = std::move(m);
                    return true;
                }
                spdlog::warn("ignored a scan for request {} (waiting for {})", m.request_id, id);
            }
            for (const idl::ScanStatus& s : scan_statuses_) {
                if (s.request_id() == id &&
                    (s.state() == idl::SCAN_REJECTED || s.state() == idl::SCAN_FAILED)) {
                    refused = std::string("scan_failed: ariadne-sensor ") + ScanStateName(s.state()) +
                              " request " + std::to_string(id) + ": " + s.reason();
                    out.end_of_recording = s.state() == idl::SCAN_REJECTED &&
                                           s.reason().rfind("end of recording", 0) == 0;
                    return true;
                }
            }
            return false;
        },
        timeouts_.scan_s, true, rewrite);
    if (!refused.empty() && !out.scan) out.failure = refused;
    if (wait == "timeout") {
        out.failure = "scan_timeout: no scan for request " + std::to_string(id) +
                      " on ariadne/scan within " + std::to_string(static_cast<int>(timeouts_.scan_s)) +
                      " s (is ariadne-sensor running on this domain?)";
    } else if (!wait.empty()) {
        out.failure = wait;
    }
    return out;
}

GoalOutcome MapperNode::DriveTo(const geometry::Pose2& T_map_goal,
                                control::DriveDirection direction) {
    const std::uint64_t id = next_goal_id_++;
    const idl::MotionGoal goal =
        conversions::ToIdl(control::DriveGoal{id, T_map_goal, 0.0, direction}, Now());
    GoalOutcome out;
    const auto last_of = [&](bool terminal_only) -> std::optional<control::GoalStatus> {
        for (auto it = goal_statuses_.rbegin(); it != goal_statuses_.rend(); ++it) {
            if (it->goal_id == id && (!terminal_only || control::IsTerminal(it->state))) return *it;
        }
        return std::nullopt;
    };
    // VOLATILE goals can be lost in the discovery race: resend (the motor ignores repeats).
    std::string wait = "timeout";
    for (int attempt = 0; attempt < 3 && wait == "timeout"; ++attempt) {
        if (const dds::WriteResult w = goal_writer_.Write(goal); !w) {
            out.failure = "motor_timeout: writing ariadne/motion_goal failed: " + w.error;
            return out;
        }
        wait = WaitUntil([&] { return last_of(false).has_value(); }, timeouts_.goal_ack_s);
    }
    if (wait == "timeout") {
        out.failure = "motor_timeout: no status for goal " + std::to_string(id) +
                      " on ariadne/motion_status within 3 x " +
                      std::to_string(static_cast<int>(timeouts_.goal_ack_s)) + " s";
        return out;
    }
    if (wait.empty()) wait = WaitUntil([&] { return last_of(true).has_value(); }, timeouts_.drive_s);
    {
        std::lock_guard lock(mutex_);
        out.status = last_of(true);
        if (!out.status) out.status = last_of(false);
    }
    if (wait == "timeout") {
        out.failure = "drive_timeout: goal " + std::to_string(id) + " did not end within " +
                      std::to_string(static_cast<int>(timeouts_.drive_s)) + " s";
    } else if (!wait.empty()) {
        out.failure = wait;
    }
    if (!out.failure.empty()) {
        Stop(out.failure);
        if (out.failure == "interrupted") {
            // Record how the goal ended (preempted by the stop), if the motor says so in time.
            WaitUntil([&] { return last_of(true).has_value(); }, 2.0, /*watch_faults=*/false);
            std::lock_guard lock(mutex_);
            if (auto s = last_of(true)) out.status = s;
        }
    }
    return out;
}

void MapperNode::PublishCorrection(const conversions::RegisteredPose& pose) {
    correction_writer_.Write(conversions::ToIdl(pose));
    if (!correction_writer_.WaitForAcknowledgments(1000ms)) {
        spdlog::warn("ariadne/pose_correction: not acknowledged within 1 s");
    }
    ++correction_count_;
}

void MapperNode::PublishMap(const idl::MapUpdate& map) { map_writer_.Write(map); }
void MapperNode::PublishPlan(const idl::PlanUpdate& plan) { plan_writer_.Write(plan); }
void MapperNode::PublishObjects(const idl::ObjectsUpdate& objects) { objects_writer_.Write(objects); }

void MapperNode::Stop(const std::string& reason) {
    idl::Stop stop;
    stop.stamp(conversions::ToIdlTime(Now()));
    stop.reason(reason);
    if (stop_writer_.Write(stop)) stop_writer_.WaitForAcknowledgments(500ms);
}

std::optional<geometry::Pose2> MapperNode::LatestTruePose() const {
    std::lock_guard lock(mutex_);
    if (truth_.empty()) return std::nullopt;
    return truth_.back().T_world_robot;
}

TrueMotion MapperNode::TrueMotionBetween(double t0_s, double t1_s) const {
    std::lock_guard lock(mutex_);
    TrueMotion m;
    const TruthSample* previous = nullptr;
    for (const TruthSample& s : truth_) {
        if (s.stamp_s > t1_s) break;
        if (s.stamp_s >= t0_s && previous != nullptr) {
            m.path_length_m += (s.T_world_robot.Translation() - previous->T_world_robot.Translation()).norm();
            m.rotation_rad +=
                std::abs(geometry::AngleDiff(s.T_world_robot.yaw_rad, previous->T_world_robot.yaw_rad));
        }
        previous = &s;
    }
    return m;
}

std::vector<mission::TrajectorySample> MapperNode::Trajectory(double period_s) const {
    std::lock_guard lock(mutex_);
    std::vector<mission::TrajectorySample> out;
    std::size_t k = 0;  // odometry_[k] is the latest with stamp <= the truth sample's
    for (std::size_t i = 0; i < truth_.size(); ++i) {
        const TruthSample& s = truth_[i];
        const bool last = i + 1 == truth_.size();
        if (!out.empty() && s.stamp_s < out.back().stamp_s + period_s && !last) continue;
        while (k + 1 < odometry_.size() && odometry_[k + 1].reading.stamp_s <= s.stamp_s + 1e-9) ++k;
        mission::TrajectorySample t;
        t.stamp_s = s.stamp_s;
        t.T_world_robot = s.T_world_robot;
        if (!odometry_.empty()) {
            t.T_odom_robot = odometry_[k].reading.T_odom_robot;
            t.T_map_robot = odometry_[k].T_map_robot;
        }
        out.push_back(t);
    }
    return out;
}

}  // namespace ariadne::components::mapper
