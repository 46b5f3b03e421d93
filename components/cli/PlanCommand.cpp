#include "PlanCommand.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "SimSetup.hpp"
#include "mapping/GeoJson.hpp"
#include "mission/Explorer.hpp"
#include "mission/MissionConfig.hpp"
#include "planning/BoxesJson.hpp"
#include "planning/NextBestView.hpp"
#include "planning/PlanImage.hpp"
#include "planning/PlanJson.hpp"

namespace ariadne::cli {
namespace {

struct PlanOptions {
    std::string map_file;
    std::string pose;
    std::string boxes_file;
    std::size_t candidates = planning::PlanningConfig{}.num_candidates;
    std::uint64_t seed = planning::PlanningConfig{}.seed;
    bool no_check = false;
    bool brief = false;
    std::string picture;
    std::string out;
};

/// Exit status when the planner refused its input (invalid input or configuration).
constexpr int kExitPlanRefused = 1;

[[noreturn]] void Fail(const std::string& message, int code = 2) {
    std::fprintf(stderr, "ariadne plan: error: %s\n", message.c_str());
    throw CommandExit{code};
}

planning::PlanningInput ReadInput(const PlanOptions& o) {
    const mapping::GeoJsonReadResult map = mapping::ReadGeoJsonFile(o.map_file);
    if (!map.ok) Fail(map.error);
    planning::PlanningInput input;
    for (const mapping::SliceMap& slice : map.map.slices) {
        input.slices.push_back({slice.spec.height_m, slice.polygons});
    }
    if (!o.boxes_file.empty()) {
        planning::BoxesReadResult boxes = planning::ReadBoxesJson(o.boxes_file);
        if (!boxes.Ok()) Fail(boxes.errors.front());
        input.boxes = std::move(boxes.boxes);
    }
    const std::optional<geometry::Pose2> pose = components::motor::ParsePose(o.pose);
    if (!pose) Fail("--pose '" + o.pose + "' is not X,Y,YAW_DEG (m, m, deg), e.g. 1.2,1.5,90");
    input.T_map_robot = *pose;
    return input;
}

/// The mission's reachability check (mission::MakeRolloutCheck with the mission's defaults).
planning::ReachabilityCheck MakeCheck(const planning::PlanningInput& input) {
    mapping::SliceMap first;
    if (!input.slices.empty()) first.polygons = input.slices.front().polygons;
    const mission::MissionConfig mission;
    return mission::MakeRolloutCheck(input.slices.empty() ? nullptr : &first, input.boxes,
                                     input.T_map_robot, mission.rollout, mission.scene);
}

void WritePicture(const PlanOptions& o, const planning::PlanningInput& input,
                  const planning::NextBestViewPlan& plan) {
    const std::size_t slice = plan.chosen_slice.value_or(0);
    const std::string error = planning::WritePng(o.picture, planning::RenderPlan(input, plan, slice));
    if (!error.empty()) Fail(error);
}

void Run(const PlanOptions& o) {
    const planning::PlanningInput input = ReadInput(o);
    planning::PlanningConfig config;
    config.num_candidates = o.candidates;
    config.seed = o.seed;
    const planning::ReachabilityCheck check =
        o.no_check ? planning::ReachabilityCheck{} : MakeCheck(input);
    const planning::NextBestViewPlan plan = planning::PlanNextBestView(input, config, check);
    if (!o.out.empty()) {
        const std::string error = planning::WritePlanJson(o.out, plan);
        if (!error.empty()) Fail(error);
    }
    if (!o.picture.empty()) WritePicture(o, input, plan);
    std::cout << planning::PlanToJson(plan, !o.brief).dump(1) << "\n";
    if (plan.status == planning::PlanStatus::kInvalidInput ||
        plan.status == planning::PlanStatus::kInvalidConfig) {
        std::fprintf(stderr, "ariadne plan: the planner refused the input: %s\n",
                     plan.reason.c_str());
        throw CommandExit{kExitPlanRefused};
    }
}

}  // namespace

void RegisterPlan(CLI::App& app, CliContext& /*context*/) {
    auto options = std::make_shared<PlanOptions>();
    CLI::App* plan = app.add_subcommand(
        "plan", "plan the next best view on a map file and print the plan as JSON (no DDS)");
    plan->add_option("--map", options->map_file, "map GeoJSON (as written by explore: map.geojson)")
        ->required();
    plan->add_option("--pose", options->pose, "X,Y,YAW_DEG of the robot in the map frame (m, m, deg)")
        ->required();
    plan->add_option("--boxes", options->boxes_file,
                     "object boxes JSON (ariadne-boxes/1); those overlapping the robot's height "
                     "are obstacles");
    plan->add_option("--candidates", options->candidates, "candidate positions per slice (nc)")
        ->capture_default_str()
        ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
    plan->add_option("--seed", options->seed, "seed of the candidate draw")->capture_default_str();
    plan->add_flag("--no-check", options->no_check,
                   "do not roll out trajectories (every view counts as reachable)");
    plan->add_flag("--brief", options->brief, "leave the candidates out of the printed JSON");
    plan->add_option("--picture", options->picture, "PNG picture of the plan (paper, figure 4)");
    plan->add_option("--out", options->out, "also write the full plan JSON to this file");
    plan->callback([options] { Run(*options); });
}

}  // namespace ariadne::cli
