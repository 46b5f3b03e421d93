#include "mapping/LabeledMap.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace ariadne::mapping {
namespace {

Eigen::AlignedBox2d BoxOf(const geometry::LabeledPolygon& polygon) {
    Eigen::AlignedBox2d box;
    for (const Eigen::Vector2d& v : polygon.outer.vertices) box.extend(v);
    return box;
}

}  // namespace

std::vector<geometry::LabeledSegment> Edges(const SliceMap& map) {
    std::vector<geometry::LabeledSegment> edges;
    edges.reserve(EdgeCount(map));
    for (const auto& polygon : map.polygons) {
        const auto e = geometry::Edges(polygon);
        edges.insert(edges.end(), e.begin(), e.end());
    }
    return edges;
}

double Area(const SliceMap& map) {
    double area = 0.0;
    for (const auto& polygon : map.polygons) area += geometry::Area(polygon);
    return area;
}

double LabeledLength(const SliceMap& map, geometry::EdgeLabel label) {
    double length = 0.0;
    for (const auto& polygon : map.polygons) {
        const LabelLengths lengths = MeasureLabels(polygon);
        length += label == geometry::EdgeLabel::kSeen ? lengths.seen_m : lengths.unseen_m;
    }
    return length;
}

std::size_t EdgeCount(const SliceMap& map) {
    std::size_t count = 0;
    for (const auto& polygon : map.polygons) {
        count += polygon.outer.vertices.size();
        for (const auto& hole : polygon.holes) count += hole.vertices.size();
    }
    return count;
}

LabeledMap::LabeledMap(SliceSpec spec, UnionConfig config) : config_(config) { map_.spec = spec; }

LabeledMap::LabeledMap(SliceMap map, UnionConfig config) : map_(std::move(map)), config_(config) {}

MergeStats LabeledMap::Merge(const geometry::LabeledPolygon& scan_polygon) {
    MergeStats stats;
    stats.area_before_m2 = area_m2();
    const auto finite = [](const geometry::LabeledRing& r) {
        return std::all_of(r.vertices.begin(), r.vertices.end(),
                           [](const Eigen::Vector2d& v) { return v.allFinite(); });
    };
    const bool usable = scan_polygon.outer.vertices.size() >= 3 && finite(scan_polygon.outer) &&
                        std::all_of(scan_polygon.holes.begin(), scan_polygon.holes.end(), finite);
    if (usable) {
        Eigen::AlignedBox2d scan_box = BoxOf(scan_polygon);
        const double margin = config_.label_tolerance_m;
        scan_box.extend(scan_box.min() - Eigen::Vector2d::Constant(margin));
        scan_box.extend(scan_box.max() + Eigen::Vector2d::Constant(margin));

        std::vector<geometry::LabeledPolygon> kept, inputs;
        for (auto& polygon : map_.polygons) {
            (BoxOf(polygon).intersects(scan_box) ? inputs : kept).push_back(std::move(polygon));
        }
        stats.polygons_reunited = inputs.size();
        inputs.push_back(scan_polygon);
        UnionResult united = LabeledUnion(inputs, config_);
        stats.slivers_removed = united.slivers_removed;
        stats.uncovered_length_m = united.uncovered_length_m;
        for (auto& polygon : united.polygons) kept.push_back(std::move(polygon));
        map_.polygons = std::move(kept);
        ++merged_scans_;
        stats.merged = true;
    }
    stats.area_after_m2 = area_m2();
    for (const auto& polygon : map_.polygons) {
        const LabelLengths lengths = MeasureLabels(polygon);
        stats.seen_length_m += lengths.seen_m;
        stats.unseen_length_m += lengths.unseen_m;
    }
    stats.polygons = map_.polygons.size();
    stats.edges = EdgeCount(map_);
    return stats;
}

}  // namespace ariadne::mapping
