#include "planning/PlanResult.hpp"

namespace ariadne::planning {

std::string_view ToString(PlanStatus status) {
    switch (status) {
        case PlanStatus::kOk:
            return "ok";
        case PlanStatus::kInvalidConfig:
            return "invalid_config";
        case PlanStatus::kInvalidInput:
            return "invalid_input";
        case PlanStatus::kEmptyMap:
            return "empty_map";
        case PlanStatus::kPoseOutsideMap:
            return "pose_outside_map";
        case PlanStatus::kNoFreeCandidates:
            return "no_free_candidates";
        case PlanStatus::kNoUnseenEdges:
            return "no_unseen_edges";
        case PlanStatus::kGainBelowThreshold:
            return "gain_below_threshold";
        case PlanStatus::kInsufficientOverlap:
            return "insufficient_overlap";
        case PlanStatus::kNoReachableView:
            return "no_reachable_view";
    }
    return "unknown";
}

std::string_view ToString(CandidateStatus status) {
    switch (status) {
        case CandidateStatus::kChosen:
            return "chosen";
        case CandidateStatus::kReachable:
            return "reachable";
        case CandidateStatus::kNotChecked:
            return "not_checked";
        case CandidateStatus::kFootprintHitsEdge:
            return "footprint_hits_edge";
        case CandidateStatus::kFootprintHitsBox:
            return "footprint_hits_box";
        case CandidateStatus::kGainBelowThreshold:
            return "gain_below_threshold";
        case CandidateStatus::kOverlapTooSmall:
            return "overlap_too_small";
        case CandidateStatus::kBeyondStepLimit:
            return "beyond_step_limit";
        case CandidateStatus::kUnreachable:
            return "unreachable";
        case CandidateStatus::kCheckBudgetExhausted:
            return "check_budget_exhausted";
    }
    return "unknown";
}

}  // namespace ariadne::planning
