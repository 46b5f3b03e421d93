// ariadne explore: runs the mission and relays its progress.
//
// Today the mission runs in this process (mission::RunSimulatedMission: the laser simulator as
// the sensor, the DriveLoop over the simulated drive as the motor, the Explorer as the mapper's
// core). The three-process DDS mode needs ariadne-sensor, ariadne-motor and ariadne-mapper,
// which have not landed; explore says so when it is asked for them (see docs/mission.md).
#include "ExploreCommand.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

#include "FinalizeRun.hpp"
#include "dds/Shutdown.hpp"
#include "mission/MissionConfig.hpp"
#include "mission/OutputWriters.hpp"
#include "mission/SimulatedMission.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::cli {

namespace {

struct ExploreOptions {
    std::string world = "castle_hall";
    std::string out = "ariadne-out";
    int max_scans = 60;
    std::uint64_t seed = 1;
    std::string planner = "nbv";
    std::string resolution = "181x256";
    std::string slices = "0.5";
    double time_scale = 0.0;
    bool inprocess = false;
};

[[noreturn]] void Fail(const std::string& message, int code = 2) {
    std::fprintf(stderr, "ariadne explore: %s\n", message.c_str());
    throw CommandExit{code};
}

bool ParseResolution(const std::string& text, int* points, int* slices) {
    const auto x = text.find('x');
    if (x == std::string::npos) return false;
    try {
        *points = std::stoi(text.substr(0, x));
        *slices = std::stoi(text.substr(x + 1));
    } catch (const std::exception&) {
        return false;
    }
    return (*points == 181 || *points == 361 || *points == 721) &&
           (*slices == 128 || *slices == 256);
}

mission::SimulatedMissionConfig MakeConfig(const ExploreOptions& o) {
    mission::SimulatedMissionConfig config;
    const auto planner = mission::ParsePlannerKind(o.planner);
    if (!planner) Fail("--planner: '" + o.planner + "' is not one of nbv, random, frontier");
    config.mission.planner = *planner;
    config.mission.max_scans = o.max_scans;
    config.mission.seed = o.seed;
    config.robot.seed = o.seed;
    config.laser.seed = o.seed;
    config.laser.threads = 0;
    int points = 0, slices = 0;
    if (!ParseResolution(o.resolution, &points, &slices)) {
        Fail("--resolution: '" + o.resolution +
             "' is not <points>x<slices> with points 181/361/721 and slices 128/256");
    }
    config.laser.geometry.points_per_slice = points;
    config.laser.geometry.slices = slices;
    const mission::SliceListParse heights = mission::ParseSliceList(o.slices);
    if (!heights.error.empty()) Fail("--slices: " + heights.error);
    config.mission.mapping.slice.slices = heights.slices;
    config.time_scale = o.time_scale;
    const auto errors = mission::Validate(config);
    if (!errors.empty()) Fail("invalid configuration: " + errors.front());
    return config;
}

int Run(const ExploreOptions& o) {
    const mission::SimulatedMissionConfig config = MakeConfig(o);
    const world::WorldLocation where = world::FindWorld(o.world);
    if (!where.ok()) Fail(where.error);
    const world::WorldLoadResult loaded = world::LoadWorldFile(where.file);
    if (!loaded.ok()) Fail(loaded.ErrorText());
    const std::string prepared = mission::PrepareOutputDir(o.out);
    if (!prepared.empty()) Fail(prepared);
    if (!o.inprocess) {
        std::fprintf(stderr,
                     "ariadne explore: note: the three-process DDS mode needs ariadne-sensor, "
                     "ariadne-motor and ariadne-mapper, which are not built yet; running the "
                     "mission in this process (as --inprocess)\n");
    }
    dds::InstallShutdownHandlers();
    std::vector<std::string> output_errors;
    const mission::MissionRecord record = mission::RunSimulatedMission(
        *loaded.world, config, o.out, [] { return dds::ShutdownRequested(); },
        [](const mission::MissionProgress& p) {
            std::printf("progress scan=%zu free_area_m2=%.1f path_m=%.1f sim_s=%.1f doing=%s\n",
                        p.scan, p.free_area_m2, p.path_length_m, p.sim_time_s, p.doing.c_str());
            std::fflush(stdout);
        },
        &output_errors);
    for (const std::string& e : output_errors) std::fprintf(stderr, "ariadne explore: %s\n", e.c_str());
    // Coverage, false free, ATE and collisions from the written files (common/evaluation).
    if (output_errors.empty() && !FinalizeRun(*loaded.world, o.out)) {
        output_errors.push_back("report.json could not be updated with the evaluation");
    }
    std::printf("done scans=%zu terminated=%s collisions=%zu wall_s=%.1f sim_s=%.1f out=%s\n",
                record.scans.size(), record.terminated.c_str(), record.collisions,
                record.wall_time_s, record.sim_time_s, o.out.c_str());
    if (!output_errors.empty()) return 1;
    if (record.terminated == "interrupted") return 130;
    if (record.terminated.rfind("scan_failed", 0) == 0 ||
        record.terminated.rfind("laser simulator", 0) == 0) {
        return 1;
    }
    return 0;
}

}  // namespace

void RegisterExplore(CLI::App& app, CliContext& /*context*/) {
    auto options = std::make_shared<ExploreOptions>();
    CLI::App* explore = app.add_subcommand(
        "explore", "explore and digitalise an environment by itself (stop, scan, plan, go)");
    explore->add_option("--world", options->world, "world name or YAML file")->capture_default_str();
    explore->add_option("--out", options->out, "output folder")->capture_default_str();
    explore->add_option("--max-scans", options->max_scans, "scan limit")
        ->check(CLI::Range(1, 10000))
        ->capture_default_str();
    explore->add_option("--seed", options->seed, "seed of noise, odometry error and planners")
        ->capture_default_str();
    explore->add_option("--planner", options->planner, "nbv, random or frontier")
        ->capture_default_str();
    explore->add_option("--resolution", options->resolution, "points x slices, e.g. 181x256")
        ->capture_default_str();
    explore->add_option("--slices", options->slices, "slice heights, m, e.g. 0.5,1.2")
        ->capture_default_str();
    explore->add_option("--time-scale", options->time_scale,
                        "sim seconds per wall second (0: as fast as possible)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    explore->add_flag("--inprocess", options->inprocess, "run the mission in this process");
    explore->callback([options] { throw CommandExit{Run(*options)}; });
}

}  // namespace ariadne::cli
