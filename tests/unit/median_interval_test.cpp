// The distribution-free interval for a median (verify/median_interval.h): its order
// statistics against the published tables, its coverage measured on a known
// distribution, and an off-by-one rank shown to be caught by that measurement.
#include "verify/median_interval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace gsb {
namespace {

// Ranks of the 95% interval as tabulated for the sign test (Conover, Practical
// Nonparametric Statistics, Table A3; the same pairs in Hahn and Meeker, Table A.15):
// n = 6 and 7 take the extremes, 10 -> 2 and 9, 20 -> 6 and 15, 50 -> 18 and 33,
// 100 -> 40 and 61. Coverages are exact sums of C(n, k) / 2^n (n = 10: 1 - 2 * 11/1024).
TEST(MedianInterval, RanksMatchTheTables) {
  struct Row {
    std::size_t n, lo, hi;
    double coverage;
  };
  for (Row r : {Row{6, 1, 6, 1 - 2.0 / 64}, Row{7, 1, 7, 1 - 2.0 / 128}, Row{10, 2, 9, 1 - 22.0 / 1024},
                Row{20, 6, 15, 1 - 2 * 21700.0 / 1048576}, Row{50, 18, 33, 0.9671608624357315}, Row{100, 40, 61, 0.9647997997822952}}) {
    const MedianRanks m = medianRanks(r.n);
    EXPECT_EQ(m.lo, r.lo) << "n = " << r.n;
    EXPECT_EQ(m.hi, r.hi) << "n = " << r.n;
    EXPECT_NEAR(m.coverage, r.coverage, 1e-12) << "n = " << r.n;  // a sum of a few dozen terms in double
  }
}

// Five draws: the widest interval [x(1), x(5)] covers only 1 - 2/32 = 93.75%.
TEST(MedianInterval, TooFewDrawsHaveNoInterval) {
  for (std::size_t n : {0u, 1u, 2u, 5u}) {
    EXPECT_EQ(medianRanks(n).lo, 0u) << n;
    EXPECT_FALSE(medianInterval(std::vector<double>(n, 1.0)).bounded) << n;
    EXPECT_TRUE(std::isinf(medianInterval(std::vector<double>(n, 1.0)).relativeHalfWidth())) << n;
  }
  EXPECT_EQ(medianRanks(5, 0.9).lo, 1u);  // a lower confidence is reachable: 93.75% >= 90%
}

TEST(MedianInterval, BinomialCdfByHand) {
  EXPECT_DOUBLE_EQ(binomialHalfCdf(10, 0), 1.0 / 1024);
  EXPECT_NEAR(binomialHalfCdf(10, 1), 11.0 / 1024, 1e-15);
  EXPECT_NEAR(binomialHalfCdf(10, 4), 386.0 / 1024, 1e-14);  // 1 + 10 + 45 + 120 + 210
  EXPECT_EQ(binomialHalfCdf(10, 10), 1.0);
}

// The sample 1..n in any order: the interval is exactly [lo, hi] and the median (n+1)/2.
// A 0-based slip (x[lo] for x(lo)) would give [lo+1, hi+1].
TEST(MedianInterval, OrderStatisticsOfAKnownSample) {
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(double(i));
  std::mt19937 shuffle(7);
  std::shuffle(v.begin(), v.end(), shuffle);
  const MedianInterval m = medianInterval(v);
  ASSERT_TRUE(m.bounded);
  EXPECT_EQ(m.low, 6.0);
  EXPECT_EQ(m.high, 15.0);
  EXPECT_EQ(m.median, 10.5);  // even n: the mean of x(10) and x(11)
  EXPECT_EQ(m.n, 20u);
  EXPECT_DOUBLE_EQ(m.relativeHalfWidth(), 4.5 / 10.5);  // max(10.5 - 6, 15 - 10.5) / 10.5
  v.push_back(21.0);
  EXPECT_EQ(medianInterval(v).median, 11.0);  // odd n: x(11)
}

// Exponential draws (median ln 2) from a fixed-seed generator, transformed by hand so the
// figures do not depend on the standard library's distributions.
double exponentialDraw(std::mt19937_64& g) {
  const double u = double(g() >> 11) * 0x1.0p-53;  // uniform on [0, 1)
  return -std::log1p(-u);
}

// The fraction of `trials` intervals at `ranks` that contain the true median.
double measuredCoverage(std::size_t n, MedianRanks ranks, int trials, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  const double truth = std::log(2.0);
  int hit = 0;
  std::vector<double> x(n);
  for (int t = 0; t < trials; ++t) {
    for (double& v : x) v = exponentialDraw(g);
    std::sort(x.begin(), x.end());
    const MedianInterval m = medianIntervalOfSorted(x, ranks);
    hit += m.bounded && m.low <= truth && truth <= m.high;
  }
  return double(hit) / trials;
}

// 20000 trials estimate a coverage p with standard error sqrt(p (1-p) / 20000), 0.0014
// at p = 0.959; 4 standard errors (0.0056) is the allowance. The rank pair is then shifted
// inwards by one, the off-by-one an implementation could make: its coverage is
// 1 - 2 P(B <= 6) = 0.885 at n = 20, and the same measurement must see it fall below 95%.
TEST(MedianInterval, CoverageOnAKnownDistributionAndAnOffByOneCaught) {
  constexpr std::uint64_t kSeed = 20261216;
  constexpr int kTrials = 20000;
  for (std::size_t n : {10u, 20u, 31u}) {
    const MedianRanks r = medianRanks(n);
    const double p = r.coverage, se = std::sqrt(p * (1 - p) / kTrials);
    const double got = measuredCoverage(n, r, kTrials, kSeed + n);
    EXPECT_NEAR(got, p, 4 * se) << "n = " << n << ", seed " << kSeed + n;
    EXPECT_GE(got, 0.95 - 4 * se) << "n = " << n;

    MedianRanks inward = r;
    inward.lo += 1, inward.hi -= 1;  // the injected fault
    const double faulty = measuredCoverage(n, inward, kTrials, kSeed + n);
    EXPECT_LT(faulty, 0.95 - 4 * se) << "an off-by-one rank pair went unnoticed at n = " << n << ": coverage " << faulty;
  }
}

}  // namespace
}  // namespace gsb
