#include <gtest/gtest.h>

#include <cmath>

#include "scan_processing/ScanProcessingConfig.hpp"

namespace ariadne::scan_processing {
namespace {

TEST(ScanProcessingConfig, DefaultsAreValid) {
    EXPECT_TRUE(Validate(ScanProcessingConfig{}).empty());
}

TEST(ScanProcessingConfig, EveryBrokenFieldIsNamed) {
    ScanProcessingConfig c;
    c.lines.min_points = 1;
    c.surfaces.max_line_angle_deg = 95.0;
    c.levelling.search_band_m = -1.0;
    c.classification.coplanar_distance_m = std::nan("");
    c.segmentation.link_distance_m = 0.0;
    c.reduction.voxel_size_m = -0.1;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 6u);
    EXPECT_EQ(errors[0], "lines.min_points must be >= 2");
    EXPECT_EQ(errors[1].rfind("surfaces.max_line_angle_deg must be in (0, 90", 0), 0u);
    EXPECT_EQ(errors[2], "levelling.search_band_m must be > 0");
    EXPECT_EQ(errors[3], "classification.coplanar_distance_m must be > 0");
    EXPECT_EQ(errors[4], "segmentation.link_distance_m must be > 0");
    EXPECT_EQ(errors[5], "reduction.voxel_size_m must be >= 0");
}

TEST(ScanProcessingConfig, AnAssumedCeilingIsNoneOrAboveTheCeilingMinimum) {
    ScanProcessingConfig c;
    c.classification.assumed_ceiling_z_m = 2.8;
    EXPECT_TRUE(Validate(c).empty());
    for (double bad : {1.0, -2.8, static_cast<double>(INFINITY)}) {
        c.classification.assumed_ceiling_z_m = bad;
        const auto errors = Validate(c);
        ASSERT_EQ(errors.size(), 1u) << bad;
        EXPECT_EQ(errors[0],
                  "classification.assumed_ceiling_z_m must be NaN (none) or >= "
                  "classification.ceiling_min_z_m");
    }
}

}  // namespace
}  // namespace ariadne::scan_processing
