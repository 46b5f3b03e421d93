#include "mission/ObjectMap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "geometry/ConvexHull.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::mission {

double FootprintOverlapRatio(const geometry::OrientedBox& a, const geometry::OrientedBox& b) {
    if (!geometry::FootprintsOverlap(a, b)) return 0.0;
    const bool a_smaller = geometry::FootprintArea(a) <= geometry::FootprintArea(b);
    const geometry::OrientedBox& small = a_smaller ? a : b;
    const geometry::OrientedBox& large = a_smaller ? b : a;
    const Eigen::Vector2d ax(std::cos(small.yaw_rad), std::sin(small.yaw_rad));
    const Eigen::Vector2d ay(-ax.y(), ax.x());
    constexpr int kSamples = 10;
    int inside = 0;
    const double z = 0.5 * (large.z_min_m + large.z_max_m);
    for (int i = 0; i < kSamples; ++i) {
        for (int j = 0; j < kSamples; ++j) {
            const double u = (2.0 * (i + 0.5) / kSamples - 1.0) * small.half_extent.x();
            const double v = (2.0 * (j + 0.5) / kSamples - 1.0) * small.half_extent.y();
            const Eigen::Vector2d p = small.center_xy + u * ax + v * ay;
            if (geometry::Contains(large, Eigen::Vector3d(p.x(), p.y(), z), 1e-9)) ++inside;
        }
    }
    return static_cast<double>(inside) / (kSamples * kSamples);
}

namespace {

std::vector<Eigen::Vector2d> CornersOf(const geometry::OrientedBox& box) {
    const auto corners = geometry::FootprintCorners(box);
    return geometry::ConvexHull({corners.begin(), corners.end()});
}

/// The hull, or the box's corners where there is none.
std::vector<Eigen::Vector2d> HullOf(const std::vector<Eigen::Vector2d>& hull,
                                    const geometry::OrientedBox& box) {
    return hull.size() >= 3 ? hull : CornersOf(box);
}

/// The corners of the square cell of width 2 h around c.
std::array<Eigen::Vector2d, 4> CellCorners(const Eigen::Vector2d& c, double h) {
    return {Eigen::Vector2d(c.x() - h, c.y() - h), Eigen::Vector2d(c.x() + h, c.y() - h),
            Eigen::Vector2d(c.x() + h, c.y() + h), Eigen::Vector2d(c.x() - h, c.y() + h)};
}

/// Whether the square cell touches the convex region (its centre or a corner inside).
bool CellTouches(const ConvexRegion& region, const Eigen::Vector2d& c,
                 const std::array<Eigen::Vector2d, 4>& corners) {
    if (ContainsPoint(region, c)) return true;
    return std::any_of(corners.begin(), corners.end(),
                       [&](const Eigen::Vector2d& p) { return ContainsPoint(region, p); });
}

/// `region` cut to the hull of `hold` and of its cells (cell_m) whose column [z_min_m, z_max_m]
/// was not seen free; nothing when no cell was free.
std::optional<ConvexRegion> WithoutSeenFree(const ConvexRegion& region,
                                            const std::vector<Eigen::Vector2d>& hold,
                                            const SeenFreeSpace& seen, double cell_m,
                                            double z_min_m, double z_max_m) {
    Eigen::AlignedBox2d bounds;
    for (const Eigen::Vector2d& v : region) bounds.extend(v);
    const double h = 0.5 * cell_m;
    std::vector<Eigen::Vector2d> kept = hold;
    bool any_free = false;
    for (double x = bounds.min().x() + h; x < bounds.max().x() + h; x += cell_m) {
        for (double y = bounds.min().y() + h; y < bounds.max().y() + h; y += cell_m) {
            const Eigen::Vector2d c(x, y);
            const auto corners = CellCorners(c, h);
            if (!CellTouches(region, c, corners)) continue;
            if (!ContainsPoint(hold, c) && seen.ColumnFree(c, z_min_m, z_max_m)) {
                any_free = true;
            } else {
                kept.insert(kept.end(), corners.begin(), corners.end());
            }
        }
    }
    if (!any_free) return std::nullopt;
    return IntersectConvex(region, geometry::ConvexHull(std::move(kept)));
}

}  // namespace

std::optional<MappedObject> ObjectMap::Merged(const MappedObject& kept,
                                              const ObjectView& view) const {
    if (!geometry::VerticalOverlap(kept.box, view.bound)) return std::nullopt;
    if (FootprintOverlapRatio(kept.box, view.bound) < config_.merge_overlap_ratio) {
        return std::nullopt;
    }
    MappedObject out = kept;
    std::vector<Eigen::Vector2d> hull = HullOf(kept.observed_hull_m, kept.observed);
    const std::vector<Eigen::Vector2d> seen = HullOf(view.observed_hull_m, view.observed);
    hull.insert(hull.end(), seen.begin(), seen.end());
    out.observed_hull_m = geometry::ConvexHull(std::move(hull));
    const double seen_z_min = std::min(kept.observed.z_min_m, view.observed.z_min_m);
    const double seen_z_max = std::max(kept.observed.z_max_m, view.observed.z_max_m);
    out.observed = LeastAreaBox(out.observed_hull_m, kept.observed.yaw_rad, seen_z_min, seen_z_max);
    // Each view bounds what the object may occupy, so it lies in all of their bounds; what any
    // view measured is part of it. Views that contradict each other keep both bounds.
    const ConvexRegion bound = CornersOf(view.bound);
    ConvexRegion both = IntersectConvex(kept.region_m, bound);
    // The bound may miss the region but overlap its box (they were merged on the boxes): the
    // overlap with the box then stands for it, as it did before the regions.
    if (both.size() < 3) both = IntersectConvex(CornersOf(kept.box), bound);
    double z_min = std::max(kept.box.z_min_m, view.bound.z_min_m);
    double z_max = std::min(kept.box.z_max_m, view.bound.z_max_m);
    if (both.size() >= 3 && z_min <= z_max) {
        both.insert(both.end(), out.observed_hull_m.begin(), out.observed_hull_m.end());
    } else {
        both = kept.region_m;
        both.insert(both.end(), bound.begin(), bound.end());
        both.insert(both.end(), out.observed_hull_m.begin(), out.observed_hull_m.end());
        z_min = std::min(kept.box.z_min_m, view.bound.z_min_m);
        z_max = std::max(kept.box.z_max_m, view.bound.z_max_m);
    }
    out.region_m = geometry::ConvexHull(std::move(both));
    out.box = LeastAreaBox(out.region_m, kept.box.yaw_rad, std::min(z_min, seen_z_min),
                           std::max(z_max, seen_z_max));
    if (2.0 * out.box.half_extent.maxCoeff() > config_.max_merged_extent_m) return std::nullopt;
    ++out.observations;
    return out;
}

MappedObject ObjectMap::NewObject(const ObjectView& view) {
    MappedObject o{view.bound, view.observed, HullOf(view.observed_hull_m, view.observed), {}, 1};
    ConvexRegion region = CornersOf(view.bound);
    region.insert(region.end(), o.observed_hull_m.begin(), o.observed_hull_m.end());
    o.region_m = geometry::ConvexHull(std::move(region));
    o.box = LeastAreaBox(o.region_m, view.bound.yaw_rad, view.bound.z_min_m, view.bound.z_max_m);
    return o;
}

std::size_t ObjectMap::AddScanObjects(const std::vector<ObjectView>& views_map) {
    std::size_t merged = 0;
    for (const ObjectView& view : views_map) {
        bool done = false;
        for (MappedObject& kept : objects_) {
            if (auto m = Merged(kept, view)) {
                kept = *m;
                Carve(kept);
                ++merged;
                done = true;
                break;
            }
        }
        if (!done && !view.refine_only) {
            objects_.push_back(NewObject(view));
            Carve(objects_.back());
        }
    }
    return merged;
}

std::size_t ObjectMap::AddScanBoxes(const std::vector<geometry::OrientedBox>& boxes_map) {
    std::vector<ObjectView> views;
    views.reserve(boxes_map.size());
    for (const geometry::OrientedBox& box : boxes_map) views.push_back({box, box, {}, false});
    return AddScanObjects(views);
}

void ObjectMap::Carve(MappedObject& object) const { CarveWith(object, free_discs_); }

void ObjectMap::CarveWith(MappedObject& object,
                          const std::vector<std::pair<Eigen::Vector2d, double>>& discs) {
    if (discs.empty()) return;
    const std::vector<Eigen::Vector2d> hold = HullOf(object.observed_hull_m, object.observed);
    const double reach_m = object.box.half_extent.norm();
    bool cut = false;
    for (const auto& [center_m, radius_m] : discs) {
        if ((center_m - object.box.center_xy).norm() >= reach_m + radius_m) continue;  // apart
        const double area_before = geometry::SignedArea(object.region_m);
        object.region_m = CutDisc(object.region_m, center_m, radius_m, hold);
        cut = cut || geometry::SignedArea(object.region_m) < area_before;
    }
    if (!cut) return;
    object.box = LeastAreaBox(object.region_m, object.box.yaw_rad, object.box.z_min_m,
                              object.box.z_max_m);
}

void ObjectMap::AddFreeDisc(const Eigen::Vector2d& center_m, double radius_m) {
    free_discs_.emplace_back(center_m, radius_m);
    for (MappedObject& object : objects_) CarveWith(object, {free_discs_.back()});
}

std::size_t ObjectMap::CarveSeenFree(const SeenFreeSpace& seen, double cell_m, double z_min_m,
                                     double z_max_m) {
    std::size_t shrunk = 0;
    for (MappedObject& object : objects_) {
        const double bottom = std::max(object.box.z_min_m, z_min_m);
        const double top = std::min(object.box.z_max_m, z_max_m);
        if (object.region_m.size() < 3 || !(top > bottom)) continue;
        const auto cut =
            WithoutSeenFree(object.region_m, HullOf(object.observed_hull_m, object.observed), seen,
                            cell_m, bottom, top);
        if (!cut || cut->size() < 3 ||
            geometry::SignedArea(*cut) >= geometry::SignedArea(object.region_m) - 1e-9) {
            continue;
        }
        object.region_m = *cut;
        object.box = LeastAreaBox(object.region_m, object.box.yaw_rad, object.box.z_min_m,
                                  object.box.z_max_m);
        ++shrunk;
    }
    return shrunk;
}

std::vector<ConvexRegion> ObjectMap::Footprints(double height_m) const {
    std::vector<ConvexRegion> out;
    for (const MappedObject& o : objects_) {
        if (o.box.z_max_m > 0.0 && o.box.z_min_m < height_m) out.push_back(o.region_m);
    }
    return out;
}

std::vector<geometry::OrientedBox> ObjectMap::Boxes() const {
    std::vector<geometry::OrientedBox> out;
    out.reserve(objects_.size());
    for (const MappedObject& o : objects_) out.push_back(o.box);
    return out;
}

}  // namespace ariadne::mission
