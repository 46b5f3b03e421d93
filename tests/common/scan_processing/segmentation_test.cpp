// Object segmentation on synthetic scans of worlds with known objects (analytic ray caster,
// 1 cm seeded range noise): every object the robot could touch is covered by boxes, no wall,
// floor or ceiling becomes an object, tables get one box over their whole top, boxes stay close
// to the objects. These should later also run on laser_sim worlds (deploy/worlds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "common/scan_processing/BoxCoverage.hpp"
#include "common/scan_processing/SceneEvaluation.hpp"
#include "common/scan_processing/SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "scan_processing/ScanProcessor.hpp"

namespace ariadne::scan_processing::test {
namespace {

constexpr double kRobotHeightM = 0.9;
constexpr double kCoverageRangeM = 8.0;  // objects this close must be covered
constexpr double kTableTopRangeM = 4.5;  // tables this close get one box over their whole top
constexpr double kSampleStepDeg = 0.2;   // visible-surface sampling, 5x finer than 181 rays
constexpr double kNoiseM = 0.01;
// Bounds on box size. A box reaches at most max_shadow_extension_m (1 m) behind a top seen at
// grazing incidence and max_edge_extension_m (0.5 m) beside an edge into unobserved space, plus
// one ray spacing and the margin; its corners may lie a little farther out than any point.
constexpr double kMaxExcessM = 1.2;
constexpr double kMaxAreaRatio = 6.0;

struct Case {
    std::string name;
    SyntheticScene (*make_scene)();
    geometry::Pose2 pose;
    int points_per_slice = 181;
};

std::string Describe(const Case& c) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s from (%.1f, %.1f, %.0f deg), %d x 256", c.name.c_str(),
                  c.pose.x_m, c.pose.y_m, geometry::RadToDeg(c.pose.yaw_rad), c.points_per_slice);
    return buf;
}

// Measured numbers over every case, printed once at the end for the report.
struct Totals {
    double min_measurable = 1.0, min_all = 1.0;
    std::vector<double> ratios, excess;
    int required = 0, boxes = 0;
};
Totals totals;

class SegmentationOnSyntheticScenes : public ::testing::TestWithParam<Case> {
  public:
    static void TearDownTestSuite() {
        if (totals.ratios.empty()) return;
        std::sort(totals.ratios.begin(), totals.ratios.end());
        std::sort(totals.excess.begin(), totals.excess.end());
        std::printf(
            "[ totals   ] %d required objects: coverage >= %.2f %% (incidence >= %.0f deg), >= "
            "%.2f %% (all)\n",
            totals.required, 100.0 * totals.min_measurable, kMinMeasurableIncidenceDeg,
            100.0 * totals.min_all);
        std::printf(
            "[ totals   ] %d boxes: area ratio median %.2f max %.2f; excess median %.2f m max %.2f "
            "m\n",
            totals.boxes, totals.ratios[totals.ratios.size() / 2], totals.ratios.back(),
            totals.excess[totals.excess.size() / 2], totals.excess.back());
    }
};

void CheckObjects(const SceneEvaluation& eval, const Case& c) {
    for (const ObjectCoverage& o : eval.objects) {
        std::printf(
            "[ object   ] %-10s visible %5d covered %6.2f %% (%6.2f %% of %5d measurable)  nearest "
            "%.2f m%s\n",
            o.name.c_str(), o.visible_samples, 100.0 * o.Fraction(), 100.0 * o.MeasurableFraction(),
            o.measurable_samples, o.nearest_m,
            o.table ? (o.top_corners_in_one_box ? "  top in one box" : "  top NOT in one box")
                    : "");
        if (o.visible_samples == 0 || o.nearest_m > kCoverageRangeM || o.z_min_m >= kRobotHeightM)
            continue;
        ++totals.required;
        totals.min_measurable = std::min(totals.min_measurable, o.MeasurableFraction());
        totals.min_all = std::min(totals.min_all, o.Fraction());
        EXPECT_GE(o.MeasurableFraction(), 0.98) << o.name << " in " << Describe(c);
        if (o.table && o.nearest_m <= kTableTopRangeM) {
            EXPECT_TRUE(o.top_corners_in_one_box)
                << o.name << " top not in one box in " << Describe(c);
        }
    }
}

void CheckBoxes(const SceneEvaluation& eval, const ScanProcessingResult& result, const Case& c) {
    for (std::size_t b = 0; b < eval.boxes.size(); ++b) {
        const BoxVerdict& v = eval.boxes[b];
        const auto& box = result.objects[b].box;
        std::printf(
            "[ box      ] %2zu label %2d structure %5.1f %%  area ratio %.2f  excess %.2f m  %.2f "
            "x %.2f m, z %.2f..%.2f\n",
            b, v.majority_label, 100.0 * v.structure_fraction, v.area_ratio, v.excess_m,
            2 * box.half_extent.x(), 2 * box.half_extent.y(), box.z_min_m, box.z_max_m);
        EXPECT_GE(v.majority_label, 0)
            << "box " << b << " is mostly floor, wall or ceiling in " << Describe(c);
        EXPECT_LE(v.structure_fraction, 0.2) << "box " << b << " in " << Describe(c);
        if (v.majority_label < 0) continue;
        ++totals.boxes;
        totals.ratios.push_back(v.area_ratio);
        totals.excess.push_back(v.excess_m);
        EXPECT_LE(v.excess_m, kMaxExcessM) << "box " << b << " in " << Describe(c);
        EXPECT_LE(v.area_ratio, kMaxAreaRatio) << "box " << b << " in " << Describe(c);
    }
}

TEST_P(SegmentationOnSyntheticScenes, CoversObjectsWithoutWallsAndTightBoxes) {
    const Case& c = GetParam();
    const SyntheticScene scene = c.make_scene();
    geometry::ScannerGeometry geometry;
    geometry.points_per_slice = c.points_per_slice;
    std::vector<int> labels;
    const geometry::Scan3D scan = scene.Scan(geometry, c.pose, kNoiseM, 42u, &labels);
    const ScanProcessingResult result = ProcessScan(scan, ScanProcessingConfig{});
    ASSERT_TRUE(result.ok) << result.errors.front();
    ASSERT_TRUE(result.floor.found) << result.floor.note;
    EXPECT_LT(result.floor.tilt_deg, 0.2);
    EXPECT_NEAR(result.floor.height_at_origin_m, 0.0, 0.01);
    EXPECT_TRUE(result.classification.ceiling_found);
    std::printf("[ scene    ] %s: %zu objects, %zu surfaces, %zu lines\n", Describe(c).c_str(),
                result.objects.size(), result.surfaces.size(), result.lines.size());
    const SceneEvaluation eval = Evaluate(scene, result, geometry, c.pose, labels, kSampleStepDeg);
    CheckObjects(eval, c);
    CheckBoxes(eval, result, c);
}

INSTANTIATE_TEST_SUITE_P(
    Worlds, SegmentationOnSyntheticScenes,
    ::testing::Values(Case{"office", MakeOfficeScene, {0.0, 0.0, 0.0}},
                      Case{"office", MakeOfficeScene, {-0.5, -1.5, geometry::DegToRad(25.0)}},
                      Case{"office", MakeOfficeScene, {0.8, 1.2, geometry::DegToRad(-20.0)}},
                      Case{"office", MakeOfficeScene, {0.0, 0.0, 0.0}, 361},
                      Case{"office", MakeOfficeScene, {-1.0, 0.5, geometry::DegToRad(-10.0)}, 361},
                      Case{"corridor", MakeCorridorScene, {0.0, 0.0, 0.0}},
                      Case{"corridor", MakeCorridorScene, {2.0, 0.3, geometry::DegToRad(5.0)}},
                      Case{
                          "corridor", MakeCorridorScene, {2.0, 0.3, geometry::DegToRad(5.0)}, 721}),
    [](const ::testing::TestParamInfo<Case>& info) {
        return info.param.name + std::to_string(info.index) + "_" +
               std::to_string(info.param.points_per_slice);
    });

/// Valid returns of the scan labelled `label` (SyntheticScene labels) lying more than x_min_m
/// ahead of the robot.
int ReturnsLabelled(const geometry::Scan3D& scan, const std::vector<int>& labels, int label,
                    double x_min_m = -std::numeric_limits<double>::infinity()) {
    int count = 0;
    for (std::size_t c = 0; c < labels.size(); ++c) {
        const Eigen::Vector3d p =
            geometry::CellPointInRobot(scan, static_cast<int>(c) / scan.geometry.points_per_slice,
                                       static_cast<int>(c) % scan.geometry.points_per_slice);
        count += scan.valid[c] && labels[c] == label && p.x() > x_min_m ? 1 : 0;
    }
    return count;
}

/// Expects at most a fifth of every box's returns on walls; returns how many returns of
/// `object` the boxes hold.
int ObjectReturnsInBoxesWithFewWallReturns(const ScanProcessingResult& result,
                                           const std::vector<int>& labels, int object) {
    int boxed = 0;
    for (const SegmentedObject& o : result.objects) {
        int wall = 0, on_object = 0;
        for (std::uint32_t cell : o.cells) {
            wall += labels[cell] == kLabelWall ? 1 : 0;
            on_object += labels[cell] == object ? 1 : 0;
        }
        std::printf("[ box      ] %zu returns, %d on walls, %d on the object\n", o.cells.size(),
                    wall, on_object);
        EXPECT_LE(wall, static_cast<int>(o.cells.size()) / 5)
            << "a box of " << o.cells.size() << " returns, " << wall << " on walls";
        boxed += on_object;
    }
    return boxed;
}

// A strip of the back wall seen through a 0.25 m slot in a partition 6 m ahead: three rays wide
// at 12 m, too few returns per slice for lines, and as a cluster narrower than any wall (0.5 m).
// It has no edge of its own (the slot's jambs, the ceiling beyond the partition and the floor in
// front of its foot are all nearer), so it is wall, not an object; the box in the room stays.
TEST(Segmentation, WallStripSeenThroughASlotIsNoObject) {
    SyntheticScene scene;
    scene.AddRoom(-2.0, 12.0, -3.0, 3.0, 2.5);
    scene.AddWall({6.0, -1.5625}, 2.875, 0.1, geometry::DegToRad(90.0), 0.0, 2.5);
    scene.AddWall({6.0, 1.5625}, 2.875, 0.1, geometry::DegToRad(90.0), 0.0, 2.5);
    const int crate = scene.AddBox("crate", {3.0, 1.5}, {0.6, 0.6}, 0.0, 0.0, 0.6);
    const geometry::ScannerGeometry geometry;
    std::vector<int> labels;
    const geometry::Scan3D scan = scene.Scan(geometry, {0.0, 0.0, 0.0}, kNoiseM, 11u, &labels);
    const ScanProcessingResult result = ProcessScan(scan, ScanProcessingConfig{});
    ASSERT_TRUE(result.ok) << result.errors.front();
    EXPECT_GT(ReturnsLabelled(scan, labels, kLabelWall, 11.0), 50)
        << "the slot shows the back wall";
    EXPECT_GT(ObjectReturnsInBoxesWithFewWallReturns(result, labels, crate), 0);
}

// Far away a depth jump passes the link tests: through a 0.5 m door in a partition 10 m ahead
// the scan sees a strip of the back wall 26 m away, three rays wide (too few for lines), and a
// 0.8 m box 1 m in front of it. Neighbouring rays (1 deg) are 0.45 m apart there, so box and
// strip link into one cluster that no vertical plane explains (without the split its box holds
// 34 wall returns and 8 of the box). The strip is the cluster's dominant vertical plane, meets
// the box only across depth jumps and has no edge of its own: it is wall; the box stays. (The
// default max_object_range_m, 15 m, leaves both to a closer scan; the split matters wherever
// objects are segmented this far, so the range is raised here.)
TEST(Segmentation, WallStripLinkedToAnObjectInFrontIsSplitOff) {
    SyntheticScene scene;
    scene.AddRoom(-2.0, 26.0, -4.0, 4.0, 3.0);
    scene.AddWall({10.0, -2.125}, 3.75, 0.2, geometry::DegToRad(90.0), 0.0, 3.0);
    scene.AddWall({10.0, 2.125}, 3.75, 0.2, geometry::DegToRad(90.0), 0.0, 3.0);
    const int chair = scene.AddBox("chair", {24.6, 0.3}, {0.8, 0.8}, 0.0, 0.0, 0.8);
    const geometry::ScannerGeometry geometry;
    std::vector<int> labels;
    const geometry::Scan3D scan = scene.Scan(geometry, {0.0, 0.0, 0.0}, kNoiseM, 5u, &labels);
    ScanProcessingConfig config;
    config.segmentation.max_object_range_m = 30.0;
    const ScanProcessingResult result = ProcessScan(scan, config);
    ASSERT_TRUE(result.ok) << result.errors.front();
    EXPECT_GT(ReturnsLabelled(scan, labels, kLabelWall, 25.0), 20)
        << "the door shows the back wall";
    const int chair_returns = ReturnsLabelled(scan, labels, chair);
    const int chair_boxed = ObjectReturnsInBoxesWithFewWallReturns(result, labels, chair);
    std::printf("[ chair    ] %d returns, %d in boxes\n", chair_returns, chair_boxed);
    EXPECT_GE(chair_returns, 8);
    EXPECT_GE(chair_boxed, chair_returns * 4 / 5);
}

/// Valid returns labelled `label` inside some box, and how many boxes hold any of them.
std::pair<int, int> ReturnsInBoxes(const geometry::Scan3D& scan, const std::vector<int>& labels,
                                   int label, const ScanProcessingResult& result) {
    int inside = 0;
    std::vector<bool> holds(result.objects.size(), false);
    for (std::size_t c = 0; c < labels.size(); ++c) {
        if (!scan.valid[c] || labels[c] != label) continue;
        const Eigen::Vector3d p =
            result.floor.T_level_robot *
            geometry::CellPointInRobot(scan, static_cast<int>(c) / scan.geometry.points_per_slice,
                                       static_cast<int>(c) % scan.geometry.points_per_slice);
        inside += InSomeBox(result, p) ? 1 : 0;
        for (std::size_t k = 0; k < result.objects.size(); ++k)
            holds[k] = holds[k] || geometry::Contains(result.objects[k].box, p, kToleranceM);
    }
    return {inside, static_cast<int>(std::count(holds.begin(), holds.end(), true))};
}

// Objects are segmented up to max_object_range_m (15 m) from the scanner: a crate 20 m ahead is
// left for a closer scan (counted as a far object), a crate 8 m ahead is boxed, and a 4 m
// cupboard standing diagonally from 13 to 16 m stays whole (its nearest return counts). With the
// range raised to 25 m the far crate is boxed too.
TEST(Segmentation, ObjectsBeyondTheObjectRangeAreLeftForACloserScan) {
    SyntheticScene scene;
    scene.AddRoom(-2.0, 26.0, -4.0, 4.0, 3.0);
    const int near = scene.AddBox("near crate", {8.0, 1.5}, {0.8, 0.8}, 0.0, 0.0, 0.8);
    const int far = scene.AddBox("far crate", {20.0, 1.5}, {1.0, 1.0}, 0.0, 0.0, 0.8);
    const int cupboard =
        scene.AddBox("cupboard", {14.5, -1.5}, {4.0, 0.4}, geometry::DegToRad(45.0), 0.0, 1.2);
    const geometry::ScannerGeometry geometry;
    std::vector<int> labels;
    const geometry::Scan3D scan = scene.Scan(geometry, {0.0, 0.0, 0.0}, kNoiseM, 9u, &labels);
    ASSERT_GE(ReturnsLabelled(scan, labels, far), 10);
    ASSERT_GT(ReturnsLabelled(scan, labels, cupboard, 15.2), 10) << "it reaches beyond 15 m";
    const ScanProcessingResult result = ProcessScan(scan, ScanProcessingConfig{});
    ASSERT_TRUE(result.ok) << result.errors.front();
    EXPECT_EQ(ReturnsInBoxes(scan, labels, far, result).first, 0);
    EXPECT_GE(result.segmentation.far_objects, 1);
    EXPECT_GE(result.segmentation.beyond_object_range, ReturnsLabelled(scan, labels, far) / 2);
    EXPECT_GE(ReturnsInBoxes(scan, labels, near, result).first,
              ReturnsLabelled(scan, labels, near) * 98 / 100);
    const auto [cupboard_boxed, cupboard_boxes] = ReturnsInBoxes(scan, labels, cupboard, result);
    EXPECT_GE(cupboard_boxed, ReturnsLabelled(scan, labels, cupboard) * 98 / 100);
    EXPECT_EQ(cupboard_boxes, 1);
    for (const SegmentedObject& o : result.objects) EXPECT_LE(o.min_range_m, 15.0);

    ScanProcessingConfig farther;
    farther.segmentation.max_object_range_m = 25.0;
    const ScanProcessingResult wide = ProcessScan(scan, farther);
    EXPECT_GE(ReturnsInBoxes(scan, labels, far, wide).first,
              ReturnsLabelled(scan, labels, far) * 98 / 100);
}

// A wall's plane runs on beyond what its surfaces showed: through a 0.3 x 0.3 m hatch in a
// partition 6 m ahead the scan sees a spot of the room's north wall in the next room, three rays
// wide and lower than wall_min_height_m, so neither its own plane nor the wall rules make it a
// wall. It lies on the plane of the north wall the classification found in front of the
// partition, and every neighbouring ray hits the nearer partition: wall, not an object.
TEST(Segmentation, SpotOfAKnownWallSeenThroughAHatchIsNoObject) {
    SyntheticScene scene;
    scene.AddRoom(-2.0, 12.0, -3.0, 3.0, 2.5);
    const double yaw = geometry::DegToRad(90.0);
    scene.AddWall({6.0, -0.6}, 4.8, 0.1, yaw, 0.0, 2.5);
    scene.AddWall({6.0, 2.55}, 0.9, 0.1, yaw, 0.0, 2.5);
    scene.AddWall({6.0, 1.95}, 0.3, 0.1, yaw, 0.0, 0.7);
    scene.AddWall({6.0, 1.95}, 0.3, 0.1, yaw, 1.0, 2.5);
    const int crate = scene.AddBox("crate", {3.0, -1.5}, {0.6, 0.6}, 0.0, 0.0, 0.6);
    const geometry::ScannerGeometry geometry;
    std::vector<int> labels;
    const geometry::Scan3D scan = scene.Scan(geometry, {0.0, 0.0, 0.0}, kNoiseM, 3u, &labels);
    const ScanProcessingResult result = ProcessScan(scan, ScanProcessingConfig{});
    ASSERT_TRUE(result.ok) << result.errors.front();
    int spot_returns = 0;
    for (std::size_t c = 0; c < labels.size(); ++c) {
        const Eigen::Vector3d p =
            geometry::CellPointInRobot(scan, static_cast<int>(c) / geometry.points_per_slice,
                                       static_cast<int>(c) % geometry.points_per_slice);
        if (scan.valid[c] && labels[c] == kLabelWall && p.x() > 6.5 && p.y() > 2.9) ++spot_returns;
    }
    EXPECT_GE(spot_returns, 5) << "the hatch shows the north wall beyond the partition";
    bool crate_boxed = false;
    for (const SegmentedObject& o : result.objects) {
        int wall = 0, on_crate = 0;
        for (std::uint32_t cell : o.cells) {
            wall += labels[cell] == kLabelWall ? 1 : 0;
            on_crate += labels[cell] == crate ? 1 : 0;
        }
        std::printf("[ box      ] %zu returns, %d on walls\n", o.cells.size(), wall);
        EXPECT_LE(wall, static_cast<int>(o.cells.size()) / 5)
            << "a box of " << o.cells.size() << " returns, " << wall << " on walls";
        crate_boxed = crate_boxed || on_crate > 0;
    }
    std::printf("[ spot     ] %d returns\n", spot_returns);
    EXPECT_TRUE(crate_boxed);
}

// The counterpart: a 1 x 1.5 m panel standing in line with a partition, beyond its end, its face
// on the partition's plane. The rays passed its top and both its sides (edges of its own), so it
// stays an object although every return lies on the plane of a wall.
TEST(Segmentation, PanelOnTheLineOfAWallButWithEdgesOfItsOwnStaysAnObject) {
    SyntheticScene scene;
    scene.AddRoom(-2.0, 10.0, -4.0, 4.0, 2.5);
    scene.AddWall({1.0, 1.55}, 6.0, 0.1, 0.0, 0.0, 2.5);  // face y = 1.5, x -2..4
    const int panel = scene.AddBox("panel", {5.5, 1.525}, {1.0, 0.05}, 0.0, 0.0, 1.5);
    const geometry::ScannerGeometry geometry;
    std::vector<int> labels;
    const geometry::Scan3D scan = scene.Scan(geometry, {0.0, 0.0, 0.0}, kNoiseM, 9u, &labels);
    for (double own_fraction : {0.05, 1.0}) {
        ScanProcessingConfig config;
        config.segmentation.wall_max_own_edge_fraction = own_fraction;
        const ScanProcessingResult result = ProcessScan(scan, config);
        ASSERT_TRUE(result.ok) << result.errors.front();
        int panel_returns = 0, panel_boxed = 0;
        for (std::size_t c = 0; c < labels.size(); ++c) {
            if (!scan.valid[c] || labels[c] != panel) continue;
            ++panel_returns;
            const Eigen::Vector3d p_level =
                result.floor.T_level_robot *
                geometry::CellPointInRobot(scan, static_cast<int>(c) / geometry.points_per_slice,
                                           static_cast<int>(c) % geometry.points_per_slice);
            panel_boxed += InSomeBox(result, p_level) ? 1 : 0;
        }
        std::printf("[ panel    ] own edge fraction <= %.2f: %d returns, %d in boxes\n",
                    own_fraction, panel_returns, panel_boxed);
        EXPECT_GT(panel_returns, 50);
        if (own_fraction < 0.5) {
            EXPECT_GE(panel_boxed, panel_returns * 98 / 100);
        } else {
            // Sanity of the scene: without the edge test the panel is taken for wall (it lies
            // on the partition's plane and on a vertical plane of its own, 1.5 m tall), so the
            // edge test is what keeps it an object.
            EXPECT_LT(panel_boxed, panel_returns / 2);
        }
    }
}

}  // namespace
}  // namespace ariadne::scan_processing::test
