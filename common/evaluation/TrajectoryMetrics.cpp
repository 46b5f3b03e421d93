#include "evaluation/TrajectoryMetrics.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Angles.hpp"
#include "world/CollisionChecker.hpp"

namespace ariadne::evaluation {

AteResult ComputeAte(const std::vector<PosePair>& pairs) {
    AteResult r;
    r.poses = pairs.size();
    if (pairs.empty()) return r;
    double sum_t2 = 0.0, sum_r2 = 0.0;
    for (const PosePair& p : pairs) {
        const double t = (p.estimate.Translation() - p.truth.Translation()).norm();
        const double a = std::abs(geometry::WrapToPi(p.estimate.yaw_rad - p.truth.yaw_rad));
        sum_t2 += t * t;
        sum_r2 += a * a;
        r.max_translation_m = std::max(r.max_translation_m, t);
        r.max_rotation_deg = std::max(r.max_rotation_deg, geometry::RadToDeg(a));
    }
    const double n = static_cast<double>(pairs.size());
    r.translation_m = std::sqrt(sum_t2 / n);
    r.rotation_deg = geometry::RadToDeg(std::sqrt(sum_r2 / n));
    return r;
}

namespace {

// Tracks runs of colliding poses.
class ContactRuns {
  public:
    void Add(const world::CollisionResult& hit, double stamp_s, const geometry::Pose2& pose) {
        if (!hit.collides) {
            open_ = false;
            return;
        }
        if (!open_) {
            result_.push_back({stamp_s, 0.0, hit.object_index, hit.object_name, pose});
            open_ = true;
        }
        result_.back().duration_s = stamp_s - result_.back().stamp_s;
    }
    std::vector<Collision> Take() { return std::move(result_); }

  private:
    bool open_ = false;
    std::vector<Collision> result_;
};

}  // namespace

CollisionSweepResult SweepCollisions(const world::World& world,
                                     const std::vector<TrajectoryRow>& trajectory,
                                     const CollisionConfig& config) {
    CollisionSweepResult r;
    const world::CollisionChecker checker(world);
    ContactRuns runs;
    auto check = [&](const geometry::Pose2& pose, double stamp_s) {
        ++r.poses_checked;
        runs.Add(checker.Check(world::RobotFootprint(pose, config.body)), stamp_s, pose);
    };
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const TrajectoryRow& b = trajectory[i];
        if (i > 0) {
            const TrajectoryRow& a = trajectory[i - 1];
            const Eigen::Vector2d dt =
                b.T_world_robot.Translation() - a.T_world_robot.Translation();
            const double dyaw =
                geometry::WrapToPi(b.T_world_robot.yaw_rad - a.T_world_robot.yaw_rad);
            const int steps =
                std::max(static_cast<int>(std::ceil(dt.norm() / config.max_step_m)),
                         static_cast<int>(std::ceil(std::abs(dyaw) / config.max_step_rad)));
            for (int k = 1; k < steps; ++k) {
                const double f = static_cast<double>(k) / steps;
                const Eigen::Vector2d t = a.T_world_robot.Translation() + f * dt;
                check({t.x(), t.y(), a.T_world_robot.yaw_rad + f * dyaw},
                      a.stamp_s + f * (b.stamp_s - a.stamp_s));
            }
        }
        check(b.T_world_robot, b.stamp_s);
    }
    r.collisions = runs.Take();
    return r;
}

}  // namespace ariadne::evaluation
