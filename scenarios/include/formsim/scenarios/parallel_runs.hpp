#pragma once
// Independent runs on worker threads: `formsim check` and `formsim sweep` run one
// simulation per worker. Simulations share nothing mutable: the engine's only global is
// the Box2D timer switch, an atomic; Box2D's own globals are its contact-function table,
// filled once (prepareBox2DForThreads, before any thread starts), and statistics counters
// (b2_gjkCalls, b2_toiCalls, ...) that it writes and never reads back into a result.

#include <atomic>
#include <cstddef>
#include <functional>

namespace formsim::scenarios {

/// Fills Box2D's lazily initialised contact-function table from this thread, once per
/// process, so that worker threads only read it.
void prepareBox2DForThreads();

/// Calls `work(i)` once for every i in [0, count), on `jobs` threads (the calling thread
/// alone when jobs <= 1), each taking the next index as it becomes free. Indices not yet
/// started are skipped once `stop` is set. An exception thrown by `work` is rethrown here
/// after every thread has finished.
void forEachInParallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                       const std::atomic<bool>* stop = nullptr);

/// The number of hardware threads, at least 1.
int hardwareJobs();

}  // namespace formsim::scenarios
