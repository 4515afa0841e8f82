#pragma once
// Threads held at hand, spinning, for a run of short loops that one thread (the owner)
// hands out in turn: the physics steps' drive trains, one loop between each two steps of
// Box2D. A pool's sleeping workers take tens of microseconds to wake for each such loop
// while the owner starts on it alone; a crew's threads start on it at once.
//
// The owner splits each loop into chunks and takes them from the front, the crew from
// the back, so each thread keeps about the same robots from one loop to the next (their
// memory stays in its cache), and a member that is late, or never scheduled, only leaves
// more chunks to the others: nothing waits for a member to arrive.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>

namespace formsim::engine {

class ThreadCrew {
 public:
  using RangeFunction = void (*)(const void* context, std::size_t begin, std::size_t end);

  /// The calling thread hands out loops from construction to destruction; the members'
  /// help() returns once it has ended.
  class Shift {
   public:
    explicit Shift(ThreadCrew& crew);
    ~Shift();
    Shift(const Shift&) = delete;
    Shift& operator=(const Shift&) = delete;

   private:
    ThreadCrew& crew_;
  };

  /// Whether the calling thread is on shift, so that its loops go to the crew.
  bool onShift() const { return owner_.load(std::memory_order_relaxed) == std::this_thread::get_id(); }

  /// On the owner: runs run(context, begin, end) over [0, count) in chunks of about
  /// `chunk`, with whichever members are helping, and returns when every chunk has run.
  void runLoop(std::size_t count, std::size_t chunk, RangeFunction run, const void* context);

  /// On a member: takes chunks of each loop the owner hands out until the shift ends.
  void help();

 private:
  // One word for a loop's number and the chunks not yet taken, [front, back), so that a
  // member that saw an earlier loop can never take a chunk of a later one.
  static std::uint64_t pack(std::uint32_t loop, std::uint32_t front, std::uint32_t back);
  /// Takes the next chunk of loop `loop` from the front or the back; false when none is left.
  bool take(std::uint32_t loop, bool fromFront, std::size_t& chunkIndex);
  void runChunk(std::size_t chunkIndex);
  /// Takes every chunk left, so that none starts after the owner has left the loop.
  void closeLoop();
  void awaitChunks(std::uint32_t chunks) const;

  alignas(64) std::atomic<std::uint64_t> claims_{0};
  alignas(64) std::atomic<std::uint32_t> finished_{0};  // chunks of the current loop done
  std::atomic<bool> onShift_{false};
  std::atomic<std::thread::id> owner_{};
  // The current loop, written by the owner before it opens the loop in claims_, and read
  // by a member only once it has taken a chunk of that loop.
  RangeFunction run_ = nullptr;
  const void* context_ = nullptr;
  std::size_t count_ = 0, chunk_ = 1;
  std::uint32_t loop_ = 0;
};

}  // namespace formsim::engine
