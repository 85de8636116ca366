// gsbump check: how far one method's tangent frames are from a reference method's, corner
// by corner: what `compare` reports for the pairs the method registry marks
// PairExpectation::kReported (core/path.h), gs, gs-kilgard, cpu and cpu-smooth against
// mikktspace, the frames tangent-space normal maps are baked against. Report only, never a
// pass/fail: the methods differ from the reference by design.
//
// A method's corner frames (MethodCorners), per bump-mapped draw of the surface scene
// (surfaceScene: displaced and placed as drawn), one per triangle corner in index order:
//   - a captured method (gs, gs-kilgard, up): what its geometry stage emitted (transform
//     feedback, Renderer::captureFrames), so an injected fault shows; the handedness is
//     sign(dot(cross(N, T), B)) of the emitted rows;
//   - an attribute method: its CPU generator (attributeTangents, core/method_tangents.h;
//     per-vertex tangents taken at each corner's vertex), w as uploaded; mikktspace through
//     mikkTangents with its corner flags.
// A corner has "no direction" where the method found no texture direction there: the
// basis-from-normal or unperturbed fallback (FrameFlag), MikkTSpace's default frame
// (kMikkDefault), or a tangent that is not finite (naive formulation).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/path.h>
#include <gsbump/core/tangent_frame.h>
#include "scene/scene.h"
#include "verify/frame_check.h"

namespace gsb {

struct CornerAgreement {
  std::size_t corners = 0;                       // triangle corners of the bump-mapped draws
  std::size_t compared = 0;                      // both give a direction: the angles and signs below are over these
  std::size_t noDirection = 0;                   // one side or both gives none (left out of the angles and signs)
  std::size_t otherSign = 0;                     // compared corners whose handedness (w) differs
  double medianDeg = 0, p99Deg = 0, maxDeg = 0;  // angle between the two unit tangents, degrees
};

struct CornerFrame {
  glm::vec3 t{0.0f};  // the tangent as the method gives it
  float w = 1.0f;     // handedness, +1 or -1
  bool direction = false;
};

// Per draw of `surface` (empty for a draw without bump mapping), per corner in index order.
using MethodCorners = std::vector<std::vector<CornerFrame>>;

// The frames of `m`: from `captured` (Renderer::captureFrames of `surface`'s scene, one
// vector per draw) where the method is captured, else from its CPU generator. A method with
// neither (a per-pixel frame) has no corner frames: unsupportedCombination. The carried
// frames (mikk-carried) are built from `scene`'s bind shapes and poses, the scene
// `surface` was made from (surfaceScene), draw for draw.
MethodCorners methodCorners(const Method& m, const Scene& surface, Formulation formulation,
                            const std::vector<std::vector<CapturedCorner>>* captured, const Scene& scene);

// `a` against the reference `ref` (same surface, same layout).
CornerAgreement compareCorners(const MethodCorners& a, const MethodCorners& ref);

// True for a method with corner frames (captured or attribute); the registry requires it of
// a reported pair's method, and an attribute method as its reference (core/path.h).
constexpr bool hasCornerFrames(const Method& m) { return m.capture || m.stage == SetupStage::kAttribute; }

}  // namespace gsb
