#pragma once

#include <chrono>
#include <cstddef>

#include "planning/EdgeGrid.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/PlanningInput.hpp"
#include "planning/ViewGain.hpp"

namespace ariadne::planning {

/// One slice prepared for a planning step: its edge grid (where the edges of holes up to
/// PlanningConfig::object_hole_max_area_m2 count as seen), its laser range and a rater. Refers
/// to the slice (which must outlive it); not copyable or movable because the rater refers to
/// the grid.
class SliceModel {
  public:
    /// exhausted_m: given-up points of unseen edges (PlanningInput::exhausted_unseen_m).
    /// outlines: PlanningInput::obstacle_outlines, for the router.
    SliceModel(const MapSlice& slice, const PlanningConfig& config,
               const std::vector<Eigen::Vector2d>& exhausted_m = {},
               std::vector<std::vector<Eigen::Vector2d>> outlines = {});
    SliceModel(const SliceModel&) = delete;
    SliceModel& operator=(const SliceModel&) = delete;

    const MapSlice& Slice() const { return slice_; }
    const EdgeGrid& Grid() const { return grid_; }
    RangeLimits Range() const { return range_; }
    ViewRater& Rater() { return rater_; }
    double AreaM2() const { return area_m2_; }
    std::size_t UnseenEdges() const { return unseen_edges_; }
    double BuildMs() const { return build_ms_; }
    /// The obstacles' footprints the router keeps clear of instead of their boxes (may be empty).
    const std::vector<std::vector<Eigen::Vector2d>>& ObstacleOutlines() const { return outlines_; }

  private:
    const MapSlice& slice_;
    std::chrono::steady_clock::time_point started_;  // first: times the members' construction
    double build_ms_ = 0.0;
    EdgeGrid grid_;
    RangeLimits range_;
    ViewRater rater_;
    double area_m2_ = 0.0;
    std::size_t unseen_edges_ = 0;
    std::vector<std::vector<Eigen::Vector2d>> outlines_;
};

}  // namespace ariadne::planning
