// ariadne: the user's command line. Each subcommand lives in its own file and registers itself
// with one line below (RegisterXxx(app, context)), so subcommands are added without conflicts.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "CliContext.hpp"
#include "DriveCommand.hpp"
#include "EvaluateCommand.hpp"
#include "ExploreCommand.hpp"
#include "PlanCommand.hpp"
#include "RegisterCommand.hpp"
#include "ScanCommand.hpp"
#include "SegmentCommand.hpp"
#include "dds/DdsOptions.hpp"

int main(int argc, char** argv) {
    namespace cli = ariadne::cli;
    CLI::App app{"Ariadne: autonomous 3D digitalization of indoor environments", "ariadne"};
    app.set_version_flag("--version", "ariadne " ARIADNE_VERSION);
    app.require_subcommand(1);
    app.fallthrough();  // the main app's options may follow the subcommand
    cli::CliContext context;
    context.dds.name = "ariadne";
    ariadne::dds::AddDdsOptions(app, context.dds);

    // One line per subcommand.
    cli::RegisterExplore(app, context);
    cli::RegisterEvaluate(app, context);
    ariadne::components::cli::RegisterRegister(app);
    cli::RegisterScan(app, context);
    cli::RegisterPlan(app, context);
    cli::RegisterDrive(app, context);
    ariadne::components::cli::RegisterSegment(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // "ariadne fly": CLI11 would only say that a subcommand is required.
        const auto extra = app.remaining();
        if (app.get_subcommands().empty() && !extra.empty() && extra.front().rfind('-', 0) != 0) {
            std::string known;
            for (const CLI::App* sub : app.get_subcommands({})) {
                known += (known.empty() ? "" : ", ") + sub->get_name();
            }
            std::fprintf(stderr,
                         "ariadne: unknown subcommand '%s' (available: %s); see ariadne --help\n",
                         extra.front().c_str(), known.c_str());
            return 2;
        }
        // --help/--version: 0. Every usage error (unknown flag, bad value, missing option) prints
        // CLI11's message and exits 2, like the subcommands' own usage errors.
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const cli::CommandExit& e) {
        return e.code;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ariadne: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
