#pragma once

#include <CLI/CLI.hpp>

#include "CliContext.hpp"

namespace ariadne::cli {

/// `ariadne evaluate --world W --run DIR`: the metrics of a run folder against its world, as JSON
/// on stdout (common/evaluation).
void RegisterEvaluate(CLI::App& app, CliContext& context);

}  // namespace ariadne::cli
