#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluation/AreaCoverage.hpp"
#include "evaluation/EvaluationConfig.hpp"
#include "evaluation/RunFiles.hpp"
#include "evaluation/SurfaceCoverage.hpp"
#include "evaluation/TrajectoryMetrics.hpp"
#include "world/World.hpp"

namespace ariadne::evaluation {

/// Version of the evaluation's JSON layout (member "format").
inline constexpr const char* kEvaluationFormat = "ariadne-evaluation/1";

/// Wall-clock time of each part of an evaluation, s.
struct EvaluationTimes {
    double area_s = 0.0;
    double surface_s = 0.0;
    double trajectory_s = 0.0;
    double total_s = 0.0;
};

/// Every metric of a run against its world (docs/algorithms.md, "Evaluation").
struct EvaluationResult {
    std::vector<std::string> errors;  ///< unreadable files, bad configuration, failed parts
    /// One per map slice, in the map's order; the first is the headline slice.
    std::vector<AreaCoverageResult> slices;
    double coverage_area = 0.0;       ///< slices.front().coverage
    double false_free_area_m2 = 0.0;  ///< slices.front().false_free_m2
    double false_free_share = 0.0;    ///< slices.front().false_free_share
    SurfaceCoverageResult surface;    ///< coverage_surface = surface.coverage
    AteResult ate;                    ///< registered vs true pose at the scans (report.json)
    AteResult trajectory_ate;         ///< corrected vs true pose over trajectory.csv
    CollisionSweepResult collisions;  ///< the true trajectory swept against the world
    EvaluationTimes times;

    bool ok() const { return errors.empty(); }
};

/// Evaluates the files of a run against the world they were recorded in. The surface
/// evaluation's viewpoints lie in the first slice's reachable free space.
EvaluationResult Evaluate(const world::World& world, const RunFiles& run,
                          const EvaluationConfig& config = {});

/// ReadRunFiles(dir) then Evaluate; unreadable files end up in errors (and nothing is measured).
EvaluationResult EvaluateRunDir(const world::World& world, const std::filesystem::path& dir,
                                const EvaluationConfig& config = {});

/// The result as JSON: format, coverage_area, coverage_surface, false_free_area_m2,
/// false_free_share, ate_translation_m, ate_rotation_deg, collisions, then the details
/// (area.slices[], surface{}, ate{}, trajectory_ate{}, collision_list[], times_s{}, errors[]).
nlohmann::json ToJson(const EvaluationResult& result, const EvaluationConfig& config = {});

}  // namespace ariadne::evaluation
