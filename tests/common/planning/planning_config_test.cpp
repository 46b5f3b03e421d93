#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "planning/PlanningConfig.hpp"

namespace ariadne::planning {
namespace {

bool Mentions(const std::vector<std::string>& errors, const std::string& field) {
    for (const auto& e : errors) {
        if (e.find(field) != std::string::npos) return true;
    }
    return false;
}

TEST(PlanningConfig, DefaultsAreValid) {
    EXPECT_TRUE(Validate(PlanningConfig{}).empty());
    EXPECT_EQ(PlanningConfig{}.num_candidates, 200u);
}

TEST(PlanningConfig, EveryBadFieldIsNamed) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<std::pair<std::string, std::function<void(PlanningConfig&)>>> cases = {
        {"num_candidates", [](PlanningConfig& c) { c.num_candidates = 0; }},
        {"laser.angular_step_deg", [](PlanningConfig& c) { c.laser.angular_step_deg = 0.7; }},
        {"laser.angular_step_deg", [&](PlanningConfig& c) { c.laser.angular_step_deg = nan; }},
        {"laser", [](PlanningConfig& c) { c.laser.min_range_m = 20.0; }},
        {"slice_ranges[0]",
         [](PlanningConfig& c) {
             c.slice_ranges.push_back({1.0, 2.0, 1.0});
         }},
        {"robot.width_m", [](PlanningConfig& c) { c.robot.width_m = -0.6; }},
        {"robot.clearance_margin_m", [&](PlanningConfig& c) { c.robot.clearance_margin_m = nan; }},
        {"score.c1_per_m", [](PlanningConfig& c) { c.score.c1_per_m = -1.0; }},
        {"score.c2_per_rad", [&](PlanningConfig& c) { c.score.c2_per_rad = nan; }},
        {"router.resolution_m", [](PlanningConfig& c) { c.router.resolution_m = 0.0; }},
        {"min_overlap_fraction", [](PlanningConfig& c) { c.min_overlap_fraction = 1.5; }},
        {"approach.max_targets", [](PlanningConfig& c) { c.approach.max_targets = 0; }},
        {"approach.max_views_per_target",
         [](PlanningConfig& c) { c.approach.max_views_per_target = 0; }},
        {"approach.sample_step_m", [](PlanningConfig& c) { c.approach.sample_step_m = 0.0; }},
        {"approach.min_progress_m", [&](PlanningConfig& c) { c.approach.min_progress_m = nan; }},
        {"approach.max_checks", [](PlanningConfig& c) { c.approach.max_checks = 0; }},
        {"exhaustion.max_unresolved_views",
         [](PlanningConfig& c) { c.exhaustion.max_unresolved_views = -1; }},
        {"exhaustion.match_radius_m", [](PlanningConfig& c) { c.exhaustion.match_radius_m = 0; }},
        {"exhaustion.exhausted_radius_m",
         [&](PlanningConfig& c) { c.exhaustion.exhausted_radius_m = nan; }},
        {"exhaustion.reached_tolerance_m",
         [](PlanningConfig& c) { c.exhaustion.reached_tolerance_m = -1; }},
        {"min_gain_deg", [](PlanningConfig& c) { c.min_gain_deg = -1.0; }},
        {"max_reachability_checks", [](PlanningConfig& c) { c.max_reachability_checks = 0; }},
    };
    for (const auto& [field, spoil] : cases) {
        PlanningConfig config;
        spoil(config);
        const auto errors = Validate(config);
        EXPECT_TRUE(Mentions(errors, field)) << "no message names " << field;
    }
}

TEST(PlanningConfig, RayCountsAndThresholds) {
    LaserConfig laser;
    EXPECT_EQ(RaysPerTurn(laser), 360);
    EXPECT_EQ(RaysPerWindow(laser), 181);
    laser.angular_step_deg = 0.25;
    EXPECT_EQ(RaysPerTurn(laser), 1440);
    EXPECT_EQ(RaysPerWindow(laser), 721);
    PlanningConfig config;
    config.min_gain_deg = 3.0;
    EXPECT_EQ(MinGainRays(config), 3);
    config.laser.angular_step_deg = 0.5;
    EXPECT_EQ(MinGainRays(config), 6);
    config.min_gain_deg = 0.0;
    EXPECT_EQ(MinGainRays(config), 1);  // a view must see at least one unseen ray
}

TEST(PlanningConfig, RangeOverridePerSliceHeight) {
    PlanningConfig config;
    config.slice_ranges.push_back({1.5, 1.0, 8.0});
    EXPECT_DOUBLE_EQ(RangeForHeight(config, 1.505).max_m, 8.0);
    EXPECT_DOUBLE_EQ(RangeForHeight(config, 1.505).min_m, 1.0);
    EXPECT_DOUBLE_EQ(RangeForHeight(config, 0.5).max_m, 15.0);
    EXPECT_DOUBLE_EQ(RangeForHeight(config, 1.6).max_m, 15.0);
}

}  // namespace
}  // namespace ariadne::planning
