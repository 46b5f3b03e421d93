#include "mission/ObjectMap.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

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

std::optional<MappedObject> ObjectMap::Merged(const MappedObject& kept,
                                              const ObjectView& view) const {
    if (!geometry::VerticalOverlap(kept.box, view.bound)) return std::nullopt;
    if (FootprintOverlapRatio(kept.box, view.bound) < config_.merge_overlap_ratio) {
        return std::nullopt;
    }
    MappedObject out = kept;
    out.observed = UnionBox(kept.observed, view.observed);
    // Each view bounds what the object may occupy, so it lies in all of their bounds; what any
    // view measured is part of it. Views that contradict each other keep both bounds.
    const auto both = IntersectionBox(kept.box, view.bound, out.observed);
    out.box = both ? *both : UnionBox(UnionBox(kept.box, view.bound), out.observed);
    if (2.0 * out.box.half_extent.maxCoeff() > config_.max_merged_extent_m) return std::nullopt;
    ++out.observations;
    return out;
}

std::size_t ObjectMap::AddScanObjects(const std::vector<ObjectView>& views_map) {
    std::size_t merged = 0;
    for (const ObjectView& view : views_map) {
        bool done = false;
        for (MappedObject& kept : objects_) {
            if (auto m = Merged(kept, view)) {
                kept = *m;
                ++merged;
                done = true;
                break;
            }
        }
        if (!done && !view.refine_only) objects_.push_back({view.bound, view.observed, 1});
    }
    return merged;
}

std::size_t ObjectMap::AddScanBoxes(const std::vector<geometry::OrientedBox>& boxes_map) {
    std::vector<ObjectView> views;
    views.reserve(boxes_map.size());
    for (const geometry::OrientedBox& box : boxes_map) views.push_back({box, box});
    return AddScanObjects(views);
}

std::vector<geometry::OrientedBox> ObjectMap::Boxes() const {
    std::vector<geometry::OrientedBox> out;
    out.reserve(objects_.size());
    for (const MappedObject& o : objects_) out.push_back(o.box);
    return out;
}

}  // namespace ariadne::mission
