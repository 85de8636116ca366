#include "app/compare_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <gsbump/core/tangent_frame.h>
#include "app/compare_reported.h"
#include "app/text.h"

namespace gsb {
namespace {

std::string percent(double share) { return format(share >= 0.1 ? "%.0f%%" : "%.1f%%", 100.0 * share); }

std::string backendText(Backend b) { return std::string(backendName(b)); }

std::string pairName(const PairResult& p, const char* sep = ":") { return std::string(pathName(p.a)) + sep + std::string(pathName(p.b)); }

std::string fraction(double x) { return std::isinf(x) ? "inf" : std::isnan(x) ? "nan" : x >= 10 ? format("%.3g", x) : format("%.3f", x); }

// The budget that decides a check: one per triangle for the frames, one per pixel for
// the images, exact equality for the displaced positions.
const char* budgetOf(const BudgetCheck& c) { return c.isFrames ? "per-triangle" : c.isPositions ? "bit-exact" : "per-pixel"; }

const BudgetCheck* worstCheck(const ComparisonReport& r) {
  const BudgetCheck* worst = nullptr;
  for (const BudgetCheck& c : r.checks)
    if (!worst || (!c.pass() && worst->pass()) || (c.pass() == worst->pass() && !(c.maxErrorOverBudget() <= worst->maxErrorOverBudget())))
      worst = &c;
  return worst;
}

const PairResult* findPair(const ComparisonReport& r, Path a, Path b) {
  for (const PairResult& p : r.pairs)
    if (p.a == a && p.b == b) return &p;
  return nullptr;
}

// The worst-check column: as wide as the longest name it holds.
int checkWidth(const std::vector<CompareRun>& runs) {
  std::size_t w = 0;
  for (const CompareRun& run : runs)
    if (const BudgetCheck* c = worstCheck(run.report)) w = std::max(w, c->name.size());
  return int(w);
}

// The share of covered pixels whose budget is blind to one 8-bit level: the worst of the
// run's pairs expected equal (the GPU-against-GPU equivalence) and the worst of its
// reference checks, each "" when at most 1%.
std::string blindNote(const ComparisonReport& r) {
  std::pair<double, std::string> pair{0.0, ""}, ref{0.0, ""};
  for (const PairResult& p : r.pairs)
    if (p.expectEqual && !p.reported && p.judged.blindShare() > pair.first) pair = {p.judged.blindShare(), pairName(p)};
  for (const BudgetCheck& c : r.checks)
    if (!c.isFrames && !c.isPositions && c.name.ends_with(":reference") && c.pixels.blindShare() > ref.first)
      ref = {c.pixels.blindShare(), c.name.substr(std::string("pixels:").size())};
  std::string s;
  for (const auto& [share, where] : {pair, ref})
    if (share > 0.01) s += (s.empty() ? "" : ", ") + percent(share) + " " + where;
  return s.empty() ? s : "blind " + s;
}

// A run's verdict, its worst check and its notes: "pass 0.282 of budget pixels:up:reference ...".
std::string runVerdict(const CompareRun& run, int checkWidth) {
  const ComparisonReport& r = run.report;
  const BudgetCheck* w = worstCheck(r);
  std::string line = format("%-4s ", r.pass() ? "pass" : "FAIL");
  line += w ? format("%s of budget %-*s", fraction(w->maxErrorOverBudget()).c_str(), checkWidth, w->name.c_str()) : "no budgeted check";
  std::vector<std::string> notes;
  // What else failed, counted (--verbose lists it): the checks, then the pairs with the
  // first one's pixels over its tolerance.
  const auto othersFailed = std::count_if(r.checks.begin(), r.checks.end(), [&](const BudgetCheck& c) { return !c.pass() && &c != w; });
  const auto pairsFailed = std::count_if(r.pairs.begin(), r.pairs.end(), [](const PairResult& p) { return !p.pass(); });
  const auto firstPair = std::find_if(r.pairs.begin(), r.pairs.end(), [](const PairResult& p) { return !p.pass(); });
  if (othersFailed || pairsFailed)
    notes.push_back(format("%+d check%s, %d pair%s over", int(othersFailed), othersFailed == 1 ? "" : "s", int(pairsFailed),
                           pairsFailed == 1 ? "" : "s") +
                    (pairsFailed ? " (" + pairName(*firstPair) + ": " + firstPair->judged.why() + ")" : ""));
  if (const std::vector<std::string> nc = r.notChecked(); !nc.empty())
    notes.push_back(std::to_string(nc.size()) + " not checked (" + nc.front() + ")");
  // A conditional pair whose condition fails on some draws and holds on others.
  for (const PairResult& p : r.pairs)
    if (p.expectEqual && !p.conditionFails.empty())
      notes.push_back(format("%s differ on %zu of %zu draws (%s), expected", pairName(p, " vs ").c_str(), p.conditionFails.size(),
                             p.conditionDraws, p.conditionFails.front().c_str()));
  if (const PairResult* k = findPair(r, Path::kGsKilgard, Path::kGs); k && !k->expectEqual)
    notes.push_back((run.conventionCause == "smooth normals"
                         ? format("gs-kilgard vs gs: rows %.2g apart", r.convention.maxRowDifference)
                         : format("gs-kilgard vs gs: %.1f°", std::max(r.convention.maxTangentDeg, r.convention.maxBitangentDeg))) +
                    (run.conventionCause.empty() ? "" : " on " + run.conventionCause) + ", expected");
  if (!r.skippedChecks.empty()) notes.push_back(std::to_string(r.skippedChecks.size()) + " skipped");
  if (const std::string b = blindNote(r); !b.empty()) notes.push_back(b);
  std::string tail;
  for (const std::string& n : notes) tail += (tail.empty() ? " " : "; ") + n;
  while (line.size() > 1 && line.back() == ' ' && tail.empty()) line.pop_back();
  return line + tail;
}

std::string runLine(const CompareRun& run, std::size_t sceneWidth, int checkWidth) {
  std::string scene = sceneText(run);
  scene += std::string(sceneWidth > columns(scene) ? sceneWidth - columns(scene) : 0, ' ');
  return fit(format("%s %-6s ", scene.c_str(), backendText(run.backend).c_str()) + runVerdict(run, checkWidth));
}

// The pairs that differ by design wherever they differ: what the footer names.
std::string byDesign(const std::vector<CompareRun>& runs) {
  bool analytic = false, derivative = false, smooth = false;
  for (const CompareRun& run : runs)
    for (const PairResult& p : run.report.pairs) {
      if (p.expectEqual || p.reported || p.judged.differing == 0) continue;
      analytic |= p.a == Path::kAnalytic, derivative |= p.a == Path::kDerivative, smooth |= p.a == Path::kCpuSmooth;
    }
  std::string s;
  const auto add = [&](bool on, const char* what) {
    if (on) s += (s.empty() ? "" : ", ") + std::string(what);
  };
  add(smooth, "cpu-smooth vs cpu (tangents averaged per vertex)");
  add(analytic, "analytic vs cpu (the per-triangle discretisation)");
  add(derivative, "derivative vs gs (screen-space derivatives)");
  // Every other pair the method registry marks different by design (up vs gs), with its reason.
  for (const Method& m : kMethods)
    for (const Pairing& q : m.pairs) {
      if (q.expect != PairExpectation::kDiffersByDesign || m.id == Path::kAnalytic || m.id == Path::kDerivative) continue;
      bool differed = false;
      for (const CompareRun& run : runs)
        if (const PairResult* p = findPair(run.report, m.id, q.with)) differed |= p->judged.differing > 0;
      add(differed, (std::string(m.name) + " vs " + std::string(pathName(q.with)) + " (" + std::string(q.condition) + ")").c_str());
    }
  return s;
}

}  // namespace

constexpr std::size_t kSceneColumns = 20;  // a longer scene name (a mesh file's) is cut

std::string sceneText(const CompareRun& run) { return fit(printable(run.scene), kSceneColumns); }

// As wide as the longest name printed.
int sceneWidth(const std::vector<CompareRun>& runs) {
  std::size_t w = 5;
  for (const CompareRun& run : runs) w = std::max(w, columns(sceneText(run)));
  return int(w);
}

std::string conventionCause(const Scene& surface, const ConventionDifference& d) {
  const double differenceDeg = std::max(d.maxTangentDeg, d.maxBitangentDeg);
  double shearDeg = 0;  // largest over the bump-mapped triangles
  for (const Draw& draw : surface.draws) {
    if (!draw.bump) continue;
    const Mesh& m = surface.meshes[std::size_t(draw.mesh)];
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
      glm::dvec3 p[3];
      glm::dvec2 w[3];
      for (int c = 0; c < 3; ++c) p[c] = m.positions[m.indices[i + std::size_t(c)]], w[c] = m.texcoords[m.indices[i + std::size_t(c)]];
      const TriangleDerivatives<double> t = lengyelTriangle(p[0], p[1], p[2], w[0], w[1], w[2]);
      if (const double a = angleDegrees(t.sdir, t.tdir); std::isfinite(a)) shearDeg = std::max(shearDeg, std::abs(90.0 - a));
    }
  }
  if (differenceDeg > 0 && shearDeg >= 0.5 * differenceDeg) return "sheared UVs";
  return d.maxRowDifference > 0 && differenceDeg < 0.5 * d.maxRowDifference * 180.0 / 3.14159265358979 ? "smooth normals" : "";
}

void printSummary(const std::vector<CompareRun>& runs, const std::string& outDir) {
  std::size_t failed = 0;
  double worst = 0;
  std::string worstWhere, failedNames, firstNotChecked;
  std::size_t notChecked = 0;
  for (const CompareRun& run : runs) {
    const std::vector<std::string> nc = run.report.notChecked();
    if (!nc.empty() && firstNotChecked.empty()) firstNotChecked = nc.front() + ", " + printable(run.scene) + " " + backendText(run.backend);
    notChecked += nc.size();
    if (!run.report.pass())
      failed++, failedNames += (failedNames.empty() ? "" : ", ") + printable(run.scene) + " " + backendText(run.backend);
    if (const BudgetCheck* w = worstCheck(run.report); w && !(w->maxErrorOverBudget() <= worst))
      worst = w->maxErrorOverBudget(), worstWhere = w->name + ", " + printable(run.scene) + " " + backendText(run.backend);
  }
  const std::string count = std::to_string(runs.size()) + (runs.size() == 1 ? " run" : " runs");
  if (failed) {
    const std::string named = format("FAIL: %zu of %s over budget: %s", failed, count.c_str(), failedNames.c_str());
    std::printf("%s\n", columns(named) <= kMaxColumns
                            ? named.c_str()
                            : format("FAIL: %zu of %s over budget (the FAIL lines)", failed, count.c_str()).c_str());
  } else {
    // What had no finite budget is named before the worst of the rest: it is what the
    // verdict could not see.
    const std::string unseen = notChecked ? format("; %zu not checked (%s)", notChecked, firstNotChecked.c_str()) : "";
    std::printf("%s\n", fit("PASS: " + count + ", every check within budget" + unseen + "; worst " + fraction(worst) + " of budget (" +
                            worstWhere + ")")
                            .c_str());
  }
  for (const CompareRun& run : runs) std::printf("%s\n", runLine(run, std::size_t(sceneWidth(runs)), checkWidth(runs)).c_str());
  if (const std::string d = byDesign(runs); !d.empty())
    for (const std::string& l : wrap(d, "differ by design, not checked: ", "  ")) std::printf("%s\n", l.c_str());
  for (const std::string& l : reportedSummary(runs)) std::printf("%s\n", l.c_str());
  for (const std::string& l :
       wrap("images, difference maps and heat maps in " + printable(outDir) + "/; --verbose prints every pair and check", "", "  "))
    std::printf("%s\n", l.c_str());
}

namespace {

void printPairTable(const std::vector<CompareRun>& runs) {
  const int w = sceneWidth(runs);
  std::printf("\n%-*s %-7s %-15s %-7s %-26s %-8s %8s %6s %s\n", w, "scene", "backend", "pair", "verdict", "max_abs(r,g,b)", "mean_abs",
              "over_tol", "blind", "tolerance (budget)");
  for (const CompareRun& run : runs)
    for (const PairResult& p : run.report.pairs) {
      if (p.reported) continue;  // in the reported-pairs table (app/compare_reported.h)
      const DiffStats& d = p.diff;
      const double mean = std::max({d.meanAbs[0], d.meanAbs[1], d.meanAbs[2]});
      const char* verdict = !p.expectEqual ? "differs" : p.verdict() == Verdict::kNotChecked ? "n/check" : p.pass() ? "equal" : "FAIL";
      std::printf("%s\n", fit(format("%-*s %-7s %-15s %-7s %.2e,%.2e,%.2e %.2e %8lld %6s %.2e (%s)", w, sceneText(run).c_str(),
                                     backendText(run.backend).c_str(), pairName(p).c_str(), verdict, d.maxAbs[0], d.maxAbs[1], d.maxAbs[2],
                                     mean, static_cast<long long>(p.judged.over), percent(p.judged.blindShare()).c_str(),
                                     p.judged.largestBudget, p.budgetName))
                              .c_str());
      if (p.verdict() == Verdict::kNotChecked)
        for (const std::string& l : wrap("not checked: " + p.judged.why(), "    ", "    ")) std::printf("%s\n", l.c_str());
      for (const std::string& f : p.conditionFails)
        for (const std::string& l : wrap("condition does not hold on " + f + ": " + std::string(p.condition), "    ", "    "))
          std::printf("%s\n", l.c_str());
    }
}

std::string checkDetail(const BudgetCheck& c) {
  if (!c.isFrames)
    return c.isPositions ? format("corners not bit-equal to the CPU displacement: %zu; worst corner %d (draw %d)",
                                  std::size_t(c.pixels.over), c.pixels.worstX, c.pixels.worstY)
                         : format("worst pixel (%d,%d); blind %s (budget over 1/255)%s", c.pixels.worstX, c.pixels.worstY,
                                  percent(c.pixels.blindShare()).c_str(),
                                  c.verdict() == Verdict::kNotChecked ? ("; not checked: " + c.notCheckedWhy()).c_str() : "");
  const FrameCheckReport& f = c.frames;
  const WorstTriangle* w = f.worst.empty() ? nullptr : &f.worst[0];
  std::string fallbacks;
  for (const auto& [flags, n] : f.fallbackCorners)
    fallbacks += (fallbacks.empty() ? "" : ", ") + frameFlagNames(flags) + " x" + std::to_string(n);
  std::string s = format("T p99 %.2e, L max %.2e deg; handedness mismatches %zu; worst tri %zu (draw %d, cond %.3g, alpha %.3g); ",
                         f.tangent.p99Deg, f.light.maxDeg, f.handednessMismatches, w ? w->triangle : 0, w ? w->draw : 0,
                         w ? w->condition : 0.0, w ? w->alpha : 0.0);
  s += "fallbacks: " + (fallbacks.empty() ? std::string("none") : fallbacks);
  if (!c.pass() && !f.firstFailure.empty()) s += "; first failure: " + f.firstFailure;
  if (f.unbudgeted) s += "; not checked: " + c.notCheckedWhy();
  return s;
}

void printCheck(const CompareRun& run, const BudgetCheck& c, int w) {
  std::string max, mean;
  std::size_t over = 0, total = 0;
  if (c.isFrames) {
    const FrameCheckReport& f = c.frames;
    max = format("%.2e°", std::max({f.tangent.maxDeg, f.bitangent.maxDeg, f.normal.maxDeg}));
    mean = format("%.2e°", f.tangent.meanDeg);
    over = f.cornersOverBudget, total = f.corners;
  } else {
    max = format("%.2e", c.pixels.maxAbs), mean = format("%.2e", c.pixels.meanAbs);
    over = std::size_t(c.pixels.over), total = std::size_t(c.pixels.covered);
  }
  std::printf("%s\n", fit(format("%-*s %-7s %-27s %-4s %-9s %-9s %-10s %-13s %s", w, sceneText(run).c_str(),
                                 backendText(run.backend).c_str(), c.name.c_str(),
                                 c.verdict() == Verdict::kNotChecked ? "n/c"
                                 : c.pass()                          ? "pass"
                                                                     : "FAIL",
                                 max.c_str(), mean.c_str(), fraction(c.maxErrorOverBudget()).c_str(),
                                 (std::to_string(over) + "/" + std::to_string(total)).c_str(), budgetOf(c)))
                          .c_str());
  for (const std::string& l : wrap(checkDetail(c), "    ", "    ")) std::printf("%s\n", l.c_str());
}

// The CPU-side facts of a scene (once per scene) and what each run skipped or measured
// against a file's own tangents.
void printRunNotes(const CompareRun& run, bool firstBackend, int w) {
  const ComparisonReport& r = run.report;
  const std::string head = sceneText(run) + " " + backendText(run.backend) + ": ";
  if (firstBackend) {
    const std::string text =
        format("frame budget %.3g rad; kilgard vs lengyel (double): T max %.3f° mean %.3f°, B max %.3f° mean %.3f°, rows |k - l| max %.3g",
               r.budget.maxFrameAngle, r.convention.maxTangentDeg, r.convention.meanTangentDeg, r.convention.maxBitangentDeg,
               r.convention.meanBitangentDeg, r.convention.maxRowDifference);
    const std::string scene = sceneText(run) +
                              std::string(std::size_t(w) > columns(sceneText(run)) ? std::size_t(w) - columns(sceneText(run)) : 0, ' ');
    for (const std::string& l : wrap(text, scene + " ", "    ")) std::printf("%s\n", l.c_str());
  }
  for (const std::string& why : r.skippedChecks)
    for (const std::string& l : wrap("skipped: " + why, head, "    ")) std::printf("%s\n", l.c_str());
  for (const AuthoredComparison& c : run.authored)
    for (const std::string& l : wrap(authoredLine(c), head, "    ")) std::printf("%s\n", l.c_str());
}

}  // namespace

void printTables(const std::vector<CompareRun>& runs) {
  printPairTable(runs);
  printReportedTable(runs);
  const int w = sceneWidth(runs);
  std::printf("\n%-*s %-7s %-27s %-4s %-9s %-9s %-10s %-13s %s\n", w, "scene", "backend", "check", "pass", "max", "mean", "max/budget",
              "over_budget", "budget");
  for (const CompareRun& run : runs)
    for (const BudgetCheck& c : run.report.checks) printCheck(run, c, w);
  std::printf("\n");
  for (const CompareRun& run : runs) printRunNotes(run, run.backend == runs.front().backend, w);
}

}  // namespace gsb

namespace gsb {

BatchCounts batchCounts(const std::vector<BatchEntry>& entries) {
  BatchCounts c;
  c.files = entries.size();
  for (const BatchEntry& e : entries) {
    if (!e.run) ++c.refused;
    else if (e.run->report.pass()) ++c.passed;
    else ++c.failed;
    if (e.run) c.notChecked += e.run->report.notChecked().size();
  }
  return c;
}

void printBatchSummary(const std::vector<BatchEntry>& entries, const std::string& outDir, bool verbose) {
  const BatchCounts c = batchCounts(entries);
  std::vector<CompareRun> runs;
  for (const BatchEntry& e : entries)
    if (e.run) runs.push_back(*e.run);
  double worst = 0;
  std::string worstWhere;
  for (const CompareRun& run : runs)
    if (const BudgetCheck* w = worstCheck(run.report); w && !(w->maxErrorOverBudget() <= worst))
      worst = w->maxErrorOverBudget(), worstWhere = w->name + ", " + printable(run.scene);
  const std::string files = std::to_string(c.files) + (c.files == 1 ? " file" : " files");
  std::string head;
  if (c.failed) head = format("FAIL: %zu of %s over budget", c.failed, files.c_str());
  else head = format("PASS: %s, every loaded file within budget", files.c_str());
  head += format("; %zu compared, %zu refused", runs.size(), c.refused);
  if (c.notChecked) head += format(", %zu not checked", c.notChecked);
  if (!runs.empty()) head += "; worst " + fraction(worst) + " of budget (" + worstWhere + ")";
  std::printf("%s\n", fit(head).c_str());
  std::size_t nameWidth = 0;
  for (const BatchEntry& e : entries) nameWidth = std::max(nameWidth, std::min<std::size_t>(48, columns(printable(e.file))));
  const int cw = checkWidth(runs);
  for (const BatchEntry& e : entries) {
    std::string name = fit(printable(e.file), 48);
    name += std::string(nameWidth > columns(name) ? nameWidth - columns(name) : 0, ' ');
    if (e.run) std::printf("%s\n", fit(name + " " + runVerdict(*e.run, cw)).c_str());
    else {
      // The loader's line is "FILE: NAME: detail"; the file and the name are already on the line.
      const std::string prefix = e.file + ": " + e.refusedName + ": ";
      const std::string detail = e.refusedMessage.rfind(prefix, 0) == 0 ? e.refusedMessage.substr(prefix.size()) : e.refusedMessage;
      std::printf("%s\n", fit(name + " refused " + printable(e.refusedName) + ": " + printable(detail)).c_str());
    }
  }
  if (c.refused) {
    std::map<std::string, std::size_t> byName;
    for (const BatchEntry& e : entries)
      if (!e.run) ++byName[e.refusedName];
    std::string s;
    for (const auto& [name, count] : byName) s += (s.empty() ? "" : ", ") + printable(name) + " " + std::to_string(count);
    for (const std::string& l : wrap(s, "refused by error: ", "  ")) std::printf("%s\n", l.c_str());
  }
  for (const std::string& l : reportedSummary(runs)) std::printf("%s\n", l.c_str());
  for (const std::string& l : wrap("images per file in " + printable(outDir) + "/; --verbose prints every pair and check", "", "  "))
    std::printf("%s\n", l.c_str());
  if (verbose && !runs.empty()) printTables(runs);
}

}  // namespace gsb
