#pragma once
// The robot stack's loops over robots, run on up to `threads` threads (oneTBB) while
// everything else, Box2D's step included, stays on the calling thread. A loop body may
// only touch robot i's own state and read what no robot writes in that phase, so the
// results do not depend on the thread count, nor on which thread ran which robot.

#include <cstddef>
#include <functional>
#include <memory>

namespace formsim::engine {

class ThreadCrew;

class RobotParallel {
 public:
  /// threads = 1 runs every loop inline, as a plain loop in robot order.
  explicit RobotParallel(int threads);
  ~RobotParallel();
  RobotParallel(const RobotParallel&) = delete;
  RobotParallel& operator=(const RobotParallel&) = delete;

  int threads() const { return threads_; }
  /// Whether the loops really run on more than one thread (not on a one-core machine).
  bool concurrent() const { return arena_ != nullptr; }

  /// Calls body(i) once for every i in [0, count), returns when all have run.
  template <typename Body>
  void forEach(std::size_t count, const Body& body) {
    if (!arena_ || count < kMinRobotsPerTask * 2) {
      for (std::size_t i = 0; i < count; ++i) body(i);
      return;
    }
    auto run = [](const void* context, std::size_t begin, std::size_t end) {
      const Body& b = *static_cast<const Body*>(context);
      for (std::size_t i = begin; i < end; ++i) b(i);
    };
    runRanges(count, run, &body);
  }

  /// Runs background() on another thread while foreground() runs on this one, and
  /// returns when both have; with one thread, background() first. Either may call
  /// forEach; neither may touch what the other writes. The other threads (the one that
  /// runs background() once it has) stay at hand, spinning, until foreground() returns,
  /// so that its loops, one per physics step between steps of Box2D, start on them at
  /// once, not when a sleeping thread has woken (tens of microseconds each).
  void alongside(const std::function<void()>& background, const std::function<void()>& foreground);

  /// Below this many robots a task costs more to hand over than its robots take.
  static constexpr std::size_t kMinRobotsPerTask = 64;

 private:
  using RangeFunction = void (*)(const void* context, std::size_t begin, std::size_t end);
  void runRanges(std::size_t count, RangeFunction run, const void* context);

  struct Arena;
  int threads_ = 1;
  std::unique_ptr<Arena> arena_;     // only when more than one thread can run
  std::unique_ptr<ThreadCrew> crew_;  // the threads at hand during alongside(), with arena_
};

}  // namespace formsim::engine
