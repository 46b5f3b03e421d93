#include "control/Rollout.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "control/Unicycle.hpp"

namespace ariadne::control {
namespace {

const char* KindName(HitKind kind) {
    switch (kind) {
        case HitKind::kBox:
            return "box";
        case HitKind::kEdge:
            return "map edge";
        case HitKind::kOutside:
            return "outside the free space";
        case HitKind::kNone:
            break;
    }
    return "nothing";
}

std::string Describe(const RolloutHit& hit) {
    std::ostringstream s;
    s << KindName(hit.kind);
    if (hit.kind != HitKind::kOutside) s << ' ' << hit.index << " touched";
    if (hit.escaping) s << " (touched at the start: the drive does not leave it)";
    s << " at (" << hit.T_map_robot.x_m << ", " << hit.T_map_robot.y_m << ") after "
      << hit.distance_m << " m";
    return s.str();
}

}  // namespace

std::vector<std::string> Validate(const RolloutConfig& config) {
    std::vector<std::string> errors = Validate(config.controller);
    for (auto& e : Validate(config.footprint)) errors.push_back(std::move(e));
    if (!(config.clearance_m >= 0.0)) errors.push_back("rollout.clearance_m must be >= 0");
    if (!(config.max_sweep_step_m > 0.0 &&
          config.max_sweep_step_m <= 0.5 * config.footprint.width_m)) {
        errors.push_back("rollout.max_sweep_step_m must be in (0, footprint width / 2]");
    }
    if (!(config.max_duration_s > 0.0)) errors.push_back("rollout.max_duration_s must be > 0");
    if (!(config.escape_distance_m >= 0.0)) {
        errors.push_back("rollout.escape_distance_m must be >= 0");
    }
    if (!(config.drift_per_m >= 0.0 && config.drift_per_m < 1.0)) {
        errors.push_back("rollout.drift_per_m must be in [0, 1)");
    }
    if (!(config.heading_drift_per_rad >= 0.0 && config.heading_drift_per_rad < 1.0)) {
        errors.push_back("rollout.heading_drift_per_rad must be in [0, 1)");
    }
    if (!(config.heading_drift_per_m >= 0.0 && config.heading_drift_per_m < 1.0)) {
        errors.push_back("rollout.heading_drift_per_m must be in [0, 1)");
    }
    if (!(config.heading_walk_per_sqrt_m >= 0.0 && config.heading_walk_per_sqrt_m < 1.0)) {
        errors.push_back("rollout.heading_walk_per_sqrt_m must be in [0, 1)");
    }
    return errors;
}

namespace {

// Checks the grown footprint along one rollout and records the first contact.
class Sweep {
  public:
    Sweep(const RolloutConfig& config, const CollisionScene& scene, const DriftState& drift,
          RolloutResult* result)
        : config_(config),
          scene_(scene),
          result_(result),
          base_m_(config.clearance_m + 0.5 * config.max_sweep_step_m),
          inflation_m_(base_m_ + drift.margin_m),
          radius_m_(CornerRadius(config.footprint)) {}

    // The clearance grows with the odometry's drift (RolloutConfig::drift_per_m). While the
    // start's contacts are being left it stays as it was, so their depths compare; once they are
    // left it grows from there (escape_drift_from_release).
    void Grow(const DriftState& drift) {
        if (!contacts_.empty()) return;
        if (leaving_ && config_.escape_drift_from_release) {
            offset_m_ = drift.margin_m - (inflation_m_ - base_m_);
        }
        leaving_ = false;
        inflation_m_ = base_m_ + drift.margin_m - offset_m_;
    }

    // The start must lie in the free space. What its body touches there it may only leave.
    bool Start(const geometry::Pose2& pose) {
        if (!scene_.InsideFreeSpace(FootprintBox(config_.footprint, pose).center_xy)) {
            result_->hit = RolloutHit{HitKind::kOutside, 0, pose, 0.0, 0.0};
            return false;
        }
        if (config_.escape_distance_m <= 0.0) return Free(pose, 0.0);
        const geometry::OrientedBox body = FootprintBox(config_.footprint, pose, inflation_m_);
        for (const SceneHit& hit : scene_.CheckAll(body)) {
            contacts_.push_back({hit, scene_.Penetration(body, hit)});
        }
        leaving_ = !contacts_.empty();
        result_->start_contacts = contacts_.size();
        return true;
    }

    // One period under (v, w) from `pose` at time t0: checks at sub-steps in which no body point
    // moves more than max_sweep_step_m (none moves faster than |v| + |w| R).
    bool Period(const geometry::Pose2& pose, double v, double w, double dt, double t0) {
        const double travel_m = (std::abs(v) + std::abs(w) * radius_m_) * dt;
        const int subs =
            std::max(1, static_cast<int>(std::ceil(travel_m / config_.max_sweep_step_m)));
        for (int j = 1; j <= subs; ++j) {
            const double t = dt * j / subs;
            travel_m_ = travel0_m_ + travel_m * j / subs;
            if (!Free(IntegrateUnicycle(pose, v, w, t), t0 + t)) return false;
        }
        travel0_m_ += travel_m;
        return true;
    }

  private:
    bool Free(const geometry::Pose2& pose, double t) {
        const geometry::OrientedBox body = FootprintBox(config_.footprint, pose, inflation_m_);
        if (!contacts_.empty()) return Escaping(body, pose, t);
        const SceneHit hit = scene_.Check(body);
        if (hit.kind == HitKind::kNone) return true;
        return Fail(hit, pose, t, false);
    }

    // While the body still touches obstacles of the start: every contact must be one of them,
    // within the escape distance and no deeper than at the last check. Left ones are dropped,
    // so touching one again is a collision.
    bool Escaping(const geometry::OrientedBox& body, const geometry::Pose2& pose, double t) {
        constexpr double kDepthSlackM = 1e-9;  // rounding only: the depth may not grow
        std::vector<Contact> still;
        for (const SceneHit& hit : scene_.CheckAll(body)) {
            const auto it = std::find_if(contacts_.begin(), contacts_.end(), [&](const Contact& c) {
                return c.hit.kind == hit.kind && c.hit.index == hit.index;
            });
            if (it == contacts_.end()) return Fail(hit, pose, t, false);
            const double depth = scene_.Penetration(body, hit);
            if (travel_m_ > config_.escape_distance_m || depth > it->depth_m + kDepthSlackM) {
                return Fail(hit, pose, t, true);
            }
            still.push_back({hit, depth});
        }
        contacts_ = std::move(still);
        return true;
    }

    bool Fail(const SceneHit& hit, const geometry::Pose2& pose, double t, bool escaping) {
        result_->hit = RolloutHit{hit.kind, hit.index, pose, t, result_->path_length_m, escaping};
        return false;
    }

    struct Contact {
        SceneHit hit;
        double depth_m;
    };

    const RolloutConfig& config_;
    const CollisionScene& scene_;
    RolloutResult* result_;
    double base_m_;
    double inflation_m_;
    double radius_m_;
    std::vector<Contact> contacts_;  // obstacles the start touched and the drive has not left
    bool leaving_ = false;           // the start touched something, not yet all left
    double offset_m_ = 0.0;          // drift margin not added to the clearance, m
    double travel0_m_ = 0.0;         // farthest any body point moved, up to this period, m
    double travel_m_ = 0.0;          // ... up to the current check, m
};

}  // namespace

RolloutResult Rollout(const RolloutConfig& config, const CollisionScene& scene,
                      const geometry::Pose2& T_map_from, const geometry::Pose2& T_map_to,
                      DriveDirection direction, const DriftState& drift) {
    RolloutResult result;
    result.drift = drift;
    TrackingController controller(config.controller);
    const double dt = controller.PeriodS();
    Sweep sweep(config, scene, drift, &result);
    geometry::Pose2 pose = T_map_from;
    if (config.keep_path) result.path.push_back(pose);
    const int max_steps = static_cast<int>(std::ceil(config.max_duration_s / dt));
    bool free = sweep.Start(pose);
    for (int k = 0; k < max_steps && free; ++k) {
        const ControlOutput out = controller.Step(T_map_to, pose, direction);
        if (out.mode == ControlMode::kReached) {
            result.reached = true;
            break;
        }
        const double v = out.command.v_mps, w = out.command.omega_radps;
        free = sweep.Period(pose, v, w, dt, k * dt);
        if (!free) break;
        pose = IntegrateUnicycle(pose, v, w, dt);
        result.path_length_m += std::abs(v) * dt;
        result.total_rotation_rad += std::abs(w) * dt;
        // Lateral drift: the heading error so far, per metre driven, plus scale and slip.
        const double s0 = result.drift.distance_m;
        result.drift.distance_m += std::abs(v) * dt;
        result.drift.heading_rad +=
            config.heading_drift_per_rad * std::abs(w) * dt +
            config.heading_drift_per_m * std::abs(v) * dt +
            config.heading_walk_per_sqrt_m * (std::sqrt(result.drift.distance_m) - std::sqrt(s0));
        result.drift.margin_m += (config.drift_per_m + result.drift.heading_rad) * std::abs(v) * dt;
        sweep.Grow(result.drift);
        result.duration_s = (k + 1) * dt;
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
    return [config, scene = std::move(scene)](
               const geometry::Pose2& from, const DriveGoal& goal) -> std::optional<std::string> {
        RolloutResult r = Rollout(config, *scene, from, goal.T_map_goal, goal.direction);
        if (r.collision_free) return std::nullopt;
        return "no collision-free trajectory: " + r.reason;
    };
}

}  // namespace ariadne::control
