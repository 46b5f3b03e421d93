#include "MapperConversions.hpp"

#include <cmath>
#include <string>

#include "conversions/MapConversions.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::components::mapper {

namespace {

idl::PlanOutcome Outcome(const mission::ScanCycleResult& cycle) {
    if (cycle.choice.has_view) return idl::PLAN_GOAL_CHOSEN;
    switch (cycle.plan.status) {
        case planning::PlanStatus::kNoUnseenEdges:
        case planning::PlanStatus::kGainBelowThreshold: return idl::PLAN_EXPLORATION_COMPLETE;
        case planning::PlanStatus::kInvalidConfig:
        case planning::PlanStatus::kInvalidInput: return idl::PLAN_FAILED;
        default: return idl::PLAN_NO_ADMISSIBLE_GOAL;
    }
}

idl::PlanCandidate ToIdl(const planning::Candidate& c, double height_m) {
    idl::PlanCandidate out;
    out.pose(conversions::ToIdl(c.T_map_view));
    out.slice_height_m(height_m);
    out.gain(static_cast<double>(c.gain_rays));
    out.score(std::isfinite(c.score) ? c.score : c.bound_score);
    if (c.status != planning::CandidateStatus::kChosen &&
        c.status != planning::CandidateStatus::kReachable) {
        out.rejected_reason(c.reason.empty() ? std::string(planning::ToString(c.status))
                                             : c.reason);
    }
    return out;
}

}  // namespace

idl::MapUpdate ToMapUpdate(const mapping::MapSnapshot& map, std::uint64_t sequence,
                           std::uint64_t scans_merged, double stamp_s) {
    idl::MapUpdate out;
    out.sequence_number(sequence);
    out.stamp(conversions::ToIdlTime(stamp_s));
    out.scans_merged(scans_merged);
    for (const mapping::SliceMap& slice : map.slices) {
        idl::MapSlice s;
        s.height_m(slice.spec.height_m);
        s.half_thickness_m(slice.spec.half_thickness_m);
        for (const auto& polygon : slice.polygons) s.polygons().push_back(conversions::ToIdl(polygon));
        out.slices().push_back(std::move(s));
    }
    return out;
}

idl::PlanUpdate ToPlanUpdate(const mission::ScanCycleResult& cycle, std::uint64_t sequence,
                             double stamp_s) {
    idl::PlanUpdate out;
    out.sequence_number(sequence);
    out.stamp(conversions::ToIdlTime(stamp_s));
    out.start_pose(conversions::ToIdl(cycle.T_map_robot));
    for (const planning::SlicePlan& slice : cycle.plan.slices) {
        for (const planning::Candidate& c : slice.candidates) {
            out.candidates().push_back(ToIdl(c, slice.height_m));
        }
    }
    out.outcome(Outcome(cycle));
    if (cycle.choice.has_view) out.chosen(conversions::ToIdl(cycle.choice.T_map_view));
    out.reason(cycle.choice.has_view ? cycle.choice.how
                                     : std::string(planning::ToString(cycle.plan.status)) +
                                           (cycle.plan.reason.empty() ? "" : ": " + cycle.plan.reason));
    return out;
}

idl::ObjectsUpdate ToObjectsUpdate(const std::vector<geometry::OrientedBox>& boxes,
                                   std::uint64_t sequence, std::uint64_t scan_sequence,
                                   double stamp_s) {
    idl::ObjectsUpdate out;
    out.sequence_number(sequence);
    out.stamp(conversions::ToIdlTime(stamp_s));
    out.scan_sequence(scan_sequence);
    for (const auto& box : boxes) out.boxes().push_back(conversions::ToIdl(box));
    return out;
}

}  // namespace ariadne::components::mapper
