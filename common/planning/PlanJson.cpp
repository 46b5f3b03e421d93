#include "planning/PlanJson.hpp"

#include <cmath>
#include <fstream>

#include "geometry/Angles.hpp"

namespace ariadne::planning {
namespace {

using nlohmann::json;

json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json PointsToJson(const std::vector<Eigen::Vector2d>& points) {
    json out = json::array();
    for (const auto& p : points) out.push_back({Number(p.x()), Number(p.y())});
    return out;
}

json PoseToJson(const geometry::Pose2& pose) {
    return {{"x_m", Number(pose.x_m)},
            {"y_m", Number(pose.y_m)},
            {"yaw_rad", Number(pose.yaw_rad)},
            {"yaw_deg", Number(geometry::RadToDeg(pose.yaw_rad))}};
}

json CandidateToJson(const Candidate& c) {
    return {{"x_m", c.T_map_view.x_m},
            {"y_m", c.T_map_view.y_m},
            {"yaw_deg", geometry::RadToDeg(c.T_map_view.yaw_rad)},
            {"gain_rays", c.gain_rays},
            {"overlap_rays", c.overlap_rays},
            {"window_start", c.window_start},
            {"bound_score", Number(c.bound_score)},
            {"score", Number(c.score)},
            {"path_length_m", Number(c.path_length_m)},
            {"rotation_rad", Number(c.rotation_rad)},
            {"routed", c.routed},
            {"approach", c.approach},
            {"status", std::string(ToString(c.status))},
            {"reason", c.reason}};
}

json SliceToJson(const SlicePlan& s, bool include_candidates) {
    json out = {{"height_m", s.height_m},
                {"status", std::string(ToString(s.status))},
                {"reason", s.reason},
                {"num_edges", s.num_edges},
                {"num_unseen_edges", s.num_unseen_edges},
                {"free_area_m2", Number(s.free_area_m2)},
                {"num_candidates", s.candidates.size()},
                {"chosen_candidate", s.chosen ? json(*s.chosen) : json(nullptr)},
                {"waypoints", PointsToJson(s.waypoints_m)},
                {"approach_target", s.approach_target ? json(*s.approach_target) : json(nullptr)},
                {"reachability_checks", s.reachability_checks},
                {"budget_exhausted", s.budget_exhausted},
                {"combined_gain_rays", s.combined_gain_rays},
                {"combined_score", Number(s.combined_score)},
                {"times_ms",
                 {{"index", s.times.index_ms},
                  {"sampling", s.times.sampling_ms},
                  {"gain", s.times.gain_ms},
                  {"selection", s.times.selection_ms}}}};
    if (include_candidates) {
        json candidates = json::array();
        for (const Candidate& c : s.candidates) candidates.push_back(CandidateToJson(c));
        out["candidates"] = std::move(candidates);
    }
    return out;
}

}  // namespace

json PlanToJson(const NextBestViewPlan& plan, bool include_candidates) {
    json slices = json::array();
    for (const SlicePlan& s : plan.slices) slices.push_back(SliceToJson(s, include_candidates));
    return {{"format", "ariadne-plan/1"},
            {"status", std::string(ToString(plan.status))},
            {"reason", plan.reason},
            {"has_view", plan.has_view},
            {"planning_time_ms", plan.planning_time_ms},
            {"seed", plan.seed},
            {"reachability_checked", plan.reachability_checked},
            {"robot", PoseToJson(plan.T_map_robot)},
            {"view", plan.has_view ? PoseToJson(plan.T_map_view) : json(nullptr)},
            {"chosen_slice", plan.chosen_slice ? json(*plan.chosen_slice) : json(nullptr)},
            {"waypoints", PointsToJson(plan.waypoints_m)},
            {"path_length_m", Number(plan.path_length_m)},
            {"rotation_rad", Number(plan.rotation_rad)},
            {"gain_rays", plan.gain_rays},
            {"score", Number(plan.score)},
            {"approach", plan.approach},
            {"target_points", plan.target_points_m.size()},
            {"exhausted_points", plan.exhausted_points},
            {"approach_target",
             plan.approach ? PoseToJson(plan.approach_target) : json(nullptr)},
            {"config_errors", plan.config_errors},
            {"slices", std::move(slices)}};
}

std::string WritePlanJson(const std::filesystem::path& path, const NextBestViewPlan& plan,
                          bool include_candidates) {
    std::ofstream out(path);
    if (!out) return "cannot open " + path.string() + " for writing";
    out << PlanToJson(plan, include_candidates).dump(2) << '\n';
    out.close();
    return out ? std::string() : "writing " + path.string() + " failed";
}

}  // namespace ariadne::planning
