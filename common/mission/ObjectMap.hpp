#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "mission/BoxGeometry.hpp"
#include "mission/ConvexRegion.hpp"
#include "mission/MissionConfig.hpp"
#include "mission/SeenFreeSpace.hpp"

namespace ariadne::mission {

/// One scan's view of an object, map frame, m: `bound` holds its returns and what the scan
/// cannot rule out it occupies unseen (scan_processing::SegmentedObject::box), `observed` its
/// returns alone (observed_box).
struct ObjectView {
    geometry::OrientedBox bound;
    geometry::OrientedBox observed;
    /// The convex hull of its returns' footprint, grown by the box margin (map frame, m);
    /// empty: the observed box's corners stand for it.
    std::vector<Eigen::Vector2d> observed_hull_m;
    /// A view from beyond the scan's object range (scan_processing far_objects): it may narrow
    /// a kept object it overlaps, never add one.
    bool refine_only = false;
};

/// One object of the map: its box (map frame) and how many scans saw it.
struct MappedObject {
    geometry::OrientedBox box;       ///< what it may occupy given every view, map frame, m
    geometry::OrientedBox observed;  ///< least-area box of every view's returns, map frame, m
    /// Convex hull of every view's returns (ObjectView::observed_hull_m), map frame, m. Kept as
    /// a hull, not a box: the box of boxes of views at other headings grows with every merge
    /// (office_floor: a desk and chair of 1.6 x 1.5 m became a 2.3 x 2.0 m box 32 deg askew
    /// over 4 views, closing over the robot, docs/mission.md).
    std::vector<Eigen::Vector2d> observed_hull_m;
    /// What it may occupy given every view, as a convex polygon (map frame, m): the overlap of
    /// the views' bounds with the returns' hull, free discs cut off. `box` is its least-area box.
    ConvexRegion region_m;
    int observations = 1;            ///< scans whose views were merged into it
};

/// The 3D objects of every scan in the map frame (docs/algorithms.md, "Object map"). A new view
/// whose bound overlaps a kept object (footprint overlap of at least merge_overlap_ratio of the
/// smaller footprint, and overlapping in z) is merged. The object lies inside every view's
/// bound, and every view's returns are part of it, so the kept region becomes the hull of the
/// overlap of the region with the new bound and of all returns seen so far, and the box its
/// least-area box: a view from the side removes what a view from the front could not rule out
/// behind the object. Where the bound misses the region and the box (the views contradict each
/// other) the region holds both. A merge that would exceed max_merged_extent_m is refused
/// (both stay). Free discs cut what no scan could rule out; objects are never removed.
class ObjectMap {
  public:
    explicit ObjectMap(const ObjectMapConfig& config = {}) : config_(config) {}

    /// Adds the object views of one scan (map frame); returns how many were merged into kept
    /// objects.
    std::size_t AddScanObjects(const std::vector<ObjectView>& views_map);
    /// The same for boxes known exactly (bound = observed).
    std::size_t AddScanBoxes(const std::vector<geometry::OrientedBox>& boxes_map);
    /// A disc of the floor known free up to the robot's height (map frame, m): where the robot
    /// stood to scan, with room to turn. What a box claims there only because no scan could
    /// rule it out is cut off (CarveDisc, holding the object's observed box), now and from
    /// every object added later: a box grown by a later view can no longer close over the
    /// place the robot stands on (office_floor, docs/mission.md).
    void AddFreeDisc(const Eigen::Vector2d& center_m, double radius_m);

    /// Cuts from every object's region what the scans saw through (SeenFreeSpace): the square
    /// cells (cell_m wide) of the region outside its returns' hull whose column, from the higher
    /// of z_min_m and the object's bottom to the lower of z_max_m and its top, was seen free.
    /// The region becomes its overlap with the hull of the returns and the cells left, the box
    /// that overlap's least-area box: a view from beyond a door jamb can no longer claim the
    /// doorway that a view through the door saw empty. Objects are never removed. Returns how
    /// many regions shrank.
    std::size_t CarveSeenFree(const SeenFreeSpace& seen, double cell_m, double z_min_m,
                              double z_max_m);

    const std::vector<MappedObject>& objects() const { return objects_; }
    /// The boxes alone, map frame.
    std::vector<geometry::OrientedBox> Boxes() const;
    /// The footprint polygon (MappedObject::region_m) of every object whose box overlaps the
    /// height band (0, height_m), map frame.
    std::vector<ConvexRegion> Footprints(double height_m) const;

  private:
    /// `kept` with `view` merged into it, or nothing when they are not one object.
    std::optional<MappedObject> Merged(const MappedObject& kept, const ObjectView& view) const;

    /// The object of a view no kept object takes.
    static MappedObject NewObject(const ObjectView& view);
    /// `object`'s region (and box) with every free disc cut off.
    void Carve(MappedObject& object) const;
    /// The same with the given discs (centre, radius; map frame, m).
    static void CarveWith(MappedObject& object,
                          const std::vector<std::pair<Eigen::Vector2d, double>>& discs);

    ObjectMapConfig config_;
    std::vector<MappedObject> objects_;
    std::vector<std::pair<Eigen::Vector2d, double>> free_discs_;  // centre (map, m), radius (m)
};

/// Overlap of two footprints as a share of the smaller footprint's area (0..1), estimated on a
/// 10 x 10 sample grid of the smaller box.
double FootprintOverlapRatio(const geometry::OrientedBox& a, const geometry::OrientedBox& b);

}  // namespace ariadne::mission
