#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "planning/PlanningConfig.hpp"

namespace ariadne::planning {

/// Remembers, across planning steps, which points of unseen edges views were aimed at
/// (NextBestViewPlan::target_points_m) and how often the scan taken there left them unseen;
/// a point left unseen by ExhaustionConfig::max_unresolved_views views is given up
/// (Exhausted(), for PlanningInput::exhausted_unseen_m). Beyond the paper, whose loop runs
/// "until nothing unseen is left" and so never ends where an unseen edge cannot be resolved.
/// Map frame, metres; owns its points; one thread.
class UnresolvedTargets {
  public:
    explicit UnresolvedTargets(const ExhaustionConfig& config) : config_(config) {}

    /// The outcome of one view: `targets_m` are the points it was aimed at, `edges` the map's
    /// edges after its scan was merged. Each target still within match_radius_m of an unseen
    /// edge counts one unresolved view for the tracked point within exhausted_radius_m of it
    /// (a new one if none); tracked points no longer near an unseen edge are dropped.
    void AddOutcome(const std::vector<Eigen::Vector2d>& targets_m,
                    const std::vector<geometry::LabeledSegment>& edges);

    /// Points given up: unresolved by at least max_unresolved_views views (none when that is 0).
    std::vector<Eigen::Vector2d> Exhausted() const;

    std::size_t Tracked() const { return points_.size(); }

  private:
    struct Point {
        Eigen::Vector2d p_m;
        int unresolved = 0;
    };
    ExhaustionConfig config_;
    std::vector<Point> points_;
};

}  // namespace ariadne::planning
