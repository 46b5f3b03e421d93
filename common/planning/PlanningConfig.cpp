#include "planning/PlanningConfig.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ariadne::planning {
namespace {

// Written as !(v > 0) so that NaN is refused as well.
void RequirePositive(double v, const char* field, std::vector<std::string>& errors) {
    if (!(v > 0.0) || !std::isfinite(v)) {
        std::ostringstream s;
        s << field << " must be a finite number > 0 (got " << v << ")";
        errors.push_back(s.str());
    }
}

void RequireNonNegative(double v, const char* field, std::vector<std::string>& errors) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
        std::ostringstream s;
        s << field << " must be a finite number >= 0 (got " << v << ")";
        errors.push_back(s.str());
    }
}

void RequireRange(double min_m, double max_m, const std::string& where,
                  std::vector<std::string>& errors) {
    if (!(min_m >= 0.0) || !(max_m > min_m) || !std::isfinite(max_m)) {
        std::ostringstream s;
        s << where << ": need 0 <= min_range_m < max_range_m < inf (got " << min_m << ", " << max_m
          << ")";
        errors.push_back(s.str());
    }
}

void ValidateLaser(const LaserConfig& laser, std::vector<std::string>& errors) {
    const double per_half_turn = 180.0 / laser.angular_step_deg;
    if (!(laser.angular_step_deg >= 0.01 && laser.angular_step_deg <= 90.0) ||
        std::abs(per_half_turn - std::round(per_half_turn)) > 1e-9 * per_half_turn) {
        std::ostringstream s;
        s << "laser.angular_step_deg must divide 180 and lie in [0.01, 90] (got "
          << laser.angular_step_deg << ")";
        errors.push_back(s.str());
    }
    RequireRange(laser.min_range_m, laser.max_range_m, "laser", errors);
}

void ValidateRobot(const RobotShapeConfig& robot, std::vector<std::string>& errors) {
    RequirePositive(robot.length_m, "robot.length_m", errors);
    RequirePositive(robot.width_m, "robot.width_m", errors);
    RequirePositive(robot.height_m, "robot.height_m", errors);
    RequireNonNegative(robot.clearance_margin_m, "robot.clearance_margin_m", errors);
    if (!std::isfinite(robot.center_offset_x_m)) {
        errors.push_back("robot.center_offset_x_m must be finite");
    }
}

void ValidateApproach(const ApproachConfig& approach, std::vector<std::string>& errors) {
    if (!approach.enabled) return;
    if (approach.max_targets < 1) errors.push_back("approach.max_targets must be at least 1");
    if (approach.max_views_per_target < 1) {
        errors.push_back("approach.max_views_per_target must be at least 1");
    }
    RequirePositive(approach.sample_step_m, "approach.sample_step_m", errors);
    RequireNonNegative(approach.min_progress_m, "approach.min_progress_m", errors);
    if (approach.max_checks < 1) errors.push_back("approach.max_checks must be at least 1");
}

void ValidateRouter(const RouterConfig& router, std::vector<std::string>& errors) {
    RequirePositive(router.resolution_m, "router.resolution_m", errors);
    RequirePositive(router.max_route_radius_m, "router.max_route_radius_m", errors);
    RequireNonNegative(router.window_margin_m, "router.window_margin_m", errors);
    RequireNonNegative(router.clearance_weight, "router.clearance_weight", errors);
    if (router.max_cells < 16) errors.push_back("router.max_cells must be at least 16");
    RequireNonNegative(router.pass_turn_room_m, "router.pass_turn_room_m", errors);
    RequirePositive(router.max_pass_approach_m, "router.max_pass_approach_m", errors);
}

}  // namespace

std::vector<std::string> Validate(const PlanningConfig& config) {
    std::vector<std::string> errors;
    if (config.num_candidates < 1 || config.num_candidates > 10'000'000) {
        errors.push_back("num_candidates must lie in [1, 10000000]");
    }
    ValidateLaser(config.laser, errors);
    for (std::size_t i = 0; i < config.slice_ranges.size(); ++i) {
        const SliceRangeConfig& r = config.slice_ranges[i];
        const std::string where = "slice_ranges[" + std::to_string(i) + "]";
        if (!std::isfinite(r.height_m)) errors.push_back(where + ".height_m must be finite");
        RequireRange(r.min_range_m, r.max_range_m, where, errors);
    }
    ValidateRobot(config.robot, errors);
    RequireNonNegative(config.score.c1_per_m, "score.c1_per_m", errors);
    RequireNonNegative(config.score.c2_per_rad, "score.c2_per_rad", errors);
    ValidateRouter(config.router, errors);
    RequireNonNegative(config.min_gain_deg, "min_gain_deg", errors);
    if (!(config.laser.overlap_max_range_m > 0.0)) {
        errors.push_back("laser.overlap_max_range_m must be > 0");
    }
    if (!(config.max_view_step_m > 0.0)) errors.push_back("max_view_step_m must be > 0");
    if (!(config.object_hole_max_area_m2 >= 0.0)) {
        errors.push_back("object_hole_max_area_m2 must be >= 0");
    }
    if (!(config.min_overlap_fraction >= 0.0 && config.min_overlap_fraction <= 1.0)) {
        errors.push_back("min_overlap_fraction must lie in [0, 1]");
    }
    if (config.max_reachability_checks < 1) {
        errors.push_back("max_reachability_checks must be at least 1");
    }
    if (config.max_slices < 1) errors.push_back("max_slices must be at least 1");
    ValidateApproach(config.approach, errors);
    if (config.exhaustion.max_unresolved_views < 0) {
        errors.push_back("exhaustion.max_unresolved_views must be >= 0");
    }
    RequirePositive(config.exhaustion.match_radius_m, "exhaustion.match_radius_m", errors);
    RequirePositive(config.exhaustion.exhausted_radius_m, "exhaustion.exhausted_radius_m", errors);
    RequirePositive(config.exhaustion.reached_tolerance_m, "exhaustion.reached_tolerance_m",
                    errors);
    return errors;
}

RangeLimits RangeForHeight(const PlanningConfig& config, double height_m) {
    for (const SliceRangeConfig& r : config.slice_ranges) {
        if (std::abs(r.height_m - height_m) <= 0.01) {
            return {r.min_range_m, r.max_range_m, config.laser.overlap_max_range_m};
        }
    }
    return {config.laser.min_range_m, config.laser.max_range_m, config.laser.overlap_max_range_m};
}

int RaysPerTurn(const LaserConfig& laser) {
    return static_cast<int>(std::lround(360.0 / laser.angular_step_deg));
}

int RaysPerWindow(const LaserConfig& laser) {
    return static_cast<int>(std::lround(180.0 / laser.angular_step_deg)) + 1;
}

int MinGainRays(const PlanningConfig& config) {
    const double rays = config.min_gain_deg / config.laser.angular_step_deg;
    return std::max(1, static_cast<int>(std::ceil(rays - 1e-9)));
}

}  // namespace ariadne::planning
