#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// How long odometry is kept to look up the pose at a correction's stamp.
struct MapCorrectionConfig {
    double history_s = 120.0;  ///< odometry history length, s of drive time
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const MapCorrectionConfig& config);

/// Outcome of one map pose correction.
struct CorrectionResult {
    bool applied = false;
    std::string reason;          ///< why it was not applied
    bool held = false;           ///< stamp newer than the odometry: the last reading was used
    geometry::Pose2 T_map_odom;  ///< the correction in force afterwards
    double jump_m = 0.0;    ///< how far the robot's map pose moved by it (at the last reading), m
    double jump_rad = 0.0;  ///< how much its map heading turned by it, rad
};

/// Keeps T_map_odom, the pose of the odometry frame in the map: the robot's map pose is
/// T_map_robot = T_map_odom * T_odom_robot. The mapper registers a scan and reports T_map_robot at
/// the scan's stamp t; with the odometry T_odom_robot(t) at that stamp (interpolated from the
/// history) the correction is T_map_odom = T_map_robot(t) * T_odom_robot(t)^-1. The odometry itself
/// is never reset, so its history stays consistent; only T_map_odom jumps. Starts at identity
/// (map = odom = world at the start). Not thread-safe.
class MapOdomCorrection {
  public:
    explicit MapOdomCorrection(const MapCorrectionConfig& config = {});

    /// Records the odometry at stamp_s (stamps non-decreasing; older ones are ignored).
    void AddOdometry(double stamp_s, const geometry::Pose2& T_odom_robot);

    /// Applies the mapper's pose T_map_robot at stamp_s.
    CorrectionResult Apply(double stamp_s, const geometry::Pose2& T_map_robot);

    /// Applies a registration that names the odometry it corrected: the mapper registered the
    /// scan taken at odometry pose T_odom_robot to map pose T_map_robot, so
    /// T_map_odom = T_map_robot * T_odom_robot^-1 exactly, without a look-up by stamp.
    CorrectionResult ApplyRegistered(const geometry::Pose2& T_odom_robot,
                                     const geometry::Pose2& T_map_robot);

    /// The odometry at stamp_s: interpolated within the history, the last reading after it.
    std::optional<geometry::Pose2> OdometryAt(double stamp_s) const;

    /// The map pose of an odometry pose under the current correction.
    geometry::Pose2 ToMap(const geometry::Pose2& T_odom_robot) const;
    const geometry::Pose2& T_map_odom() const { return T_map_odom_; }

  private:
    CorrectionResult Set(const geometry::Pose2& T_odom_robot, const geometry::Pose2& T_map_robot);

    MapCorrectionConfig config_;
    geometry::Pose2 T_map_odom_;
    std::deque<std::pair<double, geometry::Pose2>> history_;
};

}  // namespace ariadne::control
