#include "robot_parallel.hpp"

#include "thread_crew.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>

namespace formsim::engine {

// An arena of its own per simulation, so that its thread count is its own setting; oneTBB
// shares one pool of workers among arenas, so parallel runs do not multiply threads.
struct RobotParallel::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

RobotParallel::RobotParallel(int threads) : threads_(threads) {
  // More threads than the machine has would only wait for a core (and oneTBB warns on
  // stderr that it cannot start them); the results are the same either way.
  const int usable = std::min(threads_, tbb::info::default_concurrency());
  if (usable > 1) {
    arena_ = std::make_unique<Arena>(usable);
    crew_ = std::make_unique<ThreadCrew>();
  }
}

RobotParallel::~RobotParallel() = default;

void RobotParallel::alongside(const std::function<void()>& background, const std::function<void()>& foreground) {
  if (!arena_) {
    background();
    foreground();
    return;
  }
  // Both in one visit to the arena: the background task waits in this thread's queue,
  // where another thread takes it (the oldest task is what another thread steals), and
  // then helps with the foreground's loops, as the other threads do from the start,
  // while this one goes straight on to the foreground.
  arena_->arena.execute([&] {
    ThreadCrew& crew = *crew_;
    tbb::task_group group;
    {
      const ThreadCrew::Shift shift(crew);  // before the members start, and also if the foreground throws
      group.run([&] {
        background();
        crew.help();
      });
      for (int t = 2; t < arena_->arena.max_concurrency(); ++t) group.run([&] { crew.help(); });
      foreground();
    }
    group.wait();
  });
}

void RobotParallel::runRanges(std::size_t count, RangeFunction run, const void* context) {
  if (crew_->onShift()) {  // alongside()'s foreground
    crew_->runLoop(count, kMinRobotsPerTask, run, context);
    return;
  }
  // Small tasks, taken by work stealing, not a fixed split: on a machine shared with other
  // work, a thread that loses its core holds up at most one task while the others take the
  // rest. Which thread runs a robot changes nothing.
  arena_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count, kMinRobotsPerTask),
        [&](const tbb::blocked_range<std::size_t>& range) { run(context, range.begin(), range.end()); },
        tbb::simple_partitioner());
  });
}

}  // namespace formsim::engine
