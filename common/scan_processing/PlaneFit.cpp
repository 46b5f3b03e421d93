#include "scan_processing/PlaneFit.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/PrincipalAxes.hpp"

namespace ariadne::scan_processing {

PlaneFit FitPlane(const geometry::PointMoments& moments) {
    PlaneFit fit;
    if (moments.count < 3.0) return fit;
    fit.centroid = moments.Mean();
    const geometry::PrincipalAxes pca = geometry::PrincipalAxesOf(moments);
    const Eigen::Vector3d eigenvalues = pca.variances_m2.cwiseMax(0.0);  // ascending
    fit.normal = pca.axes.col(0).normalized();
    fit.major_axis = pca.axes.col(2).normalized();
    fit.offset_m = fit.normal.dot(fit.centroid);
    fit.rms_m = std::sqrt(eigenvalues(0));
    fit.minor_spread_m = std::sqrt(eigenvalues(1));
    fit.major_spread_m = std::sqrt(eigenvalues(2));
    fit.valid = fit.normal.allFinite();
    return fit;
}

double MeanSquaredDistance(const geometry::PointMoments& m, const Eigen::Vector3d& n,
                           double offset_m) {
    if (m.count <= 0.0) return 0.0;
    // sum (n.p - d)^2 = n^T S n - 2 d n.sum + N d^2
    const double total =
        n.dot(m.sum_outer * n) - 2.0 * offset_m * n.dot(m.sum) + m.count * offset_m * offset_m;
    return std::max(0.0, total / m.count);
}

}  // namespace ariadne::scan_processing
