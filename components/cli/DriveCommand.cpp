#include "DriveCommand.hpp"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "SimSetup.hpp"
#include "control/SimulateDrive.hpp"

namespace ariadne::cli {
namespace {

namespace motor = components::motor;

struct DriveArgs {
    std::string world;
    std::string from;
    std::string to;
    std::string backend = "sim";
    std::uint64_t seed = 1;
    bool path = false;
};

[[noreturn]] void Fail(const std::string& message) {
    std::fprintf(stderr, "ariadne drive: %s\n", message.c_str());
    throw CommandExit{2};
}

void RunDrive(const DriveArgs& args) {
    motor::SimWorldLoad loaded = motor::LoadSimWorld(args.world);
    if (!loaded.sim) Fail("--world " + args.world + ": " + loaded.error);
    const geometry::Pose2 from = *motor::ParsePose(args.from);
    const geometry::Pose2 to = *motor::ParsePose(args.to);
    if (const std::string problem = motor::CheckStartPose(*loaded.sim->world, from);
        !problem.empty()) {
        Fail("--from " + args.from + ": " + problem);
    }
    control::DriveSimConfig config;
    config.backend = *control::ParseDriveBackendKind(args.backend);
    config.robot.seed = args.seed;
    config.keep_path = args.path;
    const control::DriveResult result = control::SimulateDrive(config, from, to, loaded.sim->query);
    if (!result.errors.empty()) Fail(result.errors.front());
    nlohmann::json out = control::ToJson(result);
    out["world"] = loaded.sim->world->name;
    if (args.path) {
        nlohmann::json path = nlohmann::json::array();
        for (const auto& p : result.true_path) path.push_back({p.x_m, p.y_m, p.yaw_rad});
        out["true_path_x_y_yaw_rad"] = std::move(path);
    }
    std::printf("%s\n", out.dump(2).c_str());
    std::fflush(stdout);
    if (!result.reached) throw CommandExit{1};
}

}  // namespace

void RegisterDrive(CLI::App& app, CliContext& /*context*/) {
    auto args = std::make_shared<DriveArgs>();
    CLI::App* drive = app.add_subcommand(
        "drive",
        "simulate one drive in a world (Indiveri's controller, the motor's own loop) "
        "and print the outcome as JSON");
    drive->add_option("--world", args->world, "world name (deploy/worlds) or world file")
        ->required();
    drive->add_option("--from", args->from, "start pose X,Y,YAW_DEG, world frame (m, m, deg)")
        ->required()
        ->check(motor::PoseValidator());
    drive->add_option("--to", args->to, "goal pose X,Y,YAW_DEG, world frame (m, m, deg)")
        ->required()
        ->check(motor::PoseValidator());
    drive
        ->add_option("--backend", args->backend,
                     "sim (odometry with wheel and slip errors) or ideal (perfect odometry)")
        ->check(CLI::IsMember({"sim", "ideal"}))
        ->capture_default_str();
    drive->add_option("--seed", args->seed, "seed of the simulated wheel slip")
        ->capture_default_str();
    drive->add_flag("--path", args->path, "add the true path (one pose per control period)");
    drive->footer(
        "Prints JSON: reached, status and reason, final pose and errors (true and odometry), "
        "path length, rotation, duration, collisions with object names.\n"
        "Exit status: 0 reached, 1 not reached (the JSON says why), other non-zero values on "
        "bad input (the message on stderr says what is wrong).");
    drive->callback([args] { RunDrive(*args); });
}

}  // namespace ariadne::cli
