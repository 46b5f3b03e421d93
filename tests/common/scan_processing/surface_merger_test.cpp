#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "common/scan_processing/SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "scan_processing/ScanProcessor.hpp"
#include "scan_processing/SurfaceMerger.hpp"

namespace ariadne::scan_processing {
namespace {

// Labels of the returns on each surface's lines.
std::vector<std::map<int, int>> LabelsPerSurface(const ScanProcessingResult& r,
                                                 const geometry::Scan3D& scan,
                                                 const std::vector<int>& labels) {
    std::vector<std::map<int, int>> out(r.surfaces.size());
    for (const SliceLine& line : r.lines) {
        if (line.surface < 0) continue;
        for (int ray = line.first_ray; ray <= line.last_ray; ++ray) {
            const std::size_t cell = scan.Index(line.slice, ray);
            if (scan.valid[cell]) ++out[static_cast<std::size_t>(line.surface)][labels[cell]];
        }
    }
    return out;
}

class RoomWithBox : public ::testing::Test {
  protected:
    void SetUp() override {
        scene_.AddRoom(-1.0, 5.0, -2.5, 2.5, 2.6);
        scene_.AddBox("box", {2.5, 0.3}, {0.6, 0.8}, geometry::DegToRad(20.0), 0.0, 0.7);
        scan_ = scene_.Scan(geometry_, {0.0, 0.0, 0.0}, 0.01, 11u, &labels_);
        result_ = ProcessScan(scan_, ScanProcessingConfig{});
        ASSERT_TRUE(result_.ok);
    }
    test::SyntheticScene scene_;
    geometry::ScannerGeometry geometry_;
    geometry::Scan3D scan_;
    std::vector<int> labels_;
    ScanProcessingResult result_;
};

TEST_F(RoomWithBox, EverySurfaceLiesOnOnePrimitive) {
    // No surface mixes floor, walls, ceiling and the box (at most 3 % strays at the seams).
    const auto per_surface = LabelsPerSurface(result_, scan_, labels_);
    for (std::size_t s = 0; s < per_surface.size(); ++s) {
        int total = 0, best = 0;
        for (const auto& [label, count] : per_surface[s]) {
            total += count;
            best = std::max(best, count);
        }
        EXPECT_GE(best, 0.97 * total) << "surface " << s;
    }
}

TEST_F(RoomWithBox, FloorAndEachWallAreMostlyOneSurface) {
    // The floor is split by the box's shadow but re-joined where lines bridge the pieces.
    const auto per_surface = LabelsPerSurface(result_, scan_, labels_);
    std::map<int, int> total, largest;
    for (const auto& labels : per_surface) {
        for (const auto& [label, count] : labels) {
            total[label] += count;
            largest[label] = std::max(largest[label], count);
        }
    }
    EXPECT_GE(largest[test::kLabelFloor], 0.9 * total[test::kLabelFloor]);
    EXPECT_GE(largest[test::kLabelCeiling], 0.9 * total[test::kLabelCeiling]);
    // Three walls are in view; the largest wall surface holds at least a third of wall returns.
    EXPECT_GE(largest[test::kLabelWall], 0.3 * total[test::kLabelWall]);
    EXPECT_GT(total[0], 0) << "the box has surfaces of its own";
}

TEST_F(RoomWithBox, SurfacesHaveTheirPrimitivesPlanes) {
    for (const Surface& s : result_.surfaces) {
        if (s.surface_class == SurfaceClass::kFloor) {
            EXPECT_GT(s.normal.z(), 0.999);
            EXPECT_NEAR(s.offset_m, 0.0, 0.01);
        }
        if (s.surface_class == SurfaceClass::kCeiling) {
            EXPECT_LT(s.normal.z(), -0.999);
            EXPECT_NEAR(s.centroid_m.z(), 2.6, 0.01);
        }
        EXPECT_LT(s.rms_m, 0.02);
        EXPECT_GE(s.lines.size(), 2u);
        EXPECT_NEAR(s.normal.norm(), 1.0, 1e-9);
        EXPECT_NEAR(s.major_axis.dot(s.normal), 0.0, 1e-9);
    }
}

TEST_F(RoomWithBox, SliceBySliceEqualsWholeScan) {
    // As during acquisition: the buffer fills slice by slice and each slice is handed over at once.
    geometry::Scan3D buffer = geometry::MakeEmptyScan(geometry_);
    ScanProcessor processor{ScanProcessingConfig{}};
    ASSERT_TRUE(processor.Begin(buffer).empty());
    for (int s = 0; s < geometry_.slices; ++s) {
        for (int p = 0; p < geometry_.points_per_slice; ++p) {
            const std::size_t i = scan_.Index(s, p);
            buffer.range_m[i] = scan_.range_m[i];
            buffer.valid[i] = scan_.valid[i];
            buffer.reflectance[i] = scan_.reflectance[i];
        }
        buffer.slice_pitch_rad[static_cast<std::size_t>(s)] =
            scan_.slice_pitch_rad[static_cast<std::size_t>(s)];
        processor.AddSlice(buffer, s);
    }
    const ScanProcessingResult streamed = processor.Finish(buffer);
    ASSERT_TRUE(streamed.ok);
    ASSERT_EQ(streamed.lines.size(), result_.lines.size());
    ASSERT_EQ(streamed.surfaces.size(), result_.surfaces.size());
    ASSERT_EQ(streamed.objects.size(), result_.objects.size());
    for (std::size_t i = 0; i < streamed.objects.size(); ++i) {
        EXPECT_NEAR((streamed.objects[i].box.center_xy - result_.objects[i].box.center_xy).norm(),
                    0.0, 1e-9);
    }
}

// A line of slice `slice` across rays [first, last] at distance x, height z, along y.
SliceLine MakeLine(int slice, int first, int last, double x, double z, double y0, double y1) {
    SliceLine line;
    line.slice = slice;
    line.first_ray = first;
    line.last_ray = last;
    line.num_points = 41;
    line.start = Eigen::Vector3d(x, y0, z);
    line.end = Eigen::Vector3d(x, y1, z);
    line.max_range_m = x;
    for (int k = 0; k <= 40; ++k)
        line.moments.Add(Eigen::Vector3d(x, y0 + (y1 - y0) * k / 40.0, z));
    return line;
}

TEST(SurfaceMerger, SideBySidePlanesAtDifferentHeightsStaySeparate) {
    SurfaceMerger merger(SurfaceMergeConfig{}, geometry::DegToRad(0.5));
    for (int s = 0; s < 20; ++s) {
        const double x = 2.0 + 0.05 * s;
        merger.AddSlice(
            s, {MakeLine(s, 20, 80, x, 0.0, -2.0, -0.2), MakeLine(s, 100, 160, x, 0.1, 0.2, 2.0)},
            Eigen::Vector3d(0, 0, 0.85));
    }
    const SurfaceMergeResult result = merger.Finish();
    ASSERT_EQ(result.surfaces.size(), 2u);
    for (const MergedSurface& s : result.surfaces) {
        EXPECT_LT(FitPlane(s.moments).rms_m, 1e-6);
        EXPECT_EQ(s.lines.size(), 20u);
    }
}

TEST(SurfaceMerger, StepDownDoesNotJoinTheUpperPlane) {
    // Slices 0-9 see a top at z = 0.7 about 2.5 m away, slices 10-19 the floor 2 m behind it:
    // parallel lines, but the floor never joins the top's surface.
    SurfaceMerger merger(SurfaceMergeConfig{}, geometry::DegToRad(0.5));
    for (int s = 0; s < 20; ++s) {
        const SliceLine line = s < 10 ? MakeLine(s, 60, 120, 2.5 + 0.02 * s, 0.7, -0.5, 0.5)
                                      : MakeLine(s, 60, 120, 4.5 + 0.1 * (s - 10), 0.0, -1.0, 1.0);
        merger.AddSlice(s, {line}, Eigen::Vector3d(0, 0, 0.85));
    }
    const SurfaceMergeResult result = merger.Finish();
    ASSERT_EQ(result.surfaces.size(), 2u);
    for (const MergedSurface& s : result.surfaces) EXPECT_LT(FitPlane(s.moments).rms_m, 1e-6);
}

}  // namespace
}  // namespace ariadne::scan_processing
