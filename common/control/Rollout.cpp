#include "control/Rollout.hpp"

#include <cmath>
#include <sstream>

#include "control/Unicycle.hpp"

namespace ariadne::control {
namespace {

const char* KindName(HitKind kind) {
    switch (kind) {
        case HitKind::kBox: return "box";
        case HitKind::kEdge: return "map edge";
        case HitKind::kOutside: return "outside the free space";
        case HitKind::kNone: break;
    }
    return "nothing";
}

std::string Describe(const RolloutHit& hit) {
    std::ostringstream s;
    s << KindName(hit.kind);
    if (hit.kind != HitKind::kOutside) s << ' ' << hit.index << " touched";
    s << " at (" << hit.T_map_robot.x_m << ", " << hit.T_map_robot.y_m << ") after "
      << hit.distance_m << " m";
    return s.str();
}

}  // namespace

std::vector<std::string> Validate(const RolloutConfig& config) {
    std::vector<std::string> errors = Validate(config.controller);
    for (auto& e : Validate(config.footprint)) errors.push_back(std::move(e));
    if (!(config.clearance_m >= 0.0)) errors.push_back("rollout.clearance_m must be >= 0");
    if (!(config.max_sweep_step_m > 0.0 && config.max_sweep_step_m <= 0.5 * config.footprint.width_m)) {
        errors.push_back("rollout.max_sweep_step_m must be in (0, footprint width / 2]");
    }
    if (!(config.max_duration_s > 0.0)) errors.push_back("rollout.max_duration_s must be > 0");
    return errors;
}

RolloutResult Rollout(const RolloutConfig& config, const CollisionScene& scene,
                      const geometry::Pose2& T_map_from, const geometry::Pose2& T_map_to) {
    RolloutResult result;
    TrackingController controller(config.controller);
    const double dt = controller.PeriodS();
    const double inflation_m = config.clearance_m + 0.5 * config.max_sweep_step_m;
    const double radius_m = CornerRadius(config.footprint);
    geometry::Pose2 pose = T_map_from;
    if (config.keep_path) result.path.push_back(pose);
    const auto touches = [&](const geometry::Pose2& p, double t) {
        const SceneHit hit = scene.Check(FootprintBox(config.footprint, p, inflation_m));
        if (hit.kind == HitKind::kNone) return false;
        result.hit = RolloutHit{hit.kind, hit.index, p, t, result.path_length_m};
        return true;
    };
    // The start: inside the free space, and touching nothing, then no later check may touch.
    if (!scene.InsideFreeSpace(FootprintBox(config.footprint, pose).center_xy)) {
        result.hit = RolloutHit{HitKind::kOutside, 0, pose, 0.0, 0.0};
    } else {
        touches(pose, 0.0);
    }
    const int max_steps = static_cast<int>(std::ceil(config.max_duration_s / dt));
    for (int k = 0; k < max_steps && !result.hit; ++k) {
        const ControlOutput out = controller.Step(T_map_to, pose);
        if (out.mode == ControlMode::kReached) {
            result.reached = true;
            break;
        }
        const double v = out.command.v_mps, w = out.command.omega_radps;
        // No body point moves faster than |v| + |w| R.
        const double travel_m = (std::abs(v) + std::abs(w) * radius_m) * dt;
        const int subs = std::max(1, static_cast<int>(std::ceil(travel_m / config.max_sweep_step_m)));
        const double t0 = k * dt;
        for (int j = 1; j <= subs && !result.hit; ++j) {
            touches(IntegrateUnicycle(pose, v, w, dt * j / subs), t0 + dt * j / subs);
        }
        if (result.hit) break;
        pose = IntegrateUnicycle(pose, v, w, dt);
        result.path_length_m += std::abs(v) * dt;
        result.total_rotation_rad += std::abs(w) * dt;
        result.duration_s = t0 + dt;
        if (config.keep_path) result.path.push_back(pose);
    }
    result.T_map_final = pose;
    result.collision_free = result.reached && !result.hit;
    if (result.hit) {
        result.reason = Describe(*result.hit);
    } else if (!result.reached) {
        result.reason = "goal not reached within " + std::to_string(config.max_duration_s) + " s";
    }
    return result;
}

ReachabilityCheck MakeRolloutCheck(const RolloutConfig& config,
                                   std::shared_ptr<const CollisionScene> scene) {
    return [config, scene = std::move(scene)](const geometry::Pose2& from,
                                              const geometry::Pose2& to) -> std::optional<std::string> {
        RolloutResult r = Rollout(config, *scene, from, to);
        if (r.collision_free) return std::nullopt;
        return "no collision-free trajectory: " + r.reason;
    };
}

}  // namespace ariadne::control
