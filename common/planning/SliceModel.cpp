#include "planning/SliceModel.hpp"

#include <cmath>

namespace ariadne::planning {
namespace {

// The slice's edges with those of small holes (objects surrounded by the scans) taken as seen.
std::vector<geometry::LabeledSegment> PlanningEdges(const MapSlice& slice, double max_hole_m2) {
    std::vector<geometry::LabeledPolygon> polygons = slice.polygons;
    for (geometry::LabeledPolygon& polygon : polygons) {
        for (geometry::LabeledRing& hole : polygon.holes) {
            if (std::abs(geometry::SignedArea(hole.vertices)) <= max_hole_m2) {
                hole.labels.assign(hole.labels.size(), geometry::EdgeLabel::kSeen);
            }
        }
    }
    return SliceEdges(polygons);
}

}  // namespace

SliceModel::SliceModel(const MapSlice& slice, const PlanningConfig& config,
                       const std::vector<Eigen::Vector2d>& exhausted_m,
                       std::vector<std::vector<Eigen::Vector2d>> outlines)
    : slice_(slice),
      started_(std::chrono::steady_clock::now()),
      grid_(PlanningEdges(slice, config.object_hole_max_area_m2)),
      range_(RangeForHeight(config, slice.height_m)),
      rater_(grid_, config.laser, range_) {
    outlines_ = std::move(outlines);
    rater_.SetExhausted(exhausted_m, config.exhaustion.exhausted_radius_m);
    for (const auto& polygon : slice.polygons) area_m2_ += geometry::Area(polygon);
    for (const auto& edge : grid_.Edges()) {
        unseen_edges_ += edge.label == geometry::EdgeLabel::kUnseen;
    }
    const std::chrono::duration<double, std::milli> elapsed =
        std::chrono::steady_clock::now() - started_;
    build_ms_ = elapsed.count();
}

}  // namespace ariadne::planning
