#include "registration/Normals.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "geometry/PointMoments.hpp"
#include "geometry/PrincipalAxes.hpp"

namespace ariadne::registration {
namespace {

/// The normal of a neighbourhood from its moments about the query point p; `p_to_viewpoint` is
/// viewpoint - p.
Eigen::Vector3d NormalFromMoments(const geometry::PointMoments& moments_about_p,
                                  const Eigen::Vector3d& p_to_viewpoint,
                                  const NormalConfig& config) {
    if (moments_about_p.count < 3.0) return Eigen::Vector3d::Zero();
    const geometry::PrincipalAxes pca = geometry::PrincipalAxesOf(moments_about_p);
    const Eigen::Vector3d lambda = pca.variances_m2;  // ascending
    const double total = lambda.sum();
    // Linear (second eigenvalue small against the largest) or isotropic neighbourhoods define
    // no plane.
    if (!(total > 0.0) || !(lambda(2) > 0.0)) return Eigen::Vector3d::Zero();
    if ((lambda(2) - lambda(1)) / lambda(2) > config.max_linearity) return Eigen::Vector3d::Zero();
    if (lambda(0) / total > config.max_surface_variation) return Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = pca.axes.col(0).normalized();
    const double cos_incidence =
        normal.dot(p_to_viewpoint) / std::max(p_to_viewpoint.norm(), 1e-12);
    if (std::abs(cos_incidence) < std::cos(config.max_incidence_deg * std::numbers::pi / 180.0)) {
        return Eigen::Vector3d::Zero();
    }
    return cos_incidence < 0.0 ? Eigen::Vector3d(-normal) : normal;
}

}  // namespace

std::vector<std::string> Validate(const NormalConfig& config) {
    std::vector<std::string> errors;
    if (config.neighbours < 3) errors.push_back("normals.neighbours must be at least 3");
    if (!(config.max_radius_m > 0.0)) errors.push_back("normals.max_radius_m must be > 0");
    if (!(config.max_surface_variation > 0.0))
        errors.push_back("normals.max_surface_variation must be > 0");
    if (!(config.max_incidence_deg > 0.0 && config.max_incidence_deg <= 90.0)) {
        errors.push_back("normals.max_incidence_deg must be in (0, 90]");
    }
    if (!(config.max_linearity > 0.0 && config.max_linearity <= 1.0)) {
        errors.push_back("normals.max_linearity must be in (0, 1]");
    }
    return errors;
}

NormalEstimator::NormalEstimator(const std::vector<Eigen::Vector3d>& points, const KdTree& tree,
                                 const NormalConfig& config, const Eigen::Vector3d& viewpoint)
    : points_(points), tree_(tree), config_(config), viewpoint_(viewpoint) {}

Eigen::Vector3d NormalEstimator::operator()(std::size_t i) { return At(points_[i]); }

Eigen::Vector3d NormalEstimator::At(const Eigen::Vector3d& p) {
    const double max_d2 = config_.max_radius_m * config_.max_radius_m;
    tree_.FindKnn(p, static_cast<std::size_t>(config_.neighbours), indices_, distances2_, max_d2);
    std::size_t within = 0;  // sorted: the rest is farther
    while (within < distances2_.size() && !(static_cast<double>(distances2_[within]) > max_d2))
        ++within;
    // Centred on p: stable far from the origin.
    const geometry::PointMoments moments =
        geometry::MomentsAbout(p, points_, std::span(indices_).first(within));
    return NormalFromMoments(moments, viewpoint_ - p, config_);
}

std::vector<Eigen::Vector3d> EstimateNormalsAt(const std::vector<Eigen::Vector3d>& queries,
                                               const std::vector<Eigen::Vector3d>& points,
                                               const KdTree& tree, const NormalConfig& config,
                                               const Eigen::Vector3d& viewpoint) {
    std::vector<Eigen::Vector3d> normals(queries.size());
    NormalEstimator estimate(points, tree, config, viewpoint);
    for (std::size_t i = 0; i < queries.size(); ++i) normals[i] = estimate.At(queries[i]);
    return normals;
}

std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& points,
                                             const KdTree& tree, const NormalConfig& config,
                                             const Eigen::Vector3d& viewpoint) {
    std::vector<Eigen::Vector3d> normals(points.size());
    NormalEstimator estimate(points, tree, config, viewpoint);
    for (std::size_t i = 0; i < points.size(); ++i) normals[i] = estimate(i);
    return normals;
}

}  // namespace ariadne::registration
