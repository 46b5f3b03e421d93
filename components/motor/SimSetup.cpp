#include "SimSetup.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/Angles.hpp"
#include "world/CollisionChecker.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::components::motor {

std::optional<geometry::Pose2> ParsePose(const std::string& text) {
    std::istringstream in(text);
    double v[3];
    char comma1 = 0, comma2 = 0;
    if (!(in >> v[0] >> comma1 >> v[1] >> comma2 >> v[2]) || comma1 != ',' || comma2 != ',') {
        return std::nullopt;
    }
    in >> std::ws;
    if (!in.eof()) return std::nullopt;
    for (double x : v) {
        if (!std::isfinite(x)) return std::nullopt;
    }
    return geometry::Pose2{v[0], v[1], geometry::WrapToPi(geometry::DegToRad(v[2]))};
}

CLI::Validator PoseValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (ParsePose(text)) return {};
            return "'" + text +
                   "' is not a pose X,Y,YAW_DEG (metres, metres, degrees), e.g. 1.5,2,90";
        },
        "X,Y,YAW_DEG");
}

SimWorldLoad LoadSimWorld(const std::string& name_or_path) {
    SimWorldLoad out;
    const world::WorldLocation location = world::FindWorld(name_or_path);
    if (!location.ok()) {
        out.error = location.error;
        return out;
    }
    world::WorldLoadResult loaded = world::LoadWorldFile(location.file);
    if (!loaded.ok()) {
        out.error = loaded.ErrorText();
        return out;
    }
    auto shared = std::make_shared<const world::World>(std::move(*loaded.world));
    auto checker = std::make_shared<const world::CollisionChecker>(*shared);
    // The checker refers to the world: the query keeps both alive.
    control::CollisionQuery query =
        [shared, checker](const geometry::OrientedBox& body) -> std::optional<std::string> {
        const world::CollisionResult hit = checker->Check(body);
        if (!hit.collides) return std::nullopt;
        return hit.object_name;
    };
    out.sim = SimWorld{shared, std::move(query)};
    return out;
}

std::string CheckStartPose(const world::World& world, const geometry::Pose2& T_world_robot) {
    std::string text;
    for (const auto& problem : world::CheckRobotStart(world, T_world_robot)) {
        text += (text.empty() ? "" : "; ") + problem;
    }
    return text;
}

std::unique_ptr<control::SimDrive> MakeSimDrive(control::DriveBackendKind kind,
                                                const control::RobotSimConfig& config,
                                                const geometry::Pose2& T_world_start,
                                                control::CollisionQuery query) {
    if (kind == control::DriveBackendKind::kIdeal) {
        return std::make_unique<control::IdealDrive>(config, T_world_start, std::move(query));
    }
    return std::make_unique<control::SimDrive>(config, T_world_start, std::move(query));
}

std::string PoseText(const geometry::Pose2& pose) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f, %.1f deg)", pose.x_m, pose.y_m,
                  geometry::RadToDeg(pose.yaw_rad));
    return buffer;
}

}  // namespace ariadne::components::motor
