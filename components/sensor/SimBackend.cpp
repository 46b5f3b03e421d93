#include "SimBackend.hpp"

#include <cstdio>

#include "geometry/Angles.hpp"

namespace ariadne::components::sensor {
namespace {

std::string Join(const std::vector<std::string>& errors) {
    std::string out;
    for (const auto& e : errors) out += (out.empty() ? "" : "; ") + e;
    return out;
}

std::string PoseText(const geometry::Pose2& p) {
    char text[96];
    std::snprintf(text, sizeof(text), "(%.3f, %.3f, %.2f deg)", p.x_m, p.y_m,
                  geometry::RadToDeg(p.yaw_rad));
    return text;
}

}  // namespace

SimBackend::CreateResult SimBackend::Create(world::World world,
                                            const laser_sim::LaserSimConfig& config) {
    CreateResult result;
    auto first = laser_sim::LaserSimulator::Create(world, config);
    if (!first.simulator) {
        result.errors = std::move(first.errors);
        return result;
    }
    result.backend.reset(new SimBackend(std::move(world), config, std::move(first.simulator)));
    return result;
}

SimBackend::SimBackend(world::World world, const laser_sim::LaserSimConfig& config,
                       std::unique_ptr<laser_sim::LaserSimulator> first)
    : world_(std::move(world)), config_(config) {
    const auto key = std::make_pair(config.geometry.points_per_slice, config.geometry.slices);
    simulators_.emplace(key, std::move(first));
}

std::string SimBackend::Describe() const {
    return "sim: world '" + world_.name + "' (" + world_.source_file.string() + "), seed " +
           std::to_string(config_.seed) + ", " + std::to_string(world_.mesh.TriangleCount()) +
           " triangles";
}

const laser_sim::LaserSimulator* SimBackend::SimulatorFor(int points_per_slice, int slices,
                                                          std::string& error) {
    const auto key = std::make_pair(points_per_slice, slices);
    if (auto it = simulators_.find(key); it != simulators_.end()) return it->second.get();
    laser_sim::LaserSimConfig config = config_;
    config.geometry.points_per_slice = points_per_slice;
    config.geometry.slices = slices;
    auto created = laser_sim::LaserSimulator::Create(simulators_.begin()->second->shared_caster(),
                                                     world_, config);
    if (!created.simulator) {
        error = Join(created.errors);
        return nullptr;
    }
    return simulators_.emplace(key, std::move(created.simulator)).first->second.get();
}

Admission SimBackend::Admit(const AcquireRequest& request) {
    if (!request.T_world_robot || !request.T_odom_robot) {
        return {AcquireStatus::kRejected,
                "the sim backend needs the true pose and the odometry pose"};
    }
    std::string error;
    if (SimulatorFor(request.points_per_slice, request.slices, error) == nullptr) {
        return {AcquireStatus::kRejected, "resolution " + std::to_string(request.points_per_slice) +
                                              "x" + std::to_string(request.slices) + ": " + error};
    }
    return {};
}

AcquireResult SimBackend::Acquire(const AcquireRequest& request) {
    if (const Admission admission = Admit(request); !admission.ok()) {
        return AcquireResult::Error(admission.status, admission.reason);
    }
    std::string error;
    const laser_sim::LaserSimulator* simulator =
        SimulatorFor(request.points_per_slice, request.slices, error);
    laser_sim::SimulatedScan simulated = simulator->Simulate(
        request.T_world_robot->pose, request.T_odom_robot->pose, request.sequence, 0.0);
    const double duration_s = laser_sim::AcquisitionTimeS(simulator->config());
    return AcquireResult::Ok(std::move(simulated.scan), duration_s,
                             "true pose " + PoseText(request.T_world_robot->pose) + ", odometry " +
                                 PoseText(request.T_odom_robot->pose));
}

}  // namespace ariadne::components::sensor
