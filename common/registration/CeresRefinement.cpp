#include "registration/CeresRefinement.hpp"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <memory>

#include "registration/IcpSteps.hpp"
#include "registration/PointToPlaneCost.hpp"
#include "registration/PointToPointCost.hpp"

namespace ariadne::registration {
namespace {

/// B: refinement coordinates z (constrained directions first, degenerate ones last) to
/// increment coordinates; identity when no analysis is available.
Matrix6d Basis(const ConstraintAnalysis& analysis) {
    return analysis.available ? analysis.Basis() : Matrix6d::Identity();
}

void AddResiduals(ceres::Problem& problem, double* z,
                  const std::vector<Eigen::Vector3d>& source_target,
                  const std::vector<Correspondence>& matches, const Eigen::Vector3d& c,
                  const Matrix6d* B, const IcpConfig& config, ceres::LossFunction* loss) {
    for (const Correspondence& m : matches) {
        const Eigen::Vector3d& q = source_target[m.source_index];
        if (config.method == IcpMethod::kPointToPlane) {
            if (m.target_normal.squaredNorm() < 0.5) continue;
            problem.AddResidualBlock(
                PointToPlaneCost::Create(q, c, m.target_point, m.target_normal, B), loss, z);
        } else {
            problem.AddResidualBlock(PointToPointCost::Create(q, c, m.target_point, B), loss, z);
        }
    }
}

}  // namespace

CeresRefinementResult RefineWithCeres(const std::vector<Eigen::Vector3d>& source_target,
                                      const std::vector<Correspondence>& matches,
                                      const Eigen::Isometry3d& T_target_source,
                                      const ConstraintAnalysis& analysis, const IcpConfig& config,
                                      double loss_scale_m) {
    CeresRefinementResult result;
    result.T_target_source = T_target_source;
    const bool hold = config.handle_degeneracy && analysis.available && analysis.num_degenerate > 0;
    if (hold && analysis.num_degenerate >= 6) return result;
    const Matrix6d B = Basis(analysis);
    const Eigen::Vector3d c = T_target_source.translation();
    double z[6] = {0, 0, 0, 0, 0, 0};
    const std::unique_ptr<ceres::LossFunction> loss = MakeCeresLoss(config.loss, loss_scale_m);
    ceres::Problem::Options problem_options;
    problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    AddResiduals(problem, z, source_target, matches, c, &B, config, loss.get());
    if (problem.NumResidualBlocks() < 6) return result;
    if (hold) {
        std::vector<int> fixed;
        for (int k = 6 - analysis.num_degenerate; k < 6; ++k) fixed.push_back(k);
        problem.SetManifold(z, new ceres::SubsetManifold(6, fixed));
    }
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // 6 unknowns: J^T J is 6 x 6
    options.max_num_iterations = config.ceres_max_iterations;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    result.iterations = static_cast<int>(summary.iterations.size());
    result.initial_cost = summary.initial_cost;
    result.final_cost = summary.final_cost;
    result.solved = summary.IsSolutionUsable() && summary.final_cost <= summary.initial_cost;
    if (result.solved) {
        const Vector6d delta = B * Eigen::Map<const Vector6d>(z);
        result.T_target_source = ApplyIncrement(T_target_source, delta);
    }
    return result;
}

}  // namespace ariadne::registration
