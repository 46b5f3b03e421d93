#include "evaluation/ReportUpdate.hpp"

#include <fstream>
#include <system_error>

namespace ariadne::evaluation {

void MergeIntoSummary(nlohmann::json& report, const EvaluationResult& r) {
    nlohmann::json& summary = report["summary"];
    if (!r.ok() || r.slices.empty()) {
        summary["coverage_area"] = nullptr;
        summary["coverage_surface"] = nullptr;
        summary["coverage_note"] = "evaluation failed: " +
                                   (r.errors.empty() ? std::string("no result") : r.errors.front());
        return;
    }
    summary["coverage_area"] = r.coverage_area;
    summary["coverage_surface"] = r.surface.coverage;
    summary["false_free_area_m2"] = r.false_free_area_m2;
    summary["false_free_share"] = r.false_free_share;
    summary["evaluated_collisions"] = r.collisions.collisions.size();
    summary["evaluation_time_s"] = r.times.total_s;
    summary.erase("coverage_note");
}

FinalizeResult FinalizeRun(const world::World& world, const std::filesystem::path& dir,
                           const EvaluationConfig& config) {
    FinalizeResult f;
    f.evaluation = EvaluateRunDir(world, dir, config);
    const std::filesystem::path path = dir / "report.json";
    std::ifstream in(path, std::ios::binary);
    nlohmann::json report = in ? nlohmann::json::parse(in, nullptr, false)
                               : nlohmann::json(nlohmann::json::value_t::discarded);
    if (report.is_discarded() || !report.is_object()) {
        f.error = path.string() + ": cannot read it back to add the evaluation";
        return f;
    }
    MergeIntoSummary(report, f.evaluation);
    const std::filesystem::path temporary = dir / "report.json.tmp";
    {
        std::ofstream out(temporary, std::ios::binary);
        out << report.dump(1) << "\n";
        if (!out) {
            f.error = "cannot write " + temporary.string();
            return f;
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) f.error = "cannot replace " + path.string() + ": " + ec.message();
    return f;
}

}  // namespace ariadne::evaluation
