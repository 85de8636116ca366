// gsbump app: the JSON that `compare --json`, the main job's --json and `stability --json`
// print, through nlohmann::json: strings escaped (a mesh file's name is the scene's),
// non-finite numbers as null. Every field is a member of the structs it is read from
// (app/comparison.h, verify/frame_check.h, verify/reference_shading.h, app/stability.h).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "app/compare_report.h"
#include "check/stability.h"

namespace gsb {

// One scene on one backend: scene, backend, width, height, frame_budget_rad, convention,
// pass, pairs, checks, bump_left_out_draws and, for a mesh file with TANGENTs, authored.
// A reported pair (gs vs mikktspace, ...) adds "reported": true, "corners" (corners,
// compared, no_direction, other_sign, median_deg, p99_deg, max_deg), "budget_fraction"
// (null where infinite) and "pixels_over_budget". Every pair and pixel check carries its
// "verdict" (pass, FAIL, not checked) and what judgePair counted (check/pair_verdict.h):
// covered_pixels, pixels_over_budget, non_finite, not_checked_pixels, blind_pixels,
// blind_share, max_error_over_budget, largest_budget; a conditional pair its
// condition_draws and condition_fails; the run its not_checked list.
nlohmann::json comparisonJson(const CompareRun& run);

// The runs: one run is its own object, more are {"runs": [...], "pass": ...}.
nlohmann::json comparisonJson(const std::vector<CompareRun>& runs);

// The batch (`compare --mesh A B DIR ...`): one array, one object per file in order:
// {"file", "status": "pass"|"FAIL"|"refused", "error" and "message" where refused, "run"
// (comparisonJson) where compared}.
nlohmann::json batchJson(const std::vector<BatchEntry>& entries);

// One row of the stability battery.
nlohmann::json stabilityJson(const StabilityRow& row, Backend backend);

}  // namespace gsb
