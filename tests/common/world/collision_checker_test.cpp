#include <gtest/gtest.h>

#include <random>

#include "WorldTestUtil.hpp"
#include "world/CollisionChecker.hpp"
#include "world/Solids.hpp"

namespace ariadne::world {
namespace {

using test::Load;
using test::RoomHeader;

World LoadOk(const std::string& yaml) {
    const WorldLoadResult r = Load(yaml);
    EXPECT_TRUE(r.ok()) << r.ErrorText();
    return r.ok() ? *r.world : World{};
}

geometry::OrientedBox Footprint(double x, double y, double yaw_deg) {
    return RobotFootprint({x, y, yaw_deg * std::numbers::pi / 180.0});
}

TEST(CollisionChecker, HighTableTopPassesOverTheRobotButItsLegsDoNot) {
    // Legs at x = 5 +- 0.55, y = 4 +- 0.15 (inset 0.25 of a 1.6 x 0.8 top), top at 1.01..1.05 m.
    const World w = LoadOk(RoomHeader(
        "  - table: {center: [5, 4], size: [1.6, 0.8], height: 1.05, top_thickness: 0.04,\n"
        "            leg_radius: 0.03, leg_inset: 0.25, yaw: 0, name: high_table}\n"
        "  - table: {center: [5, 6.5], size: [1.6, 0.8], height: 0.75, top_thickness: 0.04,\n"
        "            leg_radius: 0.03, leg_inset: 0.25, yaw: 0, name: low_table}\n"));
    const CollisionChecker checker(w);
    // Under the high top between its legs (robot 0.8 long along x, legs 1.1 apart): free.
    EXPECT_FALSE(checker.Check(Footprint(5.0, 4.0, 0)).collides);
    // Shifted onto a leg.
    const CollisionResult leg = checker.Check(Footprint(5.0 + 0.55 - 0.4 + 0.02, 4.0, 0));
    EXPECT_TRUE(leg.collides);
    EXPECT_EQ(leg.object_name, "high_table");
    EXPECT_EQ(leg.object_index, 1);
    // Just clear of the leg (2 cm).
    EXPECT_FALSE(checker.Check(Footprint(5.0 + 0.55 - 0.4 - 0.03 - 0.02, 4.0, 0)).collides);
    // Under the low top: the top itself (0.71 m) hits the 0.9 m robot.
    const CollisionResult low = checker.Check(Footprint(5.0, 6.5, 0));
    EXPECT_TRUE(low.collides);
    EXPECT_EQ(low.object_name, "low_table");
}

TEST(CollisionChecker, DoorsLetTheRobotThroughAndWindowsDoNot) {
    const World w = LoadOk(
        RoomHeader("      openings:\n"
                   "        - {segment: 0, offset: 2.0, width: 1.2, bottom: 0.0, top: 2.2}\n"
                   "        - {segment: 0, offset: 6.0, width: 1.2, bottom: 1.0, top: 2.2}\n"));
    const CollisionChecker checker(w);
    // Robot turned to pass through the south wall (y = 0) in the door (x 2.0 .. 3.2).
    EXPECT_FALSE(checker.Check(Footprint(2.6, 0.0, 90)).collides);
    EXPECT_TRUE(checker.Check(Footprint(6.6, 0.0, 90)).collides);  // window sill at 1.0 m
    EXPECT_TRUE(checker.Check(Footprint(2.1, 0.0, 90)).collides);  // door jamb
    // Above the door: a box from 2.3 m up collides with the lintel.
    geometry::OrientedBox high = Footprint(2.6, 0.0, 90);
    high.z_min_m = 2.3;
    high.z_max_m = 2.5;
    EXPECT_TRUE(checker.Check(high).collides);
}

TEST(CollisionChecker, CylinderIsRoundNotSquare) {
    const World w =
        LoadOk(RoomHeader("  - cylinder: {center: [5, 4], radius: 0.5, bottom: 0, top: 3}\n"));
    const CollisionChecker checker(w);
    // Footprint corner (x + 0.4, y + 0.3) on the diagonal towards the pillar.
    const double d = 0.5 / std::sqrt(2.0);
    EXPECT_FALSE(checker.Check(Footprint(5.0 - d - 0.4 - 0.01, 4.0 - d - 0.3 - 0.01, 0)).collides);
    EXPECT_TRUE(checker.Check(Footprint(5.0 - d - 0.4 + 0.01, 4.0 - d - 0.3 + 0.01, 0)).collides);
}

TEST(CollisionChecker, MeshTrianglesAndCeilingCollide) {
    const test::TempDir dir;
    dir.Write("panel.obj",
              "v 0 0 0\nv 2 0 0\nv 0 0 2\nf 1 2 3\n");  // a vertical triangle in the x-z plane
    const WorldLoadResult r = Load(
        RoomHeader(
            "  - mesh: {file: panel.obj, scale: 1, position: [4, 5, 0], yaw: 0, name: panel}\n"),
        dir.path());
    ASSERT_TRUE(r.ok()) << r.ErrorText();
    const CollisionChecker checker(*r.world);
    EXPECT_EQ(checker.Check(Footprint(4.5, 5.0, 0)).object_name, "panel");
    EXPECT_FALSE(checker.Check(Footprint(4.5, 5.35, 0)).collides);
    // Beyond the hypotenuse (x + z = 2 from (4, 5)): at x = 6.45 the triangle is only 0 m high.
    EXPECT_FALSE(checker.Check(Footprint(6.45, 5.0, 0)).collides);
    geometry::OrientedBox tall = Footprint(8.0, 2.0, 0);
    tall.z_max_m = 3.5;
    const CollisionResult ceiling = checker.Check(tall);
    EXPECT_TRUE(ceiling.collides);
    EXPECT_EQ(ceiling.object_name, "ceiling");
}

TEST(CollisionChecker, AgreesWithDenseSamplingOfTheFootprint) {
    const World w = LoadOk(RoomHeader(
        "  - box: {center: [3, 3, 0.4], size: [1.0, 0.6, 0.8], yaw: 30}\n"
        "  - prism: {polygon: [[6, 2], [8, 2], [8, 4], [7, 3], [6, 4]], bottom: 0, top: 1}\n"
        "  - cylinder: {center: [4, 6], radius: 0.4, bottom: 0.2, top: 2}\n"
        "  - table: {center: [7, 6], size: [1.2, 0.8], height: 0.8, top_thickness: 0.05,\n"
        "            leg_radius: 0.04, leg_inset: 0.1, yaw: 15}\n"));
    const CollisionChecker checker(w);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(0.8, 9.2), uy(0.8, 7.2), yaw(-3.14, 3.14);
    // True when a grid point (step_m) of the box grown by grow_m lies inside a solid at a height
    // that meets some object (table top 0.75..0.8, cylinder from 0.2).
    const auto sampled_inside = [&](const geometry::OrientedBox& box, double grow_m,
                                    double step_m) {
        const Eigen::Vector2d half = box.half_extent + Eigen::Vector2d::Constant(grow_m);
        for (double u = -half.x(); u <= half.x() + 1e-9; u += step_m) {
            for (double v = -half.y(); v <= half.y() + 1e-9; v += step_m) {
                const Eigen::Vector2d p =
                    box.center_xy + Eigen::Rotation2Dd(box.yaw_rad) * Eigen::Vector2d(u, v);
                for (const double z : {0.05, 0.3, 0.5, 0.77, 0.89}) {
                    if (checker.SolidAt({p.x(), p.y(), z}) >= 0) return true;
                }
            }
        }
        return false;
    };
    int collisions = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const geometry::OrientedBox box =
            Footprint(ux(rng), uy(rng), yaw(rng) * 180.0 / std::numbers::pi);
        const bool collides = checker.Check(box).collides;
        collisions += collides ? 1 : 0;
        // A point of the footprint inside a solid forces a collision ...
        EXPECT_TRUE(!sampled_inside(box, 0.0, 0.04) || collides) << trial;
        // ... and a collision puts a solid within 6 cm of the footprint (legs are 8 cm wide).
        EXPECT_TRUE(!collides || sampled_inside(box, 0.06, 0.02)) << trial;
    }
    EXPECT_GT(collisions, 30);
    EXPECT_LT(collisions, 270);
}

TEST(CollisionChecker, ReportsEveryCollidingObject) {
    const World w =
        LoadOk(RoomHeader("  - box: {center: [5, 4, 0.4], size: [0.2, 0.2, 0.8]}\n"
                          "  - box: {center: [5.3, 4, 0.4], size: [0.2, 0.2, 0.8]}\n"));
    const CollisionChecker checker(w);
    EXPECT_EQ(checker.CollidingObjects(Footprint(5.1, 4.0, 0)), (std::vector<int>{1, 2}));
    EXPECT_EQ(checker.CollidingObjects(Footprint(0.3, 4.0, 0)),
              (std::vector<int>{0}));  // west wall
    EXPECT_TRUE(checker.CollidingObjects(Footprint(2.0, 2.0, 0)).empty());
    // Far outside the world: nothing.
    EXPECT_TRUE(checker.CollidingObjects(Footprint(100.0, 100.0, 0)).empty());
}

}  // namespace
}  // namespace ariadne::world
