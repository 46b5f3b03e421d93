#pragma once

#include <CLI/CLI.hpp>

#include "CliContext.hpp"

namespace ariadne::cli {

/// `ariadne plan`: one next-best-view planning step on a map file (GeoJSON as the mapper writes
/// it) from a robot pose, optionally with object boxes, printed as JSON ("ariadne-plan/1" with
/// planning_time_ms), optionally drawn like the paper's figure 4. No DDS.
void RegisterPlan(CLI::App& app, CliContext& context);

}  // namespace ariadne::cli
