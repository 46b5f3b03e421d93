#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "PlanningFixtures.hpp"
#include "geometry/Angles.hpp"
#include "planning/EdgeGrid.hpp"
#include "planning/NextBestView.hpp"
#include "planning/RobotFootprint.hpp"
#include "planning/ViewGain.hpp"
#include "planning/ViewScore.hpp"

namespace ariadne::planning {
namespace {

using geometry::EdgeLabel;
using geometry::Pose2;

// A 16 m x 10 m hall with two pillars, unseen gaps in the top and right walls, and two tables.
PlanningInput Hall() {
    geometry::LabeledPolygon hall;
    hall.outer.vertices = {{0, 0}, {16, 0}, {16, 4}, {16, 7}, {16, 10}, {11, 10}, {8, 10}, {0, 10}};
    hall.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kSeen, EdgeLabel::kUnseen,
                         EdgeLabel::kSeen, EdgeLabel::kSeen, EdgeLabel::kUnseen,
                         EdgeLabel::kSeen, EdgeLabel::kSeen};
    hall.holes.push_back(test::Rectangle(5, 4, 6, 5, true));
    hall.holes.push_back(test::Rectangle(10, 4, 11, 5, true));
    return test::OneSlice(
        {hall}, {2.0, 2.0, 0.0},
        {test::Box(8.0, 2.0, 1.6, 0.8, 0.3), test::Box(12.0, 7.5, 2.0, 1.0, -0.4)});
}

bool SamePlan(const NextBestViewPlan& a, const NextBestViewPlan& b) {
    if (a.status != b.status || a.slices.size() != b.slices.size()) return false;
    const auto& ca = a.slices[0].candidates;
    const auto& cb = b.slices[0].candidates;
    if (ca.size() != cb.size() || a.slices[0].chosen != b.slices[0].chosen) return false;
    for (std::size_t i = 0; i < ca.size(); ++i) {
        if (ca[i].T_map_view.x_m != cb[i].T_map_view.x_m || ca[i].gain_rays != cb[i].gain_rays ||
            ca[i].status != cb[i].status) {
            return false;
        }
    }
    return a.T_map_view.x_m == b.T_map_view.x_m && a.T_map_view.yaw_rad == b.T_map_view.yaw_rad;
}

TEST(NextBestView, FindsAReachableViewOfTheGaps) {
    const PlanningInput input = Hall();
    const auto check = test::StraightSegmentCheck::For(input);
    const NextBestViewPlan plan = PlanNextBestView(input, PlanningConfig{}, check);
    ASSERT_EQ(plan.status, PlanStatus::kOk) << plan.reason;
    ASSERT_TRUE(plan.has_view);
    EXPECT_TRUE(plan.reachability_checked);
    EXPECT_EQ(plan.slices[0].candidates.size(), 200u);
    EXPECT_GE(plan.gain_rays, MinGainRays(PlanningConfig{}));
    EXPECT_TRUE(check(input.T_map_robot, plan.T_map_view).collision_free ||
                plan.waypoints_m.size() > 1);
    EXPECT_EQ(plan.waypoints_m.back(), plan.T_map_view.Translation());
    EXPECT_GT(plan.planning_time_ms, 0.0);
}

TEST(NextBestView, SameSeedSamePlanOtherSeedOtherCandidates) {
    const PlanningInput input = Hall();
    const auto check = test::StraightSegmentCheck::For(input);
    PlanningConfig config;
    config.seed = 5;
    const auto a = PlanNextBestView(input, config, check),
               b = PlanNextBestView(input, config, check);
    EXPECT_TRUE(SamePlan(a, b));
    config.seed = 6;
    const auto c = PlanNextBestView(input, config, check);
    EXPECT_NE(a.slices[0].candidates[0].T_map_view.x_m, c.slices[0].candidates[0].T_map_view.x_m);
}

TEST(NextBestView, NoKeptCandidateOverlapsABoxOrAnEdge) {
    const PlanningInput input = Hall();
    PlanningConfig config;
    config.num_candidates = 2000;
    const auto plan = PlanNextBestView(input, config, test::StraightSegmentCheck::For(input));
    const auto edges = SliceEdges(input.slices[0].polygons);
    int box_rejections = 0;
    for (const Candidate& c : plan.slices[0].candidates) {
        bool inside_box = false;
        for (const auto& box : input.boxes) {
            inside_box |= DistanceToFootprint(box, c.T_map_view.Translation()) == 0.0;
        }
        if (c.status == CandidateStatus::kFootprintHitsBox) {
            ++box_rejections;
            continue;
        }
        ASSERT_FALSE(inside_box) << "a candidate inside a box was kept: " << ToString(c.status);
        if (c.status == CandidateStatus::kFootprintHitsEdge) continue;
        const auto footprint = FootprintAt(c.T_map_view, config.robot);
        for (const auto& box : input.boxes)
            ASSERT_FALSE(geometry::FootprintsOverlap(footprint, box));
        for (const auto& e : edges) {
            ASSERT_FALSE(geometry::FootprintIntersectsSegment(footprint, e.a, e.b));
        }
    }
    EXPECT_GT(box_rejections, 10);
}

TEST(NextBestView, ViewsLeaveRoomToTurnUnlessToldOtherwise) {
    const PlanningInput input = Hall();
    const auto edges = SliceEdges(input.slices[0].polygons);
    const auto nearest = [&](const Eigen::Vector2d& p) {
        double d = 1e9;
        for (const auto& e : edges) d = std::min(d, geometry::DistanceToSegment(p, e.a, e.b));
        for (const auto& b : input.boxes) d = std::min(d, DistanceToFootprint(b, p));
        return d;
    };
    PlanningConfig config;
    config.num_candidates = 2000;
    for (const bool turning : {true, false}) {
        config.view_needs_turning_room = turning;
        const auto plan = PlanNextBestView(input, config);
        int kept = 0, tight = 0;
        for (const Candidate& c : plan.slices[0].candidates) {
            if (c.status == CandidateStatus::kFootprintHitsBox ||
                c.status == CandidateStatus::kFootprintHitsEdge) {
                continue;
            }
            ++kept;
            tight += nearest(c.T_map_view.Translation()) < CircumscribedClearance(config.robot);
        }
        EXPECT_GT(kept, 1000);
        if (turning) {
            EXPECT_EQ(tight, 0);
        } else {
            EXPECT_GT(tight, 20);
        }
    }
}

TEST(NextBestView, TheChosenViewIsTheBestOfAnExhaustiveSearch) {
    PlanningConfig config;
    config.router.enabled = false;
    config.score = {0.3, 0.5};  // strong terms, so checking order matters
    for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        config.seed = seed;
        PlanningInput input = Hall();
        const auto check = test::StraightSegmentCheck::For(input);
        const auto plan = PlanNextBestView(input, config, check);
        ASSERT_TRUE(plan.has_view) << plan.reason;
        const auto& slice = plan.slices[0];
        double best = -1.0;
        for (const Candidate& c : slice.candidates) {
            const bool rated = c.status == CandidateStatus::kChosen ||
                               c.status == CandidateStatus::kReachable ||
                               c.status == CandidateStatus::kNotChecked ||
                               c.status == CandidateStatus::kUnreachable;
            if (!rated) continue;
            const Reachability r = check(input.T_map_robot, c.T_map_view);
            if (!r.collision_free) continue;
            const double turn =
                std::abs(geometry::AngleDiff(c.T_map_view.yaw_rad, input.T_map_robot.yaw_rad));
            best = std::max(best, Score(c.gain_rays, r.path_length_m,
                                        std::max(r.rotation_rad, turn), config.score));
        }
        EXPECT_NEAR(plan.score, best, 1e-12);
        EXPECT_LT(slice.reachability_checks, slice.candidates.size());  // lazy: not all checked
        for (const Candidate& c : slice.candidates) {
            if (c.status == CandidateStatus::kNotChecked) {
                EXPECT_LE(c.bound_score, plan.score);
            }
        }
    }
}

TEST(NextBestView, RoutesThroughADoorWhenNoViewIsDirectlyReachable) {
    // Left room explored; the right room, behind a wall with a 1.2 m door near the bottom, has
    // its unseen far wall out of sight of the left room.
    geometry::LabeledPolygon rooms;
    rooms.outer.vertices = {{0, 0},    {5, 0},   {5, 0.4},   {5.2, 0.4}, {5.2, 0}, {10.2, 0},
                            {10.2, 8}, {5.2, 8}, {5.2, 1.6}, {5, 1.6},   {5, 8},   {0, 8}};
    rooms.outer.labels.assign(12, EdgeLabel::kSeen);
    rooms.outer.labels[6] = EdgeLabel::kUnseen;  // (10.2, 8) -> (5.2, 8): the right room's top
    PlanningInput input = test::OneSlice({rooms}, {1.5, 6.0, 0.0});
    PlanningConfig config;
    config.min_overlap_fraction = 0.0;
    int calls = 0;
    auto check = test::StraightSegmentCheck::For(input);
    check.calls = &calls;
    const auto plan = PlanNextBestView(input, config, check);
    ASSERT_EQ(plan.status, PlanStatus::kOk) << plan.reason;
    const auto& view = plan.slices[0].candidates[*plan.slices[0].chosen];
    EXPECT_TRUE(view.routed);
    EXPECT_GT(plan.T_map_view.x_m, 5.2);
    ASSERT_GE(plan.waypoints_m.size(), 2u);
    EXPECT_GT(plan.path_length_m,
              (plan.T_map_view.Translation() - input.T_map_robot.Translation()).norm());
    EXPECT_EQ(static_cast<std::size_t>(calls), plan.slices[0].reachability_checks);
    Pose2 from = input.T_map_robot;  // every leg passes our own check
    for (std::size_t i = 0; i < plan.waypoints_m.size(); ++i) {
        Pose2 to = plan.T_map_view;
        if (i + 1 < plan.waypoints_m.size()) {
            const Eigen::Vector2d next = plan.waypoints_m[i + 1] - plan.waypoints_m[i];
            to = {plan.waypoints_m[i].x(), plan.waypoints_m[i].y(), std::atan2(next.y(), next.x())};
        }
        EXPECT_TRUE(check(from, to).collision_free) << "leg " << i;
        from = to;
    }
    config.router.enabled = false;  // the paper's rule alone finds nothing here
    EXPECT_EQ(PlanNextBestView(input, config, check).status, PlanStatus::kNoReachableView);
}

TEST(NextBestView, TerminationSaysWhy) {
    const auto check_of = [](const PlanningInput& in) {
        return test::StraightSegmentCheck::For(in);
    };
    geometry::LabeledPolygon closed{test::Rectangle(0, 0, 10, 10), {}};
    PlanningInput done = test::OneSlice({closed}, {5, 5, 0});
    EXPECT_EQ(PlanNextBestView(done, {}, check_of(done)).status, PlanStatus::kNoUnseenEdges);

    // A 1 cm gap: under 3 degrees of fan from anywhere beyond the 0.5 m minimum range.
    PlanningInput tiny = test::OneSlice({test::RoomWithUnseenGap(4.995, 5.005)}, {5, 2, 0});
    const auto tiny_plan = PlanNextBestView(tiny, {}, check_of(tiny));
    EXPECT_EQ(tiny_plan.status, PlanStatus::kGainBelowThreshold) << tiny_plan.reason;

    PlanningInput gap = test::OneSlice({test::RoomWithUnseenGap()}, {5, 2, 0});
    const ReachabilityCheck never = [](const Pose2&, const Pose2&) {
        return Reachability{false, "blocked", std::nan(""), std::nan("")};
    };
    PlanningConfig no_router;
    no_router.router.enabled = false;
    const auto blocked = PlanNextBestView(gap, no_router, never);
    EXPECT_EQ(blocked.status, PlanStatus::kNoReachableView);
    for (const Candidate& c : blocked.slices[0].candidates) {
        if (c.status == CandidateStatus::kUnreachable) {
            EXPECT_NE(c.reason.find("blocked"), std::string::npos);
        }
    }
    PlanningConfig tight = no_router;
    tight.max_reachability_checks = 3;
    const auto budget = PlanNextBestView(gap, tight, never);
    EXPECT_EQ(budget.status, PlanStatus::kNoReachableView);
    EXPECT_TRUE(budget.slices[0].budget_exhausted);
    EXPECT_EQ(budget.slices[0].reachability_checks, 3u);
}

TEST(NextBestView, TooLittleOverlapIsReported) {
    geometry::LabeledPolygon unknown{test::Rectangle(0, 0, 10, 10, false, EdgeLabel::kUnseen), {}};
    PlanningInput input = test::OneSlice({unknown}, {5, 5, 0});
    const auto plan = PlanNextBestView(input, {}, test::StraightSegmentCheck::For(input));
    EXPECT_EQ(plan.status, PlanStatus::kInsufficientOverlap) << plan.reason;
    PlanningConfig lax;
    lax.min_overlap_fraction = 0.0;
    EXPECT_EQ(PlanNextBestView(input, lax, test::StraightSegmentCheck::For(input)).status,
              PlanStatus::kOk);
}

// A 30 m x 6 m gallery whose only unseen edge is its far end (x = 30): only views beyond
// x = 15 see it within the laser's 15 m. Views farther than max_view_step_m from every scan
// position are refused (the map there is too sparse to register a scan against).
TEST(NextBestView, ViewsStayWithinTheStepLimitOfTheScans) {
    geometry::LabeledPolygon gallery;
    gallery.outer.vertices = {{0, 0}, {30, 0}, {30, 6}, {0, 6}};
    gallery.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kUnseen, EdgeLabel::kSeen,
                            EdgeLabel::kSeen};
    PlanningInput input = test::OneSlice({gallery}, {2, 3, 0});
    PlanningConfig config;
    config.min_overlap_fraction = 0.0;
    const auto check = test::StraightSegmentCheck::For(input);
    // No scan positions: no limit, the view lies far beyond the step.
    const auto free = PlanNextBestView(input, config, check);
    ASSERT_TRUE(free.has_view) << free.reason;
    EXPECT_GT(free.T_map_view.x_m - 2.0, config.max_view_step_m);
    // Scanned only at the start: nothing registrable sees the far end; without approach views
    // the planner gives up.
    input.scan_positions_m = {{2, 3}};
    PlanningConfig paper = config;
    paper.approach.enabled = false;
    const auto near = PlanNextBestView(input, paper, check);
    EXPECT_FALSE(near.has_view);
    EXPECT_EQ(near.status, PlanStatus::kInsufficientOverlap) << near.reason;
    // With them it goes part of the way, staying within the step limit (ApproachView tests).
    const auto approach = PlanNextBestView(input, config, check);
    ASSERT_TRUE(approach.has_view) << approach.reason;
    EXPECT_TRUE(approach.approach);
    EXPECT_LE((approach.T_map_view.Translation() - Eigen::Vector2d(2, 3)).norm(),
              config.max_view_step_m + 1e-9);
    EXPECT_GE(approach.T_map_view.x_m - 2.0, config.approach.min_progress_m);
    // A scan at x = 14 makes views up to x = 20 registrable, and those see the far end.
    input.scan_positions_m.push_back({14, 3});
    const auto relay = PlanNextBestView(input, config, check);
    ASSERT_TRUE(relay.has_view) << relay.reason;
    EXPECT_LE((relay.T_map_view.Translation() - Eigen::Vector2d(14, 3)).norm(),
              config.max_view_step_m);
    EXPECT_GT(relay.T_map_view.x_m, 15.0);
}

// A room seen all around but for a 0.4 m x 0.4 m hole whose edges are all unseen: the shadows
// of a thin object the scans surrounded. No view can make them seen, so exploration is complete;
// counting them unseen (object_hole_max_area_m2 = 0) keeps planning views of it forever.
TEST(NextBestView, SmallUnseenHolesAreObjectsNotUnexploredSpace) {
    geometry::LabeledPolygon room{test::Rectangle(0, 0, 10, 8), {}};
    room.holes.push_back(test::Rectangle(4.8, 3.8, 5.2, 4.2, true, EdgeLabel::kUnseen));
    const PlanningInput input = test::OneSlice({room}, {2, 2, 0});
    const auto check = test::StraightSegmentCheck::For(input);
    const auto plan = PlanNextBestView(input, PlanningConfig{}, check);
    EXPECT_FALSE(plan.has_view);
    EXPECT_EQ(plan.status, PlanStatus::kNoUnseenEdges) << plan.reason;
    PlanningConfig literal;
    literal.object_hole_max_area_m2 = 0.0;
    const auto chasing = PlanNextBestView(input, literal, check);
    EXPECT_TRUE(chasing.has_view) << chasing.reason;
    // A larger unexplored hole (2 m x 2 m) stays unexplored space.
    room.holes.back() = test::Rectangle(4, 3, 6, 5, true, EdgeLabel::kUnseen);
    const PlanningInput big = test::OneSlice({room}, {2, 2, 0});
    EXPECT_TRUE(PlanNextBestView(big, PlanningConfig{}, test::StraightSegmentCheck::For(big))
                    .has_view);
}

TEST(NextBestView, BadInputGivesAClearResultNeverACrash) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto expect = [](const PlanningInput& in, PlanStatus status, const std::string& words,
                           const PlanningConfig& config = {}) {
        const auto plan = PlanNextBestView(in, config, test::StraightSegmentCheck{});
        EXPECT_EQ(plan.status, status) << plan.reason;
        EXPECT_FALSE(plan.has_view);
        EXPECT_NE(plan.reason.find(words), std::string::npos) << plan.reason;
    };
    expect(PlanningInput{}, PlanStatus::kEmptyMap, "no slice");
    expect(test::OneSlice({}, {1, 1, 0}), PlanStatus::kEmptyMap, "no free area");
    expect(test::OneSlice({test::RoomWithUnseenGap()}, {20, 5, 0}), PlanStatus::kPoseOutsideMap,
           "outside");
    expect(test::OneSlice({test::RoomWithUnseenGap()}, {nan, 5, 0}), PlanStatus::kInvalidInput,
           "T_map_robot");
    auto bad_vertex = test::OneSlice({test::RoomWithUnseenGap()}, {5, 5, 0});
    bad_vertex.slices[0].polygons[0].outer.vertices[2].x() = nan;
    expect(bad_vertex, PlanStatus::kInvalidInput, "slices[0].polygons[0].outer.vertices[2]");
    auto bad_labels = test::OneSlice({test::RoomWithUnseenGap()}, {5, 5, 0});
    bad_labels.slices[0].polygons[0].outer.labels.pop_back();
    expect(bad_labels, PlanStatus::kInvalidInput, "edge labels");
    auto bad_box =
        test::OneSlice({test::RoomWithUnseenGap()}, {5, 5, 0}, {test::Box(2, 2, nan, 1)});
    expect(bad_box, PlanStatus::kInvalidInput, "boxes[0]");
    auto bad_outline = test::OneSlice({test::RoomWithUnseenGap()}, {5, 5, 0});
    bad_outline.obstacle_outlines = {{{1, 1}, {2, 1}, {2, 2}}, {{1, 1}, {nan, 1}, {2, 2}}};
    expect(bad_outline, PlanStatus::kInvalidInput, "obstacle_outlines[1]");
    bad_outline.obstacle_outlines = {{{1, 1}, {2, 1}}};
    expect(bad_outline, PlanStatus::kInvalidInput, "obstacle_outlines[0] has fewer than 3");
    PlanningConfig bad_config;
    bad_config.score.c1_per_m = -1.0;
    expect(test::OneSlice({test::RoomWithUnseenGap()}, {5, 5, 0}), PlanStatus::kInvalidConfig,
           "score.c1_per_m", bad_config);
    PlanningInput many = test::OneSlice({test::RoomWithUnseenGap()}, {5, 5, 0});
    many.slices.resize(6, many.slices[0]);
    expect(many, PlanStatus::kInvalidInput, "at most 5");
}

TEST(NextBestView, WithoutACheckEveryViewCountsAsDirect) {
    const PlanningInput input = Hall();
    const auto plan = PlanNextBestView(input, PlanningConfig{});
    ASSERT_TRUE(plan.has_view);
    EXPECT_FALSE(plan.reachability_checked);
    EXPECT_EQ(plan.slices[0].reachability_checks, 0u);
    EXPECT_NEAR(plan.path_length_m,
                (plan.T_map_view.Translation() - input.T_map_robot.Translation()).norm(), 1e-12);
}

TEST(NextBestView, SlicesAreComparedByTheGainSummedOverHeights) {
    // Slice 0: a room with a small gap; slice 1 (1.5 m): the same room seen above a low
    // cupboard row, with a wide gap on the left wall.
    PlanningInput input = test::OneSlice({test::RoomWithUnseenGap(4.5, 5.5)}, {5, 3, 0});
    geometry::LabeledPolygon upper{test::Rectangle(0, 0, 10, 10), {}};
    upper.outer.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 7}, {0, 2}};
    upper.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kSeen,   EdgeLabel::kSeen,
                          EdgeLabel::kSeen, EdgeLabel::kUnseen, EdgeLabel::kSeen};
    input.slices.push_back({1.5, {upper}});
    PlanningConfig config;
    const auto plan = PlanNextBestView(input, config, test::StraightSegmentCheck::For(input));
    ASSERT_EQ(plan.status, PlanStatus::kOk) << plan.reason;
    ASSERT_EQ(plan.slices.size(), 2u);
    for (std::size_t s = 0; s < 2; ++s) {
        const SlicePlan& slice = plan.slices[s];
        ASSERT_TRUE(slice.chosen);
        const Candidate& view = slice.candidates[*slice.chosen];
        // Re-rate the view in the other slice with the same half turn.
        const std::size_t t = 1 - s;
        const EdgeGrid other(SliceEdges(input.slices[t].polygons));
        ViewRater rater(other, config.laser, RangeForHeight(config, input.slices[t].height_m));
        const int expected =
            view.gain_rays +
            rater.RateWindow(view.T_map_view.Translation(), view.window_start).gain_rays;
        EXPECT_EQ(slice.combined_gain_rays, expected);
        EXPECT_NEAR(slice.combined_score,
                    Score(expected, view.path_length_m, view.rotation_rad, config.score), 1e-12);
    }
    const std::size_t winner = *plan.chosen_slice;
    EXPECT_GE(plan.slices[winner].combined_score, plan.slices[1 - winner].combined_score);
    EXPECT_EQ(plan.T_map_view.x_m,
              plan.slices[winner].candidates[*plan.slices[winner].chosen].T_map_view.x_m);
}

TEST(NextBestViewRouting, TheRoutingWindowGrowsWhenTheDetourIsLong) {
    // The U of the router test: the only unseen edge is the bottom of the right arm, out of
    // sight from the left arm; the route through the top is far longer than the first window.
    geometry::LabeledPolygon u{
        test::MakeRing({{0, 0}, {4, 0}, {4, 20}, {6, 20}, {6, 0}, {10, 0}, {10, 24}, {0, 24}}), {}};
    u.outer.labels[4] = EdgeLabel::kUnseen;  // (6, 0) -> (10, 0)
    const PlanningInput input = test::OneSlice({u}, {2.0, 2.0, 0.0});
    PlanningConfig config;
    config.min_overlap_fraction = 0.0;
    config.score = {0.02, 0.1};  // a far view must still be worth the drive
    const auto plan = PlanNextBestView(input, config, test::StraightSegmentCheck::For(input));
    ASSERT_EQ(plan.status, PlanStatus::kOk) << plan.reason;
    EXPECT_GT(plan.T_map_view.x_m, 6.0);
    EXPECT_GT(plan.path_length_m, 20.0);
    EXPECT_GE(plan.waypoints_m.size(), 3u);
}

}  // namespace
}  // namespace ariadne::planning
