#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "planning/PlanResult.hpp"

namespace ariadne::planning {

/// The plan as JSON ("format": "ariadne-plan/1"): status, reason, planning_time_ms, seed, the
/// view {x_m, y_m, yaw_rad, yaw_deg} (null without one), the route's waypoints [[x, y], ...], and
/// per slice its numbers and candidates {x_m, y_m, yaw_deg, gain_rays, overlap_rays,
/// bound_score, score, path_length_m, rotation_rad, routed, status, reason}. Map frame, metres.
/// Unknown numbers (NaN) are written as null. include_candidates = false leaves them out.
nlohmann::json PlanToJson(const NextBestViewPlan& plan, bool include_candidates = true);

/// Writes PlanToJson(plan) indented to path. Returns an empty string on success, otherwise
/// what went wrong, naming the file.
std::string WritePlanJson(const std::filesystem::path& path, const NextBestViewPlan& plan,
                          bool include_candidates = true);

}  // namespace ariadne::planning
