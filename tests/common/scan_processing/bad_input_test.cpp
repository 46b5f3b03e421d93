// Bad input never crashes and always gets a clear result: no objects, with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/scan_processing/SyntheticScene.hpp"
#include "scan_processing/ScanProcessor.hpp"

namespace ariadne::scan_processing {
namespace {

bool Mentions(const std::vector<std::string>& messages, const std::string& word) {
    for (const auto& m : messages) {
        if (m.find(word) != std::string::npos) return true;
    }
    return false;
}

geometry::Scan3D RoomScan(std::vector<int>* labels = nullptr) {
    test::SyntheticScene scene;
    scene.AddRoom(-1.0, 5.0, -2.5, 2.5, 2.6);
    scene.AddBox("box", {2.5, 0.0}, {0.6, 0.6}, 0.3, 0.0, 0.7);
    return scene.Scan(geometry::ScannerGeometry{}, {0.0, 0.0, 0.0}, 0.01, 1u, labels);
}

TEST(BadInput, EmptyScanIsRejectedWithTheFieldNamed) {
    const ScanProcessingResult r = ProcessScan(geometry::Scan3D{}, ScanProcessingConfig{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.objects.empty());
    EXPECT_TRUE(Mentions(r.errors, "scan.range_m has 0 values for a 256 x 181 grid"));
    EXPECT_NE(r.objects_note.find("input rejected"), std::string::npos);
}

TEST(BadInput, BrokenGeometryAndPitchesAreRejected) {
    geometry::Scan3D scan = geometry::MakeEmptyScan({});
    scan.geometry.points_per_slice = 1;
    EXPECT_TRUE(Mentions(ProcessScan(scan, {}).errors, "scan.geometry: points_per_slice"));
    scan = geometry::MakeEmptyScan({});
    scan.slice_pitch_rad[7] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(Mentions(ProcessScan(scan, {}).errors, "scan.slice_pitch_rad[7] is not finite"));
    scan = geometry::MakeEmptyScan({});
    scan.cell_points_robot.resize(3);
    EXPECT_TRUE(Mentions(ProcessScan(scan, {}).errors, "scan.cell_points_robot has 3 values"));
}

TEST(BadInput, InvalidConfigIsRejectedWithTheFieldNamed) {
    ScanProcessingConfig config;
    config.segmentation.footprint_cell_m = 0.0;
    const ScanProcessingResult r = ProcessScan(RoomScan(), config);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(Mentions(r.errors, "config: segmentation.footprint_cell_m must be > 0"));
}

TEST(BadInput, ScanWithoutValidReturns) {
    const ScanProcessingResult r = ProcessScan(geometry::MakeEmptyScan({}), ScanProcessingConfig{});
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(r.objects.empty());
    EXPECT_EQ(r.objects_note, "the scan holds no valid returns");
    EXPECT_FALSE(r.floor.found);
    EXPECT_EQ(r.stats.valid_returns, 0u);
}

TEST(BadInput, NonFiniteReturnsAreDroppedAndCounted) {
    geometry::Scan3D scan = RoomScan();
    const ScanProcessingResult clean = ProcessScan(scan, {});
    // Corrupt 500 valid cells with NaN and infinite ranges.
    int corrupted = 0;
    for (std::size_t i = 0; i < scan.CellCount() && corrupted < 500; i += 37) {
        if (!scan.valid[i]) continue;
        scan.range_m[i] = (corrupted % 2) ? std::numeric_limits<float>::infinity() : std::nanf("");
        ++corrupted;
    }
    const ScanProcessingResult r = ProcessScan(scan, {});
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.stats.non_finite_returns, 500u);
    EXPECT_TRUE(Mentions(r.warnings, "500 cells flagged valid held NaN or infinite values"));
    EXPECT_EQ(r.objects.size(), clean.objects.size());
    for (const auto& o : r.objects) EXPECT_TRUE(o.box.half_extent.allFinite());
    // Every cell NaN: the same as no returns at all.
    for (auto& range : scan.range_m) range = std::nanf("");
    const ScanProcessingResult all_nan = ProcessScan(scan, {});
    EXPECT_TRUE(all_nan.ok);
    EXPECT_TRUE(all_nan.objects.empty());
    EXPECT_EQ(all_nan.objects_note, "the scan holds no valid returns");
}

TEST(BadInput, NonFiniteExplicitPointsAreDropped) {
    geometry::Scan3D scan = RoomScan();
    std::vector<Eigen::Vector3f> points(scan.CellCount(), Eigen::Vector3f::Zero());
    for (std::size_t i = 0; i < scan.CellCount(); ++i) {
        if (!scan.valid[i]) continue;
        points[i] =
            geometry::CellPointInRobot(scan, static_cast<int>(i) / 181, static_cast<int>(i) % 181)
                .cast<float>();
    }
    scan.cell_points_robot = points;
    scan.cell_points_robot[scan.Index(100, 90)] = Eigen::Vector3f(1.0f, NAN, 0.0f);
    scan.valid[scan.Index(100, 90)] = 1;
    const ScanProcessingResult r = ProcessScan(scan, {});
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.stats.non_finite_returns, 1u);
    EXPECT_FALSE(r.objects.empty());
}

TEST(BadInput, SinglePlaneGivesNoObjectsWithTheReason) {
    test::SyntheticScene floor_only;
    floor_only.AddFloorAndCeiling(100.0);  // ceiling far beyond range: only a floor
    geometry::Scan3D scan = floor_only.Scan({}, {0.0, 0.0, 0.0}, 0.01, 2u);
    const ScanProcessingResult r = ProcessScan(scan, {});
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(r.floor.found);
    EXPECT_TRUE(r.objects.empty());
    EXPECT_EQ(r.objects_note, "no returns left once floor, ceiling and walls are removed");
    // A single wall in front and nothing else (no floor in view).
    test::SyntheticScene wall_only;
    wall_only.AddWall({4.0, 0.0}, 30.0, 0.2, 1.5707963, -50.0, 50.0);
    const ScanProcessingResult w = ProcessScan(wall_only.Scan({}, {0.0, 0.0, 0.0}, 0.01, 3u), {});
    ASSERT_TRUE(w.ok);
    EXPECT_FALSE(w.floor.found);
    EXPECT_FALSE(w.floor.note.empty());
    EXPECT_TRUE(w.objects.empty()) << w.objects.size() << " objects; " << w.objects_note;
}

TEST(BadInput, CloudsOfNothingAndOfGarbage) {
    const ScanProcessingResult empty = ProcessCloud(geometry::PointCloud{}, {}, {});
    EXPECT_TRUE(empty.ok);
    EXPECT_TRUE(empty.objects.empty());
    EXPECT_EQ(empty.objects_note, "the scan holds no valid returns");
    geometry::PointCloud garbage;
    garbage.points = {Eigen::Vector3d::Constant(NAN), Eigen::Vector3d(INFINITY, 0, 0),
                      Eigen::Vector3d(-5, 0, 0)};
    const ScanProcessingResult g = ProcessCloud(garbage, {}, {});
    EXPECT_TRUE(g.ok);
    EXPECT_TRUE(Mentions(g.warnings, "2 cloud points were NaN or infinite"));
    EXPECT_TRUE(Mentions(g.warnings, "1 cloud points lie outside the scanner's field of view"));
    geometry::ScannerGeometry bad;
    bad.slices = 0;
    EXPECT_FALSE(ProcessCloud(garbage, bad, {}).ok);
}

TEST(BadInput, ProcessorMisuseIsReportedNotFatal) {
    ScanProcessor processor{ScanProcessingConfig{}};
    const geometry::Scan3D scan = RoomScan();
    EXPECT_FALSE(processor.Finish(scan).ok) << "Finish without Begin";
    ASSERT_TRUE(processor.Begin(scan).empty());
    processor.AddSlice(scan, 5);
    processor.AddSlice(scan, 3);    // out of order
    processor.AddSlice(scan, 999);  // out of range
    const ScanProcessingResult r = processor.Finish(scan);
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(Mentions(r.warnings, "slice 3 ignored"));
    EXPECT_TRUE(Mentions(r.warnings, "slice 999 ignored"));
}

}  // namespace
}  // namespace ariadne::scan_processing
