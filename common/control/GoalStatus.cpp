#include "control/GoalStatus.hpp"

namespace ariadne::control {

const char* ToString(GoalState state) {
    switch (state) {
        case GoalState::kAccepted:
            return "accepted";
        case GoalState::kActive:
            return "active";
        case GoalState::kSucceeded:
            return "succeeded";
        case GoalState::kAborted:
            return "aborted";
        case GoalState::kPreempted:
            return "preempted";
    }
    return "unknown";
}

const char* ToString(GoalReason reason) {
    switch (reason) {
        case GoalReason::kNone:
            return "none";
        case GoalReason::kCollision:
            return "collision";
        case GoalReason::kTimeout:
            return "timeout";
        case GoalReason::kUnreachable:
            return "unreachable";
        case GoalReason::kStuck:
            return "stuck";
        case GoalReason::kDriveFault:
            return "drive_fault";
        case GoalReason::kWriterLost:
            return "writer_lost";
        case GoalReason::kNewGoal:
            return "new_goal";
        case GoalReason::kStopRequested:
            return "stop_requested";
    }
    return "unknown";
}

bool IsTerminal(GoalState state) {
    return state == GoalState::kSucceeded || state == GoalState::kAborted ||
           state == GoalState::kPreempted;
}

}  // namespace ariadne::control
