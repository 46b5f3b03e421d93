#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/Polygon2.hpp"

namespace ariadne::mapping {

/// A uniform grid over labelled segments (map frame, m) answering "which segments pass within
/// `tolerance_m` of this segment?" in time proportional to the cells the query crosses. Owns a
/// copy of the segments. Immutable after construction, so concurrent queries are safe.
class EdgeIndex {
  public:
    /// Indexes `edges`; cell_m <= 0 picks a cell size from the edges' extent and count.
    EdgeIndex(std::vector<geometry::LabeledSegment> edges, double tolerance_m, double cell_m = 0.0);

    /// Replaces `out` with the sorted, distinct indices of the edges whose widened cells meet the
    /// widened query a-b: a superset of the edges within tolerance_m of it. `out` is a scratch
    /// buffer the caller reuses across queries.
    void Near(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
              std::vector<std::size_t>& out) const;

    /// As Near, but the indices come in no particular order and an edge listed in several of the
    /// cells comes once per cell: for callers to whom repeats do not matter.
    void NearUnsorted(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      std::vector<std::size_t>& out) const;

    /// As NearUnsorted, but only edges whose direction lies within max_angle_rad of a-b's, either
    /// way along (a superset of those: the test is on a pseudo-angle that never changes faster
    /// than the angle). Edges of no length may come or not. Writes them to the front of `buffer`
    /// and returns how many: the buffer is grown when needed and never shrunk or cleared, so a
    /// caller reusing it pays for no clearing, and the filter runs without a branch on its test.
    std::size_t NearAlong(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double max_angle_rad,
                          std::vector<std::size_t>& buffer) const;

    /// Replaces `out` with the sorted, distinct indices of the edges listed in the cells that the
    /// box (grown by tolerance_m) overlaps: a superset of the edges meeting the box.
    void InBox(const Eigen::AlignedBox2d& box, std::vector<std::size_t>& out) const;

    /// Replaces `out` with the sorted, distinct indices of the edges that cross the horizontal ray
    /// from p towards one side (-x or +x: the one whose cells in p's row list fewer edges, p's own
    /// cell counted on both sides) of the grid: edges with exactly one end above
    /// p.y whose crossing lies beyond p in that direction. For a point on no edge of a closed
    /// ring, the parity of the ring's crossings says whether the ring holds the point.
    void RayCrossings(const Eigen::Vector2d& p, std::vector<std::size_t>& out) const;

    const std::vector<geometry::LabeledSegment>& edges() const { return edges_; }
    double cell_m() const { return cell_m_; }

  private:
    /// Calls visit(first cell, last cell) for every run of cells in one row that the widened
    /// segment a-b may touch: rows in ascending order, each run's cells consecutive.
    template <typename Visit>
    void ForEachRowRun(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) const;

    /// Calls visit(cell index) for every cell the widened segment a-b may touch.
    template <typename Visit>
    void ForEachCell(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) const;

    std::vector<geometry::LabeledSegment> edges_;
    double tolerance_m_ = 0.0;
    double cell_m_ = 1.0;
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    std::int64_t cols_ = 0;
    std::int64_t rows_ = 0;
    std::vector<std::uint32_t> cell_start_;  ///< CSR offsets into cell_edges_, size cells + 1
    std::vector<std::uint32_t> cell_edges_;
    std::vector<float> cell_directions_;  ///< the pseudo-angle of each cell_edges_ entry's edge
};

}  // namespace ariadne::mapping
