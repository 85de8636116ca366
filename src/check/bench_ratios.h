// gsbump check: the bench's ratios of frame times with 95% intervals (ratios.csv), and the
// machine's load average recorded with each run.
//
// A configuration's methods are timed in rounds: round r draws every method once, in an
// order rotated by r, in one process (check/bench.h). A ratio a/b is taken per round,
// t_a[r] / t_b[r], so the load the two draws of a round share cancels; the ratio reported
// is the median over rounds with the distribution-free interval of verify/median_interval.h
// (docs/results.md says why that interval and not a bootstrap).
//
// Which ratios, per configuration, all picked from the registry (core/path.h) and the
// bench's method list, never by a method's name:
//   same-picture          a against the attribute method its registry row pairs with as
//                         equal (gs -> cpu, up -> cpu-up): the same picture, precomputed
//   gs-reference          a against gs's same-picture method, for every a that is not
//                         already paired with it (one baseline for every method)
//   fastest-precomputed   a against the fastest (lowest median frame time) method whose
//                         upload is indexed per-vertex tangents (smoothVertexTangents,
//                         torusAnalyticTangents: one vertex-stage run per vertex)
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <gsbump/core/path.h>
#include "verify/median_interval.h"

namespace gsb {

struct LoadAverage {
  double one = NAN, five = NAN, fifteen = NAN;  // NaN: /proc/loadavg unreadable
};
LoadAverage readLoadAverage();
std::string loadText(const LoadAverage& l);  // "1.23 0.98 0.75" or "unknown"

// One configuration's frame times: ms[i][r] is method i's frame in round r.
struct RoundTimes {
  std::vector<std::string> names;  // the bench method names
  std::vector<Path> paths;         // their registry rows
  std::vector<bool> plain;         // a registry method as it is (not a diagnostic variant)
  std::vector<std::vector<double>> ms;
  std::size_t rounds() const { return ms.empty() ? 0 : ms[0].size(); }
};

struct RatioRow {
  std::string caseName, headline;  // headline: "geometry-bound", "fragment-bound" or ""
  std::string a, b, role;          // role: same-picture, gs-reference, fastest-precomputed
  Path aPath = Path::kGs;
  bool aPlain = false;             // a is its registry method as it is (not a diagnostic variant)
  MedianInterval ratio;            // of t_a[r] / t_b[r] over rounds
  LoadAverage loadStart, loadEnd;  // of this configuration's timing
};

// Whether an upload is indexed per-vertex tangents (the fastest precomputed kind).
bool uploadsIndexedVertexTangents(Upload u);

// Every ratio of one configuration (order: by method, then role as listed above).
std::vector<RatioRow> configurationRatios(const RoundTimes& t, const std::string& caseName, const std::string& headline);
// The ratios whose interval is wider than ±maxRelative (relativeHalfWidth), or unbounded.
std::vector<const RatioRow*> wideRatios(const std::vector<RatioRow>& rows, double maxRelative);

std::string ratiosCsv(const std::vector<RatioRow>& rows);
// The headline rows first (gs, same-picture and fastest-precomputed), then every gs row
// and every row of a method against its own same-picture path; one fixed-format line each.
std::string ratiosTable(const std::vector<RatioRow>& rows);

}  // namespace gsb
