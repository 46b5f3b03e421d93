#pragma once

#include <chrono>

namespace ariadne::dds {

/// Makes SIGINT and SIGTERM request a shutdown (an atomic flag; the handler does nothing else).
void InstallShutdownHandlers();

/// True once a shutdown was requested (by a signal or RequestShutdown()).
bool ShutdownRequested();

/// Requests a shutdown from code.
void RequestShutdown();

/// Sleeps up to `duration`, returning early (false) when a shutdown is requested.
bool SleepUnlessShutdown(std::chrono::milliseconds duration);

}  // namespace ariadne::dds
