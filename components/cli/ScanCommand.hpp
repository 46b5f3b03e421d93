#pragma once

#include <CLI/CLI.hpp>

#include "CliContext.hpp"

namespace ariadne::cli {

/// `ariadne scan`: one simulated 3D scan of a world from a pose, without DDS, written as PLY
/// (world frame, m), 3DTK uos (scanNNN.3d + .pose) and/or range and reflectance PNG images.
void RegisterScan(CLI::App& app, CliContext& context);

}  // namespace ariadne::cli
