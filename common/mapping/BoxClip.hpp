#pragma once

#include <cstddef>
#include <polyclipping/clipper.hpp>
#include <vector>

namespace ariadne::mapping {

/// An axis-aligned box on Clipper's integer grid, [x0, x1] x [y0, y1].
struct GridBox {
    ClipperLib::cInt x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// A closed path on the integer grid, prepared to be clipped to many small boxes: its vertices
/// are kept in chunks with their boxes, so that a chunk lying wholly beyond one side of a box is
/// skipped in one test.
class BoxClipPath {
  public:
    explicit BoxClipPath(ClipperLib::Path path);

    /// A closed path with the same winding number as this one at every point inside `box`
    /// (Sutherland-Hodgman, one side at a time, after replacing runs of vertices beyond one side
    /// by one segment, which stays beyond that side). The crossings with the box's sides are
    /// rounded to the grid; the stretches the clip adds run along the box's sides. Empty when the
    /// path does not enter the box; the path itself when it lies inside.
    ClipperLib::Path Clip(const GridBox& box) const;

    const ClipperLib::Path& path() const { return path_; }

  private:
    static constexpr std::size_t kChunk = 16;
    ClipperLib::Path path_;
    GridBox bounds_;
    std::vector<GridBox> chunks_;  ///< chunk c holds vertices [c kChunk, (c + 1) kChunk)
};

}  // namespace ariadne::mapping
