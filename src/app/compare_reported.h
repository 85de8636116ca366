// gsbump app: the report of the pairs the method registry marks reported against a
// reference (PairExpectation::kReported: gs, gs-kilgard, cpu and cpu-smooth against
// mikktspace), as text. Never part of the verdict: the PASS/FAIL line and the exit code
// ignore them.
//
// reportedSummary: per reference, a heading and one row per method compared with it, the
// worst over the runs of each figure (angles in degrees over the corners where both give a
// direction; corners of the other handedness; corners where one gives no direction; the
// largest image difference over the pair budget); the default report prints it after the
// run lines:
//   against mikktspace, the baked frames (reported, not checked; worst of 5 runs):
//     method       T median°   T p99°   T max° other sign no direction shading/budget
//     gs               1.990    2.813    2.813          0            0           68.4
// printReportedTable (--verbose): one row per run and pair with every figure. No line is
// wider than kMaxColumns (src/app/text.h).
#pragma once

#include <string>
#include <vector>

#include "app/compare_report.h"

namespace gsb {

std::vector<std::string> reportedSummary(const std::vector<CompareRun>& runs);
void printReportedTable(const std::vector<CompareRun>& runs);

}  // namespace gsb
