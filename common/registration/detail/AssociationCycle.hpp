#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <utility>
#include <vector>

#include "registration/Correspondence.hpp"
#include "registration/IcpConfig.hpp"

namespace ariadne::registration::detail {

/// The association's fingerprint: its pairs (source index, target point), hashed.
std::uint64_t AssociationFingerprint(const std::vector<Correspondence>& matches);

/// The associations and estimates of the last iterations at the final distance
/// (IcpConfig::cycle_window): finds the period of an association cycle.
class CycleDetector {
  public:
    explicit CycleDetector(const IcpConfig& config) : config_(config) {}

    /// Records this iteration's association (at estimate T); returns the lag (>= 2) of an
    /// earlier iteration with the same association and the same estimate, or 0.
    int Record(const std::vector<Correspondence>& matches, const Eigen::Isometry3d& T);

  private:
    const IcpConfig& config_;
    std::vector<std::pair<std::uint64_t, Eigen::Isometry3d>> history_;
};

}  // namespace ariadne::registration::detail
