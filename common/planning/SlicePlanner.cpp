#include "planning/SlicePlanner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "planning/ApproachView.hpp"
#include "planning/CandidateSampler.hpp"
#include "planning/Format.hpp"
#include "planning/RobotFootprint.hpp"
#include "planning/ViewScore.hpp"
#include "planning/ViewSelection.hpp"

namespace ariadne::planning {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void Reject(Candidate& c, CandidateStatus status, std::string reason) {
    c.status = status;
    c.reason = std::move(reason);
}

// The early outcomes that need no candidate at all; false when planning can go on.
bool FinishedBeforeDraw(SlicePlan& plan, const SliceModel& model, const geometry::Pose2& robot) {
    if (model.Slice().polygons.empty() || !(model.AreaM2() > 0.0)) {
        plan.status = PlanStatus::kEmptyMap;
        plan.reason = "the slice has no free area";
    } else if (!model.Grid().Contains(robot.Translation())) {
        plan.status = PlanStatus::kPoseOutsideMap;
        std::ostringstream s;
        s << "the robot at (" << robot.x_m << ", " << robot.y_m << ") m is outside the slice's map";
        plan.reason = s.str();
    } else if (model.UnseenEdges() == 0) {
        plan.status = PlanStatus::kNoUnseenEdges;
        plan.reason = "the map has no unseen edge left: exploration of this slice is complete";
    } else {
        return false;
    }
    return true;
}

// Positions only: a footprint that cannot fit at any heading (or, by default, cannot turn on the
// spot) is left out before rating.
void DrawCandidates(SlicePlan& plan, const SliceModel& model,
                    const std::vector<geometry::OrientedBox>& obstacles,
                    const PlanningConfig& config, std::uint64_t seed) {
    UniformRng rng(seed);
    const double radius = config.view_needs_turning_room ? CircumscribedClearance(config.robot)
                                                         : InscribedClearance(config.robot);
    const std::string what =
        config.view_needs_turning_room ? ": no room to turn" : ": no heading fits";
    for (const Eigen::Vector2d& p : SampleUniform(model.Grid(), config.num_candidates, rng)) {
        Candidate& c = plan.candidates.emplace_back();
        c.T_map_view = {p.x(), p.y(), 0.0};
        for (std::size_t b = 0; b < obstacles.size() && c.reason.empty(); ++b) {
            if (DistanceToFootprint(obstacles[b], p) < radius) {
                Reject(c, CandidateStatus::kFootprintHitsBox,
                       "inside or nearer than " + FormatNumber(radius) + " m to box " +
                           std::to_string(b) + what);
            }
        }
        if (c.reason.empty() && model.Grid().AnyEdgeWithin(p, radius)) {
            Reject(c, CandidateStatus::kFootprintHitsEdge,
                   "a map edge is nearer than " + FormatNumber(radius) + " m" + what);
        }
    }
}

void RateCandidates(SlicePlan& plan, SliceModel& model,
                    const std::vector<geometry::OrientedBox>& obstacles,
                    const geometry::Pose2& robot, const PlanningConfig& config,
                    const std::vector<Eigen::Vector2d>& scan_positions_m) {
    const int min_gain = MinGainRays(config);
    const int window = model.Rater().Fan().window_rays;
    const int min_overlap =
        static_cast<int>(std::ceil(config.min_overlap_fraction * window - 1e-9));
    for (Candidate& c : plan.candidates) {
        if (c.status != CandidateStatus::kNotChecked) continue;
        const ViewRating rating = model.Rater().Rate(c.T_map_view.Translation(), min_overlap);
        c.T_map_view.yaw_rad = rating.heading_rad;
        c.gain_rays = rating.gain_rays;
        c.overlap_rays = rating.overlap_rays;
        c.window_start = rating.window_start;
        const FootprintHit hit =
            CheckFootprint(c.T_map_view, config.robot, model.Grid(), obstacles);
        if (hit == FootprintHit::kBox) {
            Reject(c, CandidateStatus::kFootprintHitsBox,
                   "footprint at the view heading hits a box");
        } else if (hit == FootprintHit::kEdge) {
            Reject(c, CandidateStatus::kFootprintHitsEdge,
                   "footprint at the view heading hits a map edge");
        } else if (c.gain_rays < min_gain) {
            Reject(
                c, CandidateStatus::kGainBelowThreshold,
                "V = " + std::to_string(c.gain_rays) + " rays, below " + std::to_string(min_gain));
        } else if (c.overlap_rays < min_overlap) {
            Reject(c, CandidateStatus::kOverlapTooSmall,
                   std::to_string(c.overlap_rays) + " rays on seen edges, need " +
                       std::to_string(min_overlap) + " to register");
        } else if (const double step =
                       DistanceToNearest(c.T_map_view.Translation(), scan_positions_m);
                   !scan_positions_m.empty() && step > config.max_view_step_m) {
            Reject(c, CandidateStatus::kBeyondStepLimit,
                   FormatNumber(step) + " m from the nearest scan, more than " +
                       FormatNumber(config.max_view_step_m) + " m: too far to register");
        } else {
            c.bound_score = BoundScore(c.gain_rays, robot, c.T_map_view, config.score);
        }
    }
}

// Status when no candidate survived rating; false when some did.
bool NoViableView(SlicePlan& plan, int min_gain) {
    std::size_t free = 0, gaining = 0, viable = 0, beyond = 0;
    for (const Candidate& c : plan.candidates) {
        const bool blocked = c.status == CandidateStatus::kFootprintHitsBox ||
                             c.status == CandidateStatus::kFootprintHitsEdge;
        free += !blocked;
        gaining += !blocked && c.gain_rays >= min_gain;
        viable += c.status == CandidateStatus::kNotChecked;
        beyond += c.status == CandidateStatus::kBeyondStepLimit;
    }
    if (viable > 0) return false;
    const std::string drawn = std::to_string(plan.candidates.size()) + " candidates drawn";
    if (free == 0) {
        plan.status = PlanStatus::kNoFreeCandidates;
        plan.reason = drawn + ", the robot's footprint fits at none";
    } else if (gaining > 0) {
        plan.status = PlanStatus::kInsufficientOverlap;
        plan.reason = drawn + ", " + std::to_string(gaining) +
                      " see unseen edges but too little of the map to register (" +
                      std::to_string(beyond) + " of them beyond the step limit)";
    } else {
        plan.status = PlanStatus::kGainBelowThreshold;
        plan.reason = drawn + ", " + std::to_string(free) + " free, none sees " +
                      std::to_string(min_gain) + " or more rays of unseen edge";
    }
    return true;
}

// The slice's outcome once an approach view was found (the reason says why it was needed).
void ApproachChosen(SlicePlan& plan) {
    plan.reason = "approach view " + std::to_string(*plan.chosen) + " chosen (" + plan.reason + ")";
    plan.status = PlanStatus::kOk;
}

}  // namespace

SlicePlan PlanSlice(SliceModel& model, const std::vector<geometry::OrientedBox>& obstacles,
                    const geometry::Pose2& T_map_robot, const PlanningConfig& config,
                    const ReachabilityCheck& check, std::uint64_t seed,
                    const std::vector<Eigen::Vector2d>& scan_positions_m) {
    SlicePlan plan;
    plan.height_m = model.Slice().height_m;
    plan.num_edges = model.Grid().Edges().size();
    plan.num_unseen_edges = model.UnseenEdges();
    plan.free_area_m2 = model.AreaM2();
    plan.times.index_ms = model.BuildMs();
    if (FinishedBeforeDraw(plan, model, T_map_robot)) return plan;

    auto start = Clock::now();
    DrawCandidates(plan, model, obstacles, config, seed);
    plan.times.sampling_ms = MsSince(start);
    start = Clock::now();
    RateCandidates(plan, model, obstacles, T_map_robot, config, scan_positions_m);
    plan.times.gain_ms = MsSince(start);
    start = Clock::now();
    if (NoViableView(plan, MinGainRays(config))) {
        if (PlanApproachView(plan, model, obstacles, T_map_robot, config, check,
                             scan_positions_m)) {
            ApproachChosen(plan);
        }
        plan.times.selection_ms = MsSince(start);
        return plan;
    }
    SelectView(plan, model, obstacles, T_map_robot, config, check);
    if (!plan.chosen) {
        plan.status = PlanStatus::kNoReachableView;
        plan.reason = "no view that sees unseen edges can be reached (" +
                      std::to_string(plan.reachability_checks) + " checks" +
                      (plan.budget_exhausted ? ", check budget exhausted)" : ")");
        if (PlanApproachView(plan, model, obstacles, T_map_robot, config, check,
                             scan_positions_m)) {
            ApproachChosen(plan);
        }
    } else {
        plan.status = PlanStatus::kOk;
        plan.reason = "view " + std::to_string(*plan.chosen) + " chosen";
        if (config.approach.compete_with_views) {
            SlicePlan trial = plan;
            if (PlanApproachView(trial, model, obstacles, T_map_robot, config, check,
                                 scan_positions_m, plan.candidates[*plan.chosen].score)) {
                trial.candidates[*plan.chosen].status = CandidateStatus::kReachable;
                trial.candidates[*plan.chosen].reason = "reachable, but outscored by the target "
                                                        "of an approach view along its route";
                plan = std::move(trial);
                ApproachChosen(plan);
            } else {
                plan.reachability_checks = trial.reachability_checks;
            }
        }
    }
    plan.times.selection_ms = MsSince(start);
    return plan;
}

}  // namespace ariadne::planning
