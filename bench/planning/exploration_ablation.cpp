// Ablation of the score weights c1 (per metre) and c2 (per radian) on simulated explorations
// (ExplorationSim.hpp) of two floor plans, five seeds each.
//   bench_planning_exploration_ablation [quick | trace [C1 C2 SEED]]
// Prints markdown tables for docs/algorithms.md. Mission time model (printed with the tables):
// T = scans * 3.4 s (181 x 256 scan) + path / 0.4 m/s + rotation / 0.5 rad/s.

#include <cstdio>
#include <string>
#include <vector>

#include "BenchMaps.hpp"
#include "ExplorationSim.hpp"

namespace ariadne::planning::bench {
namespace {

constexpr double kScanS = 3.4, kSpeedMps = 0.4, kTurnRadps = 0.5;

World CastleTruth() {
    World w;
    w.name = "hall 20x30 m, 8 pillars";
    geometry::LabeledPolygon hall;
    hall.outer = test::Rectangle(0, 0, 20, 30);
    for (const double x : {6.5, 13.5}) {
        for (const double y : {6.0, 12.0, 18.0, 24.0})
            hall.holes.push_back(Pillar({x, y}, 0.43, false, {0, 0}));
    }
    w.polygons = {hall};
    w.boxes = CastleHallLike().boxes;
    w.start = {3.0, 3.0, std::numbers::pi / 2};
    return w;
}

World Office() {
    World w;
    w.name = "office: corridor, 3 rooms, 1 m doors";
    geometry::LabeledPolygon office;
    office.outer = test::MakeRing(
        {{0, 0},      {24, 0},     {24, 2},     {20.5, 2},   {20.5, 2.2}, {24, 2.2},   {24, 8.2},
         {16.1, 8.2}, {16.1, 2.2}, {19.5, 2.2}, {19.5, 2},   {12.5, 2},   {12.5, 2.2}, {15.9, 2.2},
         {15.9, 8.2}, {8.1, 8.2},  {8.1, 2.2},  {11.5, 2.2}, {11.5, 2},   {4.5, 2},    {4.5, 2.2},
         {7.9, 2.2},  {7.9, 8.2},  {0, 8.2},    {0, 2.2},    {3.5, 2.2},  {3.5, 2},    {0, 2}});
    w.polygons = {office};
    for (const double x : {2.0, 10.0, 18.0}) {
        w.boxes.push_back(MakeBox(x, 7.2, 1.6, 0.8, 0, 0, 0.75));
        w.boxes.push_back(MakeBox(x + 4.0, 5.0, 0.8, 1.6, 0, 0, 0.75));
    }
    w.start = {2.0, 1.0, 0.0};
    return w;
}

// The planner's defaults, but 1000 candidates: the sim's map is the whole floor plan while the
// real map covers only what was seen, so about as many candidates as the real planner's 200
// fall in the explored part early on; the rest fail the check (hence the larger budget).
PlanningConfig SimConfig() {
    PlanningConfig config;
    config.num_candidates = 1000;
    config.max_reachability_checks = 2000;
    return config;
}

struct Summary {
    std::string stops;  // the runs that ended before the map was complete, and why
    int runs = 0, reached95 = 0;
    double scans95 = 0, path95 = 0, rot95 = 0, time95 = 0, coverage = 0, scans = 0;
};

void Add(Summary& s, const ExplorationResult& r) {
    ++s.runs;
    if (r.stop != "no_unseen_edges") s.stops += (s.stops.empty() ? "" : ", ") + r.stop;
    s.coverage += r.coverage;
    s.scans += r.scans;
    if (r.scans_to[1] < 0) return;
    ++s.reached95;
    s.scans95 += r.scans_to[1];
    s.path95 += r.path_to95_m;
    s.rot95 += r.rotation_to95_rad;
    s.time95 +=
        r.scans_to[1] * kScanS + r.path_to95_m / kSpeedMps + r.rotation_to95_rad / kTurnRadps;
}

void Print(const std::string& label, const Summary& s) {
    const double n = s.reached95 > 0 ? s.reached95 : 1;
    std::printf("| %s | %d/%d | %.1f | %.1f | %.1f | %.0f | %.3f | %.1f | %s |\n", label.c_str(),
                s.reached95, s.runs, s.scans95 / n, s.path95 / n, s.rot95 / n, s.time95 / n,
                s.coverage / s.runs, s.scans / s.runs, s.stops.c_str());
}

void Header(const char* first) {
    std::printf(
        "| %s | reached 95 %% | scans to 95 %% | path to 95 %% m | rotation to 95 %% rad | T95 s |"
        " final coverage | scans | early stops |\n",
        first);
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
}

Summary RunAll(const std::vector<World>& worlds, const PlanningConfig& base, int seeds,
               int max_scans, std::vector<Summary>* per_world = nullptr) {
    Summary all;
    for (std::size_t w = 0; w < worlds.size(); ++w) {
        Summary one;
        for (int seed = 1; seed <= seeds; ++seed) {
            PlanningConfig config = base;
            config.seed = static_cast<std::uint64_t>(seed);
            ExplorationSim sim(worlds[w]);
            const ExplorationResult r = sim.Run(config, max_scans);
            Add(all, r);
            Add(one, r);
        }
        if (per_world) per_world->push_back(one);
    }
    return all;
}

}  // namespace
}  // namespace ariadne::planning::bench

int main(int argc, char** argv) {
    using namespace ariadne::planning;
    using namespace ariadne::planning::bench;
    const bool quick = argc > 1 && std::string(argv[1]) == "quick";
    if (argc > 1 && std::string(argv[1]) == "trace") {  // trace [c1 c2 seed]: one run per world
        PlanningConfig config;
        config = SimConfig();
        if (argc > 4) config.score = {std::stod(argv[2]), std::stod(argv[3])};
        if (argc > 4) config.seed = std::stoull(argv[4]);
        for (const World& world : {CastleTruth(), Office()}) {
            std::printf("%s\n", world.name.c_str());
            ExplorationSim(world).Run(config, 40, stdout);
        }
        return 0;
    }
    const std::vector<World> worlds{CastleTruth(), Office()};
    const int seeds = quick ? 1 : 5, max_scans = 40;
    const PlanningConfig base = SimConfig();
    std::printf(
        "T95 = scans * %.1f s + path / %.1f m/s + rotation / %.1f rad/s; %d seeds x %zu worlds\n\n",
        kScanS, kSpeedMps, kTurnRadps, seeds, worlds.size());

    std::printf("### c1 (1/m), c2 (1/rad), both worlds\n\n");
    Header("c1, c2");
    const std::vector<double> c1s = quick
                                        ? std::vector<double>{0.0, 0.1, 5.0}
                                        : std::vector<double>{0.0, 0.02, 0.05, 0.1, 0.2, 0.5, 5.0};
    const std::vector<double> c2s = quick ? std::vector<double>{0.0, 0.1}
                                          : std::vector<double>{0.0, 0.05, 0.1, 0.2, 0.5, 0.573};
    for (const double c1 : c1s) {
        for (const double c2 : c2s) {
            PlanningConfig config = base;
            config.score = {c1, c2};
            std::vector<Summary> per_world;
            const Summary all = RunAll(worlds, config, seeds, max_scans, &per_world);
            char label[64];
            std::snprintf(label, sizeof label, "%.3g, %.3g", c1, c2);
            Print(label, all);
            std::fflush(stdout);
        }
    }

    std::printf(
        "\n### Defaults (c1 = %.3g, c2 = %.3g) per world, and the overlap and gain thresholds\n\n",
        base.score.c1_per_m, base.score.c2_per_rad);
    Header("setting");
    std::vector<Summary> per_world;
    RunAll(worlds, base, seeds, max_scans, &per_world);
    for (std::size_t w = 0; w < worlds.size(); ++w) Print(worlds[w].name, per_world[w]);
    for (const double overlap : {0.0, 0.1, 0.3}) {
        PlanningConfig config = base;
        config.min_overlap_fraction = overlap;
        Print("min_overlap_fraction " + std::to_string(overlap).substr(0, 4),
              RunAll(worlds, config, seeds, max_scans));
    }
    for (const double gain : {1.0, 5.0, 10.0}) {
        PlanningConfig config = base;
        config.min_gain_deg = gain;
        Print("min_gain_deg " + std::to_string(gain).substr(0, 4),
              RunAll(worlds, config, seeds, max_scans));
    }
    return 0;
}
