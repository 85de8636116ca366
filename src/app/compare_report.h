// gsbump app: the report of the main job and `gsbump compare`, as text.
//
// printSummary opens with the verdict, PASS or FAIL on the first line (the exit code says
// the same: 0 or 1), then one line per scene and backend: its verdict, its worst budgeted
// check as a fraction of that check's budget (<= 1 passes), and the convention
// difference that is expected there, named as such ("gs-kilgard vs gs: 31.0° on sheared
// UVs, expected"). printTables (--verbose) adds every pair and every check, with the
// budget that decided each. No line is wider than kMaxColumns (src/app/text.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "check/authored_check.h"
#include "check/comparison.h"
#include "platform/context.h"

namespace gsb {

// One scene on one backend, as the report needs it (the images are not kept).
struct CompareRun {
  std::string scene;
  Backend backend = Backend::kEgl;
  ComparisonReport report;                   // images, references and budgets cleared
  std::vector<AuthoredComparison> authored;  // a mesh file's TANGENTs against gs and cpu
  std::vector<std::size_t> bumpLeftOut;      // draws drawn without bump mapping
  std::string conventionCause;               // "sheared UVs", "smooth normals" or ""
};

// Why Kilgard's frame is not Lengyel's on `surface` (the scene as drawn), where they
// differ by `d`: "sheared UVs" where the directions differ and dP/ds and dP/dt of a
// bump-mapped triangle are half of that angle or more from orthogonal (the torus's flat
// triangles are trapezoid halves, 2.80° from orthogonal; the frames differ there by
// 2.87°); "smooth normals" where the directions agree but the rows do not, because
// Kilgard's D x N and C x N are shorter than 1 wherever the vertex normal leaves the
// face's plane of gradients (a smooth cylinder with a rectangular chart: 0° apart, rows
// |k - l| up to 1 - cos of the normal's tilt); else "".
std::string conventionCause(const Scene& surface, const ConventionDifference& d);

// A run's scene name as printed (one line, at most 20 columns) and the scene column's
// width over the runs.
std::string sceneText(const CompareRun& run);
int sceneWidth(const std::vector<CompareRun>& runs);

void printSummary(const std::vector<CompareRun>& runs, const std::string& outDir);

// One file of `compare --mesh A B DIR ...`: compared (run, scene = the file's path), or
// refused by the loader with its named error (io/errors.h).
struct BatchEntry {
  std::string file;
  std::optional<CompareRun> run;
  std::string refusedName, refusedMessage;
};
struct BatchCounts {
  std::size_t files = 0, passed = 0, failed = 0, refused = 0, notChecked = 0;
};
BatchCounts batchCounts(const std::vector<BatchEntry>& entries);

// The batch's report: the verdict over every file first ("PASS: 41 files, ..."), one line
// per file (pass or FAIL with its worst check and notes, or refused with the error), the
// refusals counted by error name; with `verbose` the full tables of the compared files.
void printBatchSummary(const std::vector<BatchEntry>& entries, const std::string& outDir, bool verbose);
void printTables(const std::vector<CompareRun>& runs);

}  // namespace gsb
