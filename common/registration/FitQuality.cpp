#include "registration/FitQuality.hpp"

#include <algorithm>
#include <cmath>

namespace ariadne::registration {
namespace {

double Median(std::vector<double>& values) {
    if (values.empty()) return 0.0;
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

double Fraction(std::size_t n, std::size_t of) {
    return of == 0 ? 0.0 : static_cast<double>(n) / static_cast<double>(of);
}

}  // namespace

FitQuality EvaluateFit(const std::vector<Eigen::Vector3d>& source_points,
                       const std::vector<Eigen::Vector3d>& source_normals,
                       const CorrespondenceFinder& target, const Eigen::Isometry3d& T,
                       const FitQualityConfig& config) {
    FitQuality q;
    const std::size_t n = source_points.size();
    q.num_source_points = n;
    if (n == 0) return q;
    q.available = true;
    const bool has_normals = source_normals.size() == n;
    std::vector<Eigen::Vector3d> points(n), normals;
    for (std::size_t i = 0; i < n; ++i) points[i] = T * source_points[i];
    if (has_normals) {
        normals.resize(n);
        for (std::size_t i = 0; i < n; ++i) normals[i] = T.linear() * source_normals[i];
    }
    const double d = config.final_distance_m;
    std::vector<Correspondence> inliers, near;
    if (has_normals && config.min_cos_facing > -1.0)
        target.FindFacingCorrespondences(points, normals, d, config.min_cos_facing, inliers);
    else
        target.FindCorrespondences(points, d, inliers);
    target.FindCorrespondences(points, config.near_factor * d, near);
    q.num_inliers = inliers.size();
    q.inlier_fraction = Fraction(inliers.size(), n);
    q.near_fraction = Fraction(near.size(), n);

    std::vector<char> is_inlier(n, 0);
    std::vector<double> residuals, angles;
    std::size_t tight = 0;
    for (const Correspondence& c : inliers) {
        is_inlier[c.source_index] = 1;
        const Eigen::Vector3d v = points[c.source_index] - c.target_point;
        const bool plane = c.target_normal.squaredNorm() > 0.5;
        const double r = plane ? std::abs(c.target_normal.dot(v)) : v.norm();
        residuals.push_back(r);
        tight += r <= config.tight_factor * d ? 1 : 0;
        if (plane && has_normals && normals[c.source_index].squaredNorm() > 0.5) {
            const double cosine = std::clamp(normals[c.source_index].dot(c.target_normal), -1.0, 1.0);
            angles.push_back(std::acos(cosine));
        }
    }
    q.tight_share = Fraction(tight, inliers.size());
    q.median_residual_m = Median(residuals);
    q.median_normal_angle_rad = Median(angles);
    for (const Correspondence& c : near) {
        if (is_inlier[c.source_index] || c.target_normal.squaredNorm() < 0.5) continue;
        const Eigen::Vector3d v = points[c.source_index] - c.target_point;
        const double h = c.target_normal.dot(v);
        const double lateral = (v - h * c.target_normal).norm();
        q.num_in_front += h > d && lateral <= h ? 1 : 0;
    }
    q.in_front_fraction = Fraction(q.num_in_front, n);
    return q;
}

}  // namespace ariadne::registration
