#include "mapping/EdgeIndex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ariadne::mapping {
namespace {

/// floor(v / cell), inline (std::floor is a library call here).
std::int64_t FloorDiv(double v, double cell) {
    const double q = v / cell;
    const auto i = static_cast<std::int64_t>(q);
    return q < static_cast<double>(i) ? i - 1 : i;
}

/// The direction of a-b as a line (either way along) on [0, 2): 0 along +x, 1 along +y, 2 back
/// at +x. Its derivative by the angle (per radian) lies in [1/2, 1], so directions within an
/// angle of each other lie within that angle (taken as a number) of each other, round the circle.
double PseudoAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    Eigen::Vector2d d = b - a;
    if (d.y() < 0.0 || (d.y() == 0.0 && d.x() < 0.0)) d = -d;
    const double sum = std::abs(d.x()) + d.y();
    if (sum == 0.0) return 0.0;
    return d.x() >= 0.0 ? d.y() / sum : 1.0 - d.x() / sum;
}

}  // namespace

template <typename Visit>
void EdgeIndex::ForEachRowRun(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              Visit&& visit) const {
    const double tol = tolerance_m_;
    const Eigen::Vector2d pa = a - origin_;
    const Eigen::Vector2d pb = b - origin_;
    const std::int64_t r_lo =
        std::max<std::int64_t>(0, FloorDiv(std::min(pa.y(), pb.y()) - tol, cell_m_));
    const std::int64_t r_hi =
        std::min<std::int64_t>(rows_ - 1, FloorDiv(std::max(pa.y(), pb.y()) + tol, cell_m_));
    // A short segment (at most 2 x 2 cells) takes every cell of its widened box: a superset, found
    // without clipping it to each row.
    const std::int64_t box_c_lo =
        std::max<std::int64_t>(0, FloorDiv(std::min(pa.x(), pb.x()) - tol, cell_m_));
    const std::int64_t box_c_hi =
        std::min<std::int64_t>(cols_ - 1, FloorDiv(std::max(pa.x(), pb.x()) + tol, cell_m_));
    if (box_c_lo > box_c_hi) return;  // wholly left or right of the grid
    if (r_hi - r_lo <= 1 && box_c_hi - box_c_lo <= 1) {
        for (std::int64_t r = r_lo; r <= r_hi; ++r) {
            visit(static_cast<std::size_t>(r * cols_ + box_c_lo),
                  static_cast<std::size_t>(r * cols_ + box_c_hi));
        }
        return;
    }
    const double dy = pb.y() - pa.y();
    for (std::int64_t r = r_lo; r <= r_hi; ++r) {
        // The part of the segment inside this row's band widened by the tolerance.
        double t0 = 0.0, t1 = 1.0;
        if (std::abs(dy) > 1e-12) {
            t0 = (static_cast<double>(r) * cell_m_ - tol - pa.y()) / dy;
            t1 = (static_cast<double>(r + 1) * cell_m_ + tol - pa.y()) / dy;
            if (t0 > t1) std::swap(t0, t1);
            t0 = std::max(t0, 0.0);
            t1 = std::min(t1, 1.0);
            if (t0 > t1) continue;
        }
        const double x0 = pa.x() + t0 * (pb.x() - pa.x());
        const double x1 = pa.x() + t1 * (pb.x() - pa.x());
        const std::int64_t c_lo =
            std::max<std::int64_t>(0, FloorDiv(std::min(x0, x1) - tol, cell_m_));
        const std::int64_t c_hi =
            std::min<std::int64_t>(cols_ - 1, FloorDiv(std::max(x0, x1) + tol, cell_m_));
        if (c_lo <= c_hi) {
            visit(static_cast<std::size_t>(r * cols_ + c_lo),
                  static_cast<std::size_t>(r * cols_ + c_hi));
        }
    }
}

template <typename Visit>
void EdgeIndex::ForEachCell(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            Visit&& visit) const {
    ForEachRowRun(a, b, [&](std::size_t first, std::size_t last) {
        for (std::size_t c = first; c <= last; ++c) visit(c);
    });
}

EdgeIndex::EdgeIndex(std::vector<geometry::LabeledSegment> edges, double tolerance_m, double cell_m)
    : edges_(std::move(edges)), tolerance_m_(tolerance_m) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const auto& e : edges_) {
        lo = lo.cwiseMin(e.a).cwiseMin(e.b);
        hi = hi.cwiseMax(e.a).cwiseMax(e.b);
    }
    if (edges_.empty()) lo = hi = Eigen::Vector2d::Zero();
    origin_ = lo - Eigen::Vector2d::Constant(tolerance_m_);
    const Eigen::Vector2d extent = (hi - lo).array() + 2.0 * tolerance_m_ + 1e-9;
    const double cells_wanted = 1.0 * static_cast<double>(edges_.size()) + 16.0;
    const double area = extent.x() * extent.y();
    cell_m_ = cell_m > 0.0 ? cell_m : std::sqrt(area / cells_wanted);
    cell_m_ = std::max({cell_m_, 2.0 * tolerance_m_, 1e-6});
    // Long thin extents: never more than 1 << 22 cells.
    while (std::ceil(extent.x() / cell_m_) * std::ceil(extent.y() / cell_m_) > 4194304.0)
        cell_m_ *= 2.0;
    cols_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent.x() / cell_m_)));
    rows_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent.y() / cell_m_)));

    // The cells of every edge are walked once, counting each cell's edges on the way; a counting
    // sort by cell then keeps each cell's edges in ascending order. The counts go two places up,
    // so that after their running sum the fill can use the next cell's count as its cursor.
    const auto cells = static_cast<std::size_t>(cols_ * rows_);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cell_edge;  // (cell, edge)
    std::vector<float> direction(edges_.size());
    cell_edge.reserve(4 * edges_.size());
    cell_start_.assign(cells + 2, 0);
    for (std::size_t i = 0; i < edges_.size(); ++i) {
        direction[i] = static_cast<float>(PseudoAngle(edges_[i].a, edges_[i].b));
        ForEachCell(edges_[i].a, edges_[i].b, [&](std::size_t c) {
            cell_edge.emplace_back(static_cast<std::uint32_t>(c), static_cast<std::uint32_t>(i));
            ++cell_start_[c + 2];
        });
    }
    for (std::size_t c = 2; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    cell_edges_.resize(cell_edge.size());
    cell_directions_.resize(cell_edge.size());
    for (const auto& [c, i] : cell_edge) {
        const std::uint32_t at = cell_start_[c + 1]++;
        cell_directions_[at] = direction[i];
        cell_edges_[at] = i;
    }
    cell_start_.pop_back();
}

std::size_t EdgeIndex::NearAlong(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 double max_angle_rad, std::vector<std::size_t>& buffer) const {
    const auto along = static_cast<float>(PseudoAngle(a, b));
    const auto bound = static_cast<float>(max_angle_rad + 1e-5);  // room for the float rounding
    std::size_t kept = 0;
    ForEachRowRun(a, b, [&](std::size_t first, std::size_t last) {
        // A run of cells in a row lists its edges as one span.
        const std::uint32_t begin = cell_start_[first], end = cell_start_[last + 1];
        if (buffer.size() < kept + (end - begin)) buffer.resize(2 * (kept + end - begin) + 16);
        // Every listed edge is written and kept by advancing past it or not: no branch on the
        // direction test, which goes either way at random.
        std::size_t* const out = buffer.data();
        for (std::uint32_t k = begin; k < end; ++k) {
            const float apart = std::abs(cell_directions_[k] - along);
            out[kept] = cell_edges_[k];
            kept += std::min(apart, 2.0f - apart) <= bound ? 1 : 0;
        }
    });
    return kept;
}

void EdgeIndex::NearUnsorted(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             std::vector<std::size_t>& out) const {
    out.clear();
    ForEachRowRun(a, b, [&](std::size_t first, std::size_t last) {
        out.insert(out.end(), cell_edges_.begin() + cell_start_[first],
                   cell_edges_.begin() + cell_start_[last + 1]);
    });
}

void EdgeIndex::Near(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     std::vector<std::size_t>& out) const {
    NearUnsorted(a, b, out);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

void EdgeIndex::InBox(const Eigen::AlignedBox2d& box, std::vector<std::size_t>& out) const {
    out.clear();
    if (box.isEmpty()) return;
    const Eigen::Vector2d lo = box.min() - origin_, hi = box.max() - origin_;
    const std::int64_t r_lo = std::max<std::int64_t>(0, FloorDiv(lo.y() - tolerance_m_, cell_m_));
    const std::int64_t r_hi =
        std::min<std::int64_t>(rows_ - 1, FloorDiv(hi.y() + tolerance_m_, cell_m_));
    const std::int64_t c_lo = std::max<std::int64_t>(0, FloorDiv(lo.x() - tolerance_m_, cell_m_));
    const std::int64_t c_hi =
        std::min<std::int64_t>(cols_ - 1, FloorDiv(hi.x() + tolerance_m_, cell_m_));
    for (std::int64_t r = r_lo; r <= r_hi; ++r) {
        for (std::int64_t c = c_lo; c <= c_hi; ++c) {
            const auto cell = static_cast<std::size_t>(r * cols_ + c);
            for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
                out.push_back(cell_edges_[k]);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

void EdgeIndex::RayCrossings(const Eigen::Vector2d& p, std::vector<std::size_t>& out) const {
    out.clear();
    const Eigen::Vector2d q = p - origin_;
    const std::int64_t r = FloorDiv(q.y(), cell_m_);
    if (r < 0 || r >= rows_) return;
    const std::int64_t c = std::clamp<std::int64_t>(FloorDiv(q.x(), cell_m_), 0, cols_ - 1);
    // A row's cells are consecutive in the lists: the ray runs towards the side whose cells list
    // fewer edges, which it reads as one span.
    const auto row = static_cast<std::size_t>(r * cols_);
    const auto cell = row + static_cast<std::size_t>(c);
    const std::uint32_t left_end = cell_start_[cell + 1];
    const std::uint32_t right_begin = cell_start_[cell];
    const bool right = cell_start_[row + static_cast<std::size_t>(cols_)] - right_begin <
                       left_end - cell_start_[row];
    const std::uint32_t first = right ? right_begin : cell_start_[row];
    const std::uint32_t last =
        right ? cell_start_[row + static_cast<std::size_t>(cols_)] : left_end;
    for (std::uint32_t j = first; j < last; ++j) {
        const geometry::LabeledSegment& e = edges_[cell_edges_[j]];
        if ((e.a.y() > p.y()) == (e.b.y() > p.y())) continue;
        const double x = e.a.x() + (p.y() - e.a.y()) * (e.b.x() - e.a.x()) / (e.b.y() - e.a.y());
        if (right ? x > p.x() : x < p.x()) out.push_back(cell_edges_[j]);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace ariadne::mapping
