#include "registration/SurfaceNoise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/PrincipalAxes.hpp"
#include "registration/EveryNth.hpp"

namespace ariadne::registration {
namespace {

/// Out-of-plane RMS of a neighbourhood (m) when it is a plane by `max_planar_ratio`, else < 0.
/// The iterative solver resolves the small lambda_min to machine precision (PrincipalVariances).
double PlanarSpread(const std::vector<Eigen::Vector3d>& points,
                    const std::vector<std::uint32_t>& indices, double max_planar_ratio) {
    const Eigen::Vector3d l =
        geometry::PrincipalVariances(geometry::CentredCovariance(points, indices));  // ascending
    if (!(l(0) <= max_planar_ratio * (l(1) + l(2)))) return -1.0;
    return std::sqrt(std::max(0.0, l(0)));
}

}  // namespace

std::vector<std::string> Validate(const SurfaceNoiseConfig& c) {
    std::vector<std::string> errors;
    const auto require = [&errors](bool ok, const char* message) {
        if (!ok) errors.emplace_back(message);
    };
    require(c.neighbours >= 5, "surface_noise.neighbours must be at least 5");
    require(c.max_radius_m > 0.0, "surface_noise.max_radius_m must be > 0");
    require(c.max_planar_ratio > 0.0 && c.max_planar_ratio <= 0.5,
            "surface_noise.max_planar_ratio must be in (0, 0.5]");
    require(c.max_samples >= 1, "surface_noise.max_samples must be at least 1");
    require(c.min_planes >= 1, "surface_noise.min_planes must be at least 1");
    return errors;
}

SurfaceNoise EstimateSurfaceNoise(const std::vector<Eigen::Vector3d>& points, const KdTree& tree,
                                  const SurfaceNoiseConfig& config) {
    SurfaceNoise out;
    if (const auto errors = Validate(config); !errors.empty()) {
        out.message = "invalid surface noise configuration: " + errors.front();
        return out;
    }
    const std::size_t k = static_cast<std::size_t>(config.neighbours);
    const std::size_t stride = StrideFor(points.size(), config.max_samples);
    // sqrt(lambda_min) of k points scattered about a fitted plane underestimates the noise: the
    // plane's 3 degrees of freedom absorb part of it, E[lambda_min] ~ sigma^2 (k - 3) / k.
    std::vector<double> spreads;
    std::vector<std::uint32_t> indices;
    std::vector<float> distances2;
    const double r2 = config.max_radius_m * config.max_radius_m;
    for (std::size_t i = 0; i < points.size(); i += stride) {
        ++out.sampled;
        tree.FindKnn(points[i], k, indices, distances2, r2);
        if (indices.size() < k) continue;  // too sparse for the dof correction to hold
        const double spread = PlanarSpread(points, indices, config.max_planar_ratio);
        if (spread >= 0.0) spreads.push_back(spread);
    }
    out.planes = spreads.size();
    if (out.planes < config.min_planes) {
        char buffer[160];
        std::snprintf(buffer, sizeof(buffer),
                      "surface noise: %zu planar neighbourhoods of %zu sampled, need %zu",
                      out.planes, out.sampled, config.min_planes);
        out.message = buffer;
        return out;
    }
    const auto middle = spreads.begin() + static_cast<std::ptrdiff_t>(spreads.size() / 2);
    std::nth_element(spreads.begin(), middle, spreads.end());
    const double dof = std::sqrt(static_cast<double>(k) / static_cast<double>(k - 3));
    out.sigma_m = *middle * dof;
    out.available = true;
    return out;
}

}  // namespace ariadne::registration
