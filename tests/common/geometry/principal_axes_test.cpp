#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "geometry/PointMoments.hpp"
#include "geometry/PrincipalAxes.hpp"

namespace ariadne::geometry {
namespace {

Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
    std::normal_distribution<double> g(0.0, 1.0);
    return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

/// Variance of the grid 0, h, ..., (m - 1) h about its mean: h^2 (m^2 - 1) / 12.
double GridVariance(int m, double h) { return h * h * (m * m - 1.0) / 12.0; }

std::vector<std::uint32_t> AllIndices(std::size_t n) {
    std::vector<std::uint32_t> indices(n);
    std::iota(indices.begin(), indices.end(), 0u);
    return indices;
}

/// A 9 x 5 grid of spacing h in a plane with normal n (the rotation's z), each node twice, at
/// +sigma and -sigma along n: the covariance is exactly diag(sigma^2, var(5), var(9)) in the
/// rotated frame, whatever the centre (100 m from the origin at most).
struct ExactPlane {
    Eigen::Matrix3d R;
    double h = 0.0, sigma = 0.0;
    std::vector<Eigen::Vector3d> points;
};

ExactPlane RandomExactPlane(std::mt19937& rng) {
    std::uniform_real_distribution<double> centre(-100.0, 100.0), spacing(0.02, 0.2),
        noise(0.001, 0.02);
    ExactPlane plane;
    plane.R = RandomRotation(rng);
    const Eigen::Vector3d c(centre(rng), centre(rng), centre(rng));
    plane.h = spacing(rng);
    plane.sigma = noise(rng);
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 5; ++j)
            for (double s : {-plane.sigma, plane.sigma})
                plane.points.push_back(c + plane.R * Eigen::Vector3d(i * plane.h, j * plane.h, s));
    return plane;
}

void ExpectPlaneVariances(const Eigen::Vector3d& variances, const ExactPlane& plane, int trial) {
    const double s2 = plane.sigma * plane.sigma;
    EXPECT_NEAR(variances(0), s2, 1e-6 * s2) << trial;
    EXPECT_NEAR(variances(1), GridVariance(5, plane.h), 1e-9 * GridVariance(5, plane.h)) << trial;
    EXPECT_NEAR(variances(2), GridVariance(9, plane.h), 1e-9 * GridVariance(9, plane.h)) << trial;
}

/// m = 30 points evenly spaced (h) along a direction, 100 m from the origin at most: one
/// variance h^2 (m^2 - 1) / 12 along it, none across.
struct EvenLine {
    Eigen::Vector3d direction;
    double variance_m2 = 0.0;
    std::vector<Eigen::Vector3d> points;
};

EvenLine RandomLine(std::mt19937& rng) {
    std::uniform_real_distribution<double> centre(-100.0, 100.0), spacing(0.01, 0.1);
    EvenLine line;
    line.direction = RandomRotation(rng).col(0);
    const Eigen::Vector3d c(centre(rng), centre(rng), centre(rng));
    const double h = spacing(rng);
    const int m = 30;
    for (int i = 0; i < m; ++i) line.points.push_back(c + i * h * line.direction);
    line.variance_m2 = GridVariance(m, h);
    return line;
}

/// The line's variances: the largest to 1e-9, the two zero ones within `zero_bound` of it.
void ExpectLineVariances(const Eigen::Vector3d& variances, const EvenLine& line, double zero_bound,
                         int trial) {
    EXPECT_NEAR(variances(2), line.variance_m2, 1e-9 * line.variance_m2) << trial;
    EXPECT_NEAR(variances(1), 0.0, zero_bound * line.variance_m2) << trial;
    EXPECT_NEAR(variances(0), 0.0, zero_bound * line.variance_m2) << trial;
}

TEST(PrincipalAxes, ExactPlaneWithKnownNormalAndSpread) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        const ExactPlane plane = RandomExactPlane(rng);
        const auto& points = plane.points;
        const PrincipalAxes pca =
            PrincipalAxesOf(MomentsAbout(points.front(), points, AllIndices(points.size())));
        ExpectPlaneVariances(pca.variances_m2, plane, trial);
        EXPECT_GT(std::abs(pca.axes.col(0).dot(plane.R.col(2))), 1.0 - 1e-9) << trial;  // normal
        EXPECT_GT(std::abs(pca.axes.col(2).dot(plane.R.col(0))), 1.0 - 1e-9) << trial;  // long side
        EXPECT_NEAR((pca.axes.transpose() * pca.axes - Eigen::Matrix3d::Identity()).norm(), 0.0,
                    1e-12);
    }
}

// Points uniform in a 1 m x 0.5 m rectangle with Gaussian noise sigma along the normal: the
// smallest variance estimates sigma^2 (relative sd sqrt(2 / N) of the variance) and the normal's
// tilt has sd about sigma / (sqrt(N) * in-plane sd) towards each in-plane axis. Bounds: 5 sd.
TEST(PrincipalAxes, NoisyPlaneNormalAndNoiseWithinSamplingError) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> noise(0.001, 0.02), u(-0.5, 0.5), v(-0.25, 0.25);
    const int n = 500;
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Matrix3d R = RandomRotation(rng);
        const double sigma = noise(rng);
        std::normal_distribution<double> off(0.0, sigma);
        PointMoments moments;  // about the centre, as a neighbourhood about its query point
        for (int i = 0; i < n; ++i) moments.Add(R * Eigen::Vector3d(u(rng), v(rng), off(rng)));
        const PrincipalAxes pca = PrincipalAxesOf(moments);
        const double sd_variance = std::sqrt(2.0 / n) * sigma * sigma;
        EXPECT_NEAR(pca.variances_m2(0), sigma * sigma, 5.0 * sd_variance) << trial;
        const double minor_sd = 0.5 / std::sqrt(12.0);
        const double tilt_bound = 5.0 * sigma / (std::sqrt(static_cast<double>(n)) * minor_sd);
        EXPECT_LT(std::acos(std::min(1.0, std::abs(pca.axes.col(0).dot(R.col(2))))), tilt_bound)
            << trial;
    }
}

// The closed-form solver resolves a double root (the two zero variances) only to about
// sqrt(machine epsilon) of the largest variance.
TEST(PrincipalAxes, LineHasOneAxis) {
    std::mt19937 rng(13);
    for (int trial = 0; trial < 200; ++trial) {
        const EvenLine line = RandomLine(rng);
        const PrincipalAxes pca = PrincipalAxesOf(
            MomentsAbout(line.points.front(), line.points, AllIndices(line.points.size())));
        ExpectLineVariances(pca.variances_m2, line,
                            std::sqrt(std::numeric_limits<double>::epsilon()), trial);
        EXPECT_GT(std::abs(pca.axes.col(2).dot(line.direction)), 1.0 - 1e-12) << trial;
    }
}

// The same grids through the two-pass covariance and the iterative solver.
TEST(PrincipalAxes, IterativeVariancesOfExactPlane) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        const ExactPlane plane = RandomExactPlane(rng);
        ExpectPlaneVariances(
            PrincipalVariances(CentredCovariance(plane.points, AllIndices(plane.points.size()))),
            plane, trial);
    }
}

// The same lines: the iterative solver resolves the double root at zero far below the closed
// form's sqrt(epsilon).
TEST(PrincipalAxes, IterativeVariancesOfLine) {
    std::mt19937 rng(13);
    for (int trial = 0; trial < 200; ++trial) {
        const EvenLine line = RandomLine(rng);
        ExpectLineVariances(
            PrincipalVariances(CentredCovariance(line.points, AllIndices(line.points.size()))),
            line, 1e-12, trial);
    }
}

TEST(PrincipalAxes, EmptySetHasNoSpread) {
    EXPECT_EQ(PrincipalAxesOf(PointMoments{}).variances_m2, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace ariadne::geometry
