#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "geometry/PointMoments.hpp"

namespace ariadne::geometry {
namespace {

std::vector<Eigen::Vector3d> RandomPoints(std::mt19937& rng, int n, double half_extent_m) {
    std::uniform_real_distribution<double> u(-half_extent_m, half_extent_m);
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < n; ++i) points.emplace_back(u(rng), u(rng), u(rng));
    return points;
}

PointMoments MomentsOf(const std::vector<Eigen::Vector3d>& points) {
    PointMoments m;
    for (const Eigen::Vector3d& p : points) m.Add(p);
    return m;
}

TEST(PointMoments, MeanAndCovarianceOfFourPoints) {
    // (+-1, 0, 0) and (0, +-2, 0) about (1, 1, 1): mean (1, 1, 1), covariance diag(0.5, 2, 0).
    const Eigen::Vector3d c(1.0, 1.0, 1.0);
    const PointMoments m = MomentsOf({c + Eigen::Vector3d(1, 0, 0), c - Eigen::Vector3d(1, 0, 0),
                                      c + Eigen::Vector3d(0, 2, 0), c - Eigen::Vector3d(0, 2, 0)});
    EXPECT_EQ(m.count, 4.0);
    EXPECT_LT((m.Mean() - c).norm(), 1e-15);
    EXPECT_LT((m.Covariance() - Eigen::Vector3d(0.5, 2.0, 0.0).asDiagonal().toDenseMatrix()).norm(),
              1e-14);
    EXPECT_EQ(PointMoments{}.Covariance(), Eigen::Matrix3d::Zero());
}

TEST(PointMoments, MergedSetsAndTransformedMomentsMatchThePoints) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), shift(-10.0, 10.0);
    for (int trial = 0; trial < 100; ++trial) {
        const auto a = RandomPoints(rng, 30, 2.0), b = RandomPoints(rng, 20, 2.0);
        PointMoments merged = MomentsOf(a);
        merged.Add(MomentsOf(b));
        std::vector<Eigen::Vector3d> all = a;
        all.insert(all.end(), b.begin(), b.end());
        const PointMoments direct = MomentsOf(all);
        EXPECT_EQ(merged.count, direct.count);
        EXPECT_LT((merged.Covariance() - direct.Covariance()).norm(), 1e-12) << trial;

        Eigen::Isometry3d T_a_b = Eigen::Isometry3d::Identity();
        T_a_b.linear() =
            Eigen::AngleAxisd(angle(rng),
                              Eigen::Vector3d(shift(rng), shift(rng), shift(rng)).normalized())
                .toRotationMatrix();
        T_a_b.translation() = Eigen::Vector3d(shift(rng), shift(rng), shift(rng));
        std::vector<Eigen::Vector3d> all_a;
        for (const Eigen::Vector3d& p : all) all_a.push_back(T_a_b * p);
        const PointMoments expected = MomentsOf(all_a);
        const PointMoments moved = TransformMoments(T_a_b, direct);
        EXPECT_LT((moved.sum - expected.sum).norm(), 1e-10) << trial;
        EXPECT_LT((moved.sum_outer - expected.sum_outer).norm(), 1e-9) << trial;
    }
}

// Points 10 km from the origin with 1 mm spread: the moments about one of them keep the
// covariance of the same points placed at the origin.
TEST(PointMoments, MomentsAboutKeepPrecisionFarFromTheOrigin) {
    std::mt19937 rng(22);
    for (int trial = 0; trial < 50; ++trial) {
        const auto local = RandomPoints(rng, 20, 0.001);
        const Eigen::Vector3d far(1e4, -1e4, 1e4);
        std::vector<Eigen::Vector3d> points;
        for (const Eigen::Vector3d& p : local) points.push_back(far + p);
        const std::vector<std::uint32_t> indices = {0, 3, 4, 7, 8, 9, 12, 15, 19};
        std::vector<Eigen::Vector3d> chosen;
        for (std::uint32_t i : indices) chosen.push_back(local[i]);
        const PointMoments about = MomentsAbout(points[3], points, indices);
        EXPECT_EQ(about.count, static_cast<double>(indices.size()));
        const Eigen::Matrix3d expected = MomentsOf(chosen).Covariance();
        EXPECT_LT((about.Covariance() - expected).norm(), 1e-6 * expected.norm()) << trial;
    }
}

}  // namespace
}  // namespace ariadne::geometry
