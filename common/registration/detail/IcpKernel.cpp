#include "registration/detail/IcpKernel.hpp"

#include <algorithm>
#include <numbers>

namespace ariadne::registration::detail {
namespace {

/// Tuning constant of the kernel for 95 % efficiency at Gaussian residuals (in units of sigma).
double TuningConstant(RobustLoss loss) { return loss == RobustLoss::kCauchy ? 2.385 : 1.345; }

}  // namespace

double GateScale(const IcpConfig& config, double distance_m) {
    if (config.loss_scale_m > 0.0) return config.loss_scale_m;
    const bool shrinking = distance_m > config.final_max_distance_m;
    return config.graduated_loss && shrinking ? distance_m : distance_m / 3.0;
}

double KernelScale(const IcpConfig& config, double distance_m) {
    const double gate = GateScale(config, distance_m);
    const bool shrinking = distance_m > config.final_max_distance_m;
    const bool third = config.loss_scale_m <= 0.0 && !(config.graduated_loss && shrinking);
    if (!third || config.noise_sigma_m <= 0.0) return gate;
    return std::min(gate, TuningConstant(config.loss) * std::numbers::sqrt2 * config.noise_sigma_m);
}

bool NoiseScaled(const IcpConfig& config, double distance_m) {
    return KernelScale(config, distance_m) != GateScale(config, distance_m);
}

}  // namespace ariadne::registration::detail
