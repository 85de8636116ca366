#include "check/comparison.h"

#include <algorithm>
#include <functional>

namespace gsb {
namespace {

// Largest angle (radians) between the smooth per-vertex tangent and the per-corner one.
double smoothVersusCorner(const Scene& scene) {
  double worst = 0;
  for (const Draw& d : scene.draws) {
    if (!d.bump) continue;
    const Mesh& m = scene.meshes[std::size_t(d.mesh)];
    const std::vector<glm::vec4> corner = cornerTangents(m), smooth = smoothVertexTangents(m);
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
      const glm::vec4 a = corner[c], b = smooth[m.indices[c]];
      worst = std::max(worst, a.w != b.w ? 3.14159 : angleDegrees(glm::dvec3(a), glm::dvec3(b)) * 3.14159265358979 / 180.0);
    }
  }
  return worst;
}

}  // namespace

bool ComparisonReport::pass() const {
  return std::all_of(pairs.begin(), pairs.end(), [](const PairResult& p) { return p.pass(); }) &&
         std::all_of(checks.begin(), checks.end(), [](const BudgetCheck& c) { return c.pass(); });
}

const BudgetCheck* findCheck(const ComparisonReport& r, const std::string& name) {
  for (const BudgetCheck& c : r.checks)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {

// What the gs vertex stage displaced against displaceMesh(): expected equal to the bit
// (src/core/displacement.h). Reported like a pixel check over corners.
BudgetCheck positionCheck(const std::vector<std::vector<CapturedCorner>>& captured, const Scene& surface) {
  BudgetCheck c;
  c.name = "positions:gs";
  c.isPositions = true;
  PixelCheck& p = c.pixels;
  for (std::size_t d = 0; d < captured.size(); ++d) {
    const Mesh& m = surface.meshes[std::size_t(surface.draws[d].mesh)];
    for (std::size_t k = 0; k < captured[d].size() && k < m.positions.size(); ++k) {
      const glm::vec3 a = captured[d][k].position, b = m.positions[m.indices[k]];
      const double err = glm::length(glm::dvec3(a) - glm::dvec3(b));
      ++p.covered;
      p.meanAbs += err;
      if (!(a == b)) ++p.pixelsOverBudget;
      if (!std::isfinite(err)) ++p.nonFinite;
      if (err > p.maxAbs || !std::isfinite(err)) p.maxAbs = err, p.worstX = int(k), p.worstY = int(d);
    }
  }
  if (p.covered) p.meanAbs /= double(p.covered);
  p.maxErrorOverBudget = p.pixelsOverBudget ? INFINITY : 0.0;
  return c;
}

// The setup a method renders with: the fault and the naive formulation where its row has them.
SetupOptions setupFor(const Method& m, const ComparisonOptions& o) {
  return {m.faults ? o.fault : Fault::kNone, m.naive ? o.formulation : Formulation::kRobust};
}

using Captured = std::vector<std::vector<CapturedCorner>>;

// What addBudgetChecks hands on: each captured method's frames (once, as soon as they are
// read) and the per-pixel pair budget of each convention it shaded a reference for.
struct BudgetOutputs {
  std::function<void(const Method&, const Captured&)> captured;
  std::map<FrameConvention, std::vector<double>> pairBudget;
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
    // Its attribute twin (the pair expected equal): the per-pixel pair budget.
    for (const Pairing& pairing : m.pairs) {
      if (pairing.expect != PairExpectation::kEqual || !r.images.count(pairing.with)) continue;
      BudgetCheck pc;
      pc.name = "pixels:" + name + ":" + std::string(pathName(pairing.with));
      pc.pixels = checkPixels(img, r.images.at(pairing.with), ref.pairTolerance);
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
    rc.pixels = checkPixels(img, ref.color, ref.tolerance);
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
  p.perPixelBudget = p.perPixelOnly = pixel != nullptr;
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
  // Kilgard's rows equal Lengyel's as vectors, not only in direction (ConventionDifference):
  // for near-unit rows |k - l| is, to first order, the hypotenuse of the angle between them
  // (radians) and their length difference, each of which moves a tangent-space vector by
  // that fraction, so the frame budget in radians bounds it as it bounds an angle.
  const bool kilgardIsLengyel = r.convention.maxRowDifference <= r.budget.maxFrameAngle;
  const bool smoothIsCorner = smoothVersusCorner(surface) <= r.budget.maxFrameAngle;
  // Whether a pair that is equal only under its row's condition meets it here, decided
  // from the CPU frames; a condition with no test here is an error, never a guess.
  const auto conditionHolds = [&](const Method& a, const Method& b) {
    if (a.convention == FrameConvention::kKilgard && b.convention == FrameConvention::kLengyel) return kilgardIsLengyel;
    if (a.upload == Upload::kVertexTangents && b.upload == Upload::kCornerTangents) return smoothIsCorner;
    unsupportedCombination("compare: no test for the condition of pair " + std::string(a.name) + ":" + std::string(b.name));
  };
  std::map<FrameConvention, SceneBudget> budgets;  // the pair budget of each convention (gs:cpu's derivation)
  for (const Method& m : kMethods)
    for (const Pairing& pairing : m.pairs) {
      if (pairing.expect == PairExpectation::kNone || !r.images.count(m.id) || !r.images.count(pairing.with)) continue;
      const Method& b = method(pairing.with);
      const bool expectEqual = pairing.expect == PairExpectation::kEqual ||
                               (pairing.expect == PairExpectation::kEqualUnderCondition && conditionHolds(m, b));
      if (!budgets.count(m.convention)) budgets[m.convention] = sceneBudget(surface, m.convention);
      PairResult pr;
      pr.a = m.id, pr.b = b.id, pr.expectEqual = expectEqual, pr.condition = pairing.condition;
      pr.diff = compareImages(r.images.at(m.id), r.images.at(b.id), budgets.at(m.convention).channelTolerance);
      pr.reported = pairing.expect == PairExpectation::kReported;
      r.pairs.push_back(pr);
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
      if (!references.count(ref.id)) references[ref.id] = methodCorners(ref, surface, setupFor(ref, options).formulation, nullptr);
      agreement[{p.a, p.b}] = compareCorners(methodCorners(m, surface, setupFor(m, options).formulation, captured), references.at(ref.id));
    }
  };
  BudgetOutputs outputs{[&](const Method& m, const Captured& c) { agree(m, &c); }, {}};
  if (options.budgetChecks) {
    if (Status st = addBudgetChecks(renderer, scene, surface, width, height, options, r, outputs); !st) return st;
    // The whole-image gs:cpu (and up:cpu-up) tolerance assumes both paths sample the textures at the same
    // texcoords; llvmpipe interpolates the geometry stage's outputs and the vertex stage's
    // differently at some sizes (1e-6 apart at 384x384 on the sheared plane), which can
    // move a quantised filter weight by one step. Where the per-pixel pair budget allows
    // that (TexelSample::pairError), it is the pixel's tolerance.
    for (PairResult& p : r.pairs) {
      const auto budget = r.checkBudget.find("pixels:" + std::string(pathName(p.a)) + ":" + std::string(pathName(p.b)));
      if (budget == r.checkBudget.end()) continue;
      const ImageF &a = r.images.at(p.a), &b = r.images.at(p.b);
      // Where the whole-image bound is unbounded (lengthRatio: a coarse mesh whose corner
      // normals spread so far that the light may vanish between them), the per-pixel
      // budget alone decides; the reported tolerance is then its largest value.
      const bool wholeImage = std::isfinite(p.diff.tolerance);
      std::int64_t over = 0;
      double largest = 0;
      for (std::size_t px = 0; px < budget->second.size(); ++px) {
        const double tol = wholeImage ? std::max(p.diff.tolerance, budget->second[px]) : budget->second[px];
        if (!wholeImage && !std::isfinite(tol)) {  // no bound at all: cannot be vouched for
          ++over;
          continue;
        }
        largest = std::max(largest, budget->second[px]);
        if (wholeImage && budget->second[px] > p.diff.tolerance) p.perPixelRaised = true;
        for (int c = 0; c < 3; ++c)
          if (std::abs(double(a.data[4 * px + std::size_t(c)]) - double(b.data[4 * px + std::size_t(c)])) > tol) {
            ++over;
            break;
          }
      }
      p.diff.pixelsOverTolerance = over;
      p.perPixelBudget = true;
      p.perPixelOnly = !wholeImage;
      if (!wholeImage) p.diff.tolerance = largest;
    }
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
