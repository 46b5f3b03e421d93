#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ariadne::evaluation {

/// Viewpoints (world frame, m) bucketed in square cells of the plane, for visiting them near
/// first from a point. Copies the viewpoints.
class ViewpointGrid {
  public:
    ViewpointGrid(const std::vector<Eigen::Vector3d>& viewpoints, double cell_m);

    /// Calls visit(viewpoint) for every viewpoint whose horizontal distance from p may lie in
    /// [min_m, max_m] (a superset: exact filters are the caller's), ring by ring of cells around
    /// p's cell, nearest rings first; stops as soon as visit returns true and returns true then.
    template <typename Visit>
    bool VisitRings(const Eigen::Vector2d& p, double min_m, double max_m, Visit&& visit) const;

    /// False when no viewpoint can lie on the positive side of the plane n.(x - p) = 0.
    bool AnyInFront(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const;

    bool empty() const { return points_.empty(); }

  private:
    bool VisitCell(int col, int row, auto& visit) const {
        if (col < 0 || row < 0 || col >= cols_ || row >= rows_) return false;
        for (std::uint32_t i : cells_[static_cast<std::size_t>(row) * cols_ + col]) {
            if (visit(points_[i])) return true;
        }
        return false;
    }

    std::vector<Eigen::Vector3d> points_;
    Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();  ///< bounding box of the viewpoints
    Eigen::Vector3d hi_ = Eigen::Vector3d::Zero();
    double cell_m_ = 1.0;
    int cols_ = 0;
    int rows_ = 0;
    std::vector<std::vector<std::uint32_t>> cells_;  ///< viewpoint indices, row-major
};

template <typename Visit>
bool ViewpointGrid::VisitRings(const Eigen::Vector2d& p, double min_m, double max_m,
                               Visit&& visit) const {
    if (points_.empty() || max_m < 0.0) return false;
    const int cx = static_cast<int>(std::floor((p.x() - lo_.x()) / cell_m_));
    const int cy = static_cast<int>(std::floor((p.y() - lo_.y()) / cell_m_));
    // A viewpoint r rings away is at most (r + 1) sqrt(2) cells away and at least r - 1.
    const int first = std::max(0, static_cast<int>(std::floor(min_m / (cell_m_ * M_SQRT2))) - 1);
    const int reach = std::max({cx, cy, cols_ - 1 - cx, rows_ - 1 - cy});  // the farthest cell
    const int last = std::min(reach, static_cast<int>(std::ceil(max_m / cell_m_)) + 1);
    for (int r = first; r <= last; ++r) {
        if (r == 0) {
            if (VisitCell(cx, cy, visit)) return true;
            continue;
        }
        for (int col = std::max(cx - r, 0); col <= std::min(cx + r, cols_ - 1); ++col) {
            if (VisitCell(col, cy - r, visit) || VisitCell(col, cy + r, visit)) return true;
        }
        for (int row = std::max(cy - r + 1, 0); row <= std::min(cy + r - 1, rows_ - 1); ++row) {
            if (VisitCell(cx - r, row, visit) || VisitCell(cx + r, row, visit)) return true;
        }
    }
    return false;
}

}  // namespace ariadne::evaluation
