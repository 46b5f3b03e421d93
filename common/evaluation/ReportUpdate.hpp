#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "evaluation/Evaluation.hpp"
#include "world/World.hpp"

namespace ariadne::evaluation {

/// Writes the evaluation into report.json's summary: coverage_area, coverage_surface,
/// false_free_area_m2, false_free_share, evaluated_collisions (the swept true trajectory) and
/// evaluation_time_s; removes coverage_note. A failed evaluation leaves the coverage fields
/// null and sets coverage_note to its first error.
void MergeIntoSummary(nlohmann::json& report, const EvaluationResult& result);

/// The end of a run: evaluates the written folder against the world and rewrites its
/// report.json with the summary filled in (MergeIntoSummary).
struct FinalizeResult {
    EvaluationResult evaluation;
    std::string error;  ///< report.json could not be read or rewritten (else empty)
};

/// EvaluateRunDir(world, dir, config), then MergeIntoSummary into dir/report.json (written to a
/// temporary file and renamed over it).
FinalizeResult FinalizeRun(const world::World& world, const std::filesystem::path& dir,
                           const EvaluationConfig& config = {});

}  // namespace ariadne::evaluation
