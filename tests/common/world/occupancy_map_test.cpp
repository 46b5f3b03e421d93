#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "WorldTestUtil.hpp"
#include "world/CollisionChecker.hpp"
#include "world/FreeSpace.hpp"

namespace ariadne::world {
namespace {

using test::Load;
using test::TempDir;

constexpr std::uint8_t kOcc = 0, kFree = 254, kUnknown = 205;

// Binary PGM (P5) of rows (top row first).
std::string Pgm(const std::vector<std::vector<std::uint8_t>>& rows) {
    std::string out = "P5\n# test map\n" + std::to_string(rows[0].size()) + " " +
                      std::to_string(rows.size()) + "\n255\n";
    for (const auto& row : rows) out.append(row.begin(), row.end());
    return out;
}

// A 12 x 8 pixel map: occupied border, one unknown pixel at (col 3, row 2), rest free.
std::vector<std::vector<std::uint8_t>> Room() {
    std::vector<std::vector<std::uint8_t>> rows(8, std::vector<std::uint8_t>(12, kFree));
    for (int c = 0; c < 12; ++c) rows[0][c] = rows[7][c] = kOcc;
    for (int r = 0; r < 8; ++r) rows[r][0] = rows[r][11] = kOcc;
    rows[2][3] = kUnknown;
    return rows;
}

std::string MapWorld(const std::string& image, const std::string& origin,
                     const std::string& extra = "", const std::string& start = "[3.0, 1.5, 0]") {
    return "format: ariadne-world/1\nname: map\nrobot: {start: " + start +
           "}\nobjects:\n"
           "  - occupancy_map: {image: " +
           image + ", resolution: 0.5, origin: " + origin +
           ", occupied_thresh: 0.65, free_thresh: 0.196, negate: false, height: 2.0" + extra +
           "}\n";
}

// World point at the centre of pixel (col, row) for origin (ox, oy), yaw 0, 0.5 m pixels, 8 rows.
Eigen::Vector3d PixelCentre(int col, int row, double ox, double oy, double z = 1.0) {
    return {ox + (col + 0.5) * 0.5, oy + (8 - 1 - row + 0.5) * 0.5, z};
}

TEST(OccupancyMap, ExtrudesOccupiedPixelsAtTheirPlace) {
    const TempDir dir;
    dir.Write("room.pgm", Pgm(Room()));
    const WorldLoadResult result =
        Load(MapWorld("room.pgm", "[-2.0, -1.5, 0]", "", "[1.0, 0.5, 0]"), dir.path());
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const World& w = *result.world;
    const CollisionChecker checker(w);
    EXPECT_EQ(checker.SolidAt(PixelCentre(0, 7, -2.0, -1.5)),
              0);  // lower-left pixel is at the origin
    EXPECT_EQ(checker.SolidAt({-2.0 + 0.01, -1.5 + 0.01, 1.0}), 0);
    EXPECT_EQ(checker.SolidAt(PixelCentre(11, 0, -2.0, -1.5)), 0);  // upper-right
    EXPECT_EQ(checker.SolidAt(PixelCentre(5, 4, -2.0, -1.5)), -1);  // free inside
    EXPECT_EQ(checker.SolidAt(PixelCentre(3, 2, -2.0, -1.5)), 0);  // unknown -> occupied by default
    EXPECT_EQ(checker.SolidAt(PixelCentre(0, 7, -2.0, -1.5, 2.1)), -1);  // above the extrusion
    // Free area at 0.5 m: 10 x 6 interior pixels minus the unknown one, 0.25 m^2 each.
    const FreeSpaceResult free = ComputeFreeSpace(w);
    ASSERT_TRUE(free.error.empty()) << free.error;
    EXPECT_NEAR(free.free_area_m2, 59 * 0.25, 1e-6);
    ASSERT_EQ(w.enclosures.size(), 1u);  // the map's extent
}

TEST(OccupancyMap, UnknownFreeNegateAndYaw) {
    const TempDir dir;
    dir.Write("room.pgm", Pgm(Room()));
    {
        const WorldLoadResult r =
            Load(MapWorld("room.pgm", "[0, 0, 0]", ", unknown: free"), dir.path());
        ASSERT_TRUE(r.ok()) << r.ErrorText();
        EXPECT_EQ(CollisionChecker(*r.world).SolidAt(PixelCentre(3, 2, 0, 0)), -1);
        EXPECT_NEAR(ComputeFreeSpace(*r.world).free_area_m2, 60 * 0.25, 1e-6);
    }
    {
        // Negated, white is occupied: a black map with a white 2 x 2 block.
        std::vector<std::vector<std::uint8_t>> rows(8, std::vector<std::uint8_t>(12, kOcc));
        rows[3][8] = rows[3][9] = rows[4][8] = rows[4][9] = kFree;
        dir.Write("negated.pgm", Pgm(rows));
        std::string yaml = MapWorld("negated.pgm", "[0, 0, 0]", "", "[1.5, 2.0, 0]");
        yaml.replace(yaml.find("negate: false"), 13, "negate: true");
        const WorldLoadResult n = Load(yaml, dir.path());
        ASSERT_TRUE(n.ok()) << n.ErrorText();
        const CollisionChecker checker(*n.world);
        EXPECT_EQ(checker.SolidAt(PixelCentre(8, 3, 0, 0)), 0);
        EXPECT_EQ(checker.SolidAt(PixelCentre(1, 1, 0, 0)), -1);
    }
    {
        // Origin yaw 90 deg turns the map about its lower-left corner.
        const WorldLoadResult r =
            Load(MapWorld("room.pgm", "[0, 0, 90]", "", "[-2.0, 3.0, 90]"), dir.path());
        ASSERT_TRUE(r.ok()) << r.ErrorText();
        const CollisionChecker checker(*r.world);
        EXPECT_EQ(checker.SolidAt({-0.25, 0.25, 1.0}),
                  0);  // pixel (0, 7) now north of the origin's x axis
        EXPECT_EQ(checker.SolidAt({-0.25, 5.75, 1.0}), 0);   // pixel (11, 7)
        EXPECT_EQ(checker.SolidAt({-1.25, 1.25, 1.0}), -1);  // interior pixel (2, 5)
    }
}

TEST(OccupancyMap, DiagonallyTouchingPixelsAreJoined) {
    const TempDir dir;
    std::vector<std::vector<std::uint8_t>> rows(8, std::vector<std::uint8_t>(12, kFree));
    rows[3][5] = kOcc;  // upper-left of the pair
    rows[4][6] = kOcc;  // lower-right
    rows[6][1] = kOcc;  // a lone pixel elsewhere
    dir.Write("diag.pgm", Pgm(rows));
    const WorldLoadResult r =
        Load(MapWorld("diag.pgm", "[0, 0, 0]", "", "[4.5, 3.2, 0]"), dir.path());
    ASSERT_TRUE(r.ok()) << r.ErrorText();
    const CollisionChecker checker(*r.world);
    // The shared corner is at x = 3.0, y = 2.0; just beside it in the free pixels is solid now.
    EXPECT_EQ(checker.SolidAt({3.0 + 0.02, 2.0 + 0.02, 1.0}), 0);
    EXPECT_EQ(checker.SolidAt({3.0 - 0.02, 2.0 - 0.02, 1.0}), 0);
    EXPECT_EQ(checker.SolidAt({3.0 + 0.2, 2.0 + 0.2, 1.0}), -1);
    // A footprint-sized segment crossing the corner diagonally collides.
    geometry::OrientedBox thin;
    thin.center_xy = {3.0, 2.0};
    thin.half_extent = {0.3, 0.001};
    thin.yaw_rad = std::numbers::pi / 4;
    thin.z_max_m = 0.5;
    EXPECT_TRUE(checker.Check(thin).collides);
    // The pair is one obstacle in the cut; the lone pixel another.
    FreeSpaceConfig all;
    all.region = FreeRegion::kAll;
    EXPECT_EQ(ComputeFreeSpace(*r.world, all).obstacles.size(), 2u);
}

TEST(OccupancyMap, ReadsColourPngAsLuminance) {
    const TempDir dir;
    cv::Mat image(8, 12, CV_8UC3, cv::Scalar(250, 250, 250));
    image.at<cv::Vec3b>(7, 0) = cv::Vec3b(0, 0, 40);       // dark red: occupied
    image.at<cv::Vec3b>(7, 1) = cv::Vec3b(255, 255, 170);  // pale cyan: luminance 0.9 -> free
    ASSERT_TRUE(cv::imwrite((dir.path() / "map.png").string(), image));
    const WorldLoadResult r = Load(MapWorld("map.png", "[0, 0, 0]", "", "[3, 2, 0]"), dir.path());
    ASSERT_TRUE(r.ok()) << r.ErrorText();
    const CollisionChecker checker(*r.world);
    EXPECT_EQ(checker.SolidAt(PixelCentre(0, 7, 0, 0)), 0);
    EXPECT_EQ(checker.SolidAt(PixelCentre(1, 7, 0, 0)), -1);
}

TEST(OccupancyMap, RefusesAMissingImage) {
    const TempDir dir;
    const WorldLoadResult r = Load(MapWorld("none.pgm", "[0, 0, 0]"), dir.path());
    ASSERT_EQ(r.errors.size(), 1u) << r.ErrorText();
    EXPECT_EQ(r.errors[0].key_path, "objects[0].occupancy_map.image");
    EXPECT_EQ(r.errors[0].ToString().rfind(
                  "test.yaml:5:28: objects[0].occupancy_map.image: map image '", 0),
              0u)
        << r.ErrorText();
    EXPECT_NE(r.errors[0].message.find("none.pgm' does not exist"), std::string::npos);
}

TEST(OccupancyMap, RefusesAnUnreadableImage) {
    const TempDir dir;
    dir.Write("bad.pgm", "P5\nnot an image");
    const WorldLoadResult r = Load(MapWorld("bad.pgm", "[0, 0, 0]"), dir.path());
    ASSERT_EQ(r.errors.size(), 1u) << r.ErrorText();
    EXPECT_EQ(r.errors[0].key_path, "objects[0].occupancy_map.image");
    EXPECT_NE(r.errors[0].message.find("cannot read map image"), std::string::npos)
        << r.ErrorText();
}

TEST(OccupancyMap, RefusesAMapWithoutOccupiedPixels) {
    const TempDir dir;
    dir.Write("empty.pgm",
              Pgm(std::vector<std::vector<std::uint8_t>>(4, std::vector<std::uint8_t>(4, kFree))));
    const WorldLoadResult r = Load(MapWorld("empty.pgm", "[0, 0, 0]"), dir.path());
    ASSERT_EQ(r.errors.size(), 1u) << r.ErrorText();
    EXPECT_EQ(r.errors[0].key_path, "objects[0].occupancy_map.image");
    EXPECT_NE(r.errors[0].message.find("holds no occupied pixel"), std::string::npos);
}

TEST(OccupancyMap, RefusesThresholdsInTheWrongOrder) {
    const TempDir dir;
    dir.Write("room.pgm", Pgm(Room()));
    std::string yaml = MapWorld("room.pgm", "[0, 0, 0]");
    yaml.replace(yaml.find("free_thresh: 0.196"), 18, "free_thresh: 0.9");
    const WorldLoadResult r = Load(yaml, dir.path());
    ASSERT_EQ(r.errors.size(), 1u) << r.ErrorText();
    EXPECT_EQ(r.errors[0].key_path, "objects[0].occupancy_map.free_thresh");
}

}  // namespace
}  // namespace ariadne::world
