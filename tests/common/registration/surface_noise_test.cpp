#include "registration/SurfaceNoise.hpp"

#include <gtest/gtest.h>

#include <random>

#include "registration/IcpConfig.hpp"
#include "registration/KdTree.hpp"

namespace ariadne::registration {
namespace {

/// A 10 x 10 m plane through the origin with normal n, sampled every 0.1 m, each point moved
/// along n by Gaussian noise of sigma_m (seeded).
std::vector<Eigen::Vector3d> NoisyPlane(const Eigen::Vector3d& n, double sigma_m,
                                        std::mt19937& rng) {
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    std::normal_distribution<double> noise(0.0, sigma_m);
    std::vector<Eigen::Vector3d> points;
    for (int i = -50; i < 50; ++i)
        for (int j = -50; j < 50; ++j) points.push_back(0.1 * i * u + 0.1 * j * v + noise(rng) * n);
    return points;
}

TEST(SurfaceNoise, RecoversTheNoiseOfANoisyPlane) {
    std::mt19937 rng(11);
    for (const double sigma : {0.002, 0.005, 0.01}) {
        const auto points = NoisyPlane(Eigen::Vector3d(1, 2, 3).normalized(), sigma, rng);
        const KdTree tree(points);
        const SurfaceNoise noise = EstimateSurfaceNoise(points, tree);
        ASSERT_TRUE(noise.available) << noise.message;
        EXPECT_NEAR(noise.sigma_m, sigma, 0.1 * sigma);
        EXPECT_GE(noise.sampled, 1000u);
        EXPECT_EQ(noise.sampled, 2000u);  // every 5th of the 10000 points (max_samples 2000)
    }
}

TEST(SurfaceNoise, ClutterDoesNotCountAsNoise) {
    // Half the points on a plane with 3 mm of noise, half scattered through a 2 m cube above
    // it: the scattered neighbourhoods are not planes, and the estimate stays the plane's.
    std::mt19937 rng(12);
    auto points = NoisyPlane(Eigen::Vector3d::UnitZ(), 0.003, rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const std::size_t plane = points.size();
    for (std::size_t i = 0; i < plane; ++i) points.push_back({u(rng), u(rng), 2.0 + u(rng)});
    const KdTree tree(points);
    const SurfaceNoise noise = EstimateSurfaceNoise(points, tree);
    ASSERT_TRUE(noise.available) << noise.message;
    EXPECT_NEAR(noise.sigma_m, 0.003, 0.0003);
    EXPECT_LT(noise.planes, noise.sampled * 6 / 10);
}

TEST(SurfaceNoise, NoPlanesIsReportedNotGuessed) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Eigen::Vector3d> points(3000);
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    const KdTree tree(points);
    const SurfaceNoise noise = EstimateSurfaceNoise(points, tree);
    EXPECT_FALSE(noise.available);
    EXPECT_EQ(noise.sigma_m, 0.0);
    EXPECT_NE(noise.message.find("planar neighbourhoods"), std::string::npos) << noise.message;
    const std::vector<Eigen::Vector3d> none;
    EXPECT_FALSE(EstimateSurfaceNoise(none, KdTree(none)).available);
}

TEST(SurfaceNoise, ConfigurationIsValidated) {
    EXPECT_TRUE(Validate(SurfaceNoiseConfig{}).empty());
    SurfaceNoiseConfig bad;
    bad.neighbours = 3;
    bad.max_planar_ratio = 0.0;
    bad.max_samples = 0;
    EXPECT_EQ(Validate(bad).size(), 3u);
    const KdTree tree({});
    EXPECT_NE(EstimateSurfaceNoise({}, tree, bad).message.find("invalid"), std::string::npos);
    IcpConfig icp;
    EXPECT_TRUE(Validate(icp).empty());
    icp.noise_sigma_m = -0.001;
    ASSERT_EQ(Validate(icp).size(), 1u);
    EXPECT_NE(Validate(icp).front().find("noise_sigma_m"), std::string::npos);
}

}  // namespace
}  // namespace ariadne::registration
