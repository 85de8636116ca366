#include "app/compare_reported.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/text.h"

namespace gsb {
namespace {

std::string ratio(double x) { return std::isinf(x) ? "inf" : std::isnan(x) ? "nan" : x >= 10 ? format("%.3g", x) : format("%.3f", x); }

// One pair's worst figures over the runs.
struct Worst {
  const PairResult* first = nullptr;
  double median = 0, p99 = 0, max = 0, fraction = 0;
  std::size_t sign = 0, none = 0;
  void take(const PairResult& p) {
    if (!first) first = &p;
    const CornerAgreement& c = p.corners;
    median = std::max(median, c.medianDeg), p99 = std::max(p99, c.p99Deg), max = std::max(max, c.maxDeg);
    sign = std::max(sign, c.otherSign), none = std::max(none, c.noDirection);
    if (!(p.budgetFraction <= fraction)) fraction = p.budgetFraction;
  }
};

}  // namespace

std::vector<std::string> reportedSummary(const std::vector<CompareRun>& runs) {
  std::vector<Worst> worst;  // in the order the pairs first appear
  for (const CompareRun& run : runs)
    for (const PairResult& p : run.report.pairs) {
      if (!p.reported) continue;
      auto w = std::find_if(worst.begin(), worst.end(), [&](const Worst& x) { return x.first->a == p.a && x.first->b == p.b; });
      if (w == worst.end()) w = worst.insert(worst.end(), Worst{});
      w->take(p);
    }
  std::vector<std::string> lines;
  std::vector<Path> references;
  for (const Worst& x : worst)
    if (std::find(references.begin(), references.end(), x.first->b) == references.end()) references.push_back(x.first->b);
  const std::string over = runs.size() == 1 ? "" : format("; worst of %zu runs", runs.size());
  for (Path ref : references) {
    lines.push_back(
        fit(format("against %s, the baked frames (reported, not checked%s):", std::string(pathName(ref)).c_str(), over.c_str())));
    lines.push_back(format("  %-12s %9s %8s %8s %10s %12s %14s", "method", "T median°", "T p99°", "T max°", "other sign", "no direction",
                           "shading/budget"));
    for (const Worst& x : worst)
      if (x.first->b == ref)
        lines.push_back(format("  %-12s %9.3f %8.3f %8.3f %10zu %12zu %14s", std::string(pathName(x.first->a)).c_str(), x.median, x.p99,
                               x.max, x.sign, x.none, ratio(x.fraction).c_str()));
  }
  return lines;
}

void printReportedTable(const std::vector<CompareRun>& runs) {
  bool any = false;
  for (const CompareRun& run : runs)
    for (const PairResult& p : run.report.pairs) any |= p.reported;
  if (!any) return;
  const std::size_t sw = std::size_t(sceneWidth(runs));
  std::printf("\nagainst the baked frames: tangent angle per corner (degrees, where both give a direction); image over the pair budget\n");
  // corners = compared + no_dir: the angles and the sign count are over the compared ones.
  std::printf("%-*s %-7s %-21s %7s %7s %7s %7s %6s %6s %9s %8s\n", int(sw), "scene", "backend", "pair", "corners", "median", "p99", "max",
              "sign", "no_dir", "of_budget", "px_over");
  for (const CompareRun& run : runs)
    for (const PairResult& p : run.report.pairs) {
      if (!p.reported) continue;
      const CornerAgreement& c = p.corners;
      std::string scene = sceneText(run);
      scene += std::string(sw > columns(scene) ? sw - columns(scene) : 0, ' ');
      const std::string pair = std::string(pathName(p.a)) + ":" + std::string(pathName(p.b));
      std::printf("%s\n",
                  fit(format("%s %-7s %-21s %7zu %7.3f %7.3f %7.3f %6zu %6zu %9s %8lld", scene.c_str(),
                             std::string(backendName(run.backend)).c_str(), pair.c_str(), c.corners, c.medianDeg, c.p99Deg, c.maxDeg,
                             c.otherSign, c.noDirection, ratio(p.budgetFraction).c_str(), static_cast<long long>(p.pixelsOverBudget)))
                      .c_str());
    }
}

}  // namespace gsb
