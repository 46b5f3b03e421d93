#include "planning/Router.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "PlanningFixtures.hpp"
#include "planning/RobotFootprint.hpp"

namespace ariadne::planning {
namespace {

// Two 5 m x 5 m rooms with a 0.2 m wall between them and a door of the given width.
geometry::LabeledPolygon TwoRoomsWithDoor(double door_m) {
    const double y0 = 2.5 - 0.5 * door_m, y1 = 2.5 + 0.5 * door_m;
    return {test::MakeRing({{0, 0},
                            {5, 0},
                            {5, y0},
                            {5.2, y0},
                            {5.2, 0},
                            {10.2, 0},
                            {10.2, 5},
                            {5.2, 5},
                            {5.2, y1},
                            {5, y1},
                            {5, 5},
                            {0, 5}}),
            {}};
}

double Clearance(const std::vector<geometry::LabeledSegment>& edges, const Eigen::Vector2d& p) {
    double d = 1e9;
    for (const auto& e : edges) d = std::min(d, geometry::DistanceToSegment(p, e.a, e.b));
    return d;
}

struct Scene {
    std::vector<geometry::LabeledPolygon> polygons;
    std::vector<geometry::LabeledSegment> edges;
    EdgeGrid grid;
    explicit Scene(geometry::LabeledPolygon p)
        : polygons{std::move(p)}, edges(SliceEdges(polygons)), grid(edges) {}
};

TEST(Router, PassesTheDoorKeepingClearOfWalls) {
    const Scene scene(TwoRoomsWithDoor(1.0));
    const RobotShapeConfig robot;
    const Eigen::Vector2d start(1.0, 1.0), goal(9.0, 4.0);
    RouteField field(scene.polygons, scene.grid, {}, start, robot, RouterConfig{});
    const Route route = field.RouteTo(goal);
    ASSERT_TRUE(route.found) << route.reason;
    ASSERT_GE(route.waypoints_m.size(), 2u);
    EXPECT_EQ(route.waypoints_m.back(), goal);
    // Every point along the route keeps the inscribed clearance (to within a raster cell).
    std::vector<Eigen::Vector2d> points{start};
    points.insert(points.end(), route.waypoints_m.begin(), route.waypoints_m.end());
    double length = 0.0;
    bool through_door = false;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        length += (points[i + 1] - points[i]).norm();
        for (double t = 0.0; t <= 1.0; t += 0.01) {
            const Eigen::Vector2d p = points[i] + t * (points[i + 1] - points[i]);
            EXPECT_GE(Clearance(scene.edges, p), InscribedClearance(robot) - field.ResolutionM());
        }
        const Eigen::Vector2d a = points[i], b = points[i + 1];
        if ((a.x() - 5.1) * (b.x() - 5.1) <= 0.0 && a.x() != b.x()) {  // crosses the wall's middle
            const double y = a.y() + (b.y() - a.y()) * (5.1 - a.x()) / (b.x() - a.x());
            through_door = std::abs(y - 2.5) < 0.5 - InscribedClearance(robot) + 0.1;
        }
    }
    EXPECT_TRUE(through_door);
    EXPECT_NEAR(route.length_m, length, 1e-9);
    EXPECT_GT(route.length_m, (goal - start).norm());
    EXPECT_LT(route.length_m, 1.25 * (goal - start).norm());
}

TEST(Router, ADoorWiderThanTheInflatedRobotIsPassed) {
    for (const double door : {0.8, 0.85, 0.9}) {  // the robot is 0.7 m wide with its margins
        const Scene scene(TwoRoomsWithDoor(door));
        RouteField field(scene.polygons, scene.grid, {}, {1.0, 1.0}, RobotShapeConfig{},
                         RouterConfig{});
        const Route route = field.RouteTo({9.0, 4.0});
        EXPECT_TRUE(route.found) << "door " << door << ": " << route.reason;
    }
}

TEST(Router, ADoorNarrowerThanTheRobotIsNotPassed) {
    const Scene scene(TwoRoomsWithDoor(0.55));
    RouteField field(scene.polygons, scene.grid, {}, {1.0, 1.0}, RobotShapeConfig{},
                     RouterConfig{});
    const Route route = field.RouteTo({9.0, 4.0});
    EXPECT_FALSE(route.found);
    EXPECT_NE(route.reason.find("no route"), std::string::npos) << route.reason;
    EXPECT_TRUE(field.RouteTo({4.0, 4.0}).found);  // the robot's own room stays reachable
}

TEST(Router, GoesAroundABox) {
    geometry::LabeledPolygon hall{test::Rectangle(0, 0, 12, 6), {}};
    const Scene scene(hall);
    const auto box = test::Box(6.0, 3.0, 2.0, 4.0);  // leaves 1 m on either side
    const Eigen::Vector2d start(2.0, 3.0), goal(10.0, 3.0);
    RouteField field(scene.polygons, scene.grid, {box}, start, RobotShapeConfig{}, RouterConfig{});
    const Route route = field.RouteTo(goal);
    ASSERT_TRUE(route.found) << route.reason;
    Eigen::Vector2d from = start;
    for (const auto& to : route.waypoints_m) {
        EXPECT_FALSE(geometry::FootprintIntersectsSegment(box, from, to));
        from = to;
    }
    EXPECT_GT(route.length_m, 8.5);
}

TEST(Router, RobotParkedAgainstAWallCanLeave) {
    const Scene scene(TwoRoomsWithDoor(1.0));
    const Eigen::Vector2d start(0.32, 2.5);  // nearer to the wall than the inscribed clearance
    RouteField field(scene.polygons, scene.grid, {}, start, RobotShapeConfig{}, RouterConfig{});
    EXPECT_TRUE(field.RouteTo({3.0, 2.5}).found);
}

TEST(Router, CoarsensToRespectTheCellBudget) {
    const Scene scene(TwoRoomsWithDoor(1.0));
    RouterConfig config;
    config.max_cells = 2000;
    RouteField field(scene.polygons, scene.grid, {}, {1.0, 1.0}, RobotShapeConfig{}, config);
    EXPECT_LE(field.Cols() * field.Rows(), 2600);  // the padding adds a few cells
    EXPECT_GT(field.ResolutionM(), config.resolution_m);
}

// A room above a 2 m corridor, joined by a 1 m door in a 0.2 m wall.
geometry::LabeledPolygon RoomOverCorridor() {
    return {test::MakeRing({{0, 0},
                            {12, 0},
                            {12, 2},
                            {4.5, 2},
                            {4.5, 2.2},
                            {8, 2.2},
                            {8, 8.2},
                            {0, 8.2},
                            {0, 2.2},
                            {3.5, 2.2},
                            {3.5, 2},
                            {0, 2}}),
            {}};
}

TEST(Router, TurnsHappenWhereTheRobotCanTurnSoEveryLegIsDrivable) {
    // Through a 1 m door the robot (0.7 m wide with margins) must drive straight: the waypoints
    // before and after the door leave it room to turn, and every leg passes the swept-footprint
    // check of the tests.
    const RobotShapeConfig robot;
    const std::vector<std::pair<geometry::LabeledPolygon, std::vector<Eigen::Vector2d>>> scenes = {
        {TwoRoomsWithDoor(1.0), {{1.0, 4.0}, {9.0, 4.0}, {6.0, 0.8}, {9.5, 1.0}}},
        {RoomOverCorridor(), {{2.8, 6.1}, {10.0, 1.0}, {1.0, 0.8}, {6.0, 1.5}, {8.0, 1.2}}},
    };
    for (const auto& [polygon, points] : scenes) {
        const Scene scene(polygon);
        const PlanningInput input =
            test::OneSlice(scene.polygons, {points[0].x(), points[0].y(), 2.9});
        const auto check = test::StraightSegmentCheck::For(input, robot);
        for (std::size_t g = 1; g < points.size(); ++g) {
            RouteField field(scene.polygons, scene.grid, {}, points[0], robot, RouterConfig{});
            const Route route = field.RouteTo(points[g]);
            ASSERT_TRUE(route.found) << route.reason;
            geometry::Pose2 from = input.T_map_robot;
            for (std::size_t i = 0; i < route.waypoints_m.size(); ++i) {
                const Eigen::Vector2d& w = route.waypoints_m[i];
                const bool last = i + 1 == route.waypoints_m.size();
                const Eigen::Vector2d next = last ? w : route.waypoints_m[i + 1];
                const geometry::Pose2 to{
                    w.x(), w.y(),
                    last ? from.yaw_rad : std::atan2(next.y() - w.y(), next.x() - w.x())};
                if (!last) {
                    EXPECT_GE(Clearance(scene.edges, w),
                              CircumscribedClearance(robot) - field.ResolutionM());
                }
                const Reachability r = check(from, to);
                EXPECT_TRUE(r.collision_free) << "goal " << g << " leg " << i + 1 << " to "
                                              << w.transpose() << ": " << r.reason;
                from = to;
            }
        }
    }
}
// Two 5 m x 5 m rooms side by side (local frame), a wall of the given thickness at x = 5 with a
// door of the given width centred at door_y, turned by yaw about the origin and shifted.
struct DoorScene {
    double door_m, door_y_m, wall_m, yaw_rad;
    Eigen::Vector2d shift_m;
    Eigen::Vector2d ToMap(const Eigen::Vector2d& local) const {
        return Eigen::Rotation2Dd(yaw_rad) * local + shift_m;
    }
    Eigen::Vector2d ToLocal(const Eigen::Vector2d& map) const {
        return Eigen::Rotation2Dd(-yaw_rad) * (map - shift_m);
    }
    geometry::LabeledPolygon Polygon() const {
        const double y0 = door_y_m - 0.5 * door_m, y1 = door_y_m + 0.5 * door_m, x1 = 5.0 + wall_m;
        std::vector<Eigen::Vector2d> v;
        for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{{0, 0},
                                                                     {5, 0},
                                                                     {5, y0},
                                                                     {x1, y0},
                                                                     {x1, 0},
                                                                     {x1 + 5, 0},
                                                                     {x1 + 5, 5},
                                                                     {x1, 5},
                                                                     {x1, y1},
                                                                     {5, y1},
                                                                     {5, 5},
                                                                     {0, 5}}) {
            v.push_back(ToMap(p));
        }
        return {test::MakeRing(v), {}};
    }
};

// The leg that crosses the wall's middle, in the scene's local frame; nullopt when none does.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> DoorLeg(const DoorScene& door,
                                                                   const Eigen::Vector2d& start,
                                                                   const Route& route) {
    const double mid = 5.0 + 0.5 * door.wall_m;
    Eigen::Vector2d a = door.ToLocal(start);
    for (const auto& w : route.waypoints_m) {
        const Eigen::Vector2d b = door.ToLocal(w);
        if ((a.x() - mid) * (b.x() - mid) < 0.0) return std::make_pair(a, b);
        a = b;
    }
    return std::nullopt;
}

TEST(Router, ANarrowDoorIsCrossedSquareAndCentredFromPointsWithRoomToTurn) {
    // Doors 0.9-1.1 m wide (the robot is 0.7 m wide with its margins, and cannot turn in them)
    // in walls 0.1-0.3 m thick, at random places, turned and shifted; start and goal at random
    // in the two rooms. Ground truth: the door's centre line, y = door_y in the local frame.
    const RobotShapeConfig robot;
    const RouterConfig config;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> width(0.9, 1.1), door_y(1.2, 3.8), wall(0.1, 0.3),
        yaw(-3.14159, 3.14159), shift(-20.0, 20.0), inside(1.0, 4.0);
    int crossings = 0, square_without_passes = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const DoorScene door{
            width(rng), door_y(rng), wall(rng), yaw(rng), {shift(rng), shift(rng)}};
        const Scene scene(door.Polygon());
        const Eigen::Vector2d start = door.ToMap({inside(rng), inside(rng)});
        const Eigen::Vector2d goal = door.ToMap({5.0 + door.wall_m + inside(rng), inside(rng)});
        for (const bool passes : {true, false}) {
            RouterConfig c = config;
            c.door_passes = passes;
            RouteField field(scene.polygons, scene.grid, {}, start, robot, c);
            const Route route = field.RouteTo(goal);
            ASSERT_TRUE(route.found) << "trial " << trial << ": " << route.reason;
            const auto leg = DoorLeg(door, start, route);
            ASSERT_TRUE(leg.has_value()) << "trial " << trial;
            const Eigen::Vector2d d = leg->second - leg->first;
            const double tilt_deg = std::atan2(std::abs(d.y()), std::abs(d.x())) * 180.0 / M_PI;
            const double mid = 5.0 + 0.5 * door.wall_m;
            const double off_m =
                leg->first.y() + d.y() * (mid - leg->first.x()) / d.x() - door.door_y_m;
            const bool square = tilt_deg < 1.0 && std::abs(off_m) < 0.01;
            if (!passes) {
                square_without_passes += square;
                continue;
            }
            ++crossings;
            EXPECT_LT(tilt_deg, 1.0) << "trial " << trial;
            EXPECT_LT(std::abs(off_m), 0.01) << "trial " << trial;
            // Both ends of the pass leave room to turn, with the pass's margin.
            const double room = CircumscribedClearance(robot) + config.pass_turn_room_m;
            for (const Eigen::Vector2d& end : {leg->first, leg->second}) {
                EXPECT_GE(Clearance(scene.edges, door.ToMap(end)), room - 1e-9)
                    << "trial " << trial;
                EXPECT_LE(std::abs(end.x() - mid), config.max_pass_approach_m + 1e-9);
            }
        }
    }
    EXPECT_EQ(crossings, 40);
    // The raster's own route is not square and centred in most of these doors.
    EXPECT_LT(square_without_passes, 20);
}

TEST(Router, OutlinesTakeTheBoxesPlace) {
    // A slanted box over the door's west jamb closes most of a 1 m door; the jamb's own convex
    // outline (the region the box was fitted to) leaves it open. With outlines the router
    // keeps clear of them, not of the boxes; an outline across the door closes it.
    const Scene scene(TwoRoomsWithDoor(1.0));
    const Eigen::Vector2d start(1.0, 1.0), goal(9.0, 4.0);
    const auto box = test::Box(5.1, 2.25, 0.6, 0.3, 1.2);  // reaches y = 2.53 in the door
    const std::vector<Eigen::Vector2d> jamb{{4.95, 1.9}, {5.25, 1.9}, {5.25, 2.02}, {4.95, 2.02}};
    const RouterConfig config;
    RouteField boxed(scene.polygons, scene.grid, {box}, start, RobotShapeConfig{}, config);
    EXPECT_FALSE(boxed.RouteTo(goal).found);
    RouteField outlined(scene.polygons, scene.grid, {box}, start, RobotShapeConfig{}, config,
                        std::nullopt, {jamb});
    const Route route = outlined.RouteTo(goal);
    ASSERT_TRUE(route.found) << route.reason;
    Eigen::Vector2d from = start;
    for (const auto& to : route.waypoints_m) {  // the route keeps the inscribed disc off the jamb
        for (double t = 0.0; t <= 1.0; t += 0.01) {
            const Eigen::Vector2d p = from + t * (to - from);
            for (std::size_t i = 0; i < jamb.size(); ++i) {
                EXPECT_GE(geometry::DistanceToSegment(p, jamb[i], jamb[(i + 1) % jamb.size()]),
                          InscribedClearance(RobotShapeConfig{}) - outlined.ResolutionM());
            }
        }
        from = to;
    }
    const std::vector<Eigen::Vector2d> across{{4.9, 1.9}, {5.3, 1.9}, {5.3, 3.1}, {4.9, 3.1}};
    RouteField closed(scene.polygons, scene.grid, {}, start, RobotShapeConfig{}, config,
                      std::nullopt, {across});
    EXPECT_FALSE(closed.RouteTo(goal).found);
}

TEST(Router, AWindowLimitsTheRasterTheDefaultWindowIsTheWholeReach) {
    // A U: two 4 m wide arms, 24 m long, joined at the top. Start and goal at the bottom of the
    // two arms are 6 m apart; the route runs 40 m and more through the top.
    const geometry::LabeledPolygon u{
        test::MakeRing({{0, 0}, {4, 0}, {4, 20}, {6, 20}, {6, 0}, {10, 0}, {10, 24}, {0, 24}}), {}};
    const Scene scene(u);
    const Eigen::Vector2d start(2.0, 2.0), goal(8.0, 2.0);
    const Eigen::AlignedBox2d small(Eigen::Vector2d(-8.0, -8.0), Eigen::Vector2d(18.0, 12.0));
    RouteField windowed(scene.polygons, scene.grid, {}, start, RobotShapeConfig{}, RouterConfig{},
                        small);
    EXPECT_FALSE(windowed.RouteTo(goal).found);
    EXPECT_LE(windowed.Window().max().y(), 12.0);
    RouteField whole(scene.polygons, scene.grid, {}, start, RobotShapeConfig{}, RouterConfig{});
    const Route route = whole.RouteTo(goal);
    ASSERT_TRUE(route.found) << route.reason;
    EXPECT_GT(route.length_m, 40.0);
    RouterConfig near;
    near.max_route_radius_m = 15.0;  // the top of the U is beyond reach
    RouteField limited(scene.polygons, scene.grid, {}, start, RobotShapeConfig{}, near);
    EXPECT_FALSE(limited.RouteTo(goal).found);
}

}  // namespace
}  // namespace ariadne::planning
