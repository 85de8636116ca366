#include "verify/median_interval.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gsb {

namespace {
double lnBinomialHalfTerm(std::size_t n, std::size_t j) {  // ln(C(n, j) 2^-n)
  return std::lgamma(double(n) + 1.0) - std::lgamma(double(j) + 1.0) - std::lgamma(double(n - j) + 1.0) - double(n) * std::log(2.0);
}
}  // namespace

double binomialHalfCdf(std::size_t n, std::size_t k) {
  if (k >= n) return 1.0;
  double sum = 0;  // the terms rise with j up to n/2: summing from 0 adds the small ones first
  for (std::size_t j = 0; j <= k; ++j) sum += std::exp(lnBinomialHalfTerm(n, j));
  return std::min(sum, 1.0);
}

MedianRanks medianRanks(std::size_t n, double confidence) {
  // coverage(l) = 1 - 2 P(B <= l - 1) falls as l grows; take the largest l with
  // coverage(l) >= confidence, l <= (n + 1) / 2 so that x(l) <= x(n + 1 - l).
  // P(B <= l - 1) is accumulated term by term as l grows.
  const double tail = 0.5 * (1.0 - confidence);
  MedianRanks r;
  double below = 0;  // P(B <= l - 1)
  for (std::size_t l = 1; 2 * l <= n + 1; ++l) {
    below += std::exp(lnBinomialHalfTerm(n, l - 1));
    if (below > tail) break;
    r.lo = l, r.hi = n + 1 - l, r.coverage = 1.0 - 2.0 * below;
  }
  return r;
}

double MedianInterval::relativeHalfWidth() const {
  if (!bounded || median == 0) return std::numeric_limits<double>::infinity();
  return std::max(median - low, high - median) / std::fabs(median);
}

MedianInterval medianIntervalOfSorted(std::span<const double> x, MedianRanks ranks) {
  MedianInterval m;
  m.n = x.size();
  m.low = m.high = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return m;
  const std::size_t n = x.size();
  m.median = n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
  if (ranks.lo < 1 || ranks.hi > n || ranks.lo > ranks.hi) return m;
  m.low = x[ranks.lo - 1], m.high = x[ranks.hi - 1];  // 1-based order statistics
  m.coverage = ranks.coverage;
  m.bounded = true;
  return m;
}

MedianInterval medianInterval(std::vector<double> sample, double confidence) {
  std::sort(sample.begin(), sample.end());
  return medianIntervalOfSorted(sample, medianRanks(sample.size(), confidence));
}

}  // namespace gsb
