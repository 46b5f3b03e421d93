#include <spdlog/spdlog.h>

#include <chrono>
#include <string>

#include "MapperNode.hpp"
#include "conversions/MapConversions.hpp"
#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"

// The node's steps of the mission cycle: a scan request and its scan, a goal and its end, the
// publications of the registration, the map, the plan and the objects, and Stop.
namespace ariadne::components::mapper {

namespace {

using namespace std::chrono_literals;

const char* ScanStateName(idl::ScanState s) {
    switch (s) {
        case idl::SCAN_ACCEPTED:
            return "accepted";
        case idl::SCAN_COMPLETED:
            return "completed";
        case idl::SCAN_REJECTED:
            return "rejected";
        case idl::SCAN_FAILED:
            return "failed";
    }
    return "unknown";
}

}  // namespace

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
                    refused = std::string("scan_failed: ariadne-sensor ") +
                              ScanStateName(s.state()) + " request " + std::to_string(id) + ": " +
                              s.reason();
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
                      " on ariadne/scan within " +
                      std::to_string(static_cast<int>(timeouts_.scan_s)) +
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
    if (wait.empty())
        wait = WaitUntil([&] { return last_of(true).has_value(); }, timeouts_.drive_s);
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
void MapperNode::PublishObjects(const idl::ObjectsUpdate& objects) {
    objects_writer_.Write(objects);
}

void MapperNode::Stop(const std::string& reason) {
    idl::Stop stop;
    stop.stamp(conversions::ToIdlTime(Now()));
    stop.reason(reason);
    if (stop_writer_.Write(stop)) stop_writer_.WaitForAcknowledgments(500ms);
}

}  // namespace ariadne::components::mapper
