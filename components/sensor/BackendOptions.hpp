#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "ScannerBackend.hpp"

namespace ariadne::components::sensor {

/// The command-line choice of a backend and its settings (components/sensor/README.md).
struct BackendOptions {
    std::string backend = "sim";            ///< --backend sim|replay
    std::string config_file;                ///< --config: scanner YAML (empty = built-in defaults)
    std::optional<std::string> world;       ///< --world NAME|FILE (sim)
    std::optional<std::uint64_t> seed;      ///< --seed (sim): overrides the config's
    std::optional<std::string> dir;         ///< --dir (replay)
    std::optional<std::string> grid;        ///< --grid WxH (replay): overrides header/inference
    std::optional<double> origin_height_m;  ///< --origin-height-m (replay)
    bool drop_tilt = false;                 ///< --drop-tilt (replay)
    std::optional<double> min_range_m;      ///< --min-range-m (replay)
    std::optional<double> max_range_m;      ///< --max-range-m (replay)
};

/// Adds --backend, --config, --world, --seed, --dir, --grid, --origin-height-m, --drop-tilt,
/// --min-range-m, --max-range-m to `app`.
void AddBackendOptions(CLI::App& app, BackendOptions& options);

/// A backend, or a message saying what is wrong with the options (which flag, which file).
struct BackendResult {
    std::unique_ptr<ScannerBackend> backend;
    std::string error;
};

/// Builds the backend the options name: loads the world and the scanner config, or lists the
/// recording. Options of the other backend are an error (they would be silently ignored).
BackendResult MakeBackend(const BackendOptions& options);

/// Parses "WxH" (e.g. "360x226") into {W, H}; nullopt unless both are integers >= 2.
std::optional<std::pair<int, int>> ParseGrid(const std::string& text);

}  // namespace ariadne::components::sensor
