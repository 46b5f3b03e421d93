#pragma once

#include "registration/IcpConfig.hpp"

/// The robust kernel's scale of AlignIcp's steps and of its constraint analysis (docs/
/// algorithms.md, "ICP", the kernel scale).
namespace ariadne::registration::detail {

/// The kernel's scale from the gate alone at correspondence distance d (IcpConfig::
/// graduated_loss): d while it shrinks, d/3 at the final distance. The constraint analysis
/// weights the pairs with it: which directions the overlap's surfaces constrain is a question of
/// geometry, not of how tightly the residuals are fitted.
double GateScale(const IcpConfig& config, double distance_m);

/// The robust kernel's scale of the steps at correspondence distance d: GateScale, or where that
/// is d/3, the sensor's min(d/3, c sqrt(2) noise_sigma_m) when the noise is known
/// (IcpConfig::noise_sigma_m).
double KernelScale(const IcpConfig& config, double distance_m);

/// True when the steps' kernel differs from the analysis' (a known sensor noise).
bool NoiseScaled(const IcpConfig& config, double distance_m);

}  // namespace ariadne::registration::detail
