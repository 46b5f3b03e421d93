#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "mission/BoxGeometry.hpp"
#include "mission/MissionConfig.hpp"

namespace ariadne::mission {

/// One scan's view of an object, map frame, m: `bound` holds its returns and what the scan
/// cannot rule out it occupies unseen (scan_processing::SegmentedObject::box), `observed` its
/// returns alone (observed_box).
struct ObjectView {
    geometry::OrientedBox bound;
    geometry::OrientedBox observed;
    /// A view from beyond the scan's object range (scan_processing far_objects): it may narrow
    /// a kept object it overlaps, never add one.
    bool refine_only = false;
};

/// One object of the map: its box (map frame) and how many scans saw it.
struct MappedObject {
    geometry::OrientedBox box;       ///< what it may occupy given every view, map frame, m
    geometry::OrientedBox observed;  ///< least-area box of every view's returns, map frame, m
    int observations = 1;            ///< scans whose views were merged into it
};

/// The 3D objects of every scan in the map frame (docs/algorithms.md, "Object map"). A new view
/// whose bound overlaps a kept object (footprint overlap of at least merge_overlap_ratio of the
/// smaller footprint, and overlapping in z) is merged. The object lies inside every view's
/// bound, and every view's returns are part of it, so the kept box becomes the least-area box
/// holding the overlap of the two bounds and all returns seen so far (IntersectionBox): a view
/// from the side removes what a view from the front could not rule out behind the object. Where
/// the bounds do not overlap (the views contradict each other) the box holds both (UnionBox). A
/// merge that would exceed max_merged_extent_m is refused (both stay). Objects are never
/// removed: the robot must avoid everything any scan saw.
class ObjectMap {
  public:
    explicit ObjectMap(const ObjectMapConfig& config = {}) : config_(config) {}

    /// Adds the object views of one scan (map frame); returns how many were merged into kept
    /// objects.
    std::size_t AddScanObjects(const std::vector<ObjectView>& views_map);
    /// The same for boxes known exactly (bound = observed).
    std::size_t AddScanBoxes(const std::vector<geometry::OrientedBox>& boxes_map);

    const std::vector<MappedObject>& objects() const { return objects_; }
    /// The boxes alone, map frame.
    std::vector<geometry::OrientedBox> Boxes() const;

  private:
    /// `kept` with `view` merged into it, or nothing when they are not one object.
    std::optional<MappedObject> Merged(const MappedObject& kept, const ObjectView& view) const;

    ObjectMapConfig config_;
    std::vector<MappedObject> objects_;
};

/// Overlap of two footprints as a share of the smaller footprint's area (0..1), estimated on a
/// 10 x 10 sample grid of the smaller box.
double FootprintOverlapRatio(const geometry::OrientedBox& a, const geometry::OrientedBox& b);

}  // namespace ariadne::mission
