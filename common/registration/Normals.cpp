#include "registration/Normals.hpp"

#include <Eigen/Eigenvalues>

namespace ariadne::registration {
namespace {

Eigen::Vector3d NormalFromMoments(const Eigen::Vector3d& sum, const Eigen::Matrix3d& sum_outer, double n,
                                  const Eigen::Vector3d& p, const Eigen::Vector3d& viewpoint,
                                  double max_surface_variation) {
    if (n < 3.0) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d cov = sum_outer / n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
    const double total = lambda.sum();
    // Collinear (second eigenvalue ~ 0) or isotropic neighbourhoods define no plane.
    if (!(total > 0.0) || lambda(1) < 1e-6 * total) return Eigen::Vector3d::Zero();
    if (lambda(0) / total > max_surface_variation) return Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = eig.eigenvectors().col(0).normalized();
    if (normal.dot(viewpoint - p) < 0.0) normal = -normal;
    return normal;
}

}  // namespace

std::vector<std::string> Validate(const NormalConfig& config) {
    std::vector<std::string> errors;
    if (config.neighbours < 3) errors.push_back("normals.neighbours must be at least 3");
    if (!(config.max_radius_m > 0.0)) errors.push_back("normals.max_radius_m must be > 0");
    if (!(config.max_surface_variation > 0.0)) errors.push_back("normals.max_surface_variation must be > 0");
    return errors;
}

Eigen::Vector3d PcaNormal(const std::vector<Eigen::Vector3d>& neighbourhood, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& viewpoint, double max_surface_variation) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    for (const auto& q : neighbourhood) {
        const Eigen::Vector3d d = q - p;  // centred on p for numerical stability far from the origin
        sum += d;
        outer += d * d.transpose();
    }
    return NormalFromMoments(sum, outer, static_cast<double>(neighbourhood.size()), Eigen::Vector3d::Zero(),
                             viewpoint - p, max_surface_variation);
}

std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& points, const KdTree& tree,
                                             const NormalConfig& config, const Eigen::Vector3d& viewpoint) {
    std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
    std::vector<std::uint32_t> indices;
    std::vector<float> d2;
    const double max_d2 = config.max_radius_m * config.max_radius_m;
    for (std::size_t i = 0; i < points.size(); ++i) {
        tree.FindKnn(points[i], static_cast<std::size_t>(config.neighbours), indices, d2);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
        double n = 0.0;
        for (std::size_t k = 0; k < indices.size(); ++k) {
            if (static_cast<double>(d2[k]) > max_d2) break;  // sorted: the rest is farther
            const Eigen::Vector3d d = points[indices[k]] - points[i];
            sum += d;
            outer += d * d.transpose();
            n += 1.0;
        }
        normals[i] = NormalFromMoments(sum, outer, n, Eigen::Vector3d::Zero(), viewpoint - points[i],
                                       config.max_surface_variation);
    }
    return normals;
}

}  // namespace ariadne::registration
