#include <gtest/gtest.h>

#include <cmath>

#include "PlanningFixtures.hpp"
#include "planning/ApproachView.hpp"
#include "planning/CandidateSampler.hpp"
#include "planning/NextBestView.hpp"
#include "planning/Router.hpp"
#include "planning/ViewScore.hpp"

namespace ariadne::planning {
namespace {

using geometry::EdgeLabel;

// A 6 m x 6 m room, a 2 m wide corridor east (y 2..4) to x = 12 and north (x 10..12) to
// y = 12, whose end is the only unseen edge: 12 m from the room's middle, behind the bend, so
// no view within the 6 m step limit of a scan in the room can see it.
geometry::LabeledPolygon RoomAndBentCorridor() {
    geometry::LabeledPolygon map;
    map.outer = test::MakeRing(
        {{0, 0}, {6, 0}, {6, 2}, {12, 2}, {12, 12}, {10, 12}, {10, 4}, {6, 4}, {6, 6}, {0, 6}});
    map.outer.labels[4] = EdgeLabel::kUnseen;  // (12, 12) -> (10, 12)
    return map;
}

const Eigen::Vector2d kUnseenMid(11.0, 12.0);

// The planner must walk the robot towards the unseen end in steps that each stay within the
// step limit of the scans so far, and then choose a view that sees it, from several starts and
// candidate draws.
TEST(ApproachView, ReachesAnUnseenEdgeBehindACorridorInRegistrableSteps) {
    const PlanningConfig config;
    for (const Eigen::Vector2d& start :
         {Eigen::Vector2d(3, 3), Eigen::Vector2d(1.5, 4.5), Eigen::Vector2d(4.5, 1.2)}) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            SCOPED_TRACE("start (" + std::to_string(start.x()) + ", " + std::to_string(start.y()) +
                         "), seed " + std::to_string(seed));
            PlanningInput input =
                test::OneSlice({RoomAndBentCorridor()}, {start.x(), start.y(), 0.0});
            input.scan_positions_m = {start};
            const auto check = test::StraightSegmentCheck::For(input);
            PlanningConfig step_config = config;
            bool saw_it = false;
            for (int step = 0; step < 5 && !saw_it; ++step) {
                step_config.seed = DeriveSeed(seed, static_cast<std::uint64_t>(step));
                const NextBestViewPlan plan = PlanNextBestView(input, step_config, check);
                ASSERT_TRUE(plan.has_view) << "step " << step << ": " << plan.reason;
                const Eigen::Vector2d view = plan.T_map_view.Translation();
                EXPECT_LE(DistanceToNearest(view, input.scan_positions_m),
                          config.max_view_step_m + 1e-9)
                    << "step " << step;
                if (plan.approach) {
                    // Progress: nearer the unseen end than any scan so far, by a margin.
                    EXPECT_LT((view - kUnseenMid).norm() + 1.0,
                              DistanceToNearest(kUnseenMid, input.scan_positions_m))
                        << "step " << step;
                } else {
                    EXPECT_GE(plan.gain_rays, MinGainRays(config));
                    saw_it = true;
                }
                input.T_map_robot = plan.T_map_view;
                input.scan_positions_m.push_back(view);
            }
            EXPECT_TRUE(saw_it) << "no view of the corridor's end after 5 steps";
        }
    }
}

// Without approach views (the paper's rule) the same start ends the mission.
TEST(ApproachView, DisabledTheFarUnseenEdgeEndsTheMission) {
    PlanningInput input = test::OneSlice({RoomAndBentCorridor()}, {3.0, 3.0, 0.0});
    input.scan_positions_m = {{3.0, 3.0}};
    PlanningConfig config;
    config.approach.enabled = false;
    const auto plan = PlanNextBestView(input, config, test::StraightSegmentCheck::For(input));
    EXPECT_FALSE(plan.has_view);
    EXPECT_EQ(plan.status, PlanStatus::kInsufficientOverlap) << plan.reason;
}

// A corridor blocked by a box: the target lies beyond the step limit and cannot be reached, so
// there is no approach view, and the reason says so.
TEST(ApproachView, AnUnreachableTargetGivesNoApproachView) {
    PlanningInput input =
        test::OneSlice({RoomAndBentCorridor()}, {3.0, 3.0, 0.0}, {test::Box(8.0, 3.0, 0.6, 2.2)});
    input.scan_positions_m = {{3.0, 3.0}};
    const auto plan =
        PlanNextBestView(input, PlanningConfig{}, test::StraightSegmentCheck::For(input));
    EXPECT_FALSE(plan.has_view) << plan.reason;
    EXPECT_NE(plan.reason.find("approach:"), std::string::npos) << plan.reason;
}

// The leg to the waypoint at the corridor's bend is refused (as when the drift a route builds
// up leaves too little clearance there): every position past the bend shares that leg, so
// the approach view lies before the bend, where the robot scans and the drift starts anew.
TEST(ApproachView, AWaypointLegThatIsNotFreeMovesTheApproachViewBeforeIt) {
    PlanningInput input = test::OneSlice({RoomAndBentCorridor()}, {7.0, 3.0, 0.0});
    input.scan_positions_m = {{7.0, 3.0}};
    const auto straight = test::StraightSegmentCheck::For(input);
    int refused = 0;
    const ReachabilityCheck check = [&](const geometry::Pose2& from, const geometry::Pose2& to) {
        // The waypoint at the bend, heading north (and, past it, anything heading north).
        if (to.x_m > 9.5 && std::abs(to.yaw_rad - 0.5 * M_PI) < 0.5) {
            ++refused;
            return Reachability{false, "refused at the bend"};
        }
        return straight(from, to);
    };
    const NextBestViewPlan plan = PlanNextBestView(input, PlanningConfig{}, check);
    ASSERT_TRUE(plan.has_view) << plan.reason;
    EXPECT_TRUE(plan.approach) << plan.reason;
    EXPECT_LT(plan.T_map_view.y_m, 4.0);  // in the east corridor, before the bend
    EXPECT_GE(plan.T_map_view.x_m, 8.0 - 1e-9);  // at least min_progress_m along
    EXPECT_GT(refused, 0);
}

// The room of RoomAndBentCorridor with a 0.2 m unseen gap in its west wall as well: the gap is
// a reachable view's small gain, the corridor's end a large one beyond the step limit. Without
// competition the robot turns to the gap; with it, the end's score along its route is compared
// with the gap view's, and the higher wins: where the plan approaches, the target's score,
// recomputed from its route, beats the gap view's; where it does not, the gap view stays.
TEST(ApproachView, ATargetBeyondTheStepLimitCompetesWithTheReachableViewsByScore) {
    geometry::LabeledPolygon map;
    map.outer = test::MakeRing({{0, 0}, {6, 0}, {6, 2}, {12, 2}, {12, 12}, {10, 12}, {10, 4},
                                {6, 4}, {6, 6}, {0, 6}, {0, 3.1}, {0, 2.9}});
    map.outer.labels[4] = EdgeLabel::kUnseen;   // the corridor's end
    map.outer.labels[10] = EdgeLabel::kUnseen;  // the gap (0, 3.1) -> (0, 2.9)
    int approached = 0, local = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        PlanningInput input = test::OneSlice({map}, {3.0, 3.0, 0.0});
        input.scan_positions_m = {{3.0, 3.0}};
        const auto check = test::StraightSegmentCheck::For(input);
        PlanningConfig config;
        config.seed = seed;
        config.approach.compete_with_views = false;
        const NextBestViewPlan alone = PlanNextBestView(input, config, check);
        ASSERT_TRUE(alone.has_view) << alone.reason;
        EXPECT_FALSE(alone.approach) << "seed " << seed << ": " << alone.reason;
        EXPECT_LT(alone.T_map_view.x_m, 6.0) << "a view of the gap, in the room";
        config.approach.compete_with_views = true;
        const NextBestViewPlan competing = PlanNextBestView(input, config, check);
        ASSERT_TRUE(competing.has_view) << competing.reason;
        const SlicePlan& slice = competing.slices.front();
        if (competing.approach) {
            ++approached;
            ASSERT_TRUE(slice.approach_target.has_value());
            const Candidate& target = slice.candidates[*slice.approach_target];
            // The target's own route, as the planner's router finds it.
            const EdgeGrid grid(SliceEdges({map}));
            RouteField field({map}, grid, {}, input.T_map_robot.Translation(), config.robot,
                             config.router);
            const Route route = field.RouteTo(target.T_map_view.Translation());
            ASSERT_TRUE(route.found) << route.reason;
            const std::vector<Eigen::Vector2d> via(route.waypoints_m.begin(),
                                                   route.waypoints_m.end() - 1);
            const double target_score =
                Score(target.gain_rays, PolylineLength(input.T_map_robot, via, target.T_map_view),
                      TurnDriveTurnRotation(input.T_map_robot, via, target.T_map_view),
                      config.score);
            EXPECT_GT(target_score, alone.score) << "seed " << seed;
            EXPECT_GT(competing.T_map_view.x_m, 6.0) << "on the way into the corridor";
        } else {
            ++local;
            EXPECT_NEAR(competing.score, alone.score, 1e-9) << "seed " << seed;
        }
    }
    EXPECT_GT(approached, 0) << "the corridor's end outscores the gap on some draws";
}

}  // namespace
}  // namespace ariadne::planning
