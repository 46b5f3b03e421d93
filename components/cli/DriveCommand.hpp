#pragma once

#include <CLI/CLI.hpp>

#include "CliContext.hpp"

namespace ariadne::cli {

/// `ariadne drive --world W --from X,Y,YAW_DEG --to X,Y,YAW_DEG [--backend sim|ideal]`: simulates
/// one drive through the motor's own DriveLoop (no DDS) and prints its outcome as JSON: reached,
/// final errors, path length, rotation, collisions. Exit 0 when reached, 1 when not, another
/// non-zero status on bad input.
void RegisterDrive(CLI::App& app, CliContext& context);

}  // namespace ariadne::cli
