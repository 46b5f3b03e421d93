#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "registration/Correspondence.hpp"

namespace ariadne::registration {

/// Settings of EvaluateFit. Distances in metres, as multiples of the final correspondence
/// distance d (IcpConfig::final_max_distance_m), so that they follow the data's scale.
struct FitQualityConfig {
    double final_distance_m = 0.1;   ///< d: inliers are source points with a facing pair within d
    double near_factor = 3.0;        ///< "near": a target point within near_factor * d, any normal
    double tight_factor = 1.0 / 3.0;  ///< tight inliers: |residual| <= tight_factor * d
    double min_cos_facing = 0.5;     ///< the facing rule's cos(max angle); -1 = off
};

/// Quality measures of a registration at its estimate T_target_source (EvaluateFit), to tell a
/// correct alignment from a wrong local minimum. Fractions are of the source points unless said.
struct FitQuality {
    bool available = false;         ///< false without source points
    std::size_t num_source_points = 0;
    std::size_t num_inliers = 0;    ///< facing pairs within d
    double inlier_fraction = 0.0;   ///< num_inliers / source points
    double near_fraction = 0.0;     ///< source points with any target point within near_factor d
    /// Of the inliers, the share whose point-to-plane residual (point distance without a normal)
    /// is within tight_factor * d: near 1 at a correct pose (residuals are noise), about
    /// tight_factor where pairs are spread uniformly over the gate (surfaces crossing or near).
    double tight_share = 0.0;
    double median_residual_m = 0.0;  ///< median |residual| of the inliers, m
    /// Median angle between the rotated source normal and the target normal over the inliers
    /// where both are known, rad (0 when none).
    double median_normal_angle_rad = 0.0;
    /// Source points without an inlier whose nearest target point within near_factor * d has a
    /// normal that puts them more than d in front of its surface (towards the scanner that saw
    /// it), within 45 degrees of the normal: space that scanner saw empty.
    std::size_t num_in_front = 0;
    double in_front_fraction = 0.0;  ///< num_in_front / source points
};

/// Evaluates the fit of source points (source frame, m) with oriented normals (source frame,
/// unit or zero; empty = none) against a target at T_target_source. Two associations of the
/// source (within d with the facing rule, within near_factor * d without it).
FitQuality EvaluateFit(const std::vector<Eigen::Vector3d>& source_points,
                       const std::vector<Eigen::Vector3d>& source_normals,
                       const CorrespondenceFinder& target,
                       const Eigen::Isometry3d& T_target_source, const FitQualityConfig& config);

}  // namespace ariadne::registration
