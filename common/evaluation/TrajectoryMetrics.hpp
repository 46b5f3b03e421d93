#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "evaluation/EvaluationConfig.hpp"
#include "evaluation/TrajectoryCsv.hpp"
#include "geometry/Pose2.hpp"
#include "world/World.hpp"

namespace ariadne::evaluation {

/// An estimated pose and the true one, both world frame (= map frame: the map starts at the
/// world's start pose, so no alignment is estimated).
struct PosePair {
    geometry::Pose2 estimate;
    geometry::Pose2 truth;
};

/// Absolute trajectory error: RMS and maximum of the position error (m) and of the wrapped
/// heading error (deg) over the pairs.
struct AteResult {
    std::size_t poses = 0;
    double translation_m = 0.0;  ///< sqrt(mean |t_est - t_true|^2)
    double rotation_deg = 0.0;   ///< sqrt(mean WrapToPi(yaw_est - yaw_true)^2), deg
    double max_translation_m = 0.0;
    double max_rotation_deg = 0.0;
};

/// ATE of the pairs (all zero for none).
AteResult ComputeAte(const std::vector<PosePair>& pairs);

/// One contact of the true body with the world: a maximal run of colliding poses of the sweep.
struct Collision {
    double stamp_s = 0.0;     ///< sim time of the run's first colliding pose, s
    double duration_s = 0.0;  ///< until its last colliding pose, s
    int object_index = -1;    ///< World::objects index hit first
    std::string object_name;
    geometry::Pose2 T_world_robot;  ///< the first colliding pose
};

/// The true trajectory swept against the world.
struct CollisionSweepResult {
    std::size_t poses_checked = 0;  ///< trajectory rows plus interpolated poses
    std::vector<Collision> collisions;
};

/// Checks the robot body (config.body, RobotFootprint) against the world's solids
/// (world::CollisionChecker: walls, boxes, table tops and legs, pillars, meshes; the floor never
/// collides) at every row's true pose and at poses interpolated linearly between consecutive
/// rows (at most max_step_m and max_step_rad apart), so that nothing thinner than a step is
/// jumped over.
CollisionSweepResult SweepCollisions(const world::World& world,
                                     const std::vector<TrajectoryRow>& trajectory,
                                     const CollisionConfig& config = {});

}  // namespace ariadne::evaluation
