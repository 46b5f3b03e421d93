#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "registration/KdTree.hpp"

namespace ariadne::registration {

/// Normal estimation by principal component analysis of the k nearest neighbours.
struct NormalConfig {
    int neighbours = 20;        ///< k of the k-NN (the point itself included)
    double max_radius_m = 1.0;  ///< neighbours farther than this are not used, m
    double max_surface_variation =
        0.3;  ///< lambda_min / sum(lambda) above this: not a surface (0..1/3)
    /// (lambda_max - lambda_mid) / lambda_max above this: the neighbourhood is a line (e.g. one
    /// sparse scan ring at grazing incidence), whose normal is undefined (0..1).
    double max_linearity = 0.9;
    /// Normals more than this from the viewing ray are rejected, degrees. Surfaces are never seen
    /// edge-on, but a neighbourhood taken from a single scan line lies in that line's plane, which
    /// contains the sensor: its fitted "normal" is the scan plane's, perpendicular to the ray.
    /// (On the real 3DTK scans most rejected ones span several lines: docs/algorithms.md.)
    double max_incidence_deg = 87.0;
};

/// Checks a normal configuration; one message per violated constraint.
std::vector<std::string> Validate(const NormalConfig& config);

/// Unit normals of `points` (any frame, metres) from the smallest eigenvector of their
/// neighbourhood's covariance, oriented towards `viewpoint` (the sensor origin in that frame).
/// `tree` must be built over the same points. A point with fewer than 3 usable neighbours, a
/// linear neighbourhood, a surface variation or an incidence angle above the limits gets the zero
/// vector (no normal: point-to-plane skips it).
std::vector<Eigen::Vector3d> EstimateNormals(
    const std::vector<Eigen::Vector3d>& points, const KdTree& tree, const NormalConfig& config,
    const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero());

/// Normals at `queries` (e.g. the voxel centroids of a registration source) from their
/// neighbourhoods among `points` (a denser cloud of the same scan, same frame; `tree` built over
/// them), with the rule and orientation of EstimateNormals.
std::vector<Eigen::Vector3d> EstimateNormalsAt(
    const std::vector<Eigen::Vector3d>& queries, const std::vector<Eigen::Vector3d>& points,
    const KdTree& tree, const NormalConfig& config,
    const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero());

/// Estimates normals one point at a time (for callers that need only some of them), with the
/// same rule as EstimateNormals. Holds references to the points and the tree, and scratch buffers.
class NormalEstimator {
  public:
    NormalEstimator(const std::vector<Eigen::Vector3d>& points, const KdTree& tree,
                    const NormalConfig& config,
                    const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero());
    /// The normal of points[i] (zero when it has none).
    Eigen::Vector3d operator()(std::size_t i);
    /// The normal at any position p (same frame): of the neighbourhood of p among the points,
    /// oriented towards the viewpoint and checked as for the points themselves.
    Eigen::Vector3d At(const Eigen::Vector3d& p);
    /// The neighbours of the last query (indices into the points, nearest first, within
    /// max_radius_m; at most `neighbours`) and their squared distances (m^2, the tree's floats).
    const std::vector<std::uint32_t>& neighbours() const { return indices_; }
    const std::vector<float>& neighbour_distances2() const { return distances2_; }

  private:
    const std::vector<Eigen::Vector3d>& points_;
    const KdTree& tree_;
    NormalConfig config_;
    Eigen::Vector3d viewpoint_;
    std::vector<std::uint32_t> indices_;
    std::vector<float> distances2_;
};

}  // namespace ariadne::registration
