#include "mission/ObjectMap.hpp"

#include <algorithm>
#include <cmath>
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

namespace {

/// The footprint corners of both boxes.
std::vector<Eigen::Vector2d> CornersOf(const geometry::OrientedBox& a,
                                       const geometry::OrientedBox& b) {
    std::vector<Eigen::Vector2d> corners;
    for (const auto* box : {&a, &b}) {
        for (const Eigen::Vector2d& c : geometry::FootprintCorners(*box)) corners.push_back(c);
    }
    return corners;
}

/// The smallest box with heading yaw_rad holding the points, z range of both boxes.
geometry::OrientedBox BoundsAt(double yaw_rad, const std::vector<Eigen::Vector2d>& points,
                               const geometry::OrientedBox& a, const geometry::OrientedBox& b) {
    const Eigen::Vector2d ax(std::cos(yaw_rad), std::sin(yaw_rad));
    const Eigen::Vector2d ay(-ax.y(), ax.x());
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (const Eigen::Vector2d& p : points) {
        const Eigen::Vector2d d(ax.dot(p - a.center_xy), ay.dot(p - a.center_xy));
        lo = lo.cwiseMin(d);
        hi = hi.cwiseMax(d);
    }
    geometry::OrientedBox out = a;
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    out.yaw_rad = yaw_rad;
    out.center_xy = a.center_xy + mid.x() * ax + mid.y() * ay;
    out.half_extent = 0.5 * (hi - lo);
    out.z_min_m = std::min(a.z_min_m, b.z_min_m);
    out.z_max_m = std::max(a.z_max_m, b.z_max_m);
    return out;
}

}  // namespace

geometry::OrientedBox UnionInFrameOf(const geometry::OrientedBox& a,
                                     const geometry::OrientedBox& b) {
    return BoundsAt(a.yaw_rad, CornersOf(a, b), a, b);
}

geometry::OrientedBox UnionBox(const geometry::OrientedBox& a, const geometry::OrientedBox& b) {
    const std::vector<Eigen::Vector2d> corners = CornersOf(a, b);
    geometry::OrientedBox best = BoundsAt(a.yaw_rad, corners, a, b);
    double best_area = geometry::FootprintArea(best);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        for (std::size_t j = i + 1; j < corners.size(); ++j) {
            const Eigen::Vector2d d = corners[j] - corners[i];
            if (d.norm() < 1e-9) continue;
            const geometry::OrientedBox c = BoundsAt(std::atan2(d.y(), d.x()), corners, a, b);
            const double area = geometry::FootprintArea(c);
            if (area < best_area * (1.0 - 1e-9)) best = c, best_area = area;
        }
    }
    return best;
}

std::size_t ObjectMap::AddScanBoxes(const std::vector<geometry::OrientedBox>& boxes_map) {
    std::size_t merged = 0;
    for (const geometry::OrientedBox& box : boxes_map) {
        bool done = false;
        for (MappedObject& kept : objects_) {
            if (!geometry::VerticalOverlap(kept.box, box)) continue;
            if (FootprintOverlapRatio(kept.box, box) < config_.merge_overlap_ratio) continue;
            const geometry::OrientedBox grown = UnionBox(kept.box, box);
            if (2.0 * grown.half_extent.maxCoeff() > config_.max_merged_extent_m) continue;
            kept.box = grown;
            ++kept.observations;
            ++merged;
            done = true;
            break;
        }
        if (!done) objects_.push_back({box, 1});
    }
    return merged;
}

std::vector<geometry::OrientedBox> ObjectMap::Boxes() const {
    std::vector<geometry::OrientedBox> out;
    out.reserve(objects_.size());
    for (const MappedObject& o : objects_) out.push_back(o.box);
    return out;
}

}  // namespace ariadne::mission
