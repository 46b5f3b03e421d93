// ariadne-motor: the drive of ARIADNE behind DDS. Accepts goals, runs Indiveri's controller at the
// control rate on simulated time, publishes odometry, goal status and (simulated drives) the
// ground truth, applies the mapper's pose corrections, stops at once on a Stop and within 200 ms
// when the active goal's writer dies. README.md lists the flags.
//   ariadne-motor --backend sim --world small_room --time-scale 4 --domain 7
// Exit status: 0 after SIGINT/SIGTERM, 2 on bad flags or world/start problems, 1 on DDS errors.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

#include "MotorNode.hpp"
#include "SimSetup.hpp"
#include "control/SimPacer.hpp"
#include "dds/DdsOptions.hpp"
#include "dds/Shutdown.hpp"

namespace {

namespace control = ariadne::control;
namespace motor = ariadne::components::motor;

struct Flags {
    std::string backend = "sim";
    std::string world;
    std::string start;
    double time_scale = 1.0;
    double rate_hz = 50.0;
    std::uint64_t seed = 1;
};

void AddFlags(CLI::App& app, Flags& f) {
    app.add_option("--backend", f.backend,
                   "drive: sim (odometry with wheel and slip errors) or ideal (perfect odometry)")
        ->check(CLI::IsMember({"sim", "ideal"}))
        ->capture_default_str();
    app.add_option("--world", f.world,
                   "world name (deploy/worlds, $ARIADNE_WORLDS_DIR) or file: the simulated "
                   "drive's true collisions (default: an empty world)");
    app.add_option("--start", f.start,
                   "start pose X,Y,YAW_DEG in the world frame; the odometry frame starts there "
                   "(default: the world's robot start, else 0,0,0)")
        ->check(motor::PoseValidator());
    app.add_option("--time-scale", f.time_scale,
                   "simulated seconds per wall second; 0 = as fast as possible")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--rate-hz", f.rate_hz, "control rate in Hz of simulated time (>= 50)")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                char* end = nullptr;
                const double hz = std::strtod(text.c_str(), &end);
                if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
                if (hz >= 50.0 && hz <= 10000.0) return {};
                return text + " Hz is outside 50..10000 Hz (the controller needs >= 50 Hz)";
            },
            "HZ>=50"))
        ->capture_default_str();
    app.add_option("--seed", f.seed, "seed of the simulated wheel slip")->capture_default_str();
}

// Loads the world (if any) and checks the start pose; prints the problem and returns false.
bool PrepareWorld(const Flags& f, std::optional<motor::SimWorld>* sim,
                  ariadne::geometry::Pose2* start) {
    if (!f.world.empty()) {
        motor::SimWorldLoad loaded = motor::LoadSimWorld(f.world);
        if (!loaded.sim) {
            std::fprintf(stderr, "ariadne-motor: --world %s: %s\n", f.world.c_str(),
                         loaded.error.c_str());
            return false;
        }
        *sim = std::move(loaded.sim);
        *start = (*sim)->world->robot_start;
    }
    if (!f.start.empty()) *start = *motor::ParsePose(f.start);
    if (*sim) {
        const std::string problem = motor::CheckStartPose(*(*sim)->world, *start);
        if (!problem.empty()) {
            std::fprintf(stderr, "ariadne-motor: start pose %s: %s\n",
                         motor::PoseText(*start).c_str(), problem.c_str());
            return false;
        }
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    namespace dds = ariadne::dds;  // not `using namespace ariadne`: Fast DDS declares ::dds
    CLI::App app{"ariadne-motor: drives ARIADNE to goals (Indiveri's controller) over DDS",
                 "ariadne-motor"};
    dds::ParticipantConfig dds_config;
    dds_config.name = "ariadne-motor";
    dds::AddDdsOptions(app, dds_config);
    Flags flags;
    AddFlags(app, flags);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }

    motor::MotorConfig config;
    config.time_scale = flags.time_scale;
    config.executor.controller.control_rate_hz = flags.rate_hz;
    control::RobotSimConfig robot;
    robot.seed = flags.seed;
    std::vector<std::string> errors = control::Validate(config.executor);
    for (auto& e : control::Validate(robot)) errors.push_back(std::move(e));
    for (auto& e : control::ValidateTimeScale(config.time_scale)) errors.push_back(std::move(e));
    if (!errors.empty()) {
        for (const auto& e : errors) std::fprintf(stderr, "ariadne-motor: %s\n", e.c_str());
        return 2;
    }
    std::optional<motor::SimWorld> sim;
    ariadne::geometry::Pose2 start;
    if (!PrepareWorld(flags, &sim, &start)) return 2;

    try {
        dds::InstallShutdownHandlers();
        dds::Participant participant(dds_config);
        const auto kind = *control::ParseDriveBackendKind(flags.backend);
        std::unique_ptr<control::SimDrive> drive =
            motor::MakeSimDrive(kind, robot, start, sim ? sim->query : control::CollisionQuery{});
        const control::SimDrive* truth = drive.get();
        motor::MotorNode node(participant, config, std::move(drive), truth);
        spdlog::info(
            "ariadne-motor ready: backend {}, world {}, start {}, {} Hz, time scale {}, "
            "domain {}",
            flags.backend, sim ? sim->world->name : std::string("none (no collisions)"),
            motor::PoseText(start), flags.rate_hz, flags.time_scale, dds_config.domain_id);
        node.Run();
        spdlog::info("ariadne-motor: shut down");
    } catch (const std::exception& e) {
        spdlog::error("ariadne-motor: {}", e.what());
        return 1;
    }
    return 0;
}
