#include "app/report_json.h"

#include <algorithm>

namespace gsb {
namespace {

using nlohmann::json;

json angles(const AngleStats& a) { return {{"max_deg", a.maxDeg}, {"mean_deg", a.meanDeg}, {"p99_deg", a.p99Deg}}; }

// What judgePair counted (check/pair_verdict.h), in a pair's or a pixel check's object.
void judgementJson(json& j, const PairJudgement& p) {
  j["covered_pixels"] = p.covered;
  j["pixels_over_budget"] = p.over;
  j["non_finite"] = p.nonFinite;
  j["not_checked_pixels"] = p.unbudgeted;  // differ where no finite budget exists
  j["edge_pixels"] = p.edge;               // over budget on a triangle edge (coverage may differ)
  j["blind_pixels"] = p.blind;             // budget over 1/255
  j["blind_share"] = p.blindShare();
  j["max_error_over_budget"] = p.maxOverBudget;
  j["largest_budget"] = p.largestBudget;
}

json pairJson(const PairResult& p) {
  const auto rgba = [](const std::array<double, 4>& a) { return json::array({a[0], a[1], a[2], a[3]}); };
  json j = {{"a", std::string(pathName(p.a))},     {"b", std::string(pathName(p.b))}, {"expect_equal", p.expectEqual},
            {"verdict", verdictName(p.verdict())}, {"max_abs", rgba(p.diff.maxAbs)},  {"mean_abs", rgba(p.diff.meanAbs)},
            {"tolerance", p.judged.largestBudget}, {"budget", p.budgetName}};
  judgementJson(j, p.judged);
  j["excluded_pixels"] = p.judged.excluded;
  if (p.conditionDraws) {
    j["condition_draws"] = p.conditionDraws;
    j["condition_fails"] = p.conditionFails;
  }
  return j;
}

// A pair the registry reports against a reference (gs vs mikktspace): the pair's fields,
// "reported": true, its corner statistics and its image difference over the pair budget.
json reportedPairJson(const PairResult& p) {
  const CornerAgreement& c = p.corners;
  json j = pairJson(p);
  j["reported"] = true;
  j["corners"] = {{"corners", c.corners},      {"compared", c.compared},    {"no_direction", c.noDirection},
                  {"other_sign", c.otherSign}, {"median_deg", c.medianDeg}, {"p99_deg", c.p99Deg},
                  {"max_deg", c.maxDeg}};
  j["budget_fraction"] = p.budgetFraction;
  j["pixels_over_budget"] = p.pixelsOverBudget;
  return j;
}

json frameCheckJson(const BudgetCheck& c) {
  const FrameCheckReport& f = c.frames;
  json worst = json::array(), fallbacks = json::array();
  for (const WorstTriangle& w : f.worst)
    worst.push_back({{"draw", w.draw},
                     {"triangle", w.triangle},
                     {"error_over_budget", w.errorOverBudget},
                     {"tangent_deg", w.tangentDeg},
                     {"condition", w.condition},
                     {"alpha", w.alpha}});
  for (const auto& t : f.fallbackTriangles)
    fallbacks.push_back({{"draw", t.draw}, {"triangle", t.triangle}, {"fallback", frameFlagNames(t.flags)}});
  return {{"name", c.name},
          {"pass", c.pass()},
          {"verdict", verdictName(c.verdict())},
          {"corners", f.corners},
          {"not_checked_corners", f.unbudgeted},
          {"corners_over_budget", f.cornersOverBudget},
          {"max_error_over_budget", f.maxErrorOverBudget},
          {"handedness_mismatches", f.handednessMismatches},
          {"non_finite", f.nonFinite},
          {"tangent", angles(f.tangent)},
          {"bitangent", angles(f.bitangent)},
          {"normal", angles(f.normal)},
          {"light", angles(f.light)},
          {"view", angles(f.view)},
          {"worst_triangles", worst},
          {"fallback_triangles", fallbacks},
          {"flag_mismatches", f.flagMismatches}};
}

json pixelCheckJson(const BudgetCheck& c) {
  const PairJudgement& p = c.pixels;
  json j = {{"name", c.name},      {"pass", c.pass()},      {"verdict", verdictName(c.verdict())},
            {"max_abs", p.maxAbs}, {"mean_abs", p.meanAbs}, {"worst_pixel", json::array({p.worstX, p.worstY})}};
  judgementJson(j, p);
  return j;
}

json authoredJson(const AuthoredComparison& c) {
  return {{"method", c.method},
          {"corners", c.corners},
          {"max_deg", c.maxDeg},
          {"mean_deg", c.meanDeg},
          {"p95_deg", c.p95Deg},
          {"handedness_mismatches", c.handednessMismatches},
          {"uv_fallback_corners", c.flaggedCorners}};
}

}  // namespace

json comparisonJson(const CompareRun& run) {
  const ComparisonReport& r = run.report;
  json j = {{"scene", run.scene},
            {"backend", std::string(backendName(run.backend))},
            {"width", r.width},
            {"height", r.height},
            {"frame_budget_rad", r.budget.maxFrameAngle},
            {"convention",
             {{"tangent_max_deg", r.convention.maxTangentDeg},
              {"tangent_mean_deg", r.convention.meanTangentDeg},
              {"bitangent_max_deg", r.convention.maxBitangentDeg},
              {"bitangent_mean_deg", r.convention.meanBitangentDeg},
              {"row_max_difference", r.convention.maxRowDifference}}},
            {"pass", r.pass()},
            {"not_checked", r.notChecked()},
            {"pairs", json::array()},
            {"checks", json::array()},
            {"skipped_checks", r.skippedChecks},
            // The draws drawn without bump mapping (parts without texcoords): every path
            // shades them with the same variant, and the pixel checks cover them.
            {"bump_left_out_draws", run.bumpLeftOut}};
  for (const PairResult& p : r.pairs) j["pairs"].push_back(p.reported ? reportedPairJson(p) : pairJson(p));
  for (const BudgetCheck& c : r.checks) j["checks"].push_back(c.isFrames ? frameCheckJson(c) : pixelCheckJson(c));
  if (!run.authored.empty()) {
    j["authored"] = json::array();
    for (const AuthoredComparison& c : run.authored) j["authored"].push_back(authoredJson(c));
  }
  return j;
}

json comparisonJson(const std::vector<CompareRun>& runs) {
  if (runs.size() == 1) return comparisonJson(runs.front());
  json all = json::array();
  for (const CompareRun& run : runs) all.push_back(comparisonJson(run));
  const bool pass = std::all_of(runs.begin(), runs.end(), [](const CompareRun& r) { return r.report.pass(); });
  return {{"runs", all}, {"pass", pass}};
}

json batchJson(const std::vector<BatchEntry>& entries) {
  json all = json::array();
  for (const BatchEntry& e : entries) {
    json j = {{"file", e.file}};
    if (e.run) {
      j["status"] = e.run->report.pass() ? "pass" : "FAIL";
      j["run"] = comparisonJson(*e.run);
    } else {
      j["status"] = "refused";
      j["error"] = e.refusedName;
      j["message"] = e.refusedMessage;
    }
    all.push_back(std::move(j));
  }
  return all;
}

json stabilityJson(const StabilityRow& r, Backend b) {
  const auto flags = [](int f) { return f < 0 ? std::string("-") : frameFlagNames(f); };
  return {{"case", r.caseName},
          {"backend", std::string(backendName(b))},
          {"path", std::string(pathName(r.path))},
          {"formulation", r.formulation == Formulation::kRobust ? "robust" : "naive"},
          {"condition", r.condition},
          {"expected_fallback", flags(r.expectedFlags)},
          {"gs_fallback", flags(r.gsFlags)},
          {"cpu_fallback", flags(r.cpuFlags)},
          {"gs_error_deg", r.gsErrorDeg},
          {"cpu_error_deg", r.cpuErrorDeg},
          {"input_error_deg", r.inputErrorDeg},
          {"error_over_budget", r.maxErrorOverBudget},
          {"nan_frames_gs", r.nanFramesGs},
          {"nan_frames_cpu", r.nanFramesCpu},
          {"nan_pixels_gs", r.nanPixelsGs},
          {"nan_pixels_cpu", r.nanPixelsCpu},
          {"changed_pixels_gs", r.changedPixelsGs},
          {"changed_pixels_cpu", r.changedPixelsCpu},
          {"verdict", r.verdict}};
}

}  // namespace gsb
