#include <gtest/gtest.h>

#include "mapping/MappingConfig.hpp"

namespace ariadne::mapping {
namespace {

bool Mentions(const std::vector<std::string>& errors, const std::string& text) {
    for (const auto& e : errors) {
        if (e.find(text) != std::string::npos) return true;
    }
    return false;
}

TEST(MappingConfig, DefaultsAreValid) { EXPECT_TRUE(Validate(MappingConfig{}).empty()); }

TEST(MappingConfig, EachViolationIsNamed) {
    MappingConfig c;
    c.slice.slices.assign(6, SliceSpec{});
    EXPECT_TRUE(Mentions(Validate(c), "slice.slices must hold one to five"));
    c.slice.slices = {{0.5, 0.05}, {0.5, 0.1}};
    EXPECT_TRUE(Mentions(Validate(c), "slice.slices[1].height_m repeats"));
    c.slice.slices = {{0.5, 0.0}};
    EXPECT_TRUE(Mentions(Validate(c), "slice.slices[0].half_thickness_m"));
    c = MappingConfig{};
    c.slice.max_range_m = 0.05;
    EXPECT_TRUE(Mentions(Validate(c), "slice.max_range_m"));
    c = MappingConfig{};
    c.lines.min_line_points = 1;
    c.lines.theta_step_rad = 0.0;
    const auto errors = Validate(c);
    EXPECT_TRUE(Mentions(errors, "lines.min_line_points"));
    EXPECT_TRUE(Mentions(errors, "lines.theta_step_rad"));
    c = MappingConfig{};
    c.polygon.max_chord_angle_rad = 4.0;
    EXPECT_TRUE(Mentions(Validate(c), "polygon.max_chord_angle_rad"));
    c = MappingConfig{};
    c.merge.label_tolerance_m = 1e-5;
    EXPECT_TRUE(Mentions(Validate(c), "two integer units"));
    c = MappingConfig{};
    c.merge.scale_per_m = 1.0;
    EXPECT_TRUE(Mentions(Validate(c), "merge.scale_per_m"));
}

}  // namespace
}  // namespace ariadne::mapping
