// ariadne evaluate: recomputes a run's metrics from its files and the world alone and prints
// them as JSON (docs/algorithms.md, "Evaluation"). Exit 0 when everything was measured, 2 for
// bad input (unknown world, missing or malformed run files: each named on stderr), 1 when a part
// of the evaluation could not be done (the JSON says which).
#include "EvaluateCommand.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "evaluation/Evaluation.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::cli {

namespace {

struct EvaluateOptions {
    std::string world;
    std::string run;
    evaluation::EvaluationConfig config;
};

int Run(const EvaluateOptions& o) {
    auto fail = [](const std::string& message) {
        std::fprintf(stderr, "ariadne evaluate: %s\n", message.c_str());
        return 2;
    };
    const auto errors = evaluation::Validate(o.config);
    if (!errors.empty()) return fail("invalid configuration: " + errors.front());
    const world::WorldLocation where = world::FindWorld(o.world);
    if (!where.ok()) return fail(where.error);
    const world::WorldLoadResult loaded = world::LoadWorldFile(where.file);
    if (!loaded.ok()) return fail(loaded.ErrorText());
    const evaluation::RunFilesResult files = evaluation::ReadRunFiles(o.run);
    if (!files.ok()) {
        for (const std::string& e : files.errors) fail(e);
        return 2;
    }
    const evaluation::EvaluationResult result =
        evaluation::Evaluate(*loaded.world, files.files, o.config);
    std::printf("%s\n", evaluation::ToJson(result, o.config).dump(1).c_str());
    for (const std::string& e : result.errors) fail(e);
    return result.ok() ? 0 : 1;
}

}  // namespace

void RegisterEvaluate(CLI::App& app, CliContext& /*context*/) {
    auto o = std::make_shared<EvaluateOptions>();
    CLI::App* cmd = app.add_subcommand(
        "evaluate", "measure a run folder against its world: coverage, ATE, collisions (JSON)");
    cmd->add_option("--world", o->world, "world name or YAML file")->required();
    cmd->add_option("--run", o->run, "the output folder of `ariadne explore`")->required();
    evaluation::SurfaceConfig& s = o->config.surface;
    cmd->add_option("--sample-spacing", s.sample_spacing_m, "surface sample spacing, m")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--viewpoint-spacing", s.viewpoint_spacing_m, "viewpoint grid spacing, m")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--max-rays", s.max_rays_per_sample,
                    "rays per surface sample at most before it counts as hidden")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--seed", s.seed, "seed of the surface samples")->capture_default_str();
    cmd->add_option("--threads", s.threads, "ray-casting threads (0: all)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->callback([o] { throw CommandExit{Run(*o)}; });
}

}  // namespace ariadne::cli
