#pragma once

#include <functional>

namespace ariadne::laser_sim {

/// The number of threads `threads` stands for: itself when positive, else all hardware threads.
int ResolveThreads(int threads);

/// Runs task(i) for every i in [0, count) on up to ResolveThreads(threads) threads (the caller's
/// included; 1 runs inline). Tasks are handed out one at a time, so a task's result must not
/// depend on which thread runs it. Returns when all tasks are done.
void ParallelFor(int count, int threads, const std::function<void(int)>& task);

}  // namespace ariadne::laser_sim
