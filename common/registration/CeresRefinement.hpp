#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "registration/ConstraintAnalysis.hpp"
#include "registration/Correspondence.hpp"
#include "registration/IcpConfig.hpp"

namespace ariadne::registration {

/// Result of one Ceres refinement round.
struct CeresRefinementResult {
    Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
    bool solved = false;  ///< Ceres returned a usable solution
    int iterations = 0;
    double initial_cost = 0.0;
    double final_cost = 0.0;
};

/// Refines T_target_source over fixed correspondences with Ceres (Levenberg-Marquardt) and the
/// configured robust loss: point-to-plane or point-to-point residuals of the increment in the
/// coordinates of IcpSteps.hpp. With `analysis` degenerate (and handle_degeneracy on), the
/// increment is parameterised in analysis.Basis() and the degenerate coordinates are held at zero
/// (ceres::SubsetManifold), so the refinement, like the steps, keeps the guess there.
CeresRefinementResult RefineWithCeres(const std::vector<Eigen::Vector3d>& source_target,
                                      const std::vector<Correspondence>& matches,
                                      const Eigen::Isometry3d& T_target_source,
                                      const ConstraintAnalysis& analysis, const IcpConfig& config,
                                      double loss_scale_m);

}  // namespace ariadne::registration
