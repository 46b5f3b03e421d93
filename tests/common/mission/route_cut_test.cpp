// The route cut (mission/RouteCut.hpp): the robot scans again after about max_route_m.
#include <gtest/gtest.h>

#include "mission/RouteCut.hpp"

namespace ariadne::mission {
namespace {

using geometry::Pose2;

ViewChoice Route(const std::vector<Pose2>& goals) {
    ViewChoice c;
    c.has_view = true;
    c.goals = goals;
    c.T_map_view = goals.back();
    return c;
}

const LegCheck kAllFree = [](const Pose2&, const Pose2&) { return true; };
const LegCheck kNoneFree = [](const Pose2&, const Pose2&) { return false; };

TEST(CutRoute, StopsOnTheLegAtTheLimit) {
    ViewChoice c = Route({{3, 0, 0}, {6, 0, 0}, {6, 3, 1.57}});
    EXPECT_TRUE(CutRoute({0, 0, 0}, {4.0, 1.0}, kAllFree, &c));
    ASSERT_EQ(c.goals.size(), 2u);
    EXPECT_EQ(c.goals[0].x_m, 3.0);
    EXPECT_NEAR(c.goals[1].x_m, 4.0, 1e-12);  // 1 m into the second leg, heading along it
    EXPECT_NEAR(c.goals[1].y_m, 0.0, 1e-12);
    EXPECT_NEAR(c.goals[1].yaw_rad, 0.0, 1e-12);
    EXPECT_EQ(c.T_map_view.x_m, 6.0);  // the view it was meant for stays on record
    EXPECT_NE(c.how.find("route cut on leg 2 after 4.0 m of 9.0 m"), std::string::npos) << c.how;
}

TEST(CutRoute, CutsALoneFarGoalOnItsLine) {
    ViewChoice lone = Route({{0, 10, 0.3}});
    EXPECT_TRUE(CutRoute({0, 0, 0}, {4.0, 1.0}, kAllFree, &lone));
    ASSERT_EQ(lone.goals.size(), 1u);
    EXPECT_NEAR(lone.goals[0].y_m, 4.0, 1e-12);
    EXPECT_NEAR(lone.goals[0].yaw_rad, M_PI / 2, 1e-12);
}

TEST(CutRoute, FallsBackToTheWaypointOrKeepsTheViewWhenTheStopIsNotFree) {
    ViewChoice c = Route({{3, 0, 0}, {6, 0, 0}, {6, 3, 1.57}});
    EXPECT_TRUE(CutRoute({0, 0, 0}, {4.0, 1.0}, kNoneFree, &c));
    ASSERT_EQ(c.goals.size(), 2u);
    EXPECT_EQ(c.goals[1].x_m, 6.0);
    EXPECT_NE(c.how.find("at waypoint 2 after 6.0 m"), std::string::npos) << c.how;
    ViewChoice lone = Route({{10, 0, 0}});
    EXPECT_FALSE(CutRoute({0, 0, 0}, {4.0, 1.0}, kNoneFree, &lone));
    EXPECT_EQ(lone.goals.front().x_m, 10.0);
}

TEST(CutRoute, KeepsShortRoutesARestBelowTheRemainderAndADisabledLimit) {
    ViewChoice short_route = Route({{1, 0, 0}, {2, 1, 0}});
    EXPECT_FALSE(CutRoute({0, 0, 0}, {4.0, 1.0}, kAllFree, &short_route));
    ViewChoice nearly = Route({{4.9, 0, 0}});  // 0.9 m past the limit: driven on
    EXPECT_FALSE(CutRoute({0, 0, 0}, {4.0, 1.0}, kAllFree, &nearly));
    EXPECT_EQ(nearly.goals.front().x_m, 4.9);
    ViewChoice off = Route({{2, 0, 0}, {4, 0, 0}, {6, 0, 0}});
    EXPECT_FALSE(CutRoute({0, 0, 0}, {0.0, 1.0}, kAllFree, &off));
    EXPECT_EQ(off.goals.size(), 3u);
}

TEST(RouteCutConfig, Validation) {
    EXPECT_TRUE(Validate(RouteCutConfig{}).empty());
    EXPECT_FALSE(Validate(RouteCutConfig{std::nan(""), 1.0}).empty());
    EXPECT_FALSE(Validate(RouteCutConfig{4.0, -1.0}).empty());
}

}  // namespace
}  // namespace ariadne::mission
