#include "FinalizeRun.hpp"

#include <cstdio>

#include "evaluation/ReportUpdate.hpp"

namespace ariadne::cli {

bool FinalizeRun(const world::World& world, const std::filesystem::path& dir) {
    const evaluation::FinalizeResult f = evaluation::FinalizeRun(world, dir);
    const evaluation::EvaluationResult& e = f.evaluation;
    for (const std::string& error : e.errors) {
        std::fprintf(stderr, "ariadne explore: evaluation: %s\n", error.c_str());
    }
    if (!f.error.empty()) std::fprintf(stderr, "ariadne explore: %s\n", f.error.c_str());
    std::printf(
        "evaluation coverage_area=%.4f coverage_surface=%.4f false_free_m2=%.3f "
        "ate_m=%.4f collisions=%zu time_s=%.1f\n",
        e.coverage_area, e.surface.coverage, e.false_free_area_m2, e.ate.translation_m,
        e.collisions.collisions.size(), e.times.total_s);
    std::fflush(stdout);
    return f.error.empty();
}

}  // namespace ariadne::cli
