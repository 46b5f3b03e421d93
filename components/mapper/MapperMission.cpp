#include "MapperMission.hpp"

#include <chrono>

#include "MapperConversions.hpp"
#include "dds/Shutdown.hpp"
#include "mission/Explorer.hpp"
#include "mission/OutputWriters.hpp"

namespace ariadne::components::mapper {

namespace {

using Clock = std::chrono::steady_clock;

void Append(geometry::PointCloud& all, const geometry::PointCloud& more) {
    all.points.insert(all.points.end(), more.points.begin(), more.points.end());
    all.reflectance.insert(all.reflectance.end(), more.reflectance.begin(), more.reflectance.end());
}

// Drives the route goal by goal; stops at the first goal that does not succeed. *failure is
// set when a goal did not end (component lost, timeout, interrupted).
mission::DriveRecord Drive(MapperNode& node, const mission::ViewChoice& choice,
                           std::string* failure) {
    mission::DriveRecord d;
    d.attempted = true;
    d.reached = true;
    const double t0 = node.Now();
    for (const geometry::Pose2& goal : choice.goals) {
        ++d.goals;
        const GoalOutcome outcome = node.DriveTo(goal, choice.direction);
        if (outcome.status) {
            d.status = control::ToString(outcome.status->state);
            d.reason = outcome.status->message.empty() ? control::ToString(outcome.status->reason)
                                                       : outcome.status->message;
            if (outcome.status->reason == control::GoalReason::kCollision) ++d.collisions;
        }
        if (!outcome.failure.empty()) {
            *failure = outcome.failure;
            if (!outcome.status || !control::IsTerminal(outcome.status->state)) {
                d.status = "unknown";
                d.reason = outcome.failure;
            }
            d.reached = false;
            break;
        }
        if (outcome.status->state != control::GoalState::kSucceeded) {
            d.reached = false;
            break;
        }
    }
    const double t1 = node.Now();
    const TrueMotion motion = node.TrueMotionBetween(t0, t1);
    d.path_length_m = motion.path_length_m;
    d.rotation_rad = motion.rotation_rad;
    d.duration_s = t1 - t0;
    return d;
}

void Publish(MapperNode& node, const mission::ScanCycleResult& cycle,
             const mission::Explorer& explorer, const conversions::ScanMessage& scan) {
    const double stamp = scan.scan.stamp_end_s;
    node.PublishCorrection({stamp, cycle.scan_index, cycle.T_odom_robot, cycle.T_map_robot});
    node.PublishMap(ToMapUpdate(explorer.map().Snapshot(), cycle.scan_index, explorer.scans(), stamp));
    if (explorer.config().plan_views) node.PublishPlan(ToPlanUpdate(cycle, cycle.scan_index, stamp));
    node.PublishObjects(ToObjectsUpdate(explorer.objects().Boxes(), cycle.scan_index,
                                        cycle.scan_index, stamp));
}

}  // namespace

bool IsFailure(const std::string& terminated) {
    for (const char* kind : {"startup_failed", "sensor_lost", "motor_lost", "scan_failed",
                             "scan_timeout", "motor_timeout", "drive_timeout"}) {
        if (terminated.rfind(kind, 0) == 0) return true;
    }
    return false;
}

int ExitCode(const mission::MissionRecord& record, const std::vector<std::string>& output_errors) {
    if (IsFailure(record.terminated) || !output_errors.empty()) return 1;
    if (record.terminated == "interrupted") return 130;
    return 0;
}

mission::MissionRecord RunMapperMission(
    MapperNode& node, const MapperMissionConfig& config, const std::filesystem::path& out_dir,
    const std::function<void(const mission::MissionProgress&)>& progress,
    std::vector<std::string>* output_errors) {
    const auto wall0 = Clock::now();
    mission::MissionRecord record = mission::MakeMissionRecord(
        config.world_label, config.mission, config.points_per_slice, config.slices);
    const bool map_only = !config.mission.plan_views;
    mission::Explorer explorer(config.mission);
    geometry::PointCloud cloud_all;
    double path_m = 0.0;
    const auto report = [&](const std::string& doing) {
        if (progress) {
            progress({explorer.scans(), record.scans.empty() ? 0.0 : record.scans.back().free_area_m2,
                      path_m, node.Now(), doing});
        }
    };
    report(map_only ? "waiting for ariadne-sensor"
                           : "waiting for ariadne-sensor and ariadne-motor");
    if (std::string e = node.WaitForComponents(!map_only); !e.empty()) {
        record.terminated = e == "interrupted" ? e : "startup_failed: " + e;
    }
    while (record.terminated.empty()) {
        if (dds::ShutdownRequested()) {
            record.terminated = "interrupted";
            break;
        }
        report("scanning");
        const std::optional<geometry::Pose2> truth = node.LatestTruePose();  // it stands still
        ScanOutcome shot = node.RequestScan(config.points_per_slice, config.slices);
        if (!shot.scan) {
            record.terminated = shot.end_of_recording ? "end_of_recording" : shot.failure;
            break;
        }
        report("processing");
        const mission::ScanCycleResult cycle = explorer.OnScan(shot.scan->scan);
        if (!cycle.ok) {
            record.terminated = "scan_failed: " + cycle.error;
            break;
        }
        Publish(node, cycle, explorer, *shot.scan);
        mission::ScanRecord row =
            mission::MakeScanRecord(cycle, shot.scan->scan.stamp_start_s, shot.scan->scan.stamp_end_s);
        row.T_world_robot = truth;
        Append(cloud_all, cycle.cloud_map);
        for (std::string& e : mission::WriteScanOutputs(out_dir, cycle.scan_index, shot.scan->scan,
                                                        cycle.T_odom_robot, cycle.T_map_robot)) {
            if (output_errors) output_errors->push_back(std::move(e));
        }
        // Map-only: nothing drives the plan, so only the scan limit ends the run early.
        if (cycle.finished && (!map_only || cycle.termination == "max_scans")) {
            record.terminated = cycle.termination;
            record.scans.push_back(std::move(row));
            break;
        }
        if (dds::ShutdownRequested()) {  // do not start a drive that would be stopped at once
            record.terminated = "interrupted";
            record.scans.push_back(std::move(row));
            break;
        }
        if (map_only) {
            record.scans.push_back(std::move(row));
            continue;
        }
        report("driving");
        std::string failure;
        row.drive = Drive(node, cycle.choice, &failure);
        path_m += row.drive.path_length_m;
        record.collisions += row.drive.collisions;
        record.scans.push_back(std::move(row));
        if (!failure.empty()) record.terminated = failure;
    }
    // The robot stands still whatever happened (after a failure the Stop names it).
    node.Stop(IsFailure(record.terminated) || record.terminated == "interrupted"
                  ? record.terminated
                  : "mission ended: " + record.terminated);
    record.trajectory = node.Trajectory(config.trajectory_period_s);
    record.sim_time_s = node.Now();
    record.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();
    report("done: " + record.terminated);
    for (auto& e : mission::WriteFinalOutputs(out_dir, record, explorer.map().Snapshot(),
                                              explorer.objects().Boxes(), cloud_all)) {
        if (output_errors) output_errors->push_back(std::move(e));
    }
    return record;
}

}  // namespace ariadne::components::mapper
