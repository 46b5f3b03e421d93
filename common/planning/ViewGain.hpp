#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planning/EdgeGrid.hpp"
#include "planning/PlanningConfig.hpp"

namespace ariadne::planning {

/// The rays of a full turn, map frame: ray k points at phi_k = k * step_rad counter-clockwise
/// from +x, k = 0 .. num_rays - 1. The half-turn window starting at ray k holds rays
/// k .. k + window_rays - 1 (mod num_rays) and spans [phi_k, phi_k + pi], both ends included.
struct RayFan {
    int num_rays = 360;
    int window_rays = 181;
    double step_rad = 0.0;
    std::vector<Eigen::Vector2d> dir;  ///< unit direction of each ray
};

/// The fan of the laser's angular step.
RayFan MakeRayFan(const LaserConfig& laser);

/// The first edge each ray of a full turn hits.
struct RayHits {
    std::vector<double> range_m;     ///< distance to the first hit, m; +inf when none in max range
    std::vector<std::int32_t> edge;  ///< index into EdgeGrid::Edges(), -1 when none
};

/// Casts every ray of the fan from p (map frame) against the grid's edges: each edge within
/// max_range_m is projected onto the rays it subtends and the nearest hit per ray is kept (an
/// angular z-buffer, exact for these ray directions); on equal range a seen edge wins. Edges
/// collinear with p are seen edge-on and hit no ray. `out` is overwritten; its storage is reused.
void CastFullTurn(const EdgeGrid& grid, const RayFan& fan, const Eigen::Vector2d& p,
                  double max_range_m, RayHits& out);

/// The rating of one position.
struct ViewRating {
    int gain_rays = 0;       ///< V(p), or the gain of the requested window
    int overlap_rays = 0;    ///< rays of the chosen window whose first hit is a seen edge within
                             ///< [min_m, max(max_m, overlap_max_m)]
    int window_start = 0;    ///< k of the chosen window's first ray
    double heading_rad = 0;  ///< theta = phi_max + pi/2, wrapped to (-pi, pi]
};

/// Rates positions of one slice; owns its ray buffers, refers to the grid (which must outlive
/// it). One rater per thread.
class ViewRater {
  public:
    ViewRater(const EdgeGrid& grid, const LaserConfig& laser, RangeLimits range);

    /// V(p) = max over k of sum_{j < window_rays} f_{k+j}, f_i = 1 when ray i first hits an
    /// unseen edge at a range in [min, max] (paper, section 3). Among equal maxima the centre of
    /// the longest run of best windows is taken (so the unseen part sits mid-fan, with seen
    /// edges on both sides for registration); phi_max may then fall half a step between rays.
    /// Only windows with at least min_overlap_rays on seen edges compete (the scan must still
    /// register); when none has that many, the best window of all is returned (its overlap
    /// tells the caller it falls short).
    ViewRating Rate(const Eigen::Vector2d& p, int min_overlap_rays = 0);

    /// Gain and overlap of the fixed window starting at ray window_start, seen from p.
    ViewRating RateWindow(const Eigen::Vector2d& p, int window_start);

    /// Unseen edges near these points (map frame) give no gain: a ray whose first hit is an
    /// unseen edge within radius_m of one counts as measuring nothing (neither gain nor overlap).
    /// They are where repeated views failed to resolve the unseen edge (UnresolvedTargets).
    void SetExhausted(const std::vector<Eigen::Vector2d>& points_m, double radius_m);

    /// Where the gain rays of the window starting at window_start, seen from p, hit unseen
    /// edges (map frame): the parts of the map that view is aimed at.
    std::vector<Eigen::Vector2d> GainPoints(const Eigen::Vector2d& p, int window_start);

    const RayFan& Fan() const { return fan_; }
    const RayHits& LastHits() const { return hits_; }

  private:
    void Classify(const Eigen::Vector2d& p);
    bool NearExhausted(const Eigen::Vector2d& q) const;
    int CountInWindow(int start, std::uint8_t ray_class) const;

    const EdgeGrid& grid_;
    RayFan fan_;
    RangeLimits range_;
    RayHits hits_;
    std::vector<std::uint8_t> class_;  // 0 nothing measured, 1 seen edge, 2 unseen edge
    std::vector<int> window_gain_;
    std::vector<int> window_overlap_;
    std::vector<Eigen::Vector2d> exhausted_m_;  // sorted by x for a sweep
    double exhausted_radius_m_ = 0.0;
};

}  // namespace ariadne::planning
