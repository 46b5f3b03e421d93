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

TEST(CutRoute, StopsAtTheFirstWaypointPastTheLimit) {
    ViewChoice c = Route({{2, 0, 0}, {4, 0, 0}, {6, 0, 0}, {8, 0, 0}, {8, 3, 1.57}});
    EXPECT_TRUE(CutRoute({0, 0, 0}, 4.0, &c));
    ASSERT_EQ(c.goals.size(), 2u);
    EXPECT_EQ(c.goals.back().x_m, 4.0);
    EXPECT_EQ(c.T_map_view.x_m, 8.0);  // the view it was meant for stays on record
    EXPECT_NE(c.how.find("route cut at waypoint 2 after 4.0 m"), std::string::npos) << c.how;
    // A short route, a lone far goal and a disabled limit are kept.
    ViewChoice short_route = Route({{1, 0, 0}, {2, 1, 0}});
    EXPECT_FALSE(CutRoute({0, 0, 0}, 4.0, &short_route));
    ViewChoice lone = Route({{20, 0, 0}});
    EXPECT_FALSE(CutRoute({0, 0, 0}, 4.0, &lone));
    EXPECT_EQ(lone.goals.size(), 1u);
    ViewChoice off = Route({{2, 0, 0}, {4, 0, 0}, {6, 0, 0}});
    EXPECT_FALSE(CutRoute({0, 0, 0}, 0.0, &off));
    EXPECT_EQ(off.goals.size(), 3u);
}

}  // namespace
}  // namespace ariadne::mission
