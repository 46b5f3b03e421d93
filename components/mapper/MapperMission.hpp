#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "MapperNode.hpp"
#include "mission/MissionConfig.hpp"
#include "mission/MissionRecord.hpp"
#include "mission/SimulatedMission.hpp"

namespace ariadne::components::mapper {

/// What the mapper's mission needs besides the DDS node.
struct MapperMissionConfig {
    mission::MissionConfig mission;  ///< the Explorer's configuration (planner, limits, slices)
    int points_per_slice = 181;      ///< requested resolution
    int slices = 256;
    std::string world_label = "unknown";  ///< report.json's "world" (a label: never opened)
    double trajectory_period_s = 0.1;     ///< trajectory.csv sample period, sim s
    // Map-only mode (--no-plan) is mission.plan_views = false: no motor, no drive, no plan. Each
    // scan is requested where the sensor is (for the replay backend: the next recorded one),
    // registered and merged into the map; the run ends when the sensor says "end of recording"
    // (end_of_recording) or at max_scans. Nothing is published on ariadne/plan.
};

/// The cycle of the paper over DDS, as mission::RunSimulatedMission runs it in one process:
/// request a scan, Explorer::OnScan, publish the correction (to the motor), map, plan and
/// objects, drive the chosen goals one by one (waypoints, then the view), repeat until the
/// Explorer says finished (map-only: until the sensor's end of recording or max_scans). An
/// outage (link cut, restarted component) is ridden out by MapperNode up to its reconnect
/// timeout: a drive it interrupted ends the route, and the next scan is taken where the robot
/// stands. Any failure (a component lost beyond that timeout, a refused scan, a timeout) stops
/// the robot and ends the run with `terminated` = "<kind>: <message>". Writes scans/ and images/
/// per scan and the final outputs into out_dir (prepared with PrepareOutputDir); output problems
/// go to *output_errors. The summary's map_free_area_coverage stays empty: it needs the world,
/// which only the simulation knows (`ariadne explore` adds it).
mission::MissionRecord RunMapperMission(
    MapperNode& node, const MapperMissionConfig& config, const std::filesystem::path& out_dir,
    const std::function<void(const mission::MissionProgress&)>& progress,
    std::vector<std::string>* output_errors);

/// True when `terminated` names a failure (a lost component, a refused or missing scan, a
/// timeout, a startup failure) rather than an end of the mission or an interruption.
bool IsFailure(const std::string& terminated);

/// The mapper's exit status: 0 finished, 130 interrupted, 1 failure or output errors.
int ExitCode(const mission::MissionRecord& record, const std::vector<std::string>& output_errors);

}  // namespace ariadne::components::mapper
