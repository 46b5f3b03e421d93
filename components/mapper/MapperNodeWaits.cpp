#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <thread>

#include "MapperNode.hpp"
#include "dds/Shutdown.hpp"

// The node's bounded waits: for the components at startup, for a condition on what arrived,
// and through an outage (liveliness lost, writers unmatched, odometry silent) until every
// writer is back.
namespace ariadne::components::mapper {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::chrono::milliseconds Ms(double seconds) {
    return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}

}  // namespace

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

std::string MapperNode::WaitUntil(const std::function<bool()>& done, double timeout_s,
                                  bool watch_faults, const std::function<void()>& on_resume) {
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
        {"ariadne-sensor", "ariadne/scan_request",
         [&] { return request_writer_.MatchedReaders() > 0; }},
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
             return poses_.HasOdometry();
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
            if (!n.ok())
                missing +=
                    std::string(missing.empty() ? "" : ", ") + n.component + " on " + n.topic;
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
        WaitUntil([&] { return poses_.HasTruth(); }, std::min(2.0, timeouts_.startup_s));
    if (truth == "interrupted") return truth;
    if (!truth.empty())
        spdlog::info("no ground truth on ariadne/ground_truth_pose: true poses unknown");
    return {};
}

}  // namespace ariadne::components::mapper
