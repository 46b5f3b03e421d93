#pragma once

#include <CLI/CLI.hpp>

#include "CliContext.hpp"

namespace ariadne::cli {

/// `ariadne explore`: the whole mission (stop, scan, plan, go until nothing unseen is left).
void RegisterExplore(CLI::App& app, CliContext& context);

}  // namespace ariadne::cli
