#include "thread_crew.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace formsim::engine {
namespace {

using Body = std::function<void(std::size_t)>;

// The owner's loop as RobotParallel hands it over: a body called for each index.
void runLoop(ThreadCrew& crew, std::size_t count, std::size_t chunk, const Body& body) {
  crew.runLoop(
      count, chunk,
      [](const void* context, std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) (*static_cast<const Body*>(context))(i);
      },
      &body);
}

// A shift with `members` threads helping, each calling help() until the shift ends.
template <typename OwnerWork>
void onShift(ThreadCrew& crew, int members, const OwnerWork& work) {
  std::vector<std::thread> helpers;
  {
    const ThreadCrew::Shift shift(crew);
    EXPECT_TRUE(crew.onShift());
    for (int m = 0; m < members; ++m) helpers.emplace_back([&crew] { crew.help(); });
    work();
  }
  EXPECT_FALSE(crew.onShift());
  for (std::thread& t : helpers) t.join();  // help() returns once the shift has ended
}

// Every index of every loop runs exactly once, with no member, one or several, for counts
// around a chunk and beyond the 65,535 chunks one loop can count (the chunks then grow).
TEST(ThreadCrew, RunsEveryIndexOfEveryLoopOnce) {
  for (int members : {0, 1, 3}) {
    ThreadCrew crew;
    onShift(crew, members, [&] {
      for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{63}, std::size_t{64}, std::size_t{65},
                                std::size_t{5000}, std::size_t{70000}}) {
        for (int repeat = 0; repeat < 20; ++repeat) {
          SCOPED_TRACE(std::to_string(members) + " members, " + std::to_string(count) + " indices");
          std::vector<std::atomic<int>> runs(count);
          runLoop(crew, count, count == 70000 ? 1 : 4, [&runs](std::size_t i) { ++runs[i]; });
          std::size_t once = 0;
          for (const auto& r : runs) once += r.load() == 1;
          ASSERT_EQ(once, count);
        }
      }
    });
  }
}

// A member takes chunks of the owner's loops: the owner's first chunk waits until some
// other chunk of the same loop has run on the member's thread, which it could not if the
// owner ran every chunk itself.
TEST(ThreadCrew, MembersTakeChunksOfTheOwnersLoops) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core: a member may never run alongside";
  ThreadCrew crew;
  onShift(crew, 1, [&] {
    for (int loop = 0; loop < 5; ++loop) {
      const std::thread::id owner = std::this_thread::get_id();
      std::atomic<bool> memberRan{false};
      bool sawMember = false;
      runLoop(crew, 64, 1, [&](std::size_t i) {
        if (std::this_thread::get_id() != owner) memberRan = true;
        if (i != 0) return;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (!memberRan && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
        sawMember = memberRan;
      });
      EXPECT_TRUE(sawMember) << "loop " << loop << ": no chunk ran on the member's thread";
    }
  });
}

// An exception in the owner's chunk closes the loop: when it reaches the owner, no chunk
// of the loop is running any more and none starts afterwards (their body is gone), and
// the next loop runs whole.
TEST(ThreadCrew, OwnersExceptionClosesTheLoop) {
  ThreadCrew crew;
  onShift(crew, 1, [&] {
    const std::thread::id owner = std::this_thread::get_id();
    std::atomic<int> running{0}, started{0};
    const auto chunk = [&](std::size_t) {
      ++running;
      ++started;
      std::this_thread::yield();
      --running;
      if (std::this_thread::get_id() == owner && started > 100) throw std::runtime_error("chunk failed");
    };
    EXPECT_THROW(runLoop(crew, 100000, 1, chunk), std::runtime_error);
    EXPECT_EQ(running.load(), 0);
    const int startedWhenCaught = started;
    EXPECT_LT(startedWhenCaught, 100000);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(started.load(), startedWhenCaught);
    std::vector<int> runs(1000, 0);
    runLoop(crew, runs.size(), 8, [&runs](std::size_t i) { ++runs[i]; });
    EXPECT_EQ(std::vector<int>(runs.size(), 1), runs);
  });
}

// Outside a shift no thread is on shift, and a member that comes after the shift has
// ended returns at once.
TEST(ThreadCrew, HelpReturnsWhenNoShiftIsOn) {
  ThreadCrew crew;
  EXPECT_FALSE(crew.onShift());
  std::thread late([&crew] { crew.help(); });
  late.join();
  SUCCEED();
}

}  // namespace
}  // namespace formsim::engine
