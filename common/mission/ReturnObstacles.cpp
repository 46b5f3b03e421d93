#include "mission/ReturnObstacles.hpp"

#include <cmath>

namespace ariadne::mission {

std::vector<std::string> Validate(const ReturnObstacleConfig& config) {
    std::vector<std::string> errors;
    if (!(config.cell_m > 0.0 && std::isfinite(config.cell_m))) {
        errors.push_back("return_obstacles.cell_m must be > 0");
    }
    if (!(config.z_min_m < config.z_max_m)) {
        errors.push_back("return_obstacles.z_min_m must be below z_max_m");
    }
    if (!(config.max_range_m > 0.0)) errors.push_back("return_obstacles.max_range_m must be > 0");
    if (!(config.hit_log_odds > 0.0 && std::isfinite(config.hit_log_odds))) {
        errors.push_back("return_obstacles.hit_log_odds must be finite and > 0");
    }
    if (!(config.pass_log_odds > 0.0 && std::isfinite(config.pass_log_odds))) {
        errors.push_back("return_obstacles.pass_log_odds must be finite and > 0");
    }
    return errors;
}

void ReturnObstacles::AddScan(const geometry::PointCloud& cloud_map,
                              const Eigen::Vector2d& scanner_xy) {
    if (!config_.enabled) return;
    ++scans_;
    const double r2 = config_.max_range_m * config_.max_range_m;
    for (const Eigen::Vector3d& p : cloud_map.points) {
        if (p.z() < config_.z_min_m || p.z() > config_.z_max_m) continue;
        if ((p.head<2>() - scanner_xy).squaredNorm() > r2) continue;
        const auto ix = static_cast<std::int64_t>(std::floor(p.x() / config_.cell_m));
        const auto iy = static_cast<std::int64_t>(std::floor(p.y() / config_.cell_m));
        Cell& c = cells_[(ix << 32) ^ (iy & 0xffffffff)];
        c.sum += p.head<2>();
        c.sum_z += p.z();
        ++c.count;
        if (c.hit_by != scans_) {
            c.hit_by = scans_;
            ++c.hit_scans;
        }
    }
}

bool ReturnObstacles::Obstacle(const Cell& cell) const {
    return !config_.forget_seen_through ||
           config_.hit_log_odds * cell.hit_scans > config_.pass_log_odds * cell.pass_scans;
}

std::size_t ReturnObstacles::CountSeenThrough(const SeenFreeSpace& seen) {
    if (!config_.enabled || !config_.forget_seen_through) return 0;
    std::size_t forgotten = 0;
    for (auto& [key, cell] : cells_) {
        if (cell.tested_up_to >= seen.NumScans()) continue;
        const bool was = Obstacle(cell);
        const Eigen::Vector2d xy = cell.sum / cell.count;
        cell.pass_scans += seen.CountFree({xy.x(), xy.y(), cell.sum_z / cell.count},
                                          cell.tested_up_to);
        cell.tested_up_to = seen.NumScans();
        forgotten += was && !Obstacle(cell);
    }
    return forgotten;
}

std::size_t ReturnObstacles::NumForgotten() const {
    std::size_t n = 0;
    for (const auto& [key, cell] : cells_) n += !Obstacle(cell);
    return n;
}

std::vector<geometry::LabeledSegment> ReturnObstacles::Segments() const {
    constexpr double kHalfLengthM = 0.005;
    std::vector<geometry::LabeledSegment> out;
    out.reserve(cells_.size());
    for (const auto& [key, cell] : cells_) {
        if (!Obstacle(cell)) continue;
        const Eigen::Vector2d m = cell.sum / cell.count;
        out.push_back({m - Eigen::Vector2d(kHalfLengthM, 0.0), m + Eigen::Vector2d(kHalfLengthM, 0.0),
                       geometry::EdgeLabel::kSeen});
    }
    return out;
}

}  // namespace ariadne::mission
