#include "planning/EdgeGrid.hpp"

#include <algorithm>
#include <cmath>

namespace ariadne::planning {
namespace {

// The x extent of segment e within the horizontal band [y_lo, y_hi].
std::pair<double, double> XExtentInBand(const geometry::LabeledSegment& e, double y_lo,
                                        double y_hi) {
    const double ymin = std::min(e.a.y(), e.b.y()), ymax = std::max(e.a.y(), e.b.y());
    const double xmin = std::min(e.a.x(), e.b.x()), xmax = std::max(e.a.x(), e.b.x());
    const double dy = e.b.y() - e.a.y();
    if (std::abs(dy) <= 1e-12 * (1.0 + std::abs(ymax))) return {xmin, xmax};
    const double ya = std::clamp(y_lo, ymin, ymax), yb = std::clamp(y_hi, ymin, ymax);
    const double slope = (e.b.x() - e.a.x()) / dy;
    const double xa = std::clamp(e.a.x() + (ya - e.a.y()) * slope, xmin, xmax);
    const double xb = std::clamp(e.a.x() + (yb - e.a.y()) * slope, xmin, xmax);
    return {std::min(xa, xb), std::max(xa, xb)};
}

// The same crossing rule as geometry::PointInRing: the edge straddles y and lies right of x.
bool CrossesRayRight(const geometry::LabeledSegment& e, const Eigen::Vector2d& p) {
    const Eigen::Vector2d& a = e.a;
    const Eigen::Vector2d& b = e.b;
    return (a.y() > p.y()) != (b.y() > p.y()) &&
           p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x();
}

}  // namespace

EdgeGrid::EdgeGrid(std::vector<geometry::LabeledSegment> edges, double cell_size_m,
                   std::size_t max_cells)
    : edges_(std::move(edges)), stamp_(edges_.size(), 0) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(0.0), hi = Eigen::Vector2d::Constant(1.0);
    if (!edges_.empty()) {
        lo = hi = edges_.front().a;
        for (const auto& e : edges_) {
            lo = lo.cwiseMin(e.a).cwiseMin(e.b);
            hi = hi.cwiseMax(e.a).cwiseMax(e.b);
        }
    }
    const double pad = 1e-6 + 1e-9 * (hi - lo).maxCoeff();
    origin_ = lo - Eigen::Vector2d::Constant(pad);
    const Eigen::Vector2d size = (hi - lo).cwiseMax(1e-3) + Eigen::Vector2d::Constant(2 * pad);
    const double area = size.x() * size.y();
    double cell =
        cell_size_m > 0.0
            ? cell_size_m
            : std::sqrt(area / static_cast<double>(std::max<std::size_t>(1, edges_.size())));
    cell =
        std::max(cell, std::sqrt(area / static_cast<double>(std::max<std::size_t>(1, max_cells))));
    cell_m_ = cell;
    cols_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell)));
    rows_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell)));
    Register();
    ClassifyCells();
}

int EdgeGrid::ColOf(double x) const {
    const double c = std::floor((x - origin_.x()) / cell_m_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cols_ - 1)));
}

int EdgeGrid::RowOf(double y) const {
    const double r = std::floor((y - origin_.y()) / cell_m_);
    return static_cast<int>(std::clamp(r, 0.0, static_cast<double>(rows_ - 1)));
}

std::uint32_t EdgeGrid::NextStamp() const {
    if (++query_ == 0) {  // wrapped around: old stamps could collide
        std::fill(stamp_.begin(), stamp_.end(), 0);
        query_ = 1;
    }
    return query_;
}

// Conservative rasterisation: every cell the segment touches, row band by row band, padded by
// a tolerance so that rounding never drops a cell the point-in-map test relies on.
void EdgeGrid::Register() {
    const std::size_t num_cells = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
    const double eps = 1e-9 * (1.0 + cell_m_ * std::max(cols_, rows_));
    const auto for_each_cell = [&](const geometry::LabeledSegment& e, auto&& f) {
        const int r0 = RowOf(std::min(e.a.y(), e.b.y()) - eps);
        const int r1 = RowOf(std::max(e.a.y(), e.b.y()) + eps);
        for (int r = r0; r <= r1; ++r) {
            const double y_lo = origin_.y() + r * cell_m_;
            const auto [x_lo, x_hi] = XExtentInBand(e, y_lo - eps, y_lo + cell_m_ + eps);
            for (int c = ColOf(x_lo - eps); c <= ColOf(x_hi + eps); ++c) f(Index(c, r));
        }
    };
    std::vector<std::uint32_t> count(num_cells + 1, 0);
    for (const auto& e : edges_) for_each_cell(e, [&](std::size_t cell) { ++count[cell + 1]; });
    for (std::size_t i = 0; i < num_cells; ++i) count[i + 1] += count[i];
    cell_begin_ = count;
    cell_edges_.resize(count.back());
    for (std::size_t i = 0; i < edges_.size(); ++i) {
        for_each_cell(edges_[i], [&](std::size_t cell) {
            cell_edges_[count[cell]++] = static_cast<std::uint32_t>(i);
        });
    }
}

// Cells without edges are wholly inside or outside: one sweep per row along its centre line
// decides all of them (crossing parity, as in Contains).
void EdgeGrid::ClassifyCells() {
    state_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_),
                  Cell::kOutside);
    std::vector<double> crossings;
    for (int r = 0; r < rows_; ++r) {
        const double y = origin_.y() + (r + 0.5) * cell_m_;
        crossings.clear();
        ForEachEdgeIn(
            Eigen::Vector2d(origin_.x(), y), Eigen::Vector2d(origin_.x() + cols_ * cell_m_, y),
            [&](std::size_t i) {
                const auto& e = edges_[i];
                if ((e.a.y() > y) != (e.b.y() > y)) {
                    crossings.push_back((e.b.x() - e.a.x()) * (y - e.a.y()) / (e.b.y() - e.a.y()) +
                                        e.a.x());
                }
            });
        std::sort(crossings.begin(), crossings.end());
        std::size_t left = 0;  // crossings at or left of the cell centre
        for (int c = 0; c < cols_; ++c) {
            const std::size_t cell = Index(c, r);
            const double x = origin_.x() + (c + 0.5) * cell_m_;
            while (left < crossings.size() && crossings[left] <= x) ++left;
            if (cell_begin_[cell + 1] > cell_begin_[cell]) {
                state_[cell] = Cell::kBoundary;
            } else if ((crossings.size() - left) % 2 == 1) {
                state_[cell] = Cell::kInside;
            }
        }
    }
}

bool EdgeGrid::Contains(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d rel = p - origin_;
    if (!(rel.x() >= 0.0 && rel.y() >= 0.0 && rel.x() < cols_ * cell_m_ &&
          rel.y() < rows_ * cell_m_)) {
        return false;
    }
    const Cell state = CellState(ColOf(p.x()), RowOf(p.y()));
    if (state != Cell::kBoundary) return state == Cell::kInside;
    bool inside = false;
    ForEachEdgeIn(p, Eigen::Vector2d(origin_.x() + cols_ * cell_m_, p.y()), [&](std::size_t i) {
        if (CrossesRayRight(edges_[i], p)) inside = !inside;
    });
    return inside;
}

bool EdgeGrid::AnyEdgeWithin(const Eigen::Vector2d& p, double radius_m) const {
    bool found = false;
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(radius_m);
    ForEachEdgeIn(p - r, p + r, [&](std::size_t i) {
        found = geometry::DistanceToSegment(p, edges_[i].a, edges_[i].b) < radius_m;
        return !found;
    });
    return found;
}

bool EdgeGrid::AnyEdgeIntersects(const geometry::OrientedBox& footprint) const {
    const auto corners = geometry::FootprintCorners(footprint);
    Eigen::Vector2d lo = corners[0], hi = corners[0];
    for (const auto& c : corners) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
    }
    bool found = false;
    ForEachEdgeIn(lo, hi, [&](std::size_t i) {
        found = geometry::FootprintIntersectsSegment(footprint, edges_[i].a, edges_[i].b);
        return !found;
    });
    return found;
}

std::vector<geometry::LabeledSegment> SliceEdges(
    const std::vector<geometry::LabeledPolygon>& polygons) {
    std::vector<geometry::LabeledSegment> edges;
    for (const auto& polygon : polygons) {
        const auto e = geometry::Edges(polygon);
        edges.insert(edges.end(), e.begin(), e.end());
    }
    return edges;
}

}  // namespace ariadne::planning
