#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "registration/FreeSpace.hpp"
#include "registration/RobustLoss.hpp"

namespace ariadne::registration {

/// The ICP error metric.
enum class IcpMethod : std::uint8_t {
    kPointToPoint,  ///< Besl-McKay: closed-form rigid fit per iteration (SVD, Arun/Horn)
    kPointToPlane,  ///< Chen-Medioni: linearised point-to-plane Gauss-Newton step (needs target
                    ///< normals)
};

/// "point_to_point", "point_to_plane".
std::string ToString(IcpMethod method);

/// Parses ToString's names (and "p2p", "p2plane"); false for anything else.
bool ParseIcpMethod(const std::string& name, IcpMethod& method);

/// Settings of one ICP registration (AlignIcp). Distances in metres, angles in radians.
struct IcpConfig {
    IcpMethod method = IcpMethod::kPointToPlane;
    int max_iterations = 50;                  ///< closed-form/Gauss-Newton iterations
    double initial_max_distance_m = 1.0;      ///< correspondence distance of the first iteration, m
    double final_max_distance_m = 0.1;        ///< ... which shrinks to this, m
    double distance_shrink_factor = 0.7;      ///< per-iteration factor of the shrinking (0, 1]
    double convergence_translation_m = 1e-4;  ///< converged when a step moves less than this, m
    double convergence_rotation_rad = 1e-4;   ///< ... and turns less than this, rad
    /// Association cycles at the final distance: when the association (the set of pairs) and
    /// the estimate (within the convergence thresholds) repeat those of an iteration at most
    /// this many iterations back (and at least 2), the iterations cycle among the same few
    /// associations for good (pairs at the gate's edge switching in and out), and the estimate
    /// is taken as converged (IcpResult::association_cycle); 0 = off (such a case then ends
    /// kMaxIterations).
    int cycle_window = 12;
    /// Step control at the final distance (ControlStep: halve reversals, extrapolate steady
    /// steps); false applies every raw step as it is, like plain ICP (Open3D).
    bool step_control = true;
    int coarse_stride = 4;                 ///< coarse phase uses every n-th source point (1 = off)
    std::size_t coarse_min_points = 500;   ///< no coarse phase when it would have fewer points
    double coarse_looseness = 10.0;        ///< coarse phase stops at this times the thresholds
    RobustLoss loss = RobustLoss::kHuber;  ///< kernel in the IRLS steps and the Ceres refinement
    double loss_scale_m = 0.0;             ///< kernel scale, m; 0 = automatic (graduated_loss)
    /// Automatic kernel scale (loss_scale_m = 0): while the correspondence distance d shrinks the
    /// scale is d: Huber then weights every pair within the gate fully (least squares), Cauchy at
    /// least half; a large initial error gives correct pairs large residuals, which a tight
    /// kernel would discount, narrowing the basin. At the final distance it is d/3 (robust near
    /// the solution). false: d/3 throughout.
    bool graduated_loss = true;
    bool ceres_refinement = true;          ///< refine the pose with Ceres after the iterations
    int ceres_rounds = 1;                  ///< re-associate + Ceres solve, this many times
    int ceres_max_iterations = 10;         ///< Levenberg-Marquardt iterations per round
    std::size_t min_source_points = 30;    ///< fewer source points: kTooFewPoints
    std::size_t min_correspondences = 30;  ///< fewer correspondences: kTooFewCorrespondences
    double min_inlier_fraction = 0.2;      ///< final inliers / source points below this: failure
    double max_correction_translation_m = 2.0;  ///< moving farther from the guess: kDiverged, m
    double max_correction_rotation_rad = 0.6;   ///< turning farther from the guess: kDiverged, rad
    bool handle_degeneracy = true;              ///< keep the guess along unconstrained directions
    double degeneracy_threshold = 0.02;         ///< normalised eigenvalue below which a direction
                                                ///< is unconstrained (see ConstraintAnalysis)
    double min_residual_sigma_m = 0.005;        ///< floor of the residual sigma in `information`, m
    /// Facing rule: a source point pairs only with a target point whose normal is within
    /// max_facing_angle_rad of its own, both oriented towards the scanner that saw them (a
    /// surface a scanner sees faces it: the two faces of a wall never pair). Needs source normals
    /// (the AlignIcp overload taking them) and target normals; pairs where either normal is
    /// unknown are kept.
    bool facing_rule = true;
    double max_facing_angle_rad = 1.0471975511965976;  ///< 60 degrees, rad, in (0, pi]
    /// Free-space check of the estimate (RejectIfContradicted, run by RegisterPair and
    /// ScanRegistrar, which know the source's scanner), margin max(final_max_distance_m,
    /// free_space.min_margin_m).
    FreeSpaceConfig free_space;
    /// AlignIcpChecked: when the result is kInconsistent or kMaxIterations, once more without the
    /// coarse phase (the two-rooms door case at 10 deg: 19 of 24 starts converge, 17 without).
    bool retry_without_coarse_phase = true;
};

/// Checks an ICP configuration; one message per violated constraint (empty when valid).
std::vector<std::string> Validate(const IcpConfig& config);

}  // namespace ariadne::registration
