#include "BackendOptions.hpp"

#include <charconv>

#include "ReplayBackend.hpp"
#include "SimBackend.hpp"
#include "laser_sim/LaserSimConfigLoader.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::components::sensor {
namespace {

std::string Join(const std::vector<std::string>& errors, const std::string& prefix) {
    std::string out;
    for (const auto& e : errors) out += (out.empty() ? "" : "\n") + prefix + e;
    return out;
}

// The scanner config of --config (or the defaults, which deploy/config/scanner.yaml repeats).
std::optional<laser_sim::LaserSimConfig> LoadScanner(const BackendOptions& o, std::string& error) {
    laser_sim::LaserSimConfig config;
    if (!o.config_file.empty()) {
        const auto loaded = laser_sim::LoadLaserSimConfigFile(o.config_file);
        if (!loaded.ok()) {
            error = "--config: " + loaded.ErrorText();
            return std::nullopt;
        }
        config = loaded.config;
    }
    if (o.seed) config.seed = *o.seed;
    return config;
}

// Flags that belong to the other backend, e.g. "--dir" for --backend sim.
std::string ForeignFlags(const BackendOptions& o) {
    std::vector<std::string> flags;
    if (o.backend == "sim") {
        if (o.dir) flags.push_back("--dir");
        if (o.grid) flags.push_back("--grid");
        if (o.origin_height_m) flags.push_back("--origin-height-m");
        if (o.drop_tilt) flags.push_back("--drop-tilt");
        if (o.min_range_m) flags.push_back("--min-range-m");
        if (o.max_range_m) flags.push_back("--max-range-m");
    } else {
        if (o.world) flags.push_back("--world");
        if (o.seed) flags.push_back("--seed");
    }
    std::string out;
    for (const auto& f : flags) out += (out.empty() ? "" : ", ") + f;
    return out;
}

BackendResult MakeSim(const BackendOptions& o) {
    if (!o.world) return {nullptr, "--backend sim needs --world NAME|FILE (the world to scan)"};
    const world::WorldLocation location = world::FindWorld(*o.world);
    if (!location.ok()) return {nullptr, "--world: " + location.error};
    const world::WorldLoadResult loaded = world::LoadWorldFile(location.file);
    if (!loaded.ok()) return {nullptr, "--world: " + loaded.ErrorText()};
    std::string error;
    const auto scanner = LoadScanner(o, error);
    if (!scanner) return {nullptr, error};
    auto created = SimBackend::Create(*loaded.world, *scanner);
    if (!created.backend) return {nullptr, Join(created.errors, "sim backend: ")};
    return {std::move(created.backend), {}};
}

BackendResult MakeReplay(const BackendOptions& o) {
    if (!o.dir)
        return {nullptr, "--backend replay needs --dir DIR (a folder of scanNNN.3d + .pose)"};
    ReplayBackendConfig config;
    config.dir = *o.dir;
    if (o.grid) {
        const auto grid = ParseGrid(*o.grid);
        if (!grid) return {nullptr, "--grid: '" + *o.grid + "' is not WxH (e.g. 360x226)"};
        config.recording.points_per_slice = grid->first;
        config.recording.slices = grid->second;
    }
    if (o.origin_height_m) config.recording.origin_height_m = *o.origin_height_m;
    if (o.min_range_m) config.recording.min_range_m = *o.min_range_m;
    if (o.max_range_m) config.recording.max_range_m = *o.max_range_m;
    config.recording.absorb_tilt = !o.drop_tilt;
    std::string error;
    const auto scanner = LoadScanner(o, error);
    if (!scanner) return {nullptr, error};
    config.timing = *scanner;
    auto created = ReplayBackend::Create(config);
    if (!created.backend) return {nullptr, Join(created.errors, "--dir: ")};
    return {std::move(created.backend), {}};
}

}  // namespace

void AddBackendOptions(CLI::App& app, BackendOptions& o) {
    app.add_option("--backend", o.backend,
                   "scanner backend: sim (laser simulation in a world) or "
                   "replay (recorded 3DTK uos scans)")
        ->check(CLI::IsMember({"sim", "replay"}))
        ->capture_default_str();
    app.add_option("--config", o.config_file,
                   "scanner YAML (deploy/config/scanner.yaml; default: its built-in values); "
                   "replay uses only its timing keys");
    app.add_option("--world", o.world, "sim: world name (deploy/worlds) or YAML file");
    app.add_option("--seed", o.seed, "sim: noise seed (overrides the config's)");
    app.add_option("--dir", o.dir, "replay: folder of scanNNN.3d + scanNNN.pose, served in order");
    app.add_option("--grid", o.grid,
                   "replay: grid WxH of the .3d files (default: their \"W x H\" "
                   "header, else inferred from the azimuths)");
    app.add_option("--origin-height-m", o.origin_height_m,
                   "replay: height of the recording frame's origin above the floor, m (default 0; "
                   "3DTK's dat scans: 0.39)");
    app.add_flag(
        "--drop-tilt", o.drop_tilt,
        "replay: drop the recorded z/roll/pitch instead of folding them into the cell points");
    app.add_option("--min-range-m", o.min_range_m,
                   "replay: closer returns are invalid, m (default 0.48, 3DTK's dat)");
    app.add_option("--max-range-m", o.max_range_m,
                   "replay: returns at least this far are invalid, m (default 32.70)");
}

BackendResult MakeBackend(const BackendOptions& o) {
    if (const std::string foreign = ForeignFlags(o); !foreign.empty()) {
        return {nullptr, foreign + ": not an option of --backend " + o.backend};
    }
    if (o.backend == "sim") return MakeSim(o);
    if (o.backend == "replay") return MakeReplay(o);
    return {nullptr, "--backend: unknown backend '" + o.backend + "' (available: sim, replay)"};
}

std::optional<std::pair<int, int>> ParseGrid(const std::string& text) {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string::npos) return std::nullopt;
    int w = 0, h = 0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    const auto a = std::from_chars(begin, begin + x, w);
    const auto b = std::from_chars(begin + x + 1, end, h);
    if (a.ec != std::errc() || a.ptr != begin + x || b.ec != std::errc() || b.ptr != end) {
        return std::nullopt;
    }
    if (w < 2 || h < 2) return std::nullopt;
    return std::make_pair(w, h);
}

}  // namespace ariadne::components::sensor
