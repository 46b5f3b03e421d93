#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "control/MotionExecutor.hpp"
#include "control/RobotSimulator.hpp"
#include "laser_sim/LaserSimConfig.hpp"
#include "mission/MissionConfig.hpp"
#include "mission/MissionRecord.hpp"
#include "world/World.hpp"

namespace ariadne::mission {

/// The whole mission in one process without DDS: the laser simulator stands in for the sensor
/// component, a DriveLoop over the simulated drive (with odometry error and the world's true
/// collision test) for the motor component, and the Explorer is the mapper's core.
struct SimulatedMissionConfig {
    MissionConfig mission;
    laser_sim::LaserSimConfig laser;  ///< geometry = the requested resolution
    control::ExecutorConfig executor;
    control::RobotSimConfig robot;
    double time_scale = 0.0;           ///< sim seconds per wall second; 0 = as fast as possible
    double trajectory_period_s = 0.1;  ///< trajectory.csv sample period, s
    /// Records each scan's share of the true free space (0.1 m raster) for coverage curves;
    /// the final value is always computed (0.05 m).
    bool track_coverage = true;
};

/// Empty when usable; one message per problem.
std::vector<std::string> Validate(const SimulatedMissionConfig& config);

/// One progress line's content.
struct MissionProgress {
    std::size_t scan = 0;         ///< scans done
    double free_area_m2 = 0.0;    ///< map free area so far (first slice)
    double path_length_m = 0.0;   ///< true path so far
    double sim_time_s = 0.0;
    std::string doing;            ///< "scanning", "planning", "driving", "done: <reason>"
};

/// Runs the mission on `world`, writing scans/, images/ per scan and the final outputs into
/// out_dir (which must have been prepared with PrepareOutputDir). Stops early, writing what it
/// has, when stop() returns true (polled between steps and every control period). Returns the record (also written as report.json); output
/// problems are appended to *output_errors.
MissionRecord RunSimulatedMission(const world::World& world, const SimulatedMissionConfig& config,
                                  const std::filesystem::path& out_dir,
                                  const std::function<bool()>& stop,
                                  const std::function<void(const MissionProgress&)>& progress,
                                  std::vector<std::string>* output_errors);

/// Share of the true free area (cells of `truth` at resolution_m) that the map polygons cover.
double FreeAreaCoverage(const std::vector<geometry::LabeledPolygon>& map_polygons,
                        const std::vector<geometry::LabeledPolygon>& truth_polygons,
                        double resolution_m = 0.05);

}  // namespace ariadne::mission
