#pragma once
// Whether a point lies in a segmentation result's boxes, shared by the synthetic-scene and the
// simulated-world evaluations.

#include <Eigen/Core>
#include <algorithm>

#include "geometry/OrientedBox.hpp"
#include "scan_processing/ScanProcessingResult.hpp"

namespace ariadne::scan_processing::test {

/// Points count as inside within 5 mm: the level frame rests on the estimated floor, which is
/// off by about a millimetre, and samples on an object's foot touch z = 0.
inline constexpr double kToleranceM = 0.005;

/// True when p_level (level frame, m) lies in some object's box, within kToleranceM.
inline bool InSomeBox(const ScanProcessingResult& result, const Eigen::Vector3d& p_level) {
    return std::any_of(result.objects.begin(), result.objects.end(), [&](const SegmentedObject& o) {
        return geometry::Contains(o.box, p_level, kToleranceM);
    });
}

}  // namespace ariadne::scan_processing::test
