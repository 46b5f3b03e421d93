#include "mission/Baselines.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/Angles.hpp"

namespace ariadne::mission {

namespace {

using planning::CandidateStatus;

bool Admissible(const planning::Candidate& c) {
    return c.status == CandidateStatus::kChosen || c.status == CandidateStatus::kReachable ||
           c.status == CandidateStatus::kNotChecked ||
           c.status == CandidateStatus::kCheckBudgetExhausted ||
           (c.status == CandidateStatus::kUnreachable && c.gain_rays > 0);
}

std::vector<planning::Candidate> AdmissibleCandidates(const planning::NextBestViewPlan& plan) {
    std::vector<planning::Candidate> out;
    for (const planning::SlicePlan& slice : plan.slices) {
        for (const planning::Candidate& c : slice.candidates) {
            if (Admissible(c) && c.status != CandidateStatus::kUnreachable) out.push_back(c);
        }
    }
    return out;
}

ViewChoice Direct(const geometry::Pose2& view, const planning::Reachability& r,
                  const std::string& how) {
    ViewChoice choice;
    choice.has_view = true;
    choice.T_map_view = view;
    choice.goals = {view};
    choice.path_length_m = std::isfinite(r.path_length_m) ? r.path_length_m : 0.0;
    choice.rotation_rad = std::isfinite(r.rotation_rad) ? r.rotation_rad : 0.0;
    choice.how = how;
    return choice;
}

ViewChoice Fallback(const planning::NextBestViewPlan& plan, const std::string& baseline) {
    ViewChoice choice = ChooseNextBestView(plan);
    choice.how = baseline + ": no admissible candidate directly reachable; took the planner's "
                            "routed view";
    return choice;
}

}  // namespace

ViewChoice ChooseNextBestView(const planning::NextBestViewPlan& plan) {
    ViewChoice choice;
    if (!plan.has_view) return choice;
    choice.has_view = true;
    choice.T_map_view = plan.T_map_view;
    choice.goals = RouteToGoals(plan.waypoints_m, plan.T_map_view);
    choice.path_length_m = plan.path_length_m;
    choice.rotation_rad = plan.rotation_rad;
    choice.how = "nbv: " + plan.reason;
    return choice;
}

ViewChoice ChooseRandomView(const planning::NextBestViewPlan& plan,
                            const planning::ReachabilityCheck& check, std::uint64_t seed) {
    if (!plan.has_view) return {};
    std::vector<planning::Candidate> candidates = AdmissibleCandidates(plan);
    std::mt19937_64 rng(seed);
    std::shuffle(candidates.begin(), candidates.end(), rng);
    for (const planning::Candidate& c : candidates) {
        const planning::Reachability r = check(plan.T_map_robot, c.T_map_view);
        if (r.collision_free) return Direct(c.T_map_view, r, "random: drawn among admissible");
    }
    return Fallback(plan, "random");
}

ViewChoice ChooseFrontierView(const planning::NextBestViewPlan& plan, const mapping::SliceMap& map,
                              const planning::ReachabilityCheck& check) {
    if (!plan.has_view) return {};
    const Eigen::Vector2d robot = plan.T_map_robot.Translation();
    std::vector<Eigen::Vector2d> frontiers;
    for (const geometry::LabeledSegment& e : mapping::Edges(map)) {
        if (e.label == geometry::EdgeLabel::kUnseen && (e.b - e.a).norm() > 0.2) {
            frontiers.push_back(0.5 * (e.a + e.b));
        }
    }
    std::sort(frontiers.begin(), frontiers.end(), [&](const auto& a, const auto& b) {
        return (a - robot).squaredNorm() < (b - robot).squaredNorm();
    });
    std::vector<planning::Candidate> candidates = AdmissibleCandidates(plan);
    constexpr std::size_t kMaxFrontiers = 8, kMaxChecksPerFrontier = 6;
    for (std::size_t f = 0; f < std::min(frontiers.size(), kMaxFrontiers); ++f) {
        const Eigen::Vector2d target = frontiers[f];
        std::sort(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
            return (a.T_map_view.Translation() - target).squaredNorm() <
                   (b.T_map_view.Translation() - target).squaredNorm();
        });
        for (std::size_t k = 0; k < std::min(candidates.size(), kMaxChecksPerFrontier); ++k) {
            geometry::Pose2 view = candidates[k].T_map_view;
            const Eigen::Vector2d d = target - view.Translation();
            if (d.norm() > 1e-6) view.yaw_rad = std::atan2(d.y(), d.x());
            const planning::Reachability r = check(plan.T_map_robot, view);
            if (r.collision_free) return Direct(view, r, "frontier: nearest unseen edge");
        }
    }
    return Fallback(plan, "frontier");
}

}  // namespace ariadne::mission
