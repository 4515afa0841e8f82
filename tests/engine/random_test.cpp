// The project's own generator and distributions (STYLE: no std:: distributions).
#include <formsim/engine/random.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <set>
#include <vector>

using namespace formsim::engine;

TEST(Random, MixBitsIsSplitMix64) {
  // The first SplitMix64 output for state 0 is the published 0xe220a8397b1dcdaf.
  EXPECT_EQ(mixBits(0), 0xe220a8397b1dcdafULL);
}

TEST(Random, SameSeedGivesSameSequence) {
  Random a(42), b(42), c(43);
  bool differsFromOtherSeed = false;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.nextBits();
    EXPECT_EQ(x, b.nextBits());
    differsFromOtherSeed |= x != c.nextBits();
  }
  EXPECT_TRUE(differsFromOtherSeed);
  // Copies continue identically, distributions included.
  Random d(9);
  d.normal();
  Random e = d;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(d.normal(), e.normal());
}

TEST(Random, StreamsForDifferentPurposeOrIndexDiffer) {
  // Four streams that differ in one of (seed, purpose, index) from the first: their first
  // eight draws are all distinct, and each stream is reproducible.
  std::array<Random, 5> streams{Random::stream(7, StreamPurpose::kSensorNoise, 0),
                                Random::stream(7, StreamPurpose::kSensorNoise, 1),
                                Random::stream(7, StreamPurpose::kMessageLoss, 0),
                                Random::stream(8, StreamPurpose::kSensorNoise, 0),
                                Random::stream(7, StreamPurpose::kFaultSignal, 1)};
  std::set<std::uint64_t> seen;
  for (auto& s : streams)
    for (int i = 0; i < 8; ++i) seen.insert(s.nextBits());
  EXPECT_EQ(seen.size(), 40u);
  Random again = Random::stream(7, StreamPurpose::kSensorNoise, 1);
  Random first = Random::stream(7, StreamPurpose::kSensorNoise, 1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(again.nextBits(), first.nextBits());
}

TEST(Random, UniformIsInUnitIntervalWithMeanOneHalf) {
  Random r(3);
  const int n = 100000;
  double sum = 0.0, sumSq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sumSq += u * u;
  }
  // Mean 1/2, variance 1/12; the standard error of the mean is 0.289 / sqrt(1e5) = 9e-4.
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(sumSq / n - mean * mean, 1.0 / 12.0, 0.002);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform(-2.0, 3.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
  }
}

TEST(Random, NormalHasMeanZeroAndUnitVariance) {
  Random r(11);
  const int n = 100000;
  double sum = 0.0, sumSq = 0.0;
  int beyondTwoSigma = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sumSq += x * x;
    beyondTwoSigma += std::abs(x) > 2.0;
  }
  // Standard error of the mean 1/sqrt(1e5) = 0.0032; of the variance sqrt(2/1e5) = 0.0045.
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(sumSq / n - mean * mean, 1.0, 0.025);
  // P(|x| > 2) = 0.0455 for a standard normal.
  EXPECT_NEAR(static_cast<double>(beyondTwoSigma) / n, 0.0455, 0.004);
}

TEST(Random, BelowStaysInBoundsAndCoversEveryValue) {
  Random r(5);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t x = r.below(7);
    ASSERT_LT(x, 7u);
    ++counts[x];
  }
  // 10000 expected each; the standard deviation is about 93.
  for (int c : counts) EXPECT_NEAR(c, 10000, 600);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(r.below(1), 0u);
  // A bound just above 2^63 rejects almost half of the raw draws and still stays below it.
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  for (int i = 0; i < 1000; ++i) EXPECT_LT(r.below(big), big);
}

TEST(Random, BernoulliFrequency) {
  Random r(17);
  int hits = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) hits += r.bernoulli(0.3);
  // sd = sqrt(0.3 * 0.7 / 1e5) = 0.00145.
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.3, 0.008);
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(r.bernoulli(0.0));
    EXPECT_TRUE(r.bernoulli(1.0));
  }
}
