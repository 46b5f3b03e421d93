// ariadne explore: runs the mission and relays its progress.
//
// Default: three processes on a private DDS domain (ariadne-sensor and ariadne-motor with the
// simulated backends in the world, ariadne-mapper with the mission's core), started from the
// folder of this executable; the mapper's progress lines are relayed to the terminal, the
// components' logs go to <out>/logs/. --inprocess: the same mission in this process
// (mission::RunSimulatedMission). Both paths end in FinishRun, which adds what needs the world
// (cli::FinalizeRun: the evaluation's coverage, false free, ATE, collisions) to report.json and
// decides the exit status (docs/mission.md).
#include "ExploreCommand.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "ChildProcess.hpp"
#include "mapping/GeoJson.hpp"
#include "world/FreeSpace.hpp"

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

// What a run leaves for FinishRun besides its output folder.
struct RunOutcome {
    std::vector<std::string> errors;  ///< output problems, components that failed
};

void PrintProgress(const mission::MissionProgress& p) {
    std::printf("progress scan=%zu free_area_m2=%.1f path_m=%.1f sim_s=%.1f doing=%s\n", p.scan,
                p.free_area_m2, p.path_length_m, p.sim_time_s, p.doing.c_str());
    std::fflush(stdout);
}

RunOutcome RunInProcess(const world::World& world, const mission::SimulatedMissionConfig& config,
                        const ExploreOptions& o) {
    RunOutcome run;
    const mission::MissionRecord record = mission::RunSimulatedMission(
        world, config, o.out, [] { return dds::ShutdownRequested(); }, PrintProgress, &run.errors);
    if (!std::filesystem::exists(std::filesystem::path(o.out) / "report.json")) {
        run.errors.push_back(record.terminated);  // e.g. the laser simulator could not start
    }
    return run;
}

std::filesystem::path ExecutableDir() {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::current_path() : self.parent_path();
}

std::string Number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string LogTail(const std::filesystem::path& log) {
    std::ifstream in(log);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::string tail;
    for (std::size_t i = lines.size() > 5 ? lines.size() - 5 : 0; i < lines.size(); ++i) {
        tail += "\n    " + lines[i];
    }
    return tail;
}

// Sensor, motor and mapper on one private domain; waits for the mapper, relaying its progress.
// Ctrl-C goes to the mapper first (it stops the robot and writes everything), then the
// components are shut down; a component that dies is reported (the mapper notices it by itself
// within about 2 s; after 15 s it is told to stop).
RunOutcome RunThreeProcesses(const std::filesystem::path& world_file, const std::string& world_name,
                             const ExploreOptions& o, const dds::ParticipantConfig& dds_config,
                             bool explicit_domain) {
    RunOutcome run;
    std::optional<DomainReservation> reservation;
    if (!explicit_domain) reservation.emplace();
    const int domain = explicit_domain ? dds_config.domain_id : reservation->id();
    std::vector<std::string> dds_args = {"--domain", std::to_string(domain)};
    if (dds_config.profile != "default") dds_args.insert(dds_args.end(), {"--dds-profile", dds_config.profile});
    if (!dds_config.profiles_file.empty()) {
        dds_args.insert(dds_args.end(), {"--dds-profiles-file", dds_config.profiles_file});
    }
    const std::filesystem::path bin = ExecutableDir(), logs = std::filesystem::path(o.out) / "logs";
    std::filesystem::create_directories(logs);
    const std::string seed = std::to_string(o.seed), scale = Number(o.time_scale);
    auto with_dds = [&](std::vector<std::string> args) {
        args.insert(args.end(), dds_args.begin(), dds_args.end());
        return args;
    };
    std::printf("explore: three processes on DDS domain %d (logs in %s)\n", domain, logs.c_str());
    ChildProcess sensor("ariadne-sensor", bin / "ariadne-sensor",
                        with_dds({"--backend", "sim", "--world", world_file.string(), "--seed", seed,
                                  "--time-scale", scale}),
                        logs / "sensor.log");
    ChildProcess motor("ariadne-motor", bin / "ariadne-motor",
                       with_dds({"--backend", "sim", "--world", world_file.string(), "--seed", seed,
                                 "--time-scale", scale}),
                       logs / "motor.log");
    ChildProcess mapper("ariadne-mapper", bin / "ariadne-mapper",
                        with_dds({"--out", o.out, "--max-scans", std::to_string(o.max_scans),
                                  "--seed", seed, "--planner", o.planner, "--resolution",
                                  o.resolution, "--slices", o.slices, "--world-name", world_name}),
                        logs / "mapper.log", /*pipe_stdout=*/true);
    bool interrupted = false;
    std::optional<std::chrono::steady_clock::time_point> component_died;
    std::optional<int> mapper_status;
    while (!mapper_status) {
        for (const std::string& line : mapper.ReadLines()) {
            if (line.rfind("progress ", 0) == 0) std::printf("%s\n", line.c_str());
        }
        std::fflush(stdout);
        if (dds::ShutdownRequested() && !interrupted) {
            interrupted = true;
            mapper.Signal(SIGINT);
        }
        for (ChildProcess* c : {&sensor, &motor}) {
            if (c->Poll() && !component_died) {
                component_died = std::chrono::steady_clock::now();
                run.errors.push_back(c->name() + " exited with status " + std::to_string(*c->Poll()) +
                                     " during the run; its log " + c->log().string() + ":" +
                                     LogTail(c->log()));
            }
        }
        if (component_died && std::chrono::steady_clock::now() - *component_died > std::chrono::seconds(15)) {
            mapper.Signal(SIGTERM);
            component_died.reset();
        }
        mapper_status = mapper.Poll();
        if (!mapper_status) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    for (const std::string& line : mapper.ReadLines()) {
        if (line.rfind("progress ", 0) == 0) std::printf("%s\n", line.c_str());
    }
    sensor.Terminate(std::chrono::seconds(5));
    motor.Terminate(std::chrono::seconds(5));
    // 2: bad arguments; 128 + signal: killed (130 is its own exit after Ctrl-C).
    if (*mapper_status == 2 || (*mapper_status >= 128 && *mapper_status != 130)) {
        run.errors.push_back("ariadne-mapper exited with status " + std::to_string(*mapper_status) +
                             "; its log " + mapper.log().string() + ":" + LogTail(mapper.log()));
    }
    return run;
}

// The map's share of the true free space at the first slice, from map.geojson and the world.
std::optional<double> MapCoverage(const world::World& world, const mission::MissionConfig& config,
                                  const std::filesystem::path& out, std::string* error) {
    const mapping::GeoJsonReadResult map = mapping::ReadGeoJsonFile(out / "map.geojson");
    if (!map.ok) {
        *error = map.error;
        return std::nullopt;
    }
    world::FreeSpaceConfig band;
    if (!config.mapping.slice.slices.empty()) {
        const mapping::SliceSpec& spec = config.mapping.slice.slices.front();
        band.z_min_m = spec.height_m - spec.half_thickness_m;
        band.z_max_m = spec.height_m + spec.half_thickness_m;
    }
    const world::FreeSpaceResult truth = world::ComputeFreeSpace(world, band);
    if (!truth.error.empty()) {
        *error = "true free space: " + truth.error;
        return std::nullopt;
    }
    if (map.map.slices.empty()) return 0.0;
    return mission::FreeAreaCoverage(map.map.slices.front().polygons, truth.free);
}

bool IsFailure(const std::string& terminated) {
    for (const char* kind : {"scan_failed", "laser simulator", "startup_failed", "sensor_lost",
                             "motor_lost", "scan_timeout", "motor_timeout", "drive_timeout"}) {
        if (terminated.rfind(kind, 0) == 0) return true;
    }
    return false;
}

// Where both paths end: completes report.json with what needs the world, prints the summary
// line and returns the exit status (0 finished, 130 interrupted, 1 failure or output errors).
int FinishRun(const world::World& world, const mission::MissionConfig& config,
              const ExploreOptions& o, RunOutcome run) {
    const std::filesystem::path report_path = std::filesystem::path(o.out) / "report.json";
    // Coverage, false free, ATE and collisions from the written files (common/evaluation).
    if (std::filesystem::exists(report_path) && !::ariadne::cli::FinalizeRun(world, o.out)) {
        run.errors.push_back("report.json could not be updated with the evaluation");
    }
    nlohmann::json report;
    {
        std::ifstream in(report_path);
        report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    }
    if (report.is_discarded() || !report.contains("summary")) {
        run.errors.push_back("no readable " + report_path.string() + " was written");
    } else if (report["summary"].value("map_free_area_coverage", nlohmann::json()).is_null()) {
        std::string error;
        if (const auto coverage = MapCoverage(world, config, o.out, &error)) {
            report["summary"]["map_free_area_coverage"] = *coverage;
            std::ofstream out(report_path);
            if (!(out << report.dump(1) << "\n")) run.errors.push_back("cannot write " + report_path.string());
        } else {
            std::fprintf(stderr, "ariadne explore: map coverage not computed: %s\n", error.c_str());
        }
    }
    for (const std::string& e : run.errors) std::fprintf(stderr, "ariadne explore: %s\n", e.c_str());
    if (report.is_discarded() || !report.contains("summary")) return 1;
    const nlohmann::json& s = report["summary"];
    const std::string terminated = s.value("terminated", std::string("unknown"));
    const nlohmann::json coverage = s.value("map_free_area_coverage", nlohmann::json());
    std::printf("done scans=%d terminated=%s collisions=%d map_free_area_coverage=%s wall_s=%.1f "
                "sim_s=%.1f out=%s\n",
                s.value("scans", 0), terminated.c_str(), s.value("collisions", 0),
                coverage.is_number() ? Number(coverage.get<double>()).c_str() : "null",
                s.value("wall_time_s", 0.0), s.value("sim_time_s", 0.0), o.out.c_str());
    std::fflush(stdout);
    if (IsFailure(terminated)) std::fprintf(stderr, "ariadne explore: %s\n", terminated.c_str());
    if (!run.errors.empty() || IsFailure(terminated)) return 1;
    if (terminated == "interrupted") return 130;
    return 0;
}

int Run(const ExploreOptions& o, const dds::ParticipantConfig& dds_config, bool explicit_domain) {
    const mission::SimulatedMissionConfig config = MakeConfig(o);
    const world::WorldLocation where = world::FindWorld(o.world);
    if (!where.ok()) Fail(where.error);
    const world::WorldLoadResult loaded = world::LoadWorldFile(where.file);
    if (!loaded.ok()) Fail(loaded.ErrorText());
    const std::string prepared = mission::PrepareOutputDir(o.out);
    if (!prepared.empty()) Fail(prepared);
    dds::InstallShutdownHandlers();
    RunOutcome run;
    if (o.inprocess) {
        run = RunInProcess(*loaded.world, config, o);
    } else {
        try {
            run = RunThreeProcesses(std::filesystem::absolute(where.file), loaded.world->name, o,
                                    dds_config, explicit_domain);
        } catch (const std::exception& e) {
            Fail(e.what(), 1);
        }
    }
    return FinishRun(*loaded.world, config.mission, o, std::move(run));
}

}  // namespace

void RegisterExplore(CLI::App& app, CliContext& context) {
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
    explore->add_flag("--inprocess", options->inprocess,
                      "run the mission in this process instead of ariadne-sensor, ariadne-motor "
                      "and ariadne-mapper on a private DDS domain");
    explore->callback([options, &app, &context] {
        // A domain given by flag or environment is used as is; otherwise a free one is picked.
        const bool explicit_domain =
            app.get_option("--domain")->count() > 0 || std::getenv("ARIADNE_DOMAIN_ID") != nullptr;
        throw CommandExit{Run(*options, context.dds, explicit_domain)};
    });
}

}  // namespace ariadne::cli
