#include "registration/detail/AssociationCycle.hpp"

#include <algorithm>
#include <bit>

#include "geometry/Transform3.hpp"

namespace ariadne::registration::detail {

std::uint64_t AssociationFingerprint(const std::vector<Correspondence>& matches) {
    std::uint64_t h = 1469598103934665603ULL ^ matches.size();
    const auto mix = [&h](std::uint64_t v) {
        h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    };
    for (const Correspondence& m : matches) {
        mix(m.source_index);
        for (int k = 0; k < 3; ++k) mix(std::bit_cast<std::uint64_t>(m.target_point[k]));
    }
    return h;
}

int CycleDetector::Record(const std::vector<Correspondence>& matches, const Eigen::Isometry3d& T) {
    if (config_.cycle_window < 2) return 0;
    const std::uint64_t fingerprint = AssociationFingerprint(matches);
    int period = 0;
    const int n = static_cast<int>(history_.size());
    for (int lag = 2; lag <= std::min(n, config_.cycle_window) && period == 0; ++lag) {
        const auto& [f, T_then] = history_[static_cast<std::size_t>(n - lag)];
        const geometry::PoseError e = geometry::ComparePoses(T_then, T);
        if (f == fingerprint && e.translation_m < config_.convergence_translation_m &&
            e.rotation_rad < config_.convergence_rotation_rad)
            period = lag;
    }
    history_.emplace_back(fingerprint, T);
    return period;
}

}  // namespace ariadne::registration::detail
