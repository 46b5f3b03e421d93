#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "registration/KdTree.hpp"

namespace ariadne::registration {

/// Estimation of a cloud's point noise normal to its surfaces (the sensor's range noise as it
/// survives the downsampling, plus the surfaces' own roughness at the point spacing) from the
/// cloud itself: at sampled points, the PCA of the k nearest neighbours; on the neighbourhoods
/// that are planes (out-of-plane spread small against the in-plane extent) the out-of-plane RMS
/// sqrt(lambda_min), corrected for the 3 fitted degrees of freedom; the estimate is their median.
/// Neighbourhoods on curved or cluttered structure (whose lambda_min measures shape, not noise)
/// are excluded by the planarity bound. See docs/algorithms.md, "ICP", the kernel scale.
struct SurfaceNoiseConfig {
    int neighbours = 20;        ///< k of the k-NN (the point itself included), as NormalConfig
    double max_radius_m = 1.0;  ///< neighbours farther than this are not used, m
    /// A neighbourhood is a plane when lambda_min <= this * (lambda_mid + lambda_max) (with the
    /// eigenvalues of its covariance, m^2): its out-of-plane RMS is at most sqrt(this), i.e. 10 %,
    /// of its in-plane RMS. (0, 1/2].
    double max_planar_ratio = 0.01;
    /// Every floor(n / max_samples)-th of the n points is sampled (every one when n is smaller):
    /// max_samples to 2 max_samples - 1 of them for n >= max_samples; >= 1.
    std::size_t max_samples = 2000;
    std::size_t min_planes = 30;     ///< fewer planar neighbourhoods: no estimate
};

/// Checks a configuration; one message per violated constraint (empty when valid).
std::vector<std::string> Validate(const SurfaceNoiseConfig& config);

/// The estimate (SurfaceNoiseConfig). Expected failures (too few planes) are data: available =
/// false with a message.
struct SurfaceNoise {
    bool available = false;
    double sigma_m = 0.0;           ///< noise of one point along its surface normal, m
    std::size_t sampled = 0;        ///< neighbourhoods examined
    std::size_t planes = 0;         ///< of them planar
    std::string message;
};

/// The surface noise of `points` (any frame, m); `tree` built over the same points.
SurfaceNoise EstimateSurfaceNoise(const std::vector<Eigen::Vector3d>& points, const KdTree& tree,
                                  const SurfaceNoiseConfig& config = {});

}  // namespace ariadne::registration
