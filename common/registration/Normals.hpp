#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "registration/KdTree.hpp"

namespace ariadne::registration {

/// Normal estimation by principal component analysis of the k nearest neighbours.
struct NormalConfig {
    int neighbours = 20;                ///< k of the k-NN (the point itself included)
    double max_radius_m = 1.0;          ///< neighbours farther than this are not used, m
    double max_surface_variation = 0.3; ///< lambda_min / sum(lambda) above this: not a surface (0..1/3)
};

/// Checks a normal configuration; one message per violated constraint.
std::vector<std::string> Validate(const NormalConfig& config);

/// Unit normals of `points` (any frame, metres) from the smallest eigenvector of their
/// neighbourhood's covariance, oriented towards `viewpoint` (the sensor origin in that frame).
/// `tree` must be built over the same points. A point with fewer than 3 usable neighbours, a
/// collinear neighbourhood or a surface variation above the limit gets the zero vector (no
/// normal: point-to-plane skips it).
std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& points, const KdTree& tree,
                                             const NormalConfig& config,
                                             const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero());

/// The normal of one neighbourhood (PCA), oriented towards `viewpoint` from `p`; zero when the
/// neighbourhood is degenerate or not planar enough. Exposed for the map's insertion path.
Eigen::Vector3d PcaNormal(const std::vector<Eigen::Vector3d>& neighbourhood, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& viewpoint, double max_surface_variation);

}  // namespace ariadne::registration
