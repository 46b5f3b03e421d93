#include "registration/PoseGraph.hpp"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Eigenvalues>
#include <memory>
#include <numeric>

#include "registration/RelativePoseCost.hpp"

namespace ariadne::registration {
namespace {

struct NodeState {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
};

/// Upper square root S with S^T S = information (information clamped to positive semidefinite).
Matrix6d SqrtInformation(const Matrix6d& information) {
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 *
                                                      (information + information.transpose()));
    const Vector6d sqrt_lambda = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    return sqrt_lambda.asDiagonal() * eig.eigenvectors().transpose();
}

std::string CheckEdges(std::size_t nodes, const std::vector<PoseGraphEdge>& edges) {
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const PoseGraphEdge& e = edges[i];
        const std::string which = "edge " + std::to_string(i) + " (" + std::to_string(e.from) +
                                  " -> " + std::to_string(e.to) + ")";
        if (e.from >= nodes || e.to >= nodes || e.from == e.to)
            return which + ": node index out of range or a self-loop";
        if (!e.information.allFinite() || !e.T_from_to.matrix().allFinite())
            return which + ": non-finite values";
        if (!e.information.isApprox(e.information.transpose(), 1e-6))
            return which + ": information is not symmetric";
    }
    return {};
}

/// Marks the nodes that have a path to node 0 (union-find over the edges).
std::vector<bool> ConnectedToFirst(std::size_t nodes, const std::vector<PoseGraphEdge>& edges) {
    std::vector<std::size_t> parent(nodes);
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&parent](std::size_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (const PoseGraphEdge& e : edges) parent[find(e.from)] = find(e.to);
    std::vector<bool> connected(nodes);
    for (std::size_t i = 0; i < nodes; ++i) connected[i] = find(i) == find(0);
    return connected;
}

/// Builds the problem (Ceres pose_graph_3d's BuildOptimizationProblem).
void BuildProblem(const std::vector<PoseGraphEdge>& edges, const PoseGraphConfig& config,
                  ceres::LossFunction* loss, const std::vector<bool>& connected,
                  std::vector<NodeState>& nodes, ceres::Problem& problem) {
    for (const PoseGraphEdge& e : edges) {
        const Matrix6d sqrt_information = SqrtInformation(config.information_scale * e.information);
        problem.AddResidualBlock(RelativePoseCost::Create(e.T_from_to, sqrt_information), loss,
                                 nodes[e.from].p.data(), nodes[e.from].q.coeffs().data(),
                                 nodes[e.to].p.data(), nodes[e.to].q.coeffs().data());
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!problem.HasParameterBlock(nodes[i].q.coeffs().data())) continue;
        problem.SetManifold(nodes[i].q.coeffs().data(), new ceres::EigenQuaternionManifold);
        // Gauge freedom: relative constraints cannot fix the absolute pose, so node 0 (and any
        // node without a path to it) stays where it is.
        if (i == 0 || !connected[i]) {
            problem.SetParameterBlockConstant(nodes[i].p.data());
            problem.SetParameterBlockConstant(nodes[i].q.coeffs().data());
        }
    }
}

/// Solves it (Ceres pose_graph_3d's SolveOptimizationProblem).
ceres::Solver::Summary Solve(const PoseGraphConfig& config, ceres::Problem& problem) {
    ceres::Solver::Options options;
    options.max_num_iterations = config.max_iterations;
    options.linear_solver_type =
        ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
                ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)
            ? ceres::SPARSE_NORMAL_CHOLESKY
            : ceres::DENSE_QR;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    return summary;
}

}  // namespace

std::vector<std::string> Validate(const PoseGraphConfig& config) {
    std::vector<std::string> errors;
    if (config.max_iterations < 1) errors.push_back("graph.max_iterations must be at least 1");
    if (!(config.loss_scale > 0.0)) errors.push_back("graph.loss_scale must be > 0");
    if (!(config.information_scale > 0.0)) errors.push_back("graph.information_scale must be > 0");
    return errors;
}

PoseGraphResult OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& initial,
                                  const std::vector<PoseGraphEdge>& edges,
                                  const PoseGraphConfig& config) {
    PoseGraphResult result;
    result.T_map_node = initial;
    if (const auto errors = Validate(config); !errors.empty()) {
        result.message = "invalid pose-graph configuration: " + errors.front();
        return result;
    }
    if (initial.empty()) {
        result.message = "no nodes";
        return result;
    }
    result.message = CheckEdges(initial.size(), edges);
    if (!result.message.empty()) return result;
    std::vector<NodeState> nodes;
    for (const auto& T : initial)
        nodes.push_back({T.translation(), Eigen::Quaterniond(T.linear()).normalized()});
    const std::vector<bool> connected = ConnectedToFirst(initial.size(), edges);
    for (bool c : connected) result.unconnected_nodes += c ? 0 : 1;
    const std::unique_ptr<ceres::LossFunction> loss = MakeCeresLoss(config.loss, config.loss_scale);
    ceres::Problem::Options problem_options;
    problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    BuildProblem(edges, config, loss.get(), connected, nodes, problem);
    if (problem.NumResidualBlocks() == 0) {
        result.ok = true;
        result.message = "no edges: poses unchanged";
        return result;
    }
    const ceres::Solver::Summary summary = Solve(config, problem);
    result.iterations = static_cast<int>(summary.iterations.size());
    result.initial_cost = summary.initial_cost;
    result.final_cost = summary.final_cost;
    result.converged = summary.termination_type == ceres::CONVERGENCE;
    result.ok = summary.IsSolutionUsable();
    if (!result.ok) {
        result.message = "Ceres failed: " + summary.message;
        return result;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = nodes[i].q.normalized().toRotationMatrix();
        T.translation() = nodes[i].p;
        result.T_map_node[i] = T;
    }
    result.message =
        std::string(result.converged ? "converged" : "stopped") + " after " +
        std::to_string(result.iterations) + " iterations, cost " +
        std::to_string(summary.initial_cost) + " -> " + std::to_string(summary.final_cost) +
        (result.unconnected_nodes
             ? ", " + std::to_string(result.unconnected_nodes) + " unconnected nodes held"
             : "");
    return result;
}

}  // namespace ariadne::registration
