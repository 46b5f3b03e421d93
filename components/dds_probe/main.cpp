// ariadne-dds-probe: publishes, receives and echoes deterministic Ariadne samples over the real
// topics and QoS profiles, checking every value. Drives the loopback tests and the DDS benchmark.
//   ariadne-dds-probe pub  --topic scan --points 721 --slices 256 --count 10 [--go-signal]
//   ariadne-dds-probe sub  --topic scan --points 721 --slices 256 --expect 10
//   ariadne-dds-probe echo --topic scan
// Exit status: 0 on success, 1 when samples were lost/mismatched, 2 on bad usage or DDS setup.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "ProbeRoles.hpp"
#include "dds/DdsOptions.hpp"

int main(int argc, char** argv) {
    // Not `using namespace ariadne`: Fast DDS declares a global ::dds that would be ambiguous.
    namespace dds = ariadne::dds;
    namespace probe = ariadne::probe;
    // stdout carries the probe's protocol lines (READY, MATCHED, RESULT...): logs go to stderr.
    spdlog::set_default_logger(spdlog::stderr_color_mt("ariadne-dds-probe"));
    CLI::App app{"Ariadne DDS probe: sends, receives and echoes checked samples",
                 "ariadne-dds-probe"};
    app.require_subcommand(1);
    app.fallthrough();  // --domain etc. may follow the subcommand
    dds::ParticipantConfig dds_config;
    dds_config.name = "ariadne-dds-probe";
    dds::AddDdsOptions(app, dds_config);
    bool untuned = false;
    app.add_flag("--untuned-allocator", untuned,
                 "keep glibc's malloc thresholds (to measure what the tuning buys)");
    probe::ProbeOptions options;
    probe::AddProbeOptions(app, options);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    dds_config.tune_allocator = !untuned;
    try {
        return probe::Run(options, dds_config);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ariadne-dds-probe: error: %s\n", e.what());
        return 2;
    }
}
