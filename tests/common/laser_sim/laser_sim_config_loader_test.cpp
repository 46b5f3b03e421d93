#include <gtest/gtest.h>

#include "laser_sim/LaserSimConfigLoader.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::laser_sim {
namespace {

TEST(LaserSimConfigLoader, ShippedScannerFileHoldsThePaperDefaults) {
    const auto result =
        LoadLaserSimConfigFile(ariadne::test::SourceDir() / "deploy/config/scanner.yaml");
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const LaserSimConfig defaults;
    const LaserSimConfig& c = result.config;
    EXPECT_EQ(c.geometry.points_per_slice, 181);
    EXPECT_EQ(c.geometry.slices, 256);
    EXPECT_DOUBLE_EQ(c.geometry.pitch_max_deg - c.geometry.pitch_min_deg, 120.0);
    EXPECT_DOUBLE_EQ(c.geometry.mount_z_m, defaults.geometry.mount_z_m);
    EXPECT_DOUBLE_EQ(c.geometry.optical_offset_z_m, defaults.geometry.optical_offset_z_m);
    EXPECT_DOUBLE_EQ(c.geometry.max_range_m, defaults.geometry.max_range_m);
    EXPECT_DOUBLE_EQ(c.range_noise_sigma_m, defaults.range_noise_sigma_m);
    EXPECT_DOUBLE_EQ(c.reflectance_half_range_m, defaults.reflectance_half_range_m);
    EXPECT_DOUBLE_EQ(c.slice_time_1deg_s, defaults.slice_time_1deg_s);
    EXPECT_NEAR(AcquisitionTimeS(c), 3.4, 1e-12);
    EXPECT_EQ(c.seed, defaults.seed);
    EXPECT_EQ(c.threads, defaults.threads);
}

TEST(LaserSimConfigLoader, OverridesOnlyTheGivenKeys) {
    const auto result = LoadLaserSimConfigText(
        "geometry: {points_per_slice: 721, slices: 128}\nseed: 99\n", "s.yaml");
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    EXPECT_EQ(result.config.geometry.points_per_slice, 721);
    EXPECT_EQ(result.config.geometry.slices, 128);
    EXPECT_EQ(result.config.seed, 99u);
    EXPECT_DOUBLE_EQ(result.config.range_noise_sigma_m, LaserSimConfig{}.range_noise_sigma_m);
    EXPECT_NEAR(AcquisitionTimeS(result.config), 128 * 0.052 + 0.072, 1e-12);
}

TEST(LaserSimConfigLoader, RefusesUnknownKeysWithTheirPosition) {
    const auto result =
        LoadLaserSimConfigText("geometry:\n  slices: 256\n  pitch_range: 120\n", "s.yaml");
    ASSERT_EQ(result.errors.size(), 1u) << result.ErrorText();
    EXPECT_EQ(result.errors[0].ToString().rfind("s.yaml:3:3: geometry.pitch_range: unknown key", 0),
              0u)
        << result.ErrorText();
}

TEST(LaserSimConfigLoader, RefusesBadValuesWithTheirPosition) {
    const auto result =
        LoadLaserSimConfigText("range_noise_sigma_m: -0.01\nthreads: 1.5\n", "s.yaml");
    ASSERT_EQ(result.errors.size(), 2u) << result.ErrorText();
    EXPECT_EQ(result.errors[0].ToString().rfind(
                  "s.yaml:1:22: range_noise_sigma_m: expected a number in [0, ", 0),
              0u)
        << result.ErrorText();
    EXPECT_EQ(result.errors[1].ToString().rfind("s.yaml:2:10: threads: expected an integer", 0), 0u)
        << result.ErrorText();
}

TEST(LaserSimConfigLoader, RefusesInconsistentSettings) {
    const auto result =
        LoadLaserSimConfigText("geometry: {pitch_min_deg: 30, pitch_max_deg: 10}\n", "s.yaml");
    ASSERT_EQ(result.errors.size(), 1u) << result.ErrorText();
    EXPECT_NE(result.errors[0].ToString().find("s.yaml: pitch_min_deg must be below pitch_max_deg"),
              std::string::npos);
}

TEST(LaserSimConfigLoader, RefusesAMissingFile) {
    const auto result = LoadLaserSimConfigFile("/nonexistent/scanner.yaml");
    ASSERT_EQ(result.errors.size(), 1u);
    EXPECT_NE(result.errors[0].message.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace ariadne::laser_sim
