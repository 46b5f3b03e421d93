#pragma once

#include <filesystem>

#include "world/World.hpp"

namespace ariadne::cli {

/// The end of every `ariadne explore` (in-process or over DDS): evaluates the written run
/// folder against the world (evaluation::FinalizeRun), fills report.json's coverage fields and
/// prints one `evaluation ...` line on stdout (problems on stderr). False when report.json could
/// not be updated; a failed evaluation leaves the fields null with a coverage_note and is
/// reported, but does not fail the run.
bool FinalizeRun(const world::World& world, const std::filesystem::path& dir);

}  // namespace ariadne::cli
