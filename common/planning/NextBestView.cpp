#include "planning/NextBestView.hpp"

#include <chrono>
#include <memory>

#include "planning/CandidateSampler.hpp"
#include "planning/Format.hpp"
#include "planning/SlicePlanner.hpp"
#include "planning/ViewScore.hpp"

namespace ariadne::planning {
namespace {

using Models = std::vector<std::unique_ptr<SliceModel>>;

// Input problems that stop planning before any slice is looked at; false when there are none.
bool RefuseInput(NextBestViewPlan& plan, const PlanningInput& input, const PlanningConfig& config) {
    plan.config_errors = Validate(config);
    if (!plan.config_errors.empty()) {
        plan.status = PlanStatus::kInvalidConfig;
        plan.reason = "invalid config: " + plan.config_errors.front();
        return true;
    }
    if (const std::string error = FindInputError(input); !error.empty()) {
        plan.status = PlanStatus::kInvalidInput;
        plan.reason = error;
        return true;
    }
    if (input.slices.empty()) {
        plan.status = PlanStatus::kEmptyMap;
        plan.reason = "the map has no slice";
        return true;
    }
    if (input.slices.size() > config.max_slices) {
        plan.status = PlanStatus::kInvalidInput;
        plan.reason = std::to_string(input.slices.size()) + " slices given, at most " +
                      std::to_string(config.max_slices) + " accepted";
        return true;
    }
    return false;
}

// The chosen view of each slice rated in every slice whose map holds it, with the same fan.
void CombineSlices(NextBestViewPlan& plan, Models& models, const ScoreConfig& score) {
    for (std::size_t s = 0; s < plan.slices.size(); ++s) {
        SlicePlan& own = plan.slices[s];
        if (!own.chosen) continue;
        const Candidate& view = own.candidates[*own.chosen];
        int total = view.gain_rays;
        for (std::size_t t = 0; t < models.size(); ++t) {
            if (t == s || !models[t]->Grid().Contains(view.T_map_view.Translation())) continue;
            total += models[t]
                         ->Rater()
                         .RateWindow(view.T_map_view.Translation(), view.window_start)
                         .gain_rays;
        }
        own.combined_gain_rays = total;
        own.combined_score = Score(total, view.path_length_m, view.rotation_rad, score);
    }
}

// The most telling outcome when no slice has a view: the furthest any slice got.
PlanStatus WorstCase(const std::vector<SlicePlan>& slices) {
    const PlanStatus order[] = {PlanStatus::kNoReachableView,    PlanStatus::kInsufficientOverlap,
                                PlanStatus::kGainBelowThreshold, PlanStatus::kNoFreeCandidates,
                                PlanStatus::kNoUnseenEdges,      PlanStatus::kPoseOutsideMap};
    for (const PlanStatus status : order) {
        for (const SlicePlan& s : slices) {
            if (s.status == status) return status;
        }
    }
    return PlanStatus::kEmptyMap;
}

void Conclude(NextBestViewPlan& plan) {
    std::optional<std::size_t> best;
    for (std::size_t s = 0; s < plan.slices.size(); ++s) {
        if (plan.slices[s].chosen &&
            (!best || plan.slices[s].combined_score > plan.slices[*best].combined_score)) {
            best = s;
        }
    }
    if (!best) {
        plan.status = WorstCase(plan.slices);
        plan.reason.clear();
        for (std::size_t s = 0; s < plan.slices.size(); ++s) {
            plan.reason += (s ? "; " : "") + std::string("slice ") + std::to_string(s) + " (" +
                           FormatNumber(plan.slices[s].height_m) + " m): " + plan.slices[s].reason;
        }
        return;
    }
    const SlicePlan& slice = plan.slices[*best];
    const Candidate& view = slice.candidates[*slice.chosen];
    plan.status = PlanStatus::kOk;
    plan.has_view = true;
    plan.chosen_slice = best;
    plan.T_map_view = view.T_map_view;
    plan.waypoints_m = slice.waypoints_m;
    plan.path_length_m = view.path_length_m;
    plan.rotation_rad = view.rotation_rad;
    plan.gain_rays = view.gain_rays;
    plan.score = view.score;
    plan.approach = view.approach;
    if (slice.approach_target) {
        plan.approach_target = slice.candidates[*slice.approach_target].T_map_view;
    }
    plan.reason = std::string(view.approach ? "approach view: " : "") + "slice " + std::to_string(*best) + " (" + FormatNumber(slice.height_m) +
                  " m) has the highest combined score " + FormatNumber(slice.combined_score) +
                  (view.routed ? ", reached through waypoints" : ", reached directly");
}

}  // namespace

NextBestViewPlan PlanNextBestView(const PlanningInput& input, const PlanningConfig& config,
                                  const ReachabilityCheck& check) {
    const auto start = std::chrono::steady_clock::now();
    NextBestViewPlan plan;
    plan.seed = config.seed;
    plan.T_map_robot = input.T_map_robot;
    plan.reachability_checked = static_cast<bool>(check);
    if (!RefuseInput(plan, input, config)) {
        const auto obstacles = ObstacleBoxes(input.boxes, config.robot.height_m);
        Models models;
        for (std::size_t s = 0; s < input.slices.size(); ++s) {
            models.push_back(
                std::make_unique<SliceModel>(input.slices[s], config, input.exhausted_unseen_m,
                                             input.obstacle_outlines));
            plan.slices.push_back(PlanSlice(*models.back(), obstacles, input.T_map_robot, config,
                                            check, DeriveSeed(config.seed, s),
                                            input.scan_positions_m));
        }
        CombineSlices(plan, models, config.score);
        Conclude(plan);
        plan.exhausted_points = input.exhausted_unseen_m.size();
        if (!plan.has_view && plan.exhausted_points > 0) {
            plan.reason += "; unseen edges near " + std::to_string(plan.exhausted_points) +
                           " points given up after repeated views did not resolve them";
        }
        if (plan.has_view) {
            const SlicePlan& slice = plan.slices[*plan.chosen_slice];
            plan.target_points_m = models[*plan.chosen_slice]->Rater().GainPoints(
                plan.T_map_view.Translation(), slice.candidates[*slice.chosen].window_start);
        }
    }
    plan.planning_time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return plan;
}

}  // namespace ariadne::planning
