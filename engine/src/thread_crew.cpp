#include "thread_crew.hpp"

#include <algorithm>

namespace formsim::engine {

namespace {
constexpr std::uint64_t kMaxChunks = 0xffff;  // front and back take 16 bits each

std::uint32_t loopOf(std::uint64_t claims) { return static_cast<std::uint32_t>(claims >> 32); }
std::uint32_t frontOf(std::uint64_t claims) { return static_cast<std::uint32_t>(claims >> 16) & 0xffff; }
std::uint32_t backOf(std::uint64_t claims) { return static_cast<std::uint32_t>(claims) & 0xffff; }

// A short wait on the processor first (the next loop is often microseconds away), then
// the core is offered to other work between looks: a member waits out a whole step of
// Box2D this way.
void pause(int& spins) {
  if (++spins < 256) {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  } else {
    std::this_thread::yield();
  }
}
}  // namespace

ThreadCrew::Shift::Shift(ThreadCrew& crew) : crew_(crew) {
  crew_.onShift_.store(true, std::memory_order_release);
  crew_.owner_.store(std::this_thread::get_id(), std::memory_order_relaxed);
}

ThreadCrew::Shift::~Shift() {
  crew_.owner_.store(std::thread::id(), std::memory_order_relaxed);
  crew_.onShift_.store(false, std::memory_order_release);
}

std::uint64_t ThreadCrew::pack(std::uint32_t loop, std::uint32_t front, std::uint32_t back) {
  return (static_cast<std::uint64_t>(loop) << 32) | (static_cast<std::uint64_t>(front) << 16) | back;
}

bool ThreadCrew::take(std::uint32_t loop, bool fromFront, std::size_t& chunkIndex) {
  std::uint64_t claims = claims_.load(std::memory_order_acquire);
  for (;;) {
    const std::uint32_t front = frontOf(claims), back = backOf(claims);
    if (loopOf(claims) != loop || front >= back) return false;
    const std::uint64_t next = fromFront ? pack(loop, front + 1, back) : pack(loop, front, back - 1);
    if (claims_.compare_exchange_weak(claims, next, std::memory_order_acq_rel, std::memory_order_acquire)) {
      chunkIndex = fromFront ? front : back - 1;
      return true;
    }
  }
}

void ThreadCrew::runChunk(std::size_t chunkIndex) {
  struct Done {  // counted even when the chunk throws, so that the owner does not wait for ever
    std::atomic<std::uint32_t>& finished;
    ~Done() { finished.fetch_add(1, std::memory_order_release); }
  } done{finished_};
  const std::size_t begin = chunkIndex * chunk_;
  run_(context_, begin, std::min(count_, begin + chunk_));
}

void ThreadCrew::closeLoop() {
  std::uint64_t claims = claims_.load(std::memory_order_acquire);
  while (loopOf(claims) == loop_ && frontOf(claims) < backOf(claims)) {
    const std::uint32_t left = backOf(claims) - frontOf(claims);
    if (claims_.compare_exchange_weak(claims, pack(loop_, backOf(claims), backOf(claims)), std::memory_order_acq_rel,
                                      std::memory_order_acquire)) {
      finished_.fetch_add(left, std::memory_order_release);
      return;
    }
  }
}

void ThreadCrew::awaitChunks(std::uint32_t chunks) const {
  int spins = 0;
  while (finished_.load(std::memory_order_acquire) < chunks) pause(spins);
}

void ThreadCrew::runLoop(std::size_t count, std::size_t chunk, RangeFunction run, const void* context) {
  chunk_ = std::max({chunk, std::size_t{1}, (count + kMaxChunks - 1) / kMaxChunks});
  const auto chunks = static_cast<std::uint32_t>((count + chunk_ - 1) / chunk_);
  run_ = run;
  context_ = context;
  count_ = count;
  finished_.store(0, std::memory_order_relaxed);
  ++loop_;
  claims_.store(pack(loop_, 0, chunks), std::memory_order_release);  // the loop is open
  std::size_t chunkIndex = 0;
  try {
    while (take(loop_, true, chunkIndex)) runChunk(chunkIndex);
  } catch (...) {
    // The members' chunks still read the loop's body, which the exception is about to
    // unwind: none may start, and those running must end first.
    closeLoop();
    awaitChunks(chunks);
    throw;
  }
  awaitChunks(chunks);
}

void ThreadCrew::help() {
  std::uint32_t seen = loopOf(claims_.load(std::memory_order_acquire));
  std::size_t chunkIndex = 0;
  while (take(seen, false, chunkIndex)) runChunk(chunkIndex);  // a loop open when it came
  for (;;) {
    int spins = 0;
    std::uint32_t loop = seen;
    while ((loop = loopOf(claims_.load(std::memory_order_acquire))) == seen) {
      if (!onShift_.load(std::memory_order_acquire)) return;
      pause(spins);
    }
    seen = loop;
    while (take(seen, false, chunkIndex)) runChunk(chunkIndex);
  }
}

}  // namespace formsim::engine
