// ariadne-mapper: the offboard PC. Runs the mission's cycle over DDS with mission::Explorer as
// its core: request a scan, register it, merge the map, plan the next view, send the goals, wait
// for the motor, repeat; writes the run's output folder (README.md lists flags and outputs).
//   ariadne-mapper --out run1 --max-scans 20 --domain 7
// stdout carries one `progress ...` line per step and a final `done ...` line (the protocol of
// `ariadne explore`); the log goes to stderr.
// Exit status: 0 finished, 130 interrupted (SIGINT/SIGTERM), 1 a component lost / scan refused /
// timeout / output error, 2 bad flags or an unusable --out.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "MapperMission.hpp"
#include "dds/DdsOptions.hpp"
#include "dds/Shutdown.hpp"
#include "mission/OutputWriters.hpp"

namespace {

namespace mapper = ariadne::components::mapper;
namespace mission = ariadne::mission;

struct Flags {
    std::string out = "ariadne-out";
    int max_scans = 60;
    std::uint64_t seed = 1;
    std::string planner = "nbv";
    std::string resolution = "181x256";
    std::string slices = "0.5";
    std::string world_name = "unknown";
    bool no_plan = false;
    mapper::MapperTimeouts timeouts;
};

void AddFlags(CLI::App& app, Flags& f) {
    app.add_option("--out", f.out, "output folder (report.json, cloud.ply, scans/, map, ...)")
        ->capture_default_str();
    app.add_option("--max-scans", f.max_scans, "scan limit")->check(CLI::Range(1, 10000))->capture_default_str();
    app.add_option("--seed", f.seed, "seed of the planners' candidate draws")->capture_default_str();
    app.add_option("--planner", f.planner, "nbv, random or frontier")
        ->check(CLI::IsMember({"nbv", "random", "frontier"}))
        ->capture_default_str();
    app.add_option("--resolution", f.resolution, "points x slices: 181|361|721 x 128|256")
        ->capture_default_str();
    app.add_option("--slices", f.slices, "map slice heights, m, e.g. 0.5,1.2")->capture_default_str();
    app.add_option("--world-name", f.world_name,
                   "label of the run in report.json (the mapper never reads a world)")
        ->capture_default_str();
    app.add_option("--startup-timeout-s", f.timeouts.startup_s,
                   "wall s to wait for ariadne-sensor and ariadne-motor")->capture_default_str();
    app.add_option("--scan-timeout-s", f.timeouts.scan_s, "wall s to wait for one scan")
        ->capture_default_str();
    app.add_option("--drive-timeout-s", f.timeouts.drive_s, "wall s to wait for one goal to end")
        ->capture_default_str();
    app.add_option("--reconnect-timeout-s", f.timeouts.reconnect_s,
                   "wall s to wait, robot stopped, for a lost sensor/motor (link cut, restart) "
                   "to come back before the run ends with sensor_lost/motor_lost")
        ->capture_default_str();
    app.add_flag("--no-plan", f.no_plan,
                 "map-only: no motor, no drive; request scans until the sensor's end of "
                 "recording (replay) or --max-scans, register and map them");
}

bool ParseResolution(const std::string& text, int* points, int* slices) {
    const auto x = text.find('x');
    if (x == std::string::npos) return false;
    try {
        std::size_t used_p = 0, used_s = 0;
        *points = std::stoi(text.substr(0, x), &used_p);
        *slices = std::stoi(text.substr(x + 1), &used_s);
        if (used_p != x || used_s != text.size() - x - 1) return false;
    } catch (const std::exception&) {
        return false;
    }
    return (*points == 181 || *points == 361 || *points == 721) && (*slices == 128 || *slices == 256);
}

// The mission configuration from the flags, or the first problem (naming the flag).
std::string MakeConfig(const Flags& f, mapper::MapperMissionConfig* config) {
    config->mission.planner = *mission::ParsePlannerKind(f.planner);
    config->mission.max_scans = f.max_scans;
    config->mission.seed = f.seed;
    config->world_label = f.world_name;
    config->mission.plan_views = !f.no_plan;
    if (!ParseResolution(f.resolution, &config->points_per_slice, &config->slices)) {
        return "--resolution: '" + f.resolution +
               "' is not <points>x<slices> with points 181/361/721 and slices 128/256";
    }
    const mission::SliceListParse heights = mission::ParseSliceList(f.slices);
    if (!heights.error.empty()) return "--slices: " + heights.error;
    config->mission.mapping.slice.slices = heights.slices;
    if (const auto e = mission::Validate(config->mission); !e.empty()) return "configuration: " + e.front();
    if (const auto e = mapper::Validate(f.timeouts); !e.empty()) return "timeouts: " + e.front();
    return {};
}

}  // namespace

int main(int argc, char** argv) {
    namespace dds = ariadne::dds;  // not `using namespace ariadne`: Fast DDS declares ::dds
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach a pipe at once
    spdlog::set_default_logger(spdlog::stderr_color_mt("ariadne-mapper"));
    CLI::App app{"ariadne-mapper: maps, registers and plans the next best view over DDS",
                 "ariadne-mapper"};
    dds::ParticipantConfig dds_config;
    dds_config.name = "ariadne-mapper";
    dds::AddDdsOptions(app, dds_config);
    Flags flags;
    AddFlags(app, flags);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    mapper::MapperMissionConfig config;
    if (const std::string e = MakeConfig(flags, &config); !e.empty()) {
        std::fprintf(stderr, "ariadne-mapper: %s\n", e.c_str());
        return 2;
    }
    if (const std::string e = mission::PrepareOutputDir(flags.out); !e.empty()) {
        std::fprintf(stderr, "ariadne-mapper: --out: %s\n", e.c_str());
        return 2;
    }
    try {
        dds::InstallShutdownHandlers();
        dds::Participant participant(dds_config);
        mapper::MapperNode node(participant, flags.timeouts);
        spdlog::info("ariadne-mapper: domain {}, planner {}, {}, out {}{}", dds_config.domain_id,
                     flags.planner, flags.resolution, flags.out,
                     flags.no_plan ? ", map-only (--no-plan)" : "");
        std::vector<std::string> output_errors;
        const mission::MissionRecord record = mapper::RunMapperMission(
            node, config, flags.out,
            [](const mission::MissionProgress& p) {
                std::printf("progress scan=%zu free_area_m2=%.1f path_m=%.1f sim_s=%.1f doing=%s\n",
                            p.scan, p.free_area_m2, p.path_length_m, p.sim_time_s, p.doing.c_str());
            },
            &output_errors);
        for (const std::string& e : output_errors) std::fprintf(stderr, "ariadne-mapper: %s\n", e.c_str());
        if (mapper::IsFailure(record.terminated)) {
            std::fprintf(stderr, "ariadne-mapper: %s\n", record.terminated.c_str());
        }
        std::printf("done scans=%zu terminated=\"%s\" collisions=%zu wall_s=%.1f sim_s=%.1f out=%s\n",
                    record.scans.size(), record.terminated.c_str(), record.collisions,
                    record.wall_time_s, record.sim_time_s, flags.out.c_str());
        return mapper::ExitCode(record, output_errors);
    } catch (const std::exception& e) {
        spdlog::error("ariadne-mapper: {}", e.what());
        return 1;
    }
}
