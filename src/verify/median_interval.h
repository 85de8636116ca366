// gsbump core: the median of a sample and a distribution-free confidence interval for it,
// from binomial order statistics (the sign-test interval; Conover, Practical
// Nonparametric Statistics, 3rd ed., section 3.2; Hahn and Meeker, Statistical Intervals,
// section 5.2). What `gsbump bench` reports for every frame time and every ratio of frame
// times (docs/results.md, "How the intervals are made").
//
// For n independent draws of a continuous distribution with median m, sorted
// x(1) <= ... <= x(n), the number B of draws below m is Binomial(n, 1/2), and
//   P(x(l) <= m <= x(u)) = P(l <= B <= u - 1) = sum_{k=l}^{u-1} C(n, k) / 2^n.
// medianRanks picks the symmetric pair u = n + 1 - l with the largest l whose coverage is
// still at least the confidence asked for: the narrowest such interval. Its coverage holds
// for any distribution (no normality, no seed); it needs n >= 6 for 95% (2 / 2^5 > 0.05).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace gsb {

// The order statistics of the interval, 1-based: x(lo) and x(hi) of the sorted sample.
// lo == 0: n is too small for the confidence asked for (no bounded interval exists).
struct MedianRanks {
  std::size_t lo = 0, hi = 0;
  double coverage = 0;  // exact: P(lo <= B <= hi - 1); 0 when lo == 0
};

// Precondition: 0 < confidence < 1. Binomial terms in log space (lgamma): relative error
// about 1e-9 at n = 10^6, far below any coverage step (the bench uses n <= 1000).
MedianRanks medianRanks(std::size_t n, double confidence = 0.95);

// P(B <= k) for B ~ Binomial(n, 1/2).
double binomialHalfCdf(std::size_t n, std::size_t k);

struct MedianInterval {
  double median = 0;         // middle value, or the mean of the two middle values (n even)
  double low = 0, high = 0;  // x(lo), x(hi); NaN when !bounded
  double coverage = 0;       // the interval's exact coverage (>= the confidence asked for)
  std::size_t n = 0;
  bool bounded = false;  // false: n too small for the confidence (or n == 0)
  // The larger distance from the median to a bound, relative to the median: the "±" of
  // the interval. Infinity when !bounded or the median is 0.
  double relativeHalfWidth() const;
};

// Precondition: every value finite. The sample is copied and sorted.
MedianInterval medianInterval(std::vector<double> sample, double confidence = 0.95);
// The same from an ascending sample and given ranks (medianRanks of sorted.size()); a
// rank outside 1..n gives an unbounded interval.
MedianInterval medianIntervalOfSorted(std::span<const double> sorted, MedianRanks ranks);

}  // namespace gsb
