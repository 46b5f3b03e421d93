#include "Explore.hpp"

#include <cstdio>

namespace ariadne::cli {

void RegisterExplore(CLI::App& app, CliContext& /*context*/) {
    CLI::App* explore = app.add_subcommand(
        "explore", "explore and digitalise an environment by itself (stop, scan, plan, go)");
    // Accept any arguments (deploy/explore.sh passes its own through) so that the user gets
    // the message below, not a parse error about options that do not exist yet.
    explore->allow_extras();
    explore->fallthrough(false);
    explore->callback([] {
        std::fprintf(stderr,
                     "ariadne explore: not yet available: the exploration mission (issue 9) has "
                     "not landed; see README.md for what works today.\n");
        throw CommandExit{kExitUnavailable};
    });
}

}  // namespace ariadne::cli
