#include <gtest/gtest.h>

#include "WorldTestUtil.hpp"
#include "world/FreeSpace.hpp"

namespace ariadne::world {
namespace {

using test::Load;
using test::RoomHeader;

World LoadOk(const std::string& yaml) {
    const WorldLoadResult r = Load(yaml);
    EXPECT_TRUE(r.ok()) << r.ErrorText();
    return r.ok() ? *r.world : World{};
}

FreeSpaceConfig Band(double z_min, double z_max, FreeRegion region = FreeRegion::kReachable) {
    FreeSpaceConfig c;
    c.z_min_m = z_min;
    c.z_max_m = z_max;
    c.region = region;
    return c;
}

constexpr double kRoomArea = 9.8 * 7.8;  // RoomHeader: 10 x 8 m, walls 0.2 m thick, centred

TEST(FreeSpace, RoomAreaIsTheInsideOfItsWalls) {
    const World w = LoadOk(RoomHeader());
    const FreeSpaceResult r = ComputeFreeSpace(w);
    ASSERT_TRUE(r.error.empty()) << r.error;
    ASSERT_EQ(r.free.size(), 1u);
    EXPECT_NEAR(r.free_area_m2, kRoomArea, 1e-4);
    EXPECT_TRUE(r.free[0].holes.empty());
    EXPECT_GT(geometry::SignedArea(r.free[0].outer.vertices), 0.0);  // counter-clockwise
    ASSERT_EQ(r.obstacles.size(), 1u);                               // the wall ring with its hole
    EXPECT_NEAR(geometry::Area(r.obstacles[0]), 10.2 * 8.2 - kRoomArea, 1e-4);
}

TEST(FreeSpace, TableLegsAtKneeHeightTopAtItsHeight) {
    const World w = LoadOk(RoomHeader(
        "  - table: {center: [5, 4], size: [1.6, 0.8], height: 1.05, top_thickness: 0.04,\n"
        "            leg_radius: 0.03, leg_inset: 0.25, yaw: 30}\n"
        "  - box: {center: [7, 6, 0.2], size: [1.0, 0.5, 0.4]}\n"));
    const double leg = std::numbers::pi * 0.03 * 0.03;
    const FreeSpaceResult knee = ComputeFreeSpace(w, Band(0.45, 0.55));
    EXPECT_NEAR(knee.free_area_m2, kRoomArea - 4 * leg, 2e-4);  // box is 0.4 high: below the band
    ASSERT_EQ(knee.free.size(), 1u);
    EXPECT_EQ(knee.free[0].holes.size(), 4u);
    const FreeSpaceResult top = ComputeFreeSpace(w, Band(1.02, 1.03));
    EXPECT_NEAR(top.free_area_m2, kRoomArea - 1.6 * 0.8, 1e-4);
    const FreeSpaceResult low = ComputeFreeSpace(w, Band(0.1, 0.2));
    EXPECT_NEAR(low.free_area_m2, kRoomArea - 4 * leg - 0.5, 2e-4);
}

TEST(FreeSpace, DoorsConnectRoomsOnlyBelowTheirTop) {
    // A partition at x = 5 with a door splits the room into two 4.8 m wide halves.
    const World w = LoadOk(RoomHeader(
        "  - walls:\n"
        "      points: [[5, 0], [5, 8]]\n"
        "      height: 3.0\n"
        "      thickness: 0.2\n"
        "      openings: [{segment: 0, offset: 3.0, width: 1.0, bottom: 0.0, top: 2.0}]\n"));
    const double half = 4.8 * 7.8;
    const FreeSpaceResult low = ComputeFreeSpace(w, Band(0.45, 0.55));
    ASSERT_EQ(low.free.size(), 1u);
    EXPECT_NEAR(low.free_area_m2, 2 * half + 1.0 * 0.2, 1e-4);  // both halves and the doorway
    const FreeSpaceResult high = ComputeFreeSpace(w, Band(2.4, 2.5));
    ASSERT_EQ(high.free.size(), 1u);
    EXPECT_NEAR(high.free_area_m2, half, 1e-4);  // only the start's half
    const FreeSpaceResult enclosed = ComputeFreeSpace(w, Band(2.4, 2.5, FreeRegion::kAllEnclosed));
    EXPECT_EQ(enclosed.free.size(), 2u);
    EXPECT_NEAR(enclosed.free_area_m2, 2 * half, 1e-4);
    FreeSpaceConfig other = Band(2.4, 2.5);
    other.seed_xy = Eigen::Vector2d(8.0, 4.0);
    EXPECT_NEAR(ComputeFreeSpace(w, other).free_area_m2, half, 1e-4);
}

TEST(FreeSpace, AllRegionsIncludeTheOutside) {
    const World w = LoadOk(RoomHeader());
    FreeSpaceConfig c = Band(0.45, 0.55, FreeRegion::kAll);
    c.margin_m = 1.0;
    const FreeSpaceResult r = ComputeFreeSpace(w, c);
    EXPECT_EQ(r.free.size(), 2u);
    EXPECT_NEAR(r.free_area_m2, kRoomArea + 12.2 * 10.2 - 10.2 * 8.2, 1e-3);
}

TEST(FreeSpace, SeedInsideAnObstacleIsAnError) {
    const World w = LoadOk(RoomHeader());
    FreeSpaceConfig c;
    c.seed_xy = Eigen::Vector2d(0.0, 4.0);  // inside the west wall
    const FreeSpaceResult r = ComputeFreeSpace(w, c);
    EXPECT_TRUE(r.free.empty());
    EXPECT_FALSE(r.error.empty());
}

TEST(FreeSpace, MeshCrossSectionsBlockTheCut) {
    const test::TempDir dir;
    // A vertical 2 x 2 m square panel (two triangles) across the room at x = 5, y 0..8 -> splits
    // it.
    dir.Write("panel.obj", "v 0 0 0\nv 0 8 0\nv 0 8 2\nv 0 0 2\nf 1 2 3\nf 1 3 4\n");
    const WorldLoadResult loaded =
        Load(RoomHeader("  - mesh: {file: panel.obj, scale: 1, position: [5, 0, 0], yaw: 0}\n"),
             dir.path());
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    const FreeSpaceResult r = ComputeFreeSpace(*loaded.world, Band(0.45, 0.55));
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_NEAR(r.free_area_m2, (4.9 - 0.005) * 7.8, 1e-3);  // west half minus half the 1 cm width
    EXPECT_NEAR(ComputeFreeSpace(*loaded.world, Band(2.4, 2.5)).free_area_m2, kRoomArea, 1e-4);
}

TEST(FreeSpace, RasterMatchesThePolygons) {
    const World w =
        LoadOk(RoomHeader("  - cylinder: {center: [5, 4], radius: 1.0, bottom: 0, top: 3}\n"));
    const FreeSpaceResult r = ComputeFreeSpace(w);
    const FreeSpaceRaster raster = Rasterize(r.free, 0.05);
    EXPECT_NEAR(raster.FreeArea(), r.free_area_m2, 0.05 * (2 * (9.8 + 7.8) + 2 * std::numbers::pi));
    EXPECT_TRUE(raster.IsFree({2.0, 2.0}));
    EXPECT_FALSE(raster.IsFree({5.0, 4.0}));   // pillar
    EXPECT_FALSE(raster.IsFree({0.05, 4.0}));  // wall
    EXPECT_FALSE(raster.IsFree({50.0, 4.0}));  // outside the raster
    EXPECT_NEAR(r.free_area_m2, kRoomArea - std::numbers::pi, 2e-3);
}

}  // namespace
}  // namespace ariadne::world
