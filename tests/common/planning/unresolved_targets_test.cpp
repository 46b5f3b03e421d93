#include <gtest/gtest.h>

#include "PlanningFixtures.hpp"
#include "planning/CandidateSampler.hpp"
#include "planning/EdgeGrid.hpp"
#include "planning/NextBestView.hpp"
#include "planning/UnresolvedTargets.hpp"

namespace ariadne::planning {
namespace {

using geometry::EdgeLabel;

// A 10 m x 10 m room whose only unseen edge (x 3..7 on the top wall) no scan ever resolves
// (the map never changes): the planner aims views at it, and after max_unresolved_views of
// them it must stop, ending with gain_below_threshold, from several candidate draws.
TEST(UnresolvedTargets, AnUnresolvableUnseenEdgeStopsAttractingViewsAfterNViews) {
    const geometry::LabeledPolygon room = test::RoomWithUnseenGap();
    const std::vector<geometry::LabeledSegment> edges = SliceEdges({room});
    for (int n = 1; n <= 3; ++n) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
            PlanningConfig config;
            config.exhaustion.max_unresolved_views = n;
            UnresolvedTargets tracker(config.exhaustion);
            PlanningInput input = test::OneSlice({room}, {5.0, 2.0, 0.0});
            input.scan_positions_m = {{5.0, 2.0}};
            const auto check = test::StraightSegmentCheck::For(input);
            int views = 0;
            NextBestViewPlan plan;
            for (int step = 0; step < 10; ++step) {
                config.seed = DeriveSeed(seed, static_cast<std::uint64_t>(step));
                input.exhausted_unseen_m = tracker.Exhausted();
                plan = PlanNextBestView(input, config, check);
                if (!plan.has_view) break;
                ++views;
                ASSERT_FALSE(plan.target_points_m.empty());
                for (const Eigen::Vector2d& t : plan.target_points_m) {
                    EXPECT_NEAR(t.y(), 10.0, 1e-6);  // aimed at the top wall's gap
                    EXPECT_GT(t.x(), 3.0 - 1e-6);
                    EXPECT_LT(t.x(), 7.0 + 1e-6);
                }
                input.T_map_robot = plan.T_map_view;
                input.scan_positions_m.push_back(plan.T_map_view.Translation());
                tracker.AddOutcome(plan.target_points_m, edges);  // the scan resolved nothing
            }
            EXPECT_EQ(views, n);
            EXPECT_FALSE(plan.has_view);
            EXPECT_EQ(plan.status, PlanStatus::kGainBelowThreshold) << plan.reason;
            EXPECT_GT(plan.exhausted_points, 0u);
            EXPECT_NE(plan.reason.find("given up"), std::string::npos) << plan.reason;
        }
    }
}

// A point that a later scan resolved is forgotten; points of different views merge.
TEST(UnresolvedTargets, ResolvedPointsAreForgottenAndNearbyTargetsMerge) {
    ExhaustionConfig config;
    config.max_unresolved_views = 2;
    UnresolvedTargets tracker(config);
    const geometry::LabeledSegment gap{{3, 10}, {7, 10}, EdgeLabel::kUnseen};
    tracker.AddOutcome({{4.0, 10.0}, {6.0, 10.0}}, {gap});
    EXPECT_EQ(tracker.Tracked(), 2u);
    EXPECT_TRUE(tracker.Exhausted().empty());
    // The second view aims 0.1 m beside the first point: the same point, now given up.
    tracker.AddOutcome({{4.1, 10.0}, {4.15, 10.05}}, {gap});
    ASSERT_EQ(tracker.Exhausted().size(), 1u);
    EXPECT_NEAR(tracker.Exhausted()[0].x(), 4.0, 1e-12);
    // Targets away from every unseen edge (already resolved) are not tracked.
    tracker.AddOutcome({{5.0, 5.0}}, {gap});
    EXPECT_EQ(tracker.Tracked(), 2u);
    // The gap turns seen: everything is forgotten.
    tracker.AddOutcome({}, {{{3, 10}, {7, 10}, EdgeLabel::kSeen}});
    EXPECT_EQ(tracker.Tracked(), 0u);
    EXPECT_TRUE(tracker.Exhausted().empty());
    // 0 disables giving up.
    config.max_unresolved_views = 0;
    UnresolvedTargets never(config);
    for (int i = 0; i < 5; ++i) never.AddOutcome({{4.0, 10.0}}, {gap});
    EXPECT_TRUE(never.Exhausted().empty());
}

}  // namespace
}  // namespace ariadne::planning
