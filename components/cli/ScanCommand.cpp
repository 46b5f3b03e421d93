#include "ScanCommand.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "SimSetup.hpp"
#include "geometry/Angles.hpp"
#include "io/PlyWriter.hpp"
#include "io/ScanImages.hpp"
#include "io/UosWriter.hpp"
#include "laser_sim/LaserSimConfigLoader.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::cli {
namespace {

struct ScanOptions {
    std::string world;
    std::optional<std::string> pose;  // "X,Y,YAW_DEG"
    std::string resolution = "181x256";
    std::optional<std::uint64_t> seed;
    std::string config_file;
    std::string out_ply;
    std::string uos_dir;
    int uos_index = 0;
    std::string range_png;
    std::string reflectance_png;
};

[[noreturn]] void Fail(const std::string& message) {
    std::fprintf(stderr, "ariadne scan: error: %s\n", message.c_str());
    throw CommandExit{2};
}

geometry::Pose2 ParsePose(const std::string& text) {
    const std::optional<geometry::Pose2> pose = components::motor::ParsePose(text);
    if (!pose) {
        Fail("--pose: '" + text +
             "' is not X,Y,YAW_DEG (metres, metres, degrees), e.g. 1.2,1.5,90");
    }
    return *pose;
}

std::pair<int, int> ParseResolution(const std::string& text) {
    const std::size_t x = text.find('x');
    int points = 0, slices = 0;
    const char* s = text.data();
    const bool parsed = x != std::string::npos && std::from_chars(s, s + x, points).ptr == s + x &&
                        std::from_chars(s + x + 1, s + text.size(), slices).ptr == s + text.size();
    if (!parsed || (points != 181 && points != 361 && points != 721) ||
        (slices != 128 && slices != 256)) {
        Fail("--resolution: '" + text +
             "' is not POINTSxSLICES with 181, 361 or 721 points per "
             "slice and 128 or 256 slices (the scanner's modes), e.g. 181x256");
    }
    return {points, slices};
}

world::World LoadWorld(const std::string& name) {
    const world::WorldLocation location = world::FindWorld(name);
    if (!location.ok()) Fail("--world: " + location.error);
    world::WorldLoadResult loaded = world::LoadWorldFile(location.file);
    if (!loaded.ok()) Fail("--world: " + loaded.ErrorText());
    return std::move(*loaded.world);
}

laser_sim::LaserSimConfig LoadScanner(const ScanOptions& o) {
    laser_sim::LaserSimConfig config;
    if (!o.config_file.empty()) {
        const auto loaded = laser_sim::LoadLaserSimConfigFile(o.config_file);
        if (!loaded.ok()) Fail("--config: " + loaded.ErrorText());
        config = loaded.config;
    }
    const auto [points, slices] = ParseResolution(o.resolution);
    config.geometry.points_per_slice = points;
    config.geometry.slices = slices;
    if (o.seed) config.seed = *o.seed;
    return config;
}

std::string PoseText(const geometry::Pose2& p) {
    char text[96];
    std::snprintf(text, sizeof(text), "%.3f, %.3f, %.2f deg", p.x_m, p.y_m,
                  geometry::RadToDeg(p.yaw_rad));
    return text;
}

void Check(const io::WriteResult& result) {
    if (!result.ok()) Fail(result.error);
}

// Writes every output asked for; returns what was written, for the summary line.
std::string WriteOutputs(const ScanOptions& o, const world::World& world,
                         const laser_sim::SimulatedScan& simulated) {
    const geometry::Scan3D& scan = simulated.scan;
    const Eigen::Isometry3d T_world_robot = geometry::ToIsometry3(simulated.T_world_robot);
    std::string written;
    if (!o.out_ply.empty()) {
        const geometry::PointCloud cloud_world =
            geometry::TransformCloud(T_world_robot, geometry::ToRobotCloud(scan));
        io::PlyWriteOptions ply;
        ply.comments = {"ariadne scan of world " + world.name,
                        "frame world (x east, y north, z up), metres",
                        "T_world_robot " + PoseText(simulated.T_world_robot),
                        "grid " + std::to_string(scan.geometry.points_per_slice) + "x" +
                            std::to_string(scan.geometry.slices) + ", valid cells only"};
        Check(io::WritePly(o.out_ply, cloud_world, ply));
        written += " " + o.out_ply + " (" + std::to_string(cloud_world.size()) + " points)";
    }
    if (!o.uos_dir.empty()) {
        Check(io::WriteUosScan(o.uos_dir, o.uos_index, scan, T_world_robot));
        written += " " + io::UosScanPath(o.uos_dir, o.uos_index).string() + " + .pose";
    }
    if (!o.range_png.empty()) {
        Check(io::WritePng(o.range_png, io::MakeRangeImage(scan)));
        written += " " + o.range_png;
    }
    if (!o.reflectance_png.empty()) {
        Check(io::WritePng(o.reflectance_png, io::MakeReflectanceImage(scan)));
        written += " " + o.reflectance_png;
    }
    return written;
}

void RunScan(const ScanOptions& o) {
    if (o.out_ply.empty() && o.uos_dir.empty() && o.range_png.empty() &&
        o.reflectance_png.empty()) {
        Fail(
            "nothing to write: give --out FILE.ply, --uos DIR, --range-image and/or "
            "--reflectance-image");
    }
    const world::World world = LoadWorld(o.world);
    const geometry::Pose2 pose = o.pose ? ParsePose(*o.pose) : world.robot_start;
    if (const auto problems = world::CheckRobotStart(world, pose); !problems.empty()) {
        Fail("--pose " + PoseText(pose) + " is not a place for the robot in '" + world.name +
             "': " + problems.front());
    }
    const laser_sim::LaserSimConfig config = LoadScanner(o);
    auto created = laser_sim::LaserSimulator::Create(world, config);
    if (!created.simulator) Fail("scanner: " + created.errors.front());
    const auto t0 = std::chrono::steady_clock::now();
    // Without DDS the true pose is also the odometry pose (odom = world at the start).
    const laser_sim::SimulatedScan simulated = created.simulator->Simulate(pose, pose, 0, 0.0);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::string written = WriteOutputs(o, world, simulated);
    const auto& scan = simulated.scan;
    std::size_t valid = 0;
    for (std::uint8_t v : scan.valid) valid += v;
    std::printf(
        "scanned '%s' from (%s) at %dx%d: %zu of %zu cells valid, %.0f ms (%.1f s of scanner "
        "time); wrote%s\n",
        world.name.c_str(), PoseText(pose).c_str(), scan.geometry.points_per_slice,
        scan.geometry.slices, valid, scan.CellCount(), ms, scan.stamp_end_s - scan.stamp_start_s,
        written.c_str());
}

}  // namespace

void RegisterScan(CLI::App& app, CliContext& /*context: no DDS here*/) {
    auto options = std::make_shared<ScanOptions>();
    CLI::App* scan = app.add_subcommand(
        "scan", "take one simulated 3D scan of a world (no DDS) and write it to files");
    scan->add_option("--world", options->world, "world name (deploy/worlds) or YAML file")
        ->required();
    scan->add_option("--pose", options->pose,
                     "X,Y,YAW_DEG of the robot in the world frame (m, m, deg); default: the "
                     "world's robot start");
    scan->add_option("--resolution", options->resolution, "POINTSxSLICES: 181|361|721 x 128|256")
        ->capture_default_str();
    scan->add_option("--seed", options->seed, "noise seed (overrides the config's)");
    scan->add_option("--config", options->config_file,
                     "scanner YAML (deploy/config/scanner.yaml; default: its built-in values)");
    scan->add_option("--out", options->out_ply,
                     "PLY file: binary, x y z reflectance of the valid cells, world frame, m");
    scan->add_option("--uos", options->uos_dir,
                     "folder for 3DTK's uos format: scanNNN.3d (robot frame, cm, 3DTK axes) + "
                     "scanNNN.pose");
    scan->add_option("--uos-index", options->uos_index, "NNN of the uos files")
        ->check(CLI::Range(0, 999999))
        ->capture_default_str();
    scan->add_option("--range-image", options->range_png, "PNG range image, one row per slice");
    scan->add_option("--reflectance-image", options->reflectance_png,
                     "PNG reflectance image, one row per slice");
    scan->callback([options] { RunScan(*options); });
}

}  // namespace ariadne::cli
