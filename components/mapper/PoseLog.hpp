#pragma once

#include <optional>
#include <vector>

#include "conversions/DriveConversions.hpp"
#include "geometry/Pose2.hpp"
#include "mission/MissionRecord.hpp"

namespace ariadne::components::mapper {

/// True distance and absolute rotation of the robot between two sim times (ground truth), m/rad.
struct TrueMotion {
    double path_length_m = 0.0;
    double rotation_rad = 0.0;
};

/// What the mapper's report needs of the poses it received: the ground truth (simulation only)
/// and the odometry, each one sample per stamp in stamp order. Not synchronised: MapperNode
/// holds it under its mutex.
class PoseLog {
  public:
    /// A true pose; a sample with the latest stamp replaces it, an older one is dropped.
    void AddTruth(double stamp_s, const geometry::Pose2& T_world_robot);
    /// An odometry sample; kept only when newer than the last (the motor repeats its last
    /// state while the clock stands).
    void AddOdometry(const conversions::OdometrySample& odometry);

    bool HasTruth() const { return !truth_.empty(); }
    bool HasOdometry() const { return !odometry_.empty(); }
    /// The latest true pose (none on a real robot).
    std::optional<geometry::Pose2> LatestTruePose() const;
    /// Ground-truth distance and rotation within [t0_s, t1_s] of sim time.
    TrueMotion TrueMotionBetween(double t0_s, double t1_s) const;
    /// trajectory.csv's samples: every ground-truth sample at least period_s after the previous
    /// one (and the last), each with the odometry of the same or the latest earlier stamp.
    std::vector<mission::TrajectorySample> Trajectory(double period_s) const;

  private:
    struct TruthSample {
        double stamp_s;
        geometry::Pose2 T_world_robot;
    };
    std::vector<TruthSample> truth_;
    std::vector<conversions::OdometrySample> odometry_;
};

}  // namespace ariadne::components::mapper
