#pragma once

#include <Eigen/Geometry>
#include <string>

#include "registration/ConstraintAnalysis.hpp"
#include "registration/Correspondence.hpp"
#include "registration/IcpConfig.hpp"
#include "registration/IcpResult.hpp"
#include "registration/IcpSteps.hpp"
#include "registration/detail/IcpAssociation.hpp"

/// The phases of AlignIcp between its checks and its statistics: the coarse phase, the
/// iterations (steps 1-3), the remapping of the total correction and the Ceres refinement. Each
/// works on the state `s` and returns false (result filled) on failure.
namespace ariadne::registration::detail {

/// The constraint analysis of a point-to-plane system.
ConstraintAnalysis Analyze(const LinearSystem& system, const IcpConfig& config);

/// printf of up to three numbers into a message.
std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0);

/// Marks the result failed with `status` and `message`; returns false.
bool Fail(IcpResult& result, IcpStatus status, std::string message);

/// Steps 1-3; returns false (result filled) on failure.
/// `looseness` multiplies the convergence thresholds (the coarse phase stops early).
/// The degenerate directions come from each association's analysis, or from `locked` when set.
bool Iterate(const SourceView& source, const CorrespondenceFinder& target,
             const Eigen::Isometry3d& guess, const IcpConfig& config,
             const ConstraintAnalysis* locked, IcpState& s, IcpResult& result,
             double looseness = 1.0);

/// Coarse phase: every coarse_stride-th source point until the steps are below
/// coarse_looseness times the thresholds at the final distance. Most iterations of a far start
/// are spent here, at a fraction of the cost; the full cloud then takes a few steps.
bool CoarsePhase(const SourceView& source, const CorrespondenceFinder& target,
                 const Eigen::Isometry3d& guess, const IcpConfig& config, IcpState& s,
                 IcpResult& result);

/// Solution remapping of the total correction: directions found degenerate at the end may have
/// drifted during the coarse iterations (wrong matches, poor normals), so the correction
/// T * guess^-1 loses its components along them and the fine iterations re-converge with them
/// locked. The estimate then keeps the guess along the unconstrained directions.
/// `locked` receives the final analysis.
bool RemapTotalCorrection(const SourceView& source, const CorrespondenceFinder& target,
                          const Eigen::Isometry3d& guess, const IcpConfig& config,
                          ConstraintAnalysis& locked, IcpState& s, IcpResult& result);

/// Up to ceres_rounds Ceres solves at the final distance, each on a fresh association, with the
/// directions of `locked` held.
void Refine(const SourceView& source, const CorrespondenceFinder& target, const IcpConfig& config,
            const ConstraintAnalysis& locked, IcpState& s, IcpResult& result);

}  // namespace ariadne::registration::detail
