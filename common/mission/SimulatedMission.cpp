#include "mission/SimulatedMission.hpp"

#include <chrono>
#include <memory>
#include <thread>

#include "control/DriveLoop.hpp"
#include "control/SimDrive.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "mission/Explorer.hpp"
#include "mission/OutputWriters.hpp"
#include "world/CollisionChecker.hpp"
#include "world/FreeSpace.hpp"

namespace ariadne::mission {

namespace {

using Clock = std::chrono::steady_clock;

// Paces sim time against the wall clock: sim seconds per wall second = scale (0: no pacing).
class Pacer {
  public:
    explicit Pacer(double scale) : scale_(scale), start_(Clock::now()) {}
    void Wait(double sim_s) const {
        if (scale_ <= 0.0) return;
        std::this_thread::sleep_until(start_ + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(sim_s / scale_)));
    }

  private:
    double scale_;
    Clock::time_point start_;
};

struct Robot {
    control::DriveLoop* loop;
    const control::SimDrive* drive;
};

TrajectorySample Sample(const Robot& robot) {
    return {robot.loop->Now(), robot.drive->Simulator().TruePose(),
            robot.drive->Odometry().T_odom_robot, robot.loop->T_map_robot()};
}

// Drives the route goal by goal; stops at the first goal that does not succeed.
DriveRecord Drive(const ViewChoice& choice, Robot robot, std::uint64_t* next_goal_id,
                  const SimulatedMissionConfig& config, const Pacer& pacer,
                  const std::function<bool()>& stop, std::vector<TrajectorySample>* trajectory) {
    DriveRecord d;
    d.attempted = true;
    const control::RobotSimulator& sim = robot.drive->Simulator();
    const double path0 = sim.TruePathLength(), rot0 = sim.TrueRotation(), t0 = robot.loop->Now();
    const std::size_t collisions0 = sim.Collisions().size();
    double next_sample = t0;
    d.reached = true;
    for (const geometry::Pose2& goal : choice.goals) {
        ++d.goals;
        control::GoalStatus last =
            robot.loop->Accept({(*next_goal_id)++, goal, 0.0, choice.direction}).back();
        while (robot.loop->Executor().Busy()) {
            if (stop && stop()) {
                last = robot.loop->Stop(control::GoalReason::kStopRequested, "interrupted").back();
                break;
            }
            const control::TickResult tick = robot.loop->Tick();
            if (!tick.updates.empty()) last = tick.updates.back();
            if (robot.loop->Now() >= next_sample) {
                trajectory->push_back(Sample(robot));
                next_sample += config.trajectory_period_s;
            }
            pacer.Wait(robot.loop->Now());
        }
        d.status = control::ToString(last.state);
        d.reason = last.message.empty() ? control::ToString(last.reason) : last.message;
        if (last.state != control::GoalState::kSucceeded) {
            d.reached = false;
            break;
        }
    }
    trajectory->push_back(Sample(robot));
    d.path_length_m = sim.TruePathLength() - path0;
    d.rotation_rad = sim.TrueRotation() - rot0;
    d.duration_s = robot.loop->Now() - t0;
    d.collisions = sim.Collisions().size() - collisions0;
    return d;
}

}  // namespace

std::vector<std::string> Validate(const SimulatedMissionConfig& config) {
    std::vector<std::string> errors = Validate(config.mission);
    for (auto& e : laser_sim::Validate(config.laser)) errors.push_back("laser: " + e);
    for (auto& e : control::Validate(config.executor)) errors.push_back("executor: " + e);
    for (auto& e : control::Validate(config.robot)) errors.push_back("robot: " + e);
    if (!(config.time_scale >= 0.0)) errors.push_back("time_scale must be >= 0");
    if (!(config.trajectory_period_s > 0.0)) errors.push_back("trajectory_period_s must be > 0");
    return errors;
}

double FreeAreaCoverage(const std::vector<geometry::LabeledPolygon>& map_polygons,
                        const std::vector<geometry::LabeledPolygon>& truth_polygons,
                        double resolution_m) {
    const world::FreeSpaceRaster truth = world::Rasterize(truth_polygons, resolution_m);
    std::size_t free = 0, covered = 0;
    for (int r = 0; r < truth.rows; ++r) {
        for (int c = 0; c < truth.cols; ++c) {
            if (!truth.free[static_cast<std::size_t>(r) * truth.cols + c]) continue;
            ++free;
            const Eigen::Vector2d p =
                truth.origin_xy + resolution_m * Eigen::Vector2d(c + 0.5, r + 0.5);
            for (const auto& polygon : map_polygons) {
                if (geometry::PointInPolygon(polygon, p)) {
                    ++covered;
                    break;
                }
            }
        }
    }
    return free == 0 ? 0.0 : static_cast<double>(covered) / static_cast<double>(free);
}

MissionRecord RunSimulatedMission(const world::World& world, const SimulatedMissionConfig& config,
                                  const std::filesystem::path& out_dir,
                                  const std::function<bool()>& stop,
                                  const std::function<void(const MissionProgress&)>& progress,
                                  std::vector<std::string>* output_errors) {
    const auto wall0 = Clock::now();
    MissionRecord record =
        MakeMissionRecord(world.name, config.mission, config.laser.geometry.points_per_slice,
                          config.laser.geometry.slices);

    auto laser = laser_sim::LaserSimulator::Create(world, config.laser);
    if (!laser.simulator) {
        record.terminated = "laser simulator: " + laser.errors.front();
        return record;
    }
    const world::CollisionChecker checker(world);
    control::CollisionQuery query = [&checker](const geometry::OrientedBox& body) {
        const world::CollisionResult r = checker.Check(body);
        return r.collides ? std::optional<std::string>(r.object_name) : std::nullopt;
    };
    auto owned = std::make_unique<control::SimDrive>(config.robot, world.robot_start, query);
    const control::SimDrive* drive = owned.get();
    control::DriveLoop loop(config.executor, std::move(owned));
    const Robot robot{&loop, drive};
    Explorer explorer(config.mission);
    world::FreeSpaceConfig band;
    if (!config.mission.mapping.slice.slices.empty()) {
        const mapping::SliceSpec& spec = config.mission.mapping.slice.slices.front();
        band.z_min_m = spec.height_m - spec.half_thickness_m;
        band.z_max_m = spec.height_m + spec.half_thickness_m;
    }
    const world::FreeSpaceResult truth = world::ComputeFreeSpace(world, band);
    const Pacer pacer(config.time_scale);
    geometry::PointCloud cloud_all;
    std::uint64_t goal_id = 1;
    double path_m = 0.0;
    record.trajectory.push_back(Sample(robot));
    const auto report = [&](const std::string& doing) {
        if (progress) {
            progress({explorer.scans(), record.scans.empty() ? 0.0 : record.scans.back().free_area_m2,
                      path_m, loop.Now(), doing});
        }
    };
    while (true) {
        if (stop && stop()) {
            record.terminated = "interrupted";
            break;
        }
        report("scanning");
        const double t_start = loop.Now();
        laser_sim::SimulatedScan shot = laser.simulator->Simulate(
            drive->Simulator().TruePose(), drive->Odometry().T_odom_robot, explorer.scans(), t_start);
        loop.SyncClock(shot.scan.stamp_end_s);
        pacer.Wait(loop.Now());
        report("processing");
        const ScanCycleResult cycle = explorer.OnScan(shot.scan);
        if (!cycle.ok) {
            record.terminated = "scan_failed: " + cycle.error;
            break;
        }
        loop.ApplyMapPose(shot.scan.stamp_end_s, cycle.T_map_robot);
        ScanRecord row = MakeScanRecord(cycle, t_start, shot.scan.stamp_end_s);
        row.T_world_robot = shot.T_world_robot;
        if (config.track_coverage && truth.error.empty() && !explorer.map().slices().empty()) {
            row.map_coverage =
                FreeAreaCoverage(explorer.map().slices().front().polygons(), truth.free, 0.1);
        }
        cloud_all.points.insert(cloud_all.points.end(), cycle.cloud_map.points.begin(),
                                cycle.cloud_map.points.end());
        cloud_all.reflectance.insert(cloud_all.reflectance.end(),
                                     cycle.cloud_map.reflectance.begin(),
                                     cycle.cloud_map.reflectance.end());
        if (!out_dir.empty()) {
            for (std::string& e : WriteScanOutputs(out_dir, cycle.scan_index, shot.scan,
                                                   cycle.T_odom_robot, cycle.T_map_robot)) {
                if (output_errors) output_errors->push_back(std::move(e));
            }
        }
        if (cycle.finished) {
            record.terminated = cycle.termination;
            record.scans.push_back(std::move(row));
            break;
        }
        report("driving");
        row.drive = Drive(cycle.choice, robot, &goal_id, config, pacer, stop, &record.trajectory);
        path_m += row.drive.path_length_m;
        record.collisions += row.drive.collisions;
        record.scans.push_back(std::move(row));
    }
    if (loop.Executor().Busy()) loop.Stop(control::GoalReason::kStopRequested, "mission ended");
    record.sim_time_s = loop.Now();
    record.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();
    if (truth.error.empty() && !explorer.map().slices().empty()) {
        record.map_free_area_coverage =
            FreeAreaCoverage(explorer.map().slices().front().polygons(), truth.free);
    }
    report("done: " + record.terminated);
    if (!out_dir.empty()) {
        for (auto& e : WriteFinalOutputs(out_dir, record, explorer.map().Snapshot(),
                                         explorer.objects().Boxes(), cloud_all)) {
            if (output_errors) output_errors->push_back(std::move(e));
        }
    }
    return record;
}

}  // namespace ariadne::mission
