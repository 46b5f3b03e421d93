#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::planning {

/// A uniform grid (bucket index) over the edges of one slice: behind ray casting, point-in-map
/// tests, clearance and footprint checks and the candidate draw. Map frame, metres. Owns a copy
/// of the edges. Queries stamp edges to visit each once, so one grid serves one thread.
class EdgeGrid {
  public:
    /// Whether a cell lies wholly outside the map, wholly inside, or is crossed by an edge.
    enum class Cell : std::uint8_t { kOutside = 0, kInside = 1, kBoundary = 2 };

    /// Indexes the edges; cell_size_m <= 0 picks about one cell per edge (at most max_cells).
    explicit EdgeGrid(std::vector<geometry::LabeledSegment> edges, double cell_size_m = 0.0,
                      std::size_t max_cells = 4'000'000);

    const std::vector<geometry::LabeledSegment>& Edges() const { return edges_; }
    double CellSize() const { return cell_m_; }
    int Cols() const { return cols_; }
    int Rows() const { return rows_; }
    Eigen::Vector2d Origin() const { return origin_; }
    Cell CellState(int col, int row) const { return state_[Index(col, row)]; }

    /// Calls visit(edge_index) once for each edge listed in a cell overlapping [lo, hi]; a visitor
    /// returning bool stops the walk by returning false.
    template <typename Visit>
    void ForEachEdgeIn(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Visit&& visit) const;

    /// Even-odd point-in-map test over every ring (inside an outer ring, outside its holes).
    bool Contains(const Eigen::Vector2d& p) const;

    /// True when some edge comes closer to p than radius_m.
    bool AnyEdgeWithin(const Eigen::Vector2d& p, double radius_m) const;

    /// True when some edge crosses or touches the box's footprint.
    bool AnyEdgeIntersects(const geometry::OrientedBox& footprint) const;

  private:
    std::size_t Index(int col, int row) const {
        return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
               static_cast<std::size_t>(col);
    }
    int ColOf(double x) const;
    int RowOf(double y) const;
    std::uint32_t NextStamp() const;
    void Register();
    void ClassifyCells();

    std::vector<geometry::LabeledSegment> edges_;
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    double cell_m_ = 1.0;
    int cols_ = 1;
    int rows_ = 1;
    std::vector<std::uint32_t> cell_begin_;  // CSR offsets, size cols * rows + 1
    std::vector<std::uint32_t> cell_edges_;  // edge indices per cell
    std::vector<Cell> state_;
    mutable std::vector<std::uint32_t> stamp_;  // per edge: last query that visited it
    mutable std::uint32_t query_ = 0;
};

template <typename Visit>
void EdgeGrid::ForEachEdgeIn(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                             Visit&& visit) const {
    const std::uint32_t stamp = NextStamp();
    const int c0 = ColOf(lo.x()), c1 = ColOf(hi.x());
    const int r0 = RowOf(lo.y()), r1 = RowOf(hi.y());
    for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
            const std::size_t cell = Index(c, r);
            for (std::uint32_t k = cell_begin_[cell]; k < cell_begin_[cell + 1]; ++k) {
                const std::uint32_t e = cell_edges_[k];
                if (stamp_[e] == stamp) continue;
                stamp_[e] = stamp;
                if constexpr (std::is_same_v<decltype(visit(std::size_t{})), bool>) {
                    if (!visit(static_cast<std::size_t>(e))) return;
                } else {
                    visit(static_cast<std::size_t>(e));
                }
            }
        }
    }
}

/// All edges of all polygons of a slice, outer rings and holes.
std::vector<geometry::LabeledSegment> SliceEdges(
    const std::vector<geometry::LabeledPolygon>& polygons);

}  // namespace ariadne::planning
