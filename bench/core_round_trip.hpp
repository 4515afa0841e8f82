#pragma once
// How far apart two cores are: the time a cache line takes to go from one to the other
// and back. On a virtual machine two cores may share a cache, or sit on dies far apart,
// and which it is changes from one boot (or hour) to the next; a run of the threads
// benchmark is read with it.

#include <sched.h>
#include <pthread.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace formsim::bench {

namespace detail {
inline void pinTo(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
}
}  // namespace detail

/// The mean round trip (ns) of one cache line between the first two processors
/// this process may run on, each thread pinned to one; NaN with fewer than two. The
/// calling thread's affinity is restored afterwards.
inline double coreRoundTripNs(int trips = 200000) {
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0) return std::nan("");
  int cpus[2] = {-1, -1}, found = 0;
  for (int c = 0; c < CPU_SETSIZE && found < 2; ++c) {
    if (CPU_ISSET(c, &allowed)) cpus[found++] = c;
  }
  if (found < 2) return std::nan("");
  alignas(64) std::atomic<int> turn{0};
  std::thread other([&] {
    detail::pinTo(cpus[1]);
    for (int i = 0; i < trips; ++i) {
      while (turn.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      turn.store(2 * i + 2, std::memory_order_release);
    }
  });
  detail::pinTo(cpus[0]);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < trips; ++i) {
    turn.store(2 * i + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto end = std::chrono::steady_clock::now();
  other.join();
  pthread_setaffinity_np(pthread_self(), sizeof(allowed), &allowed);
  return std::chrono::duration<double, std::nano>(end - start).count() / trips;
}

}  // namespace formsim::bench
