#include "registration/FreeSpace.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ariadne::registration {

std::vector<std::string> Validate(const FreeSpaceConfig& c) {
    std::vector<std::string> errors;
    if (!(c.bin_rad > 0.0 && c.bin_rad <= 0.2))
        errors.emplace_back("free_space.bin_rad must be in (0, 0.2] rad");
    if (!(c.margin_m > 0.0)) errors.emplace_back("free_space.margin_m must be > 0");
    if (!(c.min_range_m >= 0.0)) errors.emplace_back("free_space.min_range_m must be >= 0");
    if (!(c.max_violation_fraction >= 0.0 && c.max_violation_fraction <= 1.0))
        errors.emplace_back("free_space.max_violation_fraction must be in [0, 1]");
    return errors;
}

SourceRangeImage::SourceRangeImage(const std::vector<Eigen::Vector3d>& points,
                                   const Eigen::Vector3d& viewpoint, double bin_rad)
    : viewpoint_(viewpoint), bin_rad_(bin_rad) {
    columns_ = static_cast<int>(std::ceil(2.0 * std::numbers::pi / bin_rad_));
    rows_ = static_cast<int>(std::ceil(std::numbers::pi / bin_rad_)) + 1;
    nearest_.assign(static_cast<std::size_t>(rows_ * columns_), -1.0F);
    farthest_ = nearest_;
    for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d v = p - viewpoint_;
        const double range = v.norm();
        if (!(range > 1e-6)) continue;
        int row = 0, column = 0;
        const std::size_t bin = static_cast<std::size_t>(Bin(v / range, row, column));
        const float r = static_cast<float>(range);
        if (nearest_[bin] < 0.0F || r < nearest_[bin]) nearest_[bin] = r;
        farthest_[bin] = std::max(farthest_[bin], r);
    }
    around_.assign(nearest_.size(), -1.0F);
    for (int row = 0; row < rows_; ++row) {
        for (int column = 0; column < columns_; ++column) {
            const std::size_t index = static_cast<std::size_t>(row * columns_ + column);
            if (nearest_[index] < 0.0F) continue;  // no return here: nothing known
            float best = nearest_[index];
            for (int dr = -1; dr <= 1; ++dr) {
                const int r = row + dr;
                if (r < 0 || r >= rows_) continue;
                for (int dc = -1; dc <= 1; ++dc) {
                    const int c = (column + dc + columns_) % columns_;  // azimuth wraps
                    const float n = nearest_[static_cast<std::size_t>(r * columns_ + c)];
                    if (n >= 0.0F) best = std::min(best, n);
                }
            }
            around_[index] = best;
        }
    }
}

int SourceRangeImage::Bin(const Eigen::Vector3d& u, int& row, int& column) const {
    const double azimuth = std::atan2(u.y(), u.x()) + std::numbers::pi;        // [0, 2 pi]
    const double elevation = std::asin(std::clamp(u.z(), -1.0, 1.0)) + 0.5 * std::numbers::pi;
    column = std::min(columns_ - 1, static_cast<int>(azimuth / bin_rad_));
    row = std::min(rows_ - 1, static_cast<int>(elevation / bin_rad_));
    return row * columns_ + column;
}

double SourceRangeImage::NearestAround(const Eigen::Vector3d& direction) const {
    int row = 0, column = 0;
    return around_[static_cast<std::size_t>(Bin(direction, row, column))];
}

double SourceRangeImage::Farthest(const Eigen::Vector3d& direction) const {
    int row = 0, column = 0;
    return farthest_[static_cast<std::size_t>(Bin(direction, row, column))];
}

FreeSpaceCheck CheckFreeSpace(const SourceRangeImage& view,
                              const std::vector<Eigen::Vector3d>& target_points,
                              const std::vector<Eigen::Vector3d>& target_normals,
                              const Eigen::Isometry3d& T_target_source,
                              const FreeSpaceConfig& config) {
    FreeSpaceCheck check;
    if (!config.enabled) return check;
    const Eigen::Isometry3d T_source_target = T_target_source.inverse();
    const bool planar_only = target_normals.size() == target_points.size();
    for (std::size_t i = 0; i < target_points.size(); ++i) {
        if (planar_only && target_normals[i].squaredNorm() < 0.5) continue;
        const Eigen::Vector3d v = T_source_target * target_points[i] - view.viewpoint();
        const double range = v.norm();
        if (range < config.min_range_m) continue;
        const Eigen::Vector3d u = v / range;
        const double seen = view.NearestAround(u);
        if (seen < 0.0) continue;
        ++check.points_in_view;
        if (range < seen - config.margin_m)
            ++check.violations;
        else if (range <= view.Farthest(u) + config.margin_m)
            ++check.confirmed;
    }
    const std::size_t visible = check.violations + check.confirmed;
    check.contradiction = visible == 0 ? 0.0
                                       : static_cast<double>(check.violations) /
                                             static_cast<double>(visible);
    check.available = check.points_in_view >= config.min_points_in_view;
    check.violation_fraction =
        check.points_in_view == 0 ? 0.0
                                  : static_cast<double>(check.violations) /
                                        static_cast<double>(check.points_in_view);
    return check;
}

}  // namespace ariadne::registration
