#pragma once

#include <stdexcept>

#include "dds/Participant.hpp"

namespace ariadne::cli {

/// What every subcommand may use, filled by the options of the main app before a subcommand's
/// callback runs (e.g. `ariadne --domain 7 scan ...` or `ariadne scan --domain 7 ...`).
struct CliContext {
    dds::ParticipantConfig dds;  ///< --domain, --dds-profile, --dds-profiles-file
};

/// Thrown by a subcommand's callback to end `ariadne` with `code` after it printed its message.
struct CommandExit {
    int code = 0;
};

/// Exit status of a subcommand whose feature has not landed yet (sysexits EX_UNAVAILABLE).
inline constexpr int kExitUnavailable = 69;

}  // namespace ariadne::cli
