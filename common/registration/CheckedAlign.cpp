#include "registration/CheckedAlign.hpp"

#include "registration/FreeSpaceVerdict.hpp"
#include "registration/Icp.hpp"

namespace ariadne::registration {

IcpResult AlignIcpChecked(const std::vector<Eigen::Vector3d>& source_points,
                          const std::vector<Eigen::Vector3d>& source_normals,
                          const CheckedTarget& target, const SourceRangeImage* view,
                          const Eigen::Isometry3d& guess, const IcpConfig& config) {
    const auto align = [&](const IcpConfig& c) {
        IcpResult r = AlignIcp(source_points, source_normals, target.finder, guess, c);
        if (view != nullptr)
            RejectIfContradicted(*view, target.points, target.normals, guess, c, r);
        return r;
    };
    IcpResult result = align(config);
    const bool retry =
        config.retry_without_coarse_phase && config.coarse_stride > 1 &&
        source_points.size() / static_cast<std::size_t>(config.coarse_stride) >=
            config.coarse_min_points &&
        (result.status == IcpStatus::kInconsistent || result.status == IcpStatus::kMaxIterations);
    if (!retry) return result;
    IcpConfig full = config;
    full.coarse_stride = 1;
    IcpResult second = align(full);
    if (!second.converged) return result;
    second.retried = true;
    second.message += "; retried on all points after: " + result.message;
    return second;
}

}  // namespace ariadne::registration
