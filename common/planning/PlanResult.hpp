#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/Pose2.hpp"

namespace ariadne::planning {

/// Outcome of a planning step (overall or for one slice). Only kOk carries a view. The three
/// termination outcomes are kNoUnseenEdges, kGainBelowThreshold and kNoReachableView.
enum class PlanStatus : std::uint8_t {
    kOk = 0,
    kInvalidConfig,        ///< Validate(config) found problems
    kInvalidInput,         ///< NaN, mismatched labels, negative box sizes...
    kEmptyMap,             ///< no slice, no polygon or no area
    kPoseOutsideMap,       ///< the robot is not inside the map
    kNoFreeCandidates,     ///< every candidate's footprint hits an edge or a box
    kNoUnseenEdges,        ///< termination: the map has no unseen edge left
    kGainBelowThreshold,   ///< termination: no candidate sees enough unseen edge
    kInsufficientOverlap,  ///< candidates see unseen edges but too little of the map to register
    kNoReachableView,      ///< termination: no candidate that sees unseen edges can be reached
};

/// Stable lower-case name, e.g. "no_unseen_edges" (used in JSON).
std::string_view ToString(PlanStatus status);

/// What became of one candidate.
enum class CandidateStatus : std::uint8_t {
    kChosen = 0,
    kReachable,             ///< reachable, but its score is lower than the chosen one's
    kNotChecked,            ///< its upper bound score is below the chosen score: no check needed
    kFootprintHitsEdge,     ///< the inflated footprint crosses a map edge
    kFootprintHitsBox,      ///< the inflated footprint overlaps an object box
    kGainBelowThreshold,    ///< V(p) below the gain threshold
    kOverlapTooSmall,       ///< too few rays of the chosen fan hit seen edges
    kBeyondStepLimit,       ///< farther than max_view_step_m from every scan position
    kUnreachable,           ///< neither the direct trajectory nor a route is collision-free
    kCheckBudgetExhausted,  ///< not checked: max_reachability_checks was used up
};

/// Stable lower-case name, e.g. "footprint_hits_box".
std::string_view ToString(CandidateStatus status);

/// One rated candidate view. Map frame.
struct Candidate {
    geometry::Pose2 T_map_view;  ///< position drawn; yaw = theta of the best half turn (when rated)
    int gain_rays = 0;           ///< V(p): rays of the best half turn whose first hit is unseen
    int overlap_rays = 0;        ///< rays of that half turn whose first hit is a seen edge
    int window_start = 0;        ///< index of the first ray of that half turn (ray k at k * step)
    double bound_score = 0.0;    ///< V exp(-c1 |p - r|) exp(-c2 |theta - theta_r|): an upper bound
    double score = std::numeric_limits<double>::quiet_NaN();  ///< with the real path, when checked
    double path_length_m = std::numeric_limits<double>::quiet_NaN();  ///< d used in score, m
    double rotation_rad = std::numeric_limits<double>::quiet_NaN();   ///< rotation used, rad
    bool routed = false;  ///< reached through waypoints, not directly
    bool approach = false;  ///< an approach view on the way to a view beyond the step limit
    CandidateStatus status = CandidateStatus::kNotChecked;
    std::string reason;  ///< why it was rejected or not chosen
};

/// Wall-clock durations of the steps of one slice plan, ms.
struct PhaseTimes {
    double index_ms = 0.0;      ///< edge grid
    double sampling_ms = 0.0;   ///< candidate draw and footprint filter
    double gain_ms = 0.0;       ///< ray casting and half-turn windows
    double selection_ms = 0.0;  ///< reachability checks and routing
};

/// The plan of one slice height.
struct SlicePlan {
    double height_m = 0.0;
    PlanStatus status = PlanStatus::kEmptyMap;
    std::string reason;  ///< human-readable cause of status
    std::size_t num_edges = 0;
    std::size_t num_unseen_edges = 0;
    double free_area_m2 = 0.0;
    std::vector<Candidate> candidates;         ///< in the order drawn
    std::optional<std::size_t> chosen;         ///< index into candidates
    std::vector<Eigen::Vector2d> waypoints_m;  ///< route to the chosen view, final point included
    /// When the chosen view is an approach view: the candidate beyond the step limit it leads to.
    std::optional<std::size_t> approach_target;
    std::size_t reachability_checks = 0;       ///< calls of the injected check
    bool budget_exhausted = false;             ///< the check budget ran out before proof of optimum
    int combined_gain_rays = 0;                ///< chosen view's gain summed over every slice
    double combined_score = 0.0;               ///< score with combined_gain_rays (slice comparison)
    PhaseTimes times;
};

/// The result of one next-best-view planning step.
struct NextBestViewPlan {
    PlanStatus status = PlanStatus::kEmptyMap;
    std::string reason;  ///< why there is no view, or which slice won
    bool has_view = false;
    geometry::Pose2 T_map_view;               ///< the next scan pose (valid when has_view)
    geometry::Pose2 T_map_robot;              ///< the pose planned from
    std::optional<std::size_t> chosen_slice;  ///< index into slices
    std::vector<Eigen::Vector2d>
        waypoints_m;                    ///< route to drive, final point = the view's position
    double path_length_m = 0.0;         ///< m
    double rotation_rad = 0.0;          ///< rad
    int gain_rays = 0;                  ///< V of the chosen slice
    double score = 0.0;                 ///< exact score in the chosen slice
    bool approach = false;  ///< the view is an approach view (on the way to approach_target)
    geometry::Pose2 approach_target;  ///< the view beyond the step limit it leads to
    /// Where the chosen view's gain rays hit unseen edges (map frame, m): what it is aimed at
    /// (for UnresolvedTargets). Empty without a view or for a view without gain.
    std::vector<Eigen::Vector2d> target_points_m;
    std::size_t exhausted_points = 0;  ///< given-up unseen points in the input
    bool reachability_checked = false;  ///< false when no check was injected
    std::uint64_t seed = 0;
    std::vector<SlicePlan> slices;           ///< one per input slice, same order
    std::vector<std::string> config_errors;  ///< when status == kInvalidConfig
    double planning_time_ms = 0.0;           ///< wall clock of the whole step, ms
};

}  // namespace ariadne::planning
