#pragma once

#include <CLI/CLI.hpp>

#include "dds/Participant.hpp"

namespace ariadne::dds {

/// Adds the DDS options of every Ariadne executable to `app`, filling `config`:
///   --domain            ARIADNE_DOMAIN_ID          0..232
///   --dds-profile       ARIADNE_DDS_PROFILE        participant profile (default, udp, ...)
///   --dds-profiles-file ARIADNE_DDS_PROFILES_FILE  the XML file (default: installed one)
/// A flag beats its environment variable; CLI11 rejects an out-of-range domain id with a message.
void AddDdsOptions(CLI::App& app, ParticipantConfig& config);

}  // namespace ariadne::dds
