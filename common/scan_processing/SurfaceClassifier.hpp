#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "scan_processing/FieldOfView.hpp"
#include "scan_processing/ScanProcessingConfig.hpp"
#include "scan_processing/Surface.hpp"

namespace ariadne::scan_processing {

/// Coplanar vertical surfaces taken together (a wall split by occluders, doors and windows), in
/// the level frame. Its extent runs along `axis` from u_min to u_max (relative to `origin_m`).
struct WallGroup {
    Eigen::Vector3d normal = Eigen::Vector3d::UnitX();   ///< unit, horizontal, facing the scanner
    double offset_m = 0.0;                               ///< normal . x = offset on the plane
    Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  ///< a point on the plane
    Eigen::Vector3d axis = Eigen::Vector3d::UnitY();     ///< unit, horizontal, in the plane
    double u_min_m = 0.0, u_max_m = 0.0;                 ///< extent along axis, m
    double z_min_m = 0.0, z_max_m = 0.0;                 ///< vertical extent, m
    int last_slice = 0;                                  ///< highest slice of its lines
    std::vector<int> surfaces;                           ///< member surfaces
    bool is_wall = false;
    std::string reason;  ///< the rule that decided, for reports

    double Length() const { return u_max_m - u_min_m; }
    double Height() const { return z_max_m - z_min_m; }
};

/// What classification found besides the per-surface classes.
struct ClassificationResult {
    bool ceiling_found = false;
    double ceiling_z_m = 0.0;       ///< height of the best supported ceiling surface, m
    bool ceiling_assumed = false;   ///< no surface was ceiling: ceiling_z_m is assumed_ceiling_z_m
    std::vector<WallGroup> groups;  ///< every coplanar vertical group, walls and others
};

/// Sets surface_class and wall_group of every surface (level frame):
/// floor: horizontal, facing up, within floor_max_abs_z_m of z = 0;
/// ceiling: horizontal, facing down, above ceiling_min_z_m (none: assumed_ceiling_z_m, if set);
/// wall: member of a coplanar vertical group that (1) reaches within wall_ceiling_gap_m of the
/// ceiling and is at least wall_min_height_m tall, or (2) reaches above wall_min_top_m and is at
/// least wall_min_height_tall_m tall, or (3) is at least wall_min_length_m long and reaches above
/// wall_long_min_top_m, or (4) is cut off by the top of the field of view `fov` (its lines reach
/// the last fov_top_slices slices and its top lies within wall_fov_top_gap_m of the field of
/// view's top over its extent) above wall_fov_min_top_m and is at least wall_min_height_tall_m
/// tall (a wall beside the scanner, seen by its sideways rays only); everything else: other.
ClassificationResult ClassifySurfaces(std::vector<Surface>& surfaces, const FieldOfViewTop& fov,
                                      const ClassificationConfig& config);

/// Applies the wall rules (1)-(4) of ClassifySurfaces to one group, given what classification
/// found (the ceiling) and the scan's field of view; sets is_wall and reason.
void ApplyWallRules(WallGroup& group, const ClassificationResult& found,
                    const FieldOfViewTop& fov, const ClassificationConfig& config);

/// How far the field of view reaches above the group's top over its extent (level frame, m):
/// about 0 for a wall cut off by it, the height the rays passed over it for a top that was seen.
double FieldOfViewGapAbove(const WallGroup& group, const FieldOfViewTop& fov);

/// The vertical group of a point set (level frame) that one vertical plane explains within
/// max_rms_m, with its extent; nullopt when no vertical plane does. last_slice: the highest
/// slice among the points.
std::optional<WallGroup> VerticalPlaneGroup(const std::vector<Eigen::Vector3d>& points,
                                            int last_slice, double max_rms_m,
                                            const ClassificationConfig& config);

}  // namespace ariadne::scan_processing
