#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "registration/CheckedAlign.hpp"
#include "registration/GuessUncertainty.hpp"
#include "registration/IcpConfig.hpp"
#include "registration/IcpResult.hpp"

namespace ariadne::registration {

/// Settings of the wide search after a failed registration (RecoverPose). Metres, radians.
struct PoseRecoveryConfig {
    bool enabled = true;
    OdometryDriftModel odometry;      ///< what the guess's error bound is computed from
    double min_translation_m = 0.3;   ///< the search covers at least this position error, m
    double min_yaw_rad = 0.05;        ///< ... and this heading error, rad
    double max_translation_m = 1.2;   ///< ... and at most this (a wider error needs a global
    double max_yaw_rad = 0.2;         ///< ... re-localisation), m and rad
    double translation_step_m = 0.3;  ///< spacing of the start positions (map x, y), m
    double yaw_step_rad = 0.035;      ///< spacing of the start headings, rad
    std::size_t coarse_points = 300;  ///< source points scored per hypothesis (every n-th)
    double coarse_distance_m = 0.3;   ///< a scored point counts with a facing map point this near
    /// The best this many hypotheses by score get the free-space check (margin
    /// translation_step_m); those it contradicts are no starts.
    int free_space_candidates = 30;
    int max_starts = 5;  ///< full ICPs, from the best-scored distinct hypotheses
    /// A recovered pose must leave at most this share of FreeSpaceConfig::max_contradiction
    /// (8 %): the search tries several starts in a wide window, so it has more chances than one
    /// registration to find a wrong minimum just under the limit (two rooms, facing rule off:
    /// one at 5.1 %, the truth at 0 %; correct registrations measured so far: <= 3.9 %).
    double max_contradiction_share = 0.5;
    /// Refused as ambiguous when another start's pose, also passing every check, has at least
    /// this share of the best one's inliers and lies farther than the distances below from it
    /// along the best's constrained directions.
    double ambiguity_inlier_ratio = 0.9;
    double ambiguity_translation_m = 0.2;   ///< m
    double ambiguity_rotation_rad = 0.035;  ///< rad
};

/// What RecoverPose did.
struct PoseRecovery {
    bool attempted = false;
    bool recovered = false;  ///< `icp` converged from a start of the search and is accepted
    GuessBound bound;        ///< the guess's error bound (before min/max)
    double searched_translation_m = 0.0;  ///< the position error the search covered, m
    double searched_yaw_rad = 0.0;        ///< the heading error, rad
    std::size_t hypotheses = 0;           ///< start poses scored
    int contradicted = 0;     ///< of the free_space_candidates, refused by the free-space check
    int starts = 0;           ///< full ICPs run
    int passed = 0;           ///< converged, passed the checks and ended within the bound
    double best_score = 0.0;  ///< the best hypothesis's share of scored points with a partner
    IcpResult icp;            ///< the accepted registration (default when none was)
    std::string message;      ///< one line: what was searched and what came of it
};

/// The wide search: start poses on a grid around the guess (map x, y every translation_step_m
/// within the searched position error, yaw every yaw_step_rad within the heading error) are
/// scored by the share of coarse_points source points with a facing target point within
/// coarse_distance_m; the best free_space_candidates are checked against the source's view of
/// free space (when given), and a full AlignIcpChecked (config `icp`, correspondences from 1.5
/// grid steps) runs from the best max_starts distinct ones that it does not contradict. A result is
/// accepted only when it converged, passed the free-space check and ended within the searched error
/// of the guess, and no other passing result with a similar inlier share lies elsewhere
/// (ambiguity); along the directions it reports unconstrained, the guess is kept (the ICP is run
/// again from the guess corrected along the constrained ones). Otherwise nothing is recovered and
/// the caller keeps the guess.
PoseRecovery RecoverPose(const std::vector<Eigen::Vector3d>& source_points,
                         const std::vector<Eigen::Vector3d>& source_normals,
                         const CheckedTarget& target, const SourceRangeImage* source_view,
                         const Eigen::Isometry3d& T_target_source_guess, const GuessBound& bound,
                         const IcpConfig& icp, const PoseRecoveryConfig& config);

/// Checks the configuration; one message per problem (empty when valid).
std::vector<std::string> Validate(const PoseRecoveryConfig& config);

}  // namespace ariadne::registration
