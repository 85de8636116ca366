#include "check/comparison.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>

#include "check/frame_conditions.h"

namespace gsb {
bool ComparisonReport::pass() const {
  return std::all_of(pairs.begin(), pairs.end(), [](const PairResult& p) { return p.pass(); }) &&
         std::all_of(checks.begin(), checks.end(), [](const BudgetCheck& c) { return c.pass(); });
}

std::string BudgetCheck::notCheckedWhy() const {
  if (isFrames) return std::to_string(frames.unbudgeted) + " corners without a finite budget (UV determinant's sign unreliable)";
  return pixels.why();
}

std::vector<std::string> ComparisonReport::notChecked() const {
  std::vector<std::string> out;
  for (const PairResult& p : pairs)
    if (p.verdict() == Verdict::kNotChecked)
      out.push_back(std::string(pathName(p.a)) + ":" + std::string(pathName(p.b)) + ": " + p.judged.why());
  for (const BudgetCheck& c : checks)
    if (c.verdict() == Verdict::kNotChecked) out.push_back(c.name + ": " + c.notCheckedWhy());
  return out;
}

const BudgetCheck* findCheck(const ComparisonReport& r, const std::string& name) {
  for (const BudgetCheck& c : r.checks)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {

// What the gs vertex stage displaced against displaceMesh(): expected equal to the bit
// (src/scene/displacement.h). Reported like a pixel check over corners.
BudgetCheck positionCheck(const std::vector<std::vector<CapturedCorner>>& captured, const Scene& surface) {
  BudgetCheck c;
  c.name = "positions:gs";
  c.isPositions = true;
  PairJudgement& p = c.pixels;
  for (std::size_t d = 0; d < captured.size(); ++d) {
    const Mesh& m = surface.meshes[std::size_t(surface.draws[d].mesh)];
    for (std::size_t k = 0; k < captured[d].size() && k < m.positions.size(); ++k) {
      const glm::vec3 a = captured[d][k].position, b = m.positions[m.indices[k]];
      const double err = glm::length(glm::dvec3(a) - glm::dvec3(b));
      ++p.covered;
      p.meanAbs += err;
      if (!(a == b)) ++p.over, ++p.differing;
      if (!std::isfinite(err)) ++p.nonFinite;
      if (err > p.maxAbs || !std::isfinite(err)) p.maxAbs = err, p.worstX = int(k), p.worstY = int(d);
    }
  }
  if (p.covered) p.meanAbs /= double(p.covered);
  p.maxOverBudget = p.over ? INFINITY : 0.0;
  return c;
}

// The setup a method renders with: the fault and the naive formulation where its row has them.
SetupOptions setupFor(const Method& m, const ComparisonOptions& o) {
  return {m.faults ? o.fault : Fault::kNone, m.naive ? o.formulation : Formulation::kRobust};
}

using Captured = std::vector<std::vector<CapturedCorner>>;

std::string formatNumber(const char* fmt, double x) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}

const Pairing& pairingOf(Path a, Path b) {
  for (const Pairing& p : method(a).pairs)
    if (p.with == b && p.expect != PairExpectation::kNone) return p;
  unsupportedCombination("compare: no registry pairing " + std::string(pathName(a)) + ":" + std::string(pathName(b)));
}

// What addBudgetChecks hands on: each captured method's frames (once, as soon as they are
// read) and the per-pixel pair budget of each convention it shaded a reference for.
struct BudgetOutputs {
  std::function<void(const Method&, const Captured&)> captured;
  std::map<FrameConvention, std::vector<double>> pairBudget;
  std::map<Path, PixelBudget> gpuPair;     // each captured method's pair budget (pairBudgetOf kGpuPair)
  std::optional<PixelBudget> equalFrames;  // from gs's reference (Lengyel, with the cpu generator's term)
};

Status addBudgetChecks(Renderer& renderer, const Scene& scene, const Scene& surface, int width, int height, const ComparisonOptions& o,
                       ComparisonReport& r, BudgetOutputs& out) {
  // The CPU references see the surface the attribute paths draw; the gs paths displace
  // the scene's own meshes on the GPU.
  Result<VisibilityBuffer> vis = renderer.renderVisibility(surface, width, height);
  if (!vis.isOk()) return vis.status();
  // Every method whose frames can be captured, against its own convention's twin.
  for (const Method& m : kMethods) {
    if (!m.capture || !r.images.count(m.id)) continue;
    const SetupOptions setup = setupFor(m, o);
    auto captured = renderer.captureFrames(scene, m.id, setup);
    if (!captured.isOk()) return captured.status();
    out.captured(m, captured.value());
    const std::string name(m.name);
    BudgetCheck frames;
    frames.name = "frames:" + name;
    frames.isFrames = true;
    frames.frames = checkFrames(surface, m.convention, captured.value(), setup.formulation);
    r.checks.push_back(std::move(frames));
    // The vertex stage that displaces is the same for every geometry-stage method: checked once, on gs.
    if (scene.displacement && m.id == Path::kGs) r.checks.push_back(positionCheck(captured.value(), surface));

    const ImageF& img = r.images.at(m.id);
    ReferenceImage ref = shadeReference(surface, m.convention, vis.value(), setup.formulation);
    if (!out.pairBudget.count(m.convention)) out.pairBudget[m.convention] = ref.pairTolerance;
    const PixelBudget pairBudget = pairBudgetOf(ref, BudgetKind::kGpuPair);
    out.gpuPair[m.id] = pairBudget;
    if (m.id == Path::kGs) out.equalFrames = pairBudgetOf(ref, BudgetKind::kEqualFrames);
    // Its attribute twin (the pair expected equal): the per-pixel pair budget.
    for (const Pairing& pairing : m.pairs) {
      if (pairing.expect != PairExpectation::kEqual || !r.images.count(pairing.with)) continue;
      BudgetCheck pc;
      pc.name = "pixels:" + name + ":" + std::string(pathName(pairing.with));
      pc.pixels = judgePair(img, r.images.at(pairing.with), pairBudget);
      r.checkReference[pc.name] = toDouble(r.images.at(pairing.with));
      r.checkBudget[pc.name] = ref.pairTolerance;
      r.checkImage[pc.name] = m.id;
      r.checks.push_back(std::move(pc));
    }
    if (scene.features & kFeatureShadow) {
      // The CPU reference shades without the shadow map; gs against cpu still holds,
      // since both scale light 0 by the same shadow factor (same map, same coordinates).
      r.skippedChecks.push_back("pixels:" + name + ":reference (the reference does not model shadows)");
      continue;
    }
    BudgetCheck rc;
    rc.name = "pixels:" + name + ":reference";
    rc.pixels = judgeAgainst(img, ref.color, pairBudgetOf(ref, BudgetKind::kReference));
    r.checkReference[rc.name] = std::move(ref.color);
    r.checkBudget[rc.name] = std::move(ref.tolerance);
    r.checkImage[rc.name] = m.id;
    r.checks.push_back(std::move(rc));
  }
  return Status::ok();
}

// A reported pair's image difference against the pair budget of a's convention: the
// per-pixel pair budget where the budget checks derived one (the budget of pixels:gs:cpu,
// which bounds an equal pair on its own), else the whole image's channel tolerance. A pixel
// that differs where the budget is zero or not finite makes the fraction infinite.
void measureAgainstBudget(PairResult& p, const ImageF& a, const ImageF& b, const std::vector<double>* pixel) {
  const std::size_t n = a.data.size() / 4;
  for (std::size_t px = 0; px < n; ++px) {
    const double tol = pixel ? (px < pixel->size() ? (*pixel)[px] : 0.0) : p.diff.tolerance;
    double d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(double(a.data[4 * px + std::size_t(c)]) - double(b.data[4 * px + std::size_t(c)])));
    const double f = d == 0 ? 0.0 : std::isfinite(tol) && tol > 0 && std::isfinite(d) ? d / tol : INFINITY;
    if (f > 1) ++p.pixelsOverBudget;
    p.budgetFraction = std::max(p.budgetFraction, f);
  }
}

}  // namespace

Result<PixelBudget> pairBudgetFor(Renderer& renderer, const Scene& scene, Path path, int width, int height, Formulation formulation) {
  const Method& m = method(path);
  if (!m.capture) unsupportedCombination("pairBudgetFor: " + std::string(m.name) + " has no geometry-stage frame to budget");
  const Scene surface = surfaceScene(scene);
  Result<VisibilityBuffer> vis = renderer.renderVisibility(surface, width, height);
  if (!vis.isOk()) return vis.status();
  return pairBudgetOf(shadeReference(surface, m.convention, vis.value(), m.naive ? formulation : Formulation::kRobust),
                      BudgetKind::kGpuPair);
}

Result<ComparisonReport> runComparison(Renderer& renderer, const Scene& scene, int width, int height, const ComparisonOptions& options) {
  ComparisonReport r;
  r.scene = scene.name;
  r.width = width, r.height = height;
  const Scene surface = surfaceScene(scene);
  r.budget = sceneBudget(surface);
  for (const Draw& d : surface.draws) {
    if (!d.bump) continue;
    const ConventionDifference c = kilgardVersusLengyel(surface.meshes[std::size_t(d.mesh)]);
    r.convention.maxTangentDeg = std::max(r.convention.maxTangentDeg, c.maxTangentDeg);
    r.convention.maxBitangentDeg = std::max(r.convention.maxBitangentDeg, c.maxBitangentDeg);
    r.convention.meanTangentDeg = std::max(r.convention.meanTangentDeg, c.meanTangentDeg);
    r.convention.meanBitangentDeg = std::max(r.convention.meanBitangentDeg, c.meanBitangentDeg);
    r.convention.maxRowDifference = std::max(r.convention.maxRowDifference, c.maxRowDifference);
  }
  for (const Method& m : kMethods) {
    if (!(m.available & kInCompare) || !pathAvailable(scene, m.id)) continue;
    Result<ImageF> img = renderer.render(scene, m.id, width, height, setupFor(m, options));
    if (!img.isOk()) return img.status();
    r.images.emplace(m.id, std::move(img.value()));
  }
  // Whether a pair that is equal only under its row's condition meets it, decided per draw
  // from the CPU frames (check/frame_conditions.h); a condition with no test here is an
  // error, never a guess.
  const DrawConditions conditions = drawConditions(surface);
  const auto conditionOf = [&](const Pairing& p) -> const std::vector<DrawCondition>& {
    switch (p.when) {
      case PairCondition::kKilgardIsLengyel: return conditions.kilgardIsLengyel;
      case PairCondition::kSmoothIsCorner: return conditions.smoothIsCorner;
      case PairCondition::kNone: break;
    }
    unsupportedCombination("compare: a pair equal under a condition names no test of it (core/path.h PairCondition)");
  };
  std::map<FrameConvention, SceneBudget> budgets;  // the whole-image tolerance of each convention (statistics only)
  std::vector<std::vector<bool>> expectedDraws;    // per pair: the draws expected equal (empty: every draw)
  for (const Method& m : kMethods)
    for (const Pairing& pairing : m.pairs) {
      if (pairing.expect == PairExpectation::kNone || !r.images.count(m.id) || !r.images.count(pairing.with)) continue;
      const Method& b = method(pairing.with);
      PairResult pr;
      pr.a = m.id, pr.b = b.id, pr.condition = pairing.condition;
      pr.reported = pairing.expect == PairExpectation::kReported;
      pr.expectEqual = pairing.expect == PairExpectation::kEqual;
      std::vector<bool> expected;
      if (pairing.expect == PairExpectation::kEqualUnderCondition) {
        const std::vector<DrawCondition>& cond = conditionOf(pairing);
        const bool rows = pairing.when == PairCondition::kKilgardIsLengyel;
        expected.assign(surface.draws.size(), true);
        for (std::size_t d = 0; d < surface.draws.size(); ++d) {
          if (!surface.draws[d].bump) continue;
          ++pr.conditionDraws;
          if (cond[d].holds) continue;
          expected[d] = false;
          pr.conditionFails.push_back(drawLabel(surface, d) + " (" +
                                      (rows ? formatNumber("rows %.2g apart", cond[d].worst)
                                            : formatNumber("tangents %.2g deg apart", cond[d].worst * 180.0 / 3.14159265358979323846)) +
                                      ", triangle " + std::to_string(cond[d].worstTriangle) + ")");
        }
        pr.expectEqual = pr.conditionDraws == 0 || pr.conditionFails.size() < pr.conditionDraws;
        if (!pr.expectEqual) expected.clear(), pr.conditionFails.clear();  // a convention difference on every draw: judged whole
      }
      if (!budgets.count(m.convention)) budgets[m.convention] = sceneBudget(surface, m.convention);
      pr.diff = compareImages(r.images.at(m.id), r.images.at(b.id), budgets.at(m.convention).channelTolerance);
      r.pairs.push_back(pr);
      expectedDraws.push_back(std::move(expected));
    }
  // The reported pairs' corner frames: each reference's once, a captured method's from the
  // capture the budget checks make (or one of its own without them).
  std::map<Path, MethodCorners> references;
  std::map<std::pair<Path, Path>, CornerAgreement> agreement;
  const auto agree = [&](const Method& m, const Captured* captured) {
    for (const PairResult& p : r.pairs) {
      if (!p.reported || p.a != m.id) continue;
      const Method& ref = method(p.b);
      if (ref.capture) unsupportedCombination("compare: a captured reference (" + std::string(ref.name) + ")");
      if (!references.count(ref.id)) references[ref.id] = methodCorners(ref, surface, setupFor(ref, options).formulation, nullptr, scene);
      agreement[{p.a, p.b}] = compareCorners(methodCorners(m, surface, setupFor(m, options).formulation, captured, scene),
                                             references.at(ref.id));
    }
  };
  BudgetOutputs outputs{[&](const Method& m, const Captured& c) { agree(m, &c); }, {}, {}, std::nullopt};
  if (options.budgetChecks)
    if (Status st = addBudgetChecks(renderer, scene, surface, width, height, options, r, outputs); !st) return st;
  // Every pair judged by the one rule of check/pair_verdict.h against the per-pixel budget
  // its expectation calls for: the geometry stage against its twin (the pair budget of the
  // captured side), two conventions under their condition (equal frames), and a pair that
  // differs by design against gs's pair budget (reported as differing where it does).
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    PairResult& p = r.pairs[i];
    if (p.reported) continue;
    const PixelBudget* budget = nullptr;
    const auto pair = [&](Path path) { return outputs.gpuPair.count(path) ? &outputs.gpuPair.at(path) : nullptr; };
    const PairExpectation expect = pairingOf(p.a, p.b).expect;
    if (expect == PairExpectation::kEqual) budget = pair(p.a) ? pair(p.a) : pair(p.b), p.budgetName = "pixel pair";
    else if (expect == PairExpectation::kEqualUnderCondition && outputs.equalFrames)
      budget = &*outputs.equalFrames, p.budgetName = "equal frames";
    else budget = pair(Path::kGs), p.budgetName = "pixel pair";
    PixelBudget whole;
    if (!budget) {  // no visibility buffer: the whole image's channel tolerance at every pixel, every pixel covered
      whole.width = width, whole.height = height;
      whole.budget.assign(std::size_t(width) * std::size_t(height), p.diff.tolerance);
      whole.draw.assign(whole.budget.size(), 0);
      budget = &whole, p.budgetName = "image";
    }
    p.judged = judgePair(r.images.at(p.a), r.images.at(p.b), *budget, budget == &whole ? std::vector<bool>{} : expectedDraws[i]);
  }
  for (PairResult& p : r.pairs) {
    if (!p.reported) continue;
    const Method& m = method(p.a);
    if (!agreement.count({p.a, p.b})) {
      Result<Captured> captured = m.capture ? renderer.captureFrames(scene, m.id, setupFor(m, options)) : Captured{};
      if (!captured.isOk()) return captured.status();
      agree(m, m.capture ? &captured.value() : nullptr);
    }
    p.corners = agreement.at({p.a, p.b});
    const auto pixel = outputs.pairBudget.find(m.convention);
    measureAgainstBudget(p, r.images.at(p.a), r.images.at(p.b), pixel == outputs.pairBudget.end() ? nullptr : &pixel->second);
  }
  return r;
}

}  // namespace gsb
