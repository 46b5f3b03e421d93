#include <gtest/gtest.h>

#include <map>
#include <polyclipping/clipper.hpp>

#include "support/TestPaths.hpp"
#include "world/CollisionChecker.hpp"
#include "world/FreeSpace.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::world {
namespace {

namespace cl = ClipperLib;

// Points in every room of each shipped world that the robot must be able to reach.
const std::map<std::string, std::vector<Eigen::Vector2d>> kRooms = {
    {"castle_hall",
     {{2.5, 10.0},
      {27.0, 3.0},
      {15.0, 10.0},
      {3.0, 18.5},
      {5.0, 21.5},
      {15.0, 23.0},
      {25.0, 22.0}}},
    {"small_room", {{1.2, 2.5}, {4.5, 3.0}, {6.9, 1.2}}},
    {"office_floor",
     {{2.0, 7.25},
      {22.0, 7.25},
      {3.0, 3.0},
      {11.0, 3.0},
      {17.5, 4.5},
      {3.0, 11.5},
      {11.0, 11.5},
      {22.0, 11.5}}},
    {"cluttered_hall", {{1.5, 1.5}, {18.5, 13.5}, {10.0, 9.5}, {1.5, 13.5}, {18.5, 1.5}}},
};

constexpr double kScale = 1e4;

// The connected regions left of the free space (everything the 0.9 m high robot could touch
// counts) after shrinking it by half a 0.9 m passage.
cl::PolyTree Eroded(const World& world, double half_passage_m) {
    FreeSpaceConfig c;
    c.z_min_m = 0.0;
    c.z_max_m = RobotBody{}.height_m;
    const FreeSpaceResult free = ComputeFreeSpace(world, c);
    EXPECT_TRUE(free.error.empty()) << free.error;
    cl::ClipperOffset offset;
    for (const auto& polygon : free.free) {
        cl::Path outer;
        for (const auto& v : polygon.outer.vertices)
            outer.emplace_back(std::llround(v.x() * kScale), std::llround(v.y() * kScale));
        offset.AddPath(outer, cl::jtMiter, cl::etClosedPolygon);
        for (const auto& hole : polygon.holes) {
            cl::Path h;
            for (const auto& v : hole.vertices)
                h.emplace_back(std::llround(v.x() * kScale), std::llround(v.y() * kScale));
            offset.AddPath(h, cl::jtMiter, cl::etClosedPolygon);
        }
    }
    cl::PolyTree tree;
    offset.Execute(tree, -half_passage_m * kScale);
    return tree;
}

// Index of the eroded region containing p, -1 if none.
int RegionOf(const cl::PolyTree& tree, const Eigen::Vector2d& p) {
    const cl::IntPoint q(std::llround(p.x() * kScale), std::llround(p.y() * kScale));
    int index = 0;
    for (const cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
        if (node->IsHole()) continue;
        bool inside = cl::PointInPolygon(q, node->Contour) == 1;
        for (const cl::PolyNode* hole : node->Childs)
            inside = inside && cl::PointInPolygon(q, hole->Contour) == 0;
        if (inside) return index;
        ++index;
    }
    return -1;
}

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, LoadsWithAValidStart) {
    const WorldLocation location =
        FindWorld(GetParam(), {ariadne::test::SourceDir() / "deploy/worlds"});
    ASSERT_TRUE(location.ok()) << location.error;
    const WorldLoadResult result = LoadWorldFile(location.file);
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const World& w = *result.world;
    EXPECT_EQ(w.name, GetParam());
    EXPECT_TRUE(CheckRobotStart(w, w.robot_start).empty());
    EXPECT_FALSE(CollisionChecker(w).Check(RobotFootprint(w.robot_start)).collides);
    EXPECT_FALSE(w.enclosures.empty());
    EXPECT_GT(w.mesh.TriangleCount(), 100u);
}

TEST_P(ShippedWorld, EveryRoomIsReachableThroughPassagesOf90cm) {
    const WorldLoadResult result =
        LoadWorldFile(ariadne::test::SourceDir() / "deploy/worlds" / (GetParam() + ".yaml"));
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const cl::PolyTree tree = Eroded(*result.world, 0.45);
    const auto& rooms = kRooms.at(GetParam());
    const int start_region = RegionOf(tree, result.world->robot_start.Translation());
    ASSERT_GE(start_region, 0) << "the start has less than 0.45 m clearance";
    for (const auto& room : rooms)
        EXPECT_EQ(RegionOf(tree, room), start_region) << room.transpose();
}

INSTANTIATE_TEST_SUITE_P(DeployWorlds, ShippedWorld,
                         ::testing::Values("castle_hall", "small_room", "office_floor",
                                           "cluttered_hall"));

TEST(ShippedWorlds, CastleHallIsThePapersHall) {
    const WorldLoadResult result =
        LoadWorldFile(ariadne::test::SourceDir() / "deploy/worlds/castle_hall.yaml");
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const World& w = *result.world;
    ASSERT_TRUE(w.ceiling_m.has_value());
    EXPECT_GE(*w.ceiling_m, 6.0);
    FreeSpaceConfig hall_only;
    hall_only.z_min_m = hall_only.z_max_m = 5.5;  // above doors and windows: the hall alone
    const double hall = ComputeFreeSpace(w, hall_only).free_area_m2;
    EXPECT_GT(hall, 0.9 * 20 * 30);
    EXPECT_LT(hall, 20 * 30);
    int tables_jutting = 0;
    for (const auto& o : w.objects) {
        if (o.kind != ObjectKind::kTable || o.part_boxes.front().z_min_m < 0.9) continue;
        ++tables_jutting;  // top above the robot: only the legs block it
    }
    EXPECT_GE(tables_jutting, 4);
}

}  // namespace
}  // namespace ariadne::world
