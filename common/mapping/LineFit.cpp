#include "mapping/LineFit.hpp"

#include <cmath>

namespace ariadne::mapping {

LineFit FitLine(const std::vector<Eigen::Vector2d>& points,
                const std::vector<std::size_t>& indices) {
    LineFit fit;
    const std::size_t n = indices.empty() ? points.size() : indices.size();
    fit.count = n;
    if (n == 0) return fit;
    const auto at = [&](std::size_t k) -> const Eigen::Vector2d& {
        return indices.empty() ? points[k] : points[indices[k]];
    };
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < n; ++k) sum += at(k);
    fit.centroid = sum / static_cast<double>(n);
    if (n < 2) return fit;
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector2d d = at(k) - fit.centroid;
        sxx += d.x() * d.x();
        sxy += d.x() * d.y();
        syy += d.y() * d.y();
    }
    // Principal axis of [[sxx sxy][sxy syy]]: angle 0.5 atan2(2 sxy, sxx - syy).
    const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    fit.direction = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    double sq = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const double d = fit.Distance(at(k));
        sq += d * d;
    }
    fit.rms_m = std::sqrt(sq / static_cast<double>(n));
    return fit;
}

}  // namespace ariadne::mapping
