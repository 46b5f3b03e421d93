#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace ceres {
class LossFunction;
}

namespace ariadne::registration {

/// Robust kernel applied to ICP residuals (IRLS weights in the closed-form/Gauss-Newton steps,
/// the same rho in the Ceres refinement).
enum class RobustLoss : std::uint8_t {
    kNone,    ///< least squares: rho(s) = s
    kHuber,   ///< rho(s) = s for s <= k^2, 2 k sqrt(s) - k^2 beyond; weight min(1, k/|r|)
    kCauchy,  ///< rho(s) = k^2 log(1 + s/k^2); weight 1 / (1 + r^2/k^2)
};

/// "none", "huber", "cauchy".
std::string ToString(RobustLoss loss);

/// Parses ToString's names; false for anything else.
bool ParseRobustLoss(const std::string& name, RobustLoss& loss);

/// IRLS weight w(r) = rho'(r^2) of a residual r (m) for kernel scale k (m).
double RobustWeight(RobustLoss loss, double residual_m, double scale_m);

/// The matching Ceres loss (nullptr for kNone); the caller owns it.
std::unique_ptr<ceres::LossFunction> MakeCeresLoss(RobustLoss loss, double scale_m);

}  // namespace ariadne::registration
