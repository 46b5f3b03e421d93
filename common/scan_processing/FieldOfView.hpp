#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scan_processing/SliceProfile.hpp"

namespace ariadne::scan_processing {

/// The top of the pitched scanner's field of view: the fan of its last slice, rays from
/// `origin_robot` pitched up by `pitch_rad` (robot frame). A vertical surface whose highest
/// return lies on that fan may continue above it unseen; one whose top lies well below it, where
/// the rays passed over it, ends there. Plain data, copied.
struct FieldOfViewTop {
    Eigen::Isometry3d T_robot_level = Eigen::Isometry3d::Identity();
    Eigen::Vector3d origin_robot = Eigen::Vector3d::Zero();  ///< ray origin of the last slice, m
    double pitch_rad = 0.0;                                  ///< pitch of the last slice, rad
    int slices = 0;                                          ///< slices of the scan
};

/// The field of view's top of a scan's ray model (measured pitches) and its levelling.
FieldOfViewTop MakeFieldOfViewTop(const RayModel& rays, const Eigen::Isometry3d& T_level_robot);

/// Highest height (level frame, m) at which the field of view reaches the vertical line through
/// `xy_level`; -infinity where the line lies behind the scanner (no ray reaches it).
double FieldOfViewTopZ(const FieldOfViewTop& fov, const Eigen::Vector2d& xy_level);

}  // namespace ariadne::scan_processing
