#include "laser_sim/CounterNoise.hpp"

#include <Eigen/Core>
#include <numbers>

namespace ariadne::laser_sim {

void GaussianPairs(std::uint64_t seed, std::uint64_t stream, std::uint64_t first_index, int count,
                   float* n1, float* n2) {
    Eigen::ArrayXf u1(count), u2(count);
    constexpr float kUnit = 1.0F / 16777216.0F;  // 2^-24
    for (int i = 0; i < count; ++i) {
        const std::uint64_t bits =
            CounterBits(seed, stream, first_index + static_cast<std::uint64_t>(i));
        // Two 24-bit uniforms; u1 in (0, 1] keeps the logarithm finite.
        u1[i] = static_cast<float>((bits >> 40U) + 1U) * kUnit;
        u2[i] = static_cast<float>((bits >> 16U) & 0xFFFFFFU) * kUnit;
    }
    const Eigen::ArrayXf radius = (-2.0F * u1.log()).sqrt();
    const Eigen::ArrayXf angle = (2.0F * std::numbers::pi_v<float>)*u2;
    Eigen::Map<Eigen::ArrayXf>(n1, count) = radius * angle.cos();
    Eigen::Map<Eigen::ArrayXf>(n2, count) = radius * angle.sin();
}

}  // namespace ariadne::laser_sim
