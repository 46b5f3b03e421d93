// ariadne-sensor: serves 3D scan requests over DDS and publishes the scans. The scanner is a
// backend chosen by flag (components/sensor/README.md):
//   ariadne-sensor --backend sim --world small_room [--config deploy/config/scanner.yaml]
//   ariadne-sensor --backend replay --dir ../shared/data/real-scans/3dtk-dat --origin-height-m 0.39
// Exit status: 0 after SIGINT/SIGTERM, 2 on bad options (a message says which), 1 on DDS errors.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "BackendOptions.hpp"
#include "SensorNode.hpp"
#include "dds/DdsOptions.hpp"
#include "dds/Shutdown.hpp"

int main(int argc, char** argv) {
    // Not `using namespace ariadne`: Fast DDS declares a global ::dds that would be ambiguous.
    namespace dds = ariadne::dds;
    namespace sensor = ariadne::components::sensor;
    // The log is the component's protocol for tests and supervisors (READY, SCAN, ...): line
    // buffered and flushed at once even when stdout is a file.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    spdlog::flush_on(spdlog::level::info);
    CLI::App app{"ariadne-sensor: serves 3D scan requests over DDS (backends: sim, replay)",
                 "ariadne-sensor"};
    sensor::BackendOptions backend_options;
    sensor::AddBackendOptions(app, backend_options);
    sensor::SensorNodeConfig node_config;
    app.add_option("--time-scale", node_config.time_scale,
                   "sim seconds per wall second for the acquisition (3.4 s per 181x256 scan); "
                   "0 = as fast as possible")
        ->capture_default_str();
    app.add_option("--sensor-id", node_config.sensor_id, "Scan3D.sensor_id")->capture_default_str();
    app.add_option("--input-timeout-s", node_config.input_timeout_s,
                   "wall seconds to wait for a true pose / odometry before rejecting a request")
        ->capture_default_str();
    dds::ParticipantConfig dds_config;
    dds_config.name = "ariadne-sensor";
    dds::AddDdsOptions(app, dds_config);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (const auto errors = sensor::Validate(node_config); !errors.empty()) {
        std::fprintf(stderr, "ariadne-sensor: error: %s\n", errors.front().c_str());
        return 2;
    }
    sensor::BackendResult made = sensor::MakeBackend(backend_options);
    if (!made.backend) {
        std::fprintf(stderr, "ariadne-sensor: error: %s\n", made.error.c_str());
        return 2;
    }
    try {
        dds::InstallShutdownHandlers();
        dds::Participant participant(dds_config);
        const std::string description = made.backend->Describe();
        sensor::SensorNode node(participant, std::move(made.backend), node_config);
        spdlog::info("READY backend={} domain={} time_scale={} | {}", backend_options.backend,
                     dds_config.domain_id, node_config.time_scale, description);
        node.Run();
    } catch (const std::exception& e) {
        spdlog::error("ariadne-sensor: {}", e.what());
        return 1;
    }
    return 0;
}
