#include "check/pair_verdict.h"

#include <algorithm>
#include <cmath>

namespace gsb {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kPass: return "pass";
    case Verdict::kFail: return "FAIL";
    case Verdict::kNotChecked: return "not checked";
  }
  return "?";
}

PixelBudget pairBudgetOf(const ReferenceImage& ref, BudgetKind kind) {
  PixelBudget b;
  b.width = ref.width, b.height = ref.height;
  b.budget = kind == BudgetKind::kGpuPair ? ref.pairTolerance : kind == BudgetKind::kEqualFrames ? ref.equalFramesTolerance : ref.tolerance;
  b.draw = ref.draw;
  b.edge = ref.edge;
  return b;
}

Verdict PairJudgement::verdict() const {
  if (over || nonFinite) return Verdict::kFail;
  return unbudgeted || edge ? Verdict::kNotChecked : Verdict::kPass;
}

std::string PairJudgement::why() const {
  if (over || nonFinite)
    return std::to_string(over + nonFinite) + " px over" + (nonFinite ? " (" + std::to_string(nonFinite) + " not finite)" : "");
  std::string s;
  if (unbudgeted) s = std::to_string(unbudgeted) + " px without a finite budget";
  if (edge) s += (s.empty() ? "" : ", ") + std::to_string(edge) + " px over budget on a triangle edge (coverage may differ)";
  return s;
}

namespace {

// a(p) as doubles; `b` the other side, from an image or a reference.
template <class Other>
PairJudgement judge(const ImageF& a, Other b, const PixelBudget& budget, const std::vector<bool>& expectedDraw) {
  PairJudgement j;
  const std::size_t n = std::size_t(a.width) * std::size_t(a.height);
  double sum = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const int draw = p < budget.draw.size() ? budget.draw[p] : -1;
    const double tol = p < budget.budget.size() ? budget.budget[p] : 0.0;
    const bool covered = draw >= 0;
    bool finite = true, equal = true;
    double worst = 0;
    for (int c = 0; c < 4; ++c) {
      const double x = a.data[4 * p + std::size_t(c)], y = b(p, c);
      finite = finite && std::isfinite(x) && std::isfinite(y);
      equal = equal && x == y;
      if (std::isfinite(x) && std::isfinite(y)) worst = std::max(worst, std::abs(x - y));
    }
    if (covered) {
      ++j.covered, sum += worst;
      if (std::isfinite(tol)) j.largestBudget = std::max(j.largestBudget, tol);
      if (!(tol <= kBlindBudget)) ++j.blind;
    }
    const auto worstHere = [&](double ratio) {
      if (ratio > j.maxOverBudget || (j.worstX < 0 && ratio > 0)) {
        j.maxOverBudget = ratio;
        j.worstX = int(p % std::size_t(a.width)), j.worstY = int(p / std::size_t(a.width));
      }
    };
    if (!finite) {
      ++j.nonFinite, worstHere(INFINITY);
      continue;
    }
    if (equal) continue;
    ++j.differing;
    if (covered && !expectedDraw.empty() && (std::size_t(draw) >= expectedDraw.size() || !expectedDraw[std::size_t(draw)])) {
      ++j.excluded;
      continue;
    }
    j.maxAbs = std::max(j.maxAbs, worst);
    if (!std::isfinite(tol)) {
      ++j.unbudgeted;
      continue;
    }
    const double ratio = tol > 0 ? worst / tol : INFINITY;
    if (ratio > 1.0 && p < budget.edge.size() && budget.edge[p]) {
      ++j.edge;
      continue;
    }
    worstHere(ratio);
    if (ratio > 1.0) ++j.over;
  }
  j.meanAbs = j.covered ? sum / double(j.covered) : 0.0;
  return j;
}

}  // namespace

PairJudgement judgePair(const ImageF& a, const ImageF& b, const PixelBudget& budget, const std::vector<bool>& expectedDraw) {
  return judge(
      a, [&b](std::size_t p, int c) { return double(b.data[4 * p + std::size_t(c)]); }, budget, expectedDraw);
}

PairJudgement judgeAgainst(const ImageF& a, const std::vector<glm::dvec4>& reference, const PixelBudget& budget) {
  return judge(a, [&reference](std::size_t p, int c) { return reference[p][c]; }, budget, {});
}

}  // namespace gsb
