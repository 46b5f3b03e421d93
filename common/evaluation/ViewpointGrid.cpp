#include "evaluation/ViewpointGrid.hpp"

#include <limits>

namespace ariadne::evaluation {

ViewpointGrid::ViewpointGrid(const std::vector<Eigen::Vector3d>& viewpoints, double cell_m)
    : points_(viewpoints), cell_m_(cell_m) {
    if (points_.empty()) return;
    lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    hi_ = -lo_;
    for (const Eigen::Vector3d& v : points_) {
        lo_ = lo_.cwiseMin(v);
        hi_ = hi_.cwiseMax(v);
    }
    cols_ = static_cast<int>(std::floor((hi_.x() - lo_.x()) / cell_m_)) + 1;
    rows_ = static_cast<int>(std::floor((hi_.y() - lo_.y()) / cell_m_)) + 1;
    cells_.resize(static_cast<std::size_t>(cols_) * rows_);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const int col = std::min(cols_ - 1, static_cast<int>((points_[i].x() - lo_.x()) / cell_m_));
        const int row = std::min(rows_ - 1, static_cast<int>((points_[i].y() - lo_.y()) / cell_m_));
        cells_[static_cast<std::size_t>(row) * cols_ + col].push_back(
            static_cast<std::uint32_t>(i));
    }
}

bool ViewpointGrid::AnyInFront(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d v((corner & 1) ? hi_.x() : lo_.x(), (corner & 2) ? hi_.y() : lo_.y(),
                                (corner & 4) ? hi_.z() : lo_.z());
        if (n.dot(v - p) > 0.0) return true;
    }
    return false;
}

}  // namespace ariadne::evaluation
