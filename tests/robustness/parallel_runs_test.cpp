// Runs on worker threads share nothing: every index runs once, and results do not depend
// on the number of threads (scenarios/src/parallel_runs.cpp).
#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/parallel_runs.hpp>
#include <formsim/scenarios/runner.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace formsim::scenarios {
namespace {

TEST(ParallelRuns, EveryIndexRunsOnce) {
  std::vector<std::atomic<int>> hits(97);
  forEachInParallel(hits.size(), 4, [&](std::size_t i) { hits[i].fetch_add(1); });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  forEachInParallel(0, 4, [](std::size_t) { FAIL(); });
}

TEST(ParallelRuns, AnExceptionComesBackAfterTheOthersFinish) {
  std::atomic<int> done{0};
  EXPECT_THROW(forEachInParallel(8, 2,
                                 [&](std::size_t i) {
                                   if (i == 3) throw std::runtime_error("boom");
                                   done.fetch_add(1);
                                 }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 7);
}

TEST(ParallelRuns, ResultsDoNotDependOnTheNumberOfThreads) {
  // Faults with random draws (bursty loss) and expectations, three seeds each.
  std::vector<ScenarioDef> scenarios;
  for (const char* file : {"/paper/case1.toml", "/faults/bursty_loss.toml", "/faults/random_robot_loss.toml"}) {
    for (int seed = 1; seed <= 2; ++seed) {
      const std::vector<std::string> overrides{"simulation.seed=" + std::to_string(seed), "simulation.duration=25"};
      LoadResult r = loadScenarioFile(std::string(FORMSIM_SCENARIO_DIR) + file, overrides);
      ASSERT_TRUE(r.ok()) << file;
      scenarios.push_back(std::move(*r.scenario));
    }
  }
  auto runAll = [&](int jobs) {
    std::vector<RunReport> reports(scenarios.size());
    forEachInParallel(scenarios.size(), jobs, [&](std::size_t i) {
      ScenarioRunner runner(scenarios[i]);
      reports[i] = runner.run({});
    });
    return reports;
  };
  const std::vector<RunReport> one = runAll(1), two = runAll(2);
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    ASSERT_TRUE(one[i].completed && two[i].completed);
    EXPECT_EQ(one[i].digest, two[i].digest) << scenarios[i].name;
    ASSERT_EQ(one[i].expectations.size(), two[i].expectations.size());
    for (std::size_t e = 0; e < one[i].expectations.size(); ++e) {
      EXPECT_EQ(one[i].expectations[e].margin, two[i].expectations[e].margin);  // bit for bit
      EXPECT_EQ(one[i].expectations[e].value, two[i].expectations[e].value);
    }
  }
  // Different seeds of the bursty loss differ: the comparison above is not vacuous.
  EXPECT_NE(one[2].digest, one[3].digest);
}

}  // namespace
}  // namespace formsim::scenarios
