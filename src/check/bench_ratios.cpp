#include "check/bench_ratios.h"

#include <cstdio>
#include <fstream>
#include <optional>

namespace gsb {

LoadAverage readLoadAverage() {
  LoadAverage l;
  std::ifstream f("/proc/loadavg");
  double a, b, c;
  if (f >> a >> b >> c) l = {a, b, c};
  return l;
}

std::string loadText(const LoadAverage& l) {
  if (std::isnan(l.one)) return "unknown";
  char s[64];
  std::snprintf(s, sizeof s, "%.2f %.2f %.2f", l.one, l.five, l.fifteen);
  return s;
}

bool uploadsIndexedVertexTangents(Upload u) { return u == Upload::kVertexTangents || u == Upload::kAnalyticTangents; }

namespace {

double medianOf(const std::vector<double>& v) { return medianInterval(v).median; }

// The attribute method a's registry row pairs with as equal: the same picture, precomputed.
std::optional<Path> samePictureOf(Path a) {
  for (const Pairing& p : method(a).pairs)
    if (p.expect == PairExpectation::kEqual && method(p.with).stage == SetupStage::kAttribute) return p.with;
  return std::nullopt;
}

// Index of the plain (not a diagnostic variant) bench method of `path`, if timed.
std::optional<std::size_t> plainIndex(const RoundTimes& t, Path path) {
  for (std::size_t i = 0; i < t.paths.size(); ++i)
    if (t.plain[i] && t.paths[i] == path) return i;
  return std::nullopt;
}

std::optional<std::size_t> fastestIndexedPrecomputed(const RoundTimes& t) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < t.paths.size(); ++i) {
    const Method& row = method(t.paths[i]);
    if (!t.plain[i] || row.stage != SetupStage::kAttribute || !uploadsIndexedVertexTangents(row.upload)) continue;
    if (!best || medianOf(t.ms[i]) < medianOf(t.ms[*best])) best = i;
  }
  return best;
}

}  // namespace

std::vector<RatioRow> configurationRatios(const RoundTimes& t, const std::string& caseName, const std::string& headline) {
  const std::optional<Path> gsReferencePath = samePictureOf(Path::kGs);
  const std::optional<std::size_t> gsReference = gsReferencePath ? plainIndex(t, *gsReferencePath) : std::nullopt;
  const std::optional<std::size_t> fastest = fastestIndexedPrecomputed(t);
  std::vector<RatioRow> out;
  auto add = [&](std::size_t a, std::size_t b, const char* role) {
    std::vector<double> r(t.rounds());
    for (std::size_t k = 0; k < r.size(); ++k) r[k] = t.ms[a][k] / t.ms[b][k];
    RatioRow row;
    row.caseName = caseName, row.headline = headline, row.a = t.names[a], row.b = t.names[b], row.role = role;
    row.aPath = t.paths[a], row.aPlain = t.plain[a];
    row.ratio = medianInterval(std::move(r));
    out.push_back(std::move(row));
  };
  for (std::size_t a = 0; a < t.names.size(); ++a) {
    const std::optional<Path> own = samePictureOf(t.paths[a]);
    const std::optional<std::size_t> ownIndex = own ? plainIndex(t, *own) : std::nullopt;
    if (ownIndex && *ownIndex != a) add(a, *ownIndex, "same-picture");
    if (gsReference && *gsReference != a && ownIndex != gsReference) add(a, *gsReference, "gs-reference");
    if (fastest && *fastest != a) add(a, *fastest, "fastest-precomputed");
  }
  return out;
}

std::vector<const RatioRow*> wideRatios(const std::vector<RatioRow>& rows, double maxRelative) {
  std::vector<const RatioRow*> wide;
  for (const RatioRow& r : rows)
    if (!(r.ratio.relativeHalfWidth() <= maxRelative)) wide.push_back(&r);
  return wide;
}

namespace {
std::string num(double v) {
  if (std::isnan(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
}  // namespace

std::string ratiosCsv(const std::vector<RatioRow>& rows) {
  std::string s = "case,a,b,ratio,ci_low,ci_high,rounds,coverage,role,headline,load1_start,load1_end\n";
  for (const RatioRow& r : rows)
    s += r.caseName + "," + r.a + "," + r.b + "," + num(r.ratio.median) + "," + num(r.ratio.low) + "," + num(r.ratio.high) + "," +
         std::to_string(r.ratio.n) + "," + num(r.ratio.coverage) + "," + r.role + "," + r.headline + "," + num(r.loadStart.one) + "," +
         num(r.loadEnd.one) + "\n";
  return s;
}

namespace {
bool isGs(const RatioRow& r) { return r.aPlain && r.aPath == Path::kGs; }

std::string line(const RatioRow& r) {
  char s[400];
  char ci[64] = "(too few rounds)", pm[32] = "";
  if (r.ratio.bounded) {
    std::snprintf(ci, sizeof ci, "[%.4g, %.4g]", r.ratio.low, r.ratio.high);
    std::snprintf(pm, sizeof pm, "±%.3g%%", 100 * r.ratio.relativeHalfWidth());
  }
  std::snprintf(s, sizeof s, "%-15s %-28s %-12s %-12s %-20s %7.3fx %-20s %-8s %6zu %6.2f\n", r.headline.empty() ? "-" : r.headline.c_str(),
                r.caseName.c_str(), r.a.c_str(), r.b.c_str(), r.role.c_str(), r.ratio.median, ci, pm, r.ratio.n, r.loadStart.one);
  return s;
}
}  // namespace

std::string ratiosTable(const std::vector<RatioRow>& rows) {
  char head[400];
  std::snprintf(head, sizeof head, "%-15s %-28s %-12s %-12s %-20s %8s %-20s %-8s %6s %6s\n", "headline", "case", "a", "b", "role", "median",
                "95% interval", "±", "rounds", "load1");
  std::string s = "ratios of frame times, median over rounds of the per-round ratio, 95% order-statistic interval:\n";
  s += head;
  for (const RatioRow& r : rows)
    if (!r.headline.empty() && isGs(r) && r.role != "gs-reference") s += line(r);
  s += "\n";
  s += head;
  for (const RatioRow& r : rows)
    if ((r.headline.empty() && isGs(r)) || (!r.headline.empty() && !isGs(r))) s += line(r);
  return s;
}

}  // namespace gsb
