#include "robot_parallel.hpp"

#include <gtest/gtest.h>
#include <tbb/info.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace formsim::engine {
namespace {

// Every robot's body runs exactly once, whatever the count and the thread count, small
// teams (run inline) and large ones (split into tasks) alike.
TEST(RobotParallel, RunsEveryRobotExactlyOnce) {
  for (int threads : {1, 2, 3, 7}) {
    RobotParallel parallel(threads);
    EXPECT_EQ(parallel.threads(), threads);
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{127}, std::size_t{128}, std::size_t{5000}}) {
      SCOPED_TRACE(std::to_string(threads) + " threads, " + std::to_string(count) + " robots");
      std::vector<int> runs(count, 0);
      parallel.forEach(count, [&runs](std::size_t i) { ++runs[i]; });
      EXPECT_EQ(std::vector<int>(count, 1), runs);
    }
  }
}

// alongside() runs both parts, each once, and returns only when both are done; the
// background's own loops over robots run too. With more than one thread the two parts
// overlap: the background waits for the foreground to start, which it could not if it
// ran first on this thread (one thread, or a one-core machine: the background first).
TEST(RobotParallel, RunsBackgroundAlongsideForeground) {
  for (int threads : {1, 2}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    RobotParallel parallel(threads);
    const bool overlaps = threads > 1 && tbb::info::default_concurrency() > 1;
    std::atomic<bool> foregroundStarted{false};
    std::atomic<int> background{0}, foreground{0};
    std::vector<int> runs(5000, 0);
    bool sawForeground = false;
    parallel.alongside(
        [&] {
          if (overlaps) {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
            while (!foregroundStarted && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
            sawForeground = foregroundStarted;
          }
          parallel.forEach(runs.size(), [&runs](std::size_t i) { ++runs[i]; });
          ++background;
        },
        [&] {
          foregroundStarted = true;
          ++foreground;
        });
    EXPECT_EQ(background, 1);
    EXPECT_EQ(foreground, 1);
    EXPECT_EQ(std::vector<int>(runs.size(), 1), runs);
    if (overlaps) {
      EXPECT_TRUE(sawForeground) << "the background did not run alongside the foreground";
    }
  }
}

}  // namespace
}  // namespace formsim::engine
