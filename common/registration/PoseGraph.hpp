#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "registration/ConstraintAnalysis.hpp"
#include "registration/RobustLoss.hpp"

namespace ariadne::registration {

/// A relative-pose constraint between two nodes (scans): the measured T_from_to (m) and its
/// information for a right perturbation T_from_to * Exp([dt; dtheta]) (IcpResult::information).
struct PoseGraphEdge {
    std::size_t from = 0;
    std::size_t to = 0;
    Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();
    Matrix6d information = Matrix6d::Identity();
};

/// Settings of the pose-graph optimisation (3DTK GraphSLAM's role, solved with Ceres).
struct PoseGraphConfig {
    int max_iterations = 50;              ///< Levenberg-Marquardt iterations
    RobustLoss loss = RobustLoss::kNone;  ///< on each edge's whitened 6-vector (outlier edges)
    double loss_scale = 3.0;              ///< kernel scale in whitened units (sigmas)
    double information_scale = 1.0;  ///< multiplies every edge's information (ICP is overconfident)
};

/// Checks a pose-graph configuration; one message per violated constraint.
std::vector<std::string> Validate(const PoseGraphConfig& config);

/// Result of OptimizePoseGraph.
struct PoseGraphResult {
    std::vector<Eigen::Isometry3d> T_map_node;  ///< optimised poses (the input where it failed)
    bool ok = false;         ///< the problem was valid and Ceres returned a usable solution
    bool converged = false;  ///< Ceres reported convergence
    int iterations = 0;
    double initial_cost = 0.0;
    double final_cost = 0.0;
    std::size_t unconnected_nodes = 0;  ///< nodes with no path to node 0: held at their input
    std::string message;
};

/// Optimises the node poses T_map_node against the edges. Node 0 is held fixed: relative
/// constraints leave the absolute pose free (gauge freedom), so one pose must anchor the graph;
/// nodes without a path to node 0 are held too (they would be free as well) and counted.
/// Bad edges (node index out of range, non-finite or asymmetric information) make ok = false.
PoseGraphResult OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& T_map_node_initial,
                                  const std::vector<PoseGraphEdge>& edges,
                                  const PoseGraphConfig& config);

}  // namespace ariadne::registration
