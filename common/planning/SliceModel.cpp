#include "planning/SliceModel.hpp"

namespace ariadne::planning {

SliceModel::SliceModel(const MapSlice& slice, const PlanningConfig& config)
    : slice_(slice),
      started_(std::chrono::steady_clock::now()),
      grid_(SliceEdges(slice.polygons)),
      range_(RangeForHeight(config, slice.height_m)),
      rater_(grid_, config.laser, range_) {
    for (const auto& polygon : slice.polygons) area_m2_ += geometry::Area(polygon);
    for (const auto& edge : grid_.Edges()) {
        unseen_edges_ += edge.label == geometry::EdgeLabel::kUnseen;
    }
    const std::chrono::duration<double, std::milli> elapsed =
        std::chrono::steady_clock::now() - started_;
    build_ms_ = elapsed.count();
}

}  // namespace ariadne::planning
