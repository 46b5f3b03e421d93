#include "cli/SegmentCommand.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "io/ScanFile.hpp"  // common/io (in progress): reads PLY and uos scans
#include "scan_processing/Export.hpp"

namespace ariadne::components::cli {
namespace {

struct SegmentOptions {
    std::string scan_file;
    std::string out_dir = "ariadne-out/segment";
};

// All logic lives in scan_processing::RunSegment; this only reads the file and reports.
// Wiring note for the lead: adapt the two io calls below to common/io's reader API. Organised
// scans (our scanner's format, uos) go in as Scan3D; unorganised PLY clouds go in with the
// scanner geometry they were taken with (the paper's defaults unless the file says otherwise).
int Run(const SegmentOptions& options) {
    const io::ScanFile file = io::ReadScanFile(options.scan_file);
    if (!file.ok) {
        std::cerr << "ariadne segment: " << file.error << '\n';
        return 2;
    }
    const scan_processing::SegmentReport report =
        file.scan ? scan_processing::RunSegment(*file.scan, options.out_dir)
                  : scan_processing::RunSegment(file.cloud, file.geometry, options.out_dir);
    for (const std::string& line : report.summary) std::cout << line << '\n';
    return report.ok ? 0 : 1;
}

}  // namespace

void RegisterSegment(CLI::App& app) {
    auto options = std::make_shared<SegmentOptions>();
    CLI::App* command = app.add_subcommand(
        "segment", "Lines, surfaces and object boxes of one scan, as JSON and PNG");
    command->add_option("SCAN_FILE", options->scan_file, "scan file: PLY or 3DTK uos (.3d)")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("--out", options->out_dir, "output folder (created)")
        ->capture_default_str();
    command->callback([options] {
        if (const int code = Run(*options); code != 0) throw CLI::RuntimeError(code);
    });
}

}  // namespace ariadne::components::cli
