#include <formsim/scenarios/parallel_runs.hpp>

#include <box2d/box2d.h>

#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace formsim::scenarios {

void prepareBox2DForThreads() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Two overlapping bodies make the first contact, which fills b2Contact's table.
    b2World world(b2Vec2(0.0f, 0.0f));
    b2CircleShape circle;
    circle.m_radius = 1.0f;
    for (float x : {0.0f, 0.5f}) {
      b2BodyDef body;
      body.type = b2_dynamicBody;
      body.position.Set(x, 0.0f);
      world.CreateBody(&body)->CreateFixture(&circle, 1.0f);
    }
    world.Step(0.01f, 1, 1);
  });
}

int hardwareJobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void forEachInParallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                       const std::atomic<bool>* stop) {
  prepareBox2DForThreads();
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&] {
    while (!(stop && stop->load())) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        work(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const std::size_t threads = jobs <= 1 ? 1 : std::min<std::size_t>(static_cast<std::size_t>(jobs), count);
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace formsim::scenarios
