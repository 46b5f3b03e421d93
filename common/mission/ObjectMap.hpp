#pragma once

#include <cstddef>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "mission/MissionConfig.hpp"

namespace ariadne::mission {

/// One object of the map: its box (map frame) and how many scans saw it.
struct MappedObject {
    geometry::OrientedBox box;  ///< map frame, m
    int observations = 1;       ///< scans whose boxes were merged into it
};

/// The 3D objects of every scan in the map frame. A new box that overlaps a kept one (footprint
/// overlap of at least merge_overlap_ratio of the smaller footprint, and overlapping in z) is
/// merged: the kept box grows to the union's bounding box in its own orientation, unless that
/// would exceed max_merged_extent_m (then both stay). Boxes are never removed: the robot must
/// avoid everything any scan saw.
class ObjectMap {
  public:
    explicit ObjectMap(const ObjectMapConfig& config = {}) : config_(config) {}

    /// Adds the boxes of one scan (map frame); returns how many were merged into kept ones.
    std::size_t AddScanBoxes(const std::vector<geometry::OrientedBox>& boxes_map);

    const std::vector<MappedObject>& objects() const { return objects_; }
    /// The boxes alone, map frame.
    std::vector<geometry::OrientedBox> Boxes() const;

  private:
    ObjectMapConfig config_;
    std::vector<MappedObject> objects_;
};

/// Overlap of two footprints as a share of the smaller footprint's area (0..1), estimated on a
/// 10 x 10 sample grid of the smaller box.
double FootprintOverlapRatio(const geometry::OrientedBox& a, const geometry::OrientedBox& b);

/// The smallest box in `a`'s orientation that holds both footprints and both z ranges.
geometry::OrientedBox UnionInFrameOf(const geometry::OrientedBox& a,
                                     const geometry::OrientedBox& b);

/// The box of least footprint area, in any orientation, that holds both footprints and both z
/// ranges (one side of the least-area rectangle around a point set lies along an edge of its
/// convex hull, so every direction between two of the eight corners is tried). Ties keep `a`'s
/// orientation. Growing in `a`'s own frame instead inflates a box with every view that sees the
/// object at another yaw: two 0.6 m squares 35 deg apart give 0.70 m^2 there, 0.57 m^2 here.
geometry::OrientedBox UnionBox(const geometry::OrientedBox& a, const geometry::OrientedBox& b);

}  // namespace ariadne::mission
