#include "registration/FreeSpace.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ariadne::registration {

std::vector<std::string> Validate(const FreeSpaceConfig& c) {
    std::vector<std::string> errors;
    if (!(c.bin_rad > 0.0 && c.bin_rad <= 0.2))
        errors.emplace_back("free_space.bin_rad must be in (0, 0.2] rad");
    if (!(c.min_range_m >= 0.0)) errors.emplace_back("free_space.min_range_m must be >= 0");
    if (!(c.min_margin_m >= 0.0)) errors.emplace_back("free_space.min_margin_m must be >= 0");
    if (!(c.max_contradiction >= 0.0 && c.max_contradiction <= 1.0))
        errors.emplace_back("free_space.max_contradiction must be in [0, 1]");
    if (c.min_visible_points < 1)
        errors.emplace_back("free_space.min_visible_points must be at least 1");
    return errors;
}

SourceRangeImage::SourceRangeImage(const std::vector<Eigen::Vector3d>& points,
                                   const Eigen::Vector3d& viewpoint, double bin_rad)
    : viewpoint_(viewpoint), bin_rad_(bin_rad) {
    columns_ = static_cast<int>(std::ceil(2.0 * std::numbers::pi / bin_rad_));
    rows_ = static_cast<int>(std::ceil(std::numbers::pi / bin_rad_)) + 1;
    Assign(points, viewpoint);
}

void SourceRangeImage::Assign(const std::vector<Eigen::Vector3d>& points,
                              const Eigen::Vector3d& viewpoint) {
    viewpoint_ = viewpoint;
    max_range_ = 0.0;
    const std::size_t bins = static_cast<std::size_t>(rows_) * static_cast<std::size_t>(columns_);
    nearest_.assign(bins, -1.0F);  // same size: no reallocation after the first scan
    farthest_.assign(bins, -1.0F);
    for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d v = p - viewpoint_;
        const double range = v.norm();
        if (!(range > 1e-6)) continue;
        const std::size_t bin = Bin(v / range);
        const float r = static_cast<float>(range);
        if (nearest_[bin] < 0.0F || r < nearest_[bin]) nearest_[bin] = r;
        farthest_[bin] = std::max(farthest_[bin], r);
        max_range_ = std::max(max_range_, range);
    }
    NearestOfNeighbourhoods();
}

void SourceRangeImage::NearestOfNeighbourhoods() {
    around_.assign(nearest_.size(), -1.0F);
    const auto at = [this](int row, int column) {
        return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
               static_cast<std::size_t>(column);
    };
    for (int row = 0; row < rows_; ++row) {
        for (int column = 0; column < columns_; ++column) {
            if (nearest_[at(row, column)] < 0.0F) continue;  // no return here: nothing known
            float best = nearest_[at(row, column)];
            for (int r = std::max(0, row - 1); r <= std::min(rows_ - 1, row + 1); ++r) {
                for (int dc = -1; dc <= 1; ++dc) {
                    const float n = nearest_[at(r, (column + dc + columns_) % columns_)];
                    if (n >= 0.0F) best = std::min(best, n);  // azimuth wraps around
                }
            }
            around_[at(row, column)] = best;
        }
    }
}

std::size_t SourceRangeImage::Bin(const Eigen::Vector3d& u) const {
    const double azimuth = std::atan2(u.y(), u.x()) + std::numbers::pi;  // [0, 2 pi]
    const double elevation = std::asin(std::clamp(u.z(), -1.0, 1.0)) + 0.5 * std::numbers::pi;
    const int column = std::min(columns_ - 1, static_cast<int>(azimuth / bin_rad_));
    const int row = std::min(rows_ - 1, static_cast<int>(elevation / bin_rad_));
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(column);
}

double SourceRangeImage::NearestAround(const Eigen::Vector3d& direction) const {
    return around_[Bin(direction)];
}

double SourceRangeImage::Farthest(const Eigen::Vector3d& direction) const {
    return farthest_[Bin(direction)];
}

SourceRangeImage::Seen SourceRangeImage::Look(const Eigen::Vector3d& direction) const {
    const std::size_t bin = Bin(direction);
    return {around_[bin], farthest_[bin]};
}

FreeSpaceCheck CheckFreeSpace(const SourceRangeImage& view,
                              const std::vector<Eigen::Vector3d>& target_points,
                              const std::vector<Eigen::Vector3d>& target_normals,
                              const Eigen::Isometry3d& T_target_source, double margin_m,
                              const FreeSpaceConfig& config) {
    FreeSpaceCheck check;
    check.margin_m = margin_m;
    if (!config.enabled) return check;
    const Eigen::Isometry3d T_source_target = T_target_source.inverse();
    const bool planar_only = target_normals.size() == target_points.size();
    for (std::size_t i = 0; i < target_points.size(); ++i) {
        if (planar_only && target_normals[i].squaredNorm() < 0.5) continue;
        const Eigen::Vector3d v = T_source_target * target_points[i] - view.viewpoint();
        const double range = v.norm();
        // Nearer than min_range_m: ignored; beyond every return: hidden (neither test can hold).
        if (range < config.min_range_m || range > view.max_range() + margin_m) continue;
        const SourceRangeImage::Seen seen = view.Look(v / range);
        if (seen.nearest_around_m < 0.0) continue;  // the source saw nothing there
        if (range < seen.nearest_around_m - margin_m)
            ++check.violations;
        else if (range <= seen.farthest_m + margin_m)
            ++check.confirmed;
    }
    const std::size_t visible = check.violations + check.confirmed;
    check.available = visible >= config.min_visible_points;
    if (check.available)
        check.contradiction = static_cast<double>(check.violations) / static_cast<double>(visible);
    return check;
}

}  // namespace ariadne::registration
