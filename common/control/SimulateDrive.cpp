#include "control/SimulateDrive.hpp"

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "control/DriveLoop.hpp"
#include "control/SimDrive.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

nlohmann::json PoseJson(const geometry::Pose2& p) {
    return {{"x_m", p.x_m}, {"y_m", p.y_m}, {"yaw_deg", geometry::RadToDeg(p.yaw_rad)}};
}

void Finish(const SimDrive& drive, DriveResult* r) {
    const RobotSimulator& sim = drive.Simulator();
    r->T_world_robot_final = sim.TruePose();
    r->T_odom_robot_final = drive.Odometry().T_odom_robot;
    r->position_error_m =
        std::hypot(sim.TruePose().x_m - r->to.x_m, sim.TruePose().y_m - r->to.y_m);
    r->yaw_error_rad = geometry::AngleDiff(sim.TruePose().yaw_rad, r->to.yaw_rad);
    r->odometry_position_error_m = std::hypot(r->T_odom_robot_final.x_m - sim.TruePose().x_m,
                                              r->T_odom_robot_final.y_m - sim.TruePose().y_m);
    r->odometry_yaw_error_rad =
        geometry::AngleDiff(r->T_odom_robot_final.yaw_rad, sim.TruePose().yaw_rad);
    r->path_length_m = sim.TruePathLength();
    r->rotation_rad = sim.TrueRotation();
    r->collisions = sim.Collisions();
}

}  // namespace

std::optional<DriveBackendKind> ParseDriveBackendKind(std::string_view name) {
    if (name == "sim") return DriveBackendKind::kSim;
    if (name == "ideal") return DriveBackendKind::kIdeal;
    return std::nullopt;
}

const char* ToString(DriveBackendKind kind) {
    return kind == DriveBackendKind::kSim ? "sim" : "ideal";
}

std::vector<std::string> Validate(const DriveSimConfig& config) {
    std::vector<std::string> errors = Validate(config.executor);
    for (auto& e : Validate(config.robot)) errors.push_back(std::move(e));
    if (!(config.max_sim_time_s > 0.0)) errors.push_back("drive.max_sim_time_s must be > 0");
    return errors;
}

DriveResult SimulateDrive(const DriveSimConfig& config, const geometry::Pose2& from,
                          const geometry::Pose2& to, const CollisionQuery& query) {
    DriveResult r;
    r.backend = config.backend;
    r.from = from;
    r.to = to;
    r.errors = Validate(config);
    if (r.errors.empty() &&
        !(std::isfinite(from.x_m) && std::isfinite(from.y_m) && std::isfinite(from.yaw_rad))) {
        r.errors.push_back("start pose is not finite");
    }
    if (!r.errors.empty()) return r;
    std::unique_ptr<SimDrive> owned = config.backend == DriveBackendKind::kIdeal
                                          ? std::make_unique<IdealDrive>(config.robot, from, query)
                                          : std::make_unique<SimDrive>(config.robot, from, query);
    const SimDrive& drive = *owned;
    DriveLoop loop(config.executor, std::move(owned));
    const DriveGoal goal{1, to};
    if (drive.Fault().kind == DriveFaultKind::kCollision) {  // placed into an object
        r.final_status = {goal.id, GoalState::kAborted, GoalReason::kCollision,
                          "start pose in collision with " + drive.Fault().detail, 0.0};
        Finish(drive, &r);
        return r;
    }
    if (config.keep_path) r.true_path.push_back(drive.Simulator().TruePose());
    r.final_status = loop.Accept(goal).back();
    while (loop.Executor().Busy() && loop.Now() < config.max_sim_time_s) {
        const TickResult tick = loop.Tick();
        if (!tick.updates.empty()) r.final_status = tick.updates.back();
        if (config.keep_path) r.true_path.push_back(drive.Simulator().TruePose());
    }
    if (loop.Executor().Busy()) {
        r.final_status = loop.Stop(GoalReason::kTimeout, "simulation time limit reached").back();
    }
    r.reached = r.final_status.state == GoalState::kSucceeded;
    r.duration_s = r.final_status.stamp_s;
    Finish(drive, &r);
    return r;
}

nlohmann::json ToJson(const DriveResult& r) {
    nlohmann::json collisions = nlohmann::json::array();
    for (const CollisionEvent& c : r.collisions) {
        collisions.push_back({{"object", c.object_name},
                              {"time_s", c.stamp_s},
                              {"pose", PoseJson(c.T_world_robot)}});
    }
    nlohmann::json j = {
        {"backend", ToString(r.backend)},
        {"reached", r.reached},
        {"status", ToString(r.final_status.state)},
        {"reason", ToString(r.final_status.reason)},
        {"message", r.final_status.message},
        {"from", PoseJson(r.from)},
        {"to", PoseJson(r.to)},
        {"final_pose", PoseJson(r.T_world_robot_final)},
        {"final_odometry_pose", PoseJson(r.T_odom_robot_final)},
        {"final_error",
         {{"position_m", r.position_error_m}, {"yaw_deg", geometry::RadToDeg(r.yaw_error_rad)}}},
        {"odometry_error",
         {{"position_m", r.odometry_position_error_m},
          {"yaw_deg", geometry::RadToDeg(r.odometry_yaw_error_rad)}}},
        {"path_length_m", r.path_length_m},
        {"rotation_deg", geometry::RadToDeg(r.rotation_rad)},
        {"duration_s", r.duration_s},
        {"num_collisions", r.collisions.size()},
        {"collisions", collisions},
    };
    if (!r.errors.empty()) j["errors"] = r.errors;
    return j;
}

}  // namespace ariadne::control
