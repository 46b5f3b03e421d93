#pragma once

#include <string>
#include <vector>

namespace ariadne::dds {

/// Sends Fast DDS's own log (errors and warnings, e.g. "[XMLPARSER Error] Invalid element ...")
/// through spdlog instead of Fast DDS's colour codes on stdout, and remembers the latest errors so
/// that our exceptions can quote them. Idempotent; Participant and LoadProfiles call it.
void RouteFastDdsLog();

/// Flushes Fast DDS's asynchronous log and returns the errors logged since the last call.
std::vector<std::string> TakeFastDdsErrors();

}  // namespace ariadne::dds
