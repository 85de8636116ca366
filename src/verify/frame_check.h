// gsbump core: checking the frames a geometry shader emitted against the C++ twins in
// double precision, corner by corner, against the per-triangle budget of
// verify/error_budget.h.
//
// Every corner's T, B, N and its tangent-space light and view vectors are compared.
// A corner is over budget when, for any of them, |gpu - reference| exceeds
//   frame vectors:       frameAngle                         (|T|, |B|, |N| <= 1)
//   light/view vectors:  (frameAngle + (kDotUlps + 1) u) * |light - P|
// The report gives angle statistics in degrees for people and the worst triangles with
// their UV-Jacobian condition number, so a large error can be traced to its cause.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <gsbump/core/tangent_frame.h>
#include "scene/scene.h"

namespace gsb {

// The convention of a method is its registry row's (core/path.h, Method::convention); the
// frames of the geometry stage exist for kLengyel, kKilgard and kUp. referenceCorners
// and checkFrames of any other convention are a programming error: the caller checks
// Method::capture first (they abort naming the convention).

// What the geometry stage emitted for one triangle corner (captured as float).
struct CapturedCorner {
  glm::vec3 t, b, n, viewTs;
  std::array<glm::vec3, kMaxLights> lightTs{};
  int flags = 0;             // FrameFlag bits (robust formulation)
  glm::vec3 position{0.0f};  // the corner as the geometry stage received it (displaced when the scene is)
};

// The same quantities from the C++ twins in double, from the same float inputs
// (positions, normals, texcoords, object-space light and eye positions).
struct ReferenceCorner {
  glm::dvec3 t, b, n, viewTs;
  std::array<glm::dvec3, kMaxLights> lightTs{};
  std::array<double, kMaxLights> lightLength{};  // |light - P|
  double viewLength = 0;                         // |eye - P|
  int flags = 0;
};
// 3 per triangle, in index order. Lengyel and Kilgard use `formulation`: robust
// (robustTangent, robustKilgardFrame, with their FrameFlag bits) or naive (as published);
// up has the robust one only (upFrame, core/up_frame.h). A draw without bump mapping
// (Draw::bump false) has the flat frame (flatFrame) whatever the convention, as the
// renderer draws it on every path.
std::vector<ReferenceCorner> referenceCorners(const Scene& scene, const Draw& draw, FrameConvention convention,
                                              Formulation formulation = Formulation::kRobust);

struct AngleStats {
  double maxDeg = 0, meanDeg = 0, p99Deg = 0;
};

struct WorstTriangle {
  int draw = 0;
  std::size_t triangle = 0;
  double errorOverBudget = 0;  // max over its corners and vectors
  double tangentDeg = 0;       // max tangent angle over its corners
  double condition = 0;        // UV-Jacobian condition number
  double alpha = 0;            // cancellation ratio
};

struct FrameCheckReport {
  std::size_t corners = 0;
  AngleStats tangent, bitangent, normal, light, view;
  std::size_t handednessMismatches = 0;
  std::size_t flagMismatches = 0;  // corners where the GPU took another fallback than the CPU
  // No fallback is silent: corners per fallback (FrameFlag bits as the GPU reported them)
  // and the first triangles that took one.
  std::map<int, std::size_t> fallbackCorners;
  struct Fallback {
    int draw;
    std::size_t triangle;
    int flags;
  };
  std::vector<Fallback> fallbackTriangles;  // up to 16, in draw and triangle order
  std::size_t nonFinite = 0;
  std::size_t cornersOverBudget = 0;
  // Corners whose frame budget is no bound at all (the triangle's det sign is unreliable:
  // pi, more than two unit vectors can differ by): their vectors and handedness are not
  // compared, and the check says "not checked" with their count.
  std::size_t unbudgeted = 0;
  double maxErrorOverBudget = 0;
  std::vector<WorstTriangle> worst;  // up to 5, largest error/budget first
  std::string firstFailure;          // "draw 0 triangle 12 corner 1: bitangent off by 180.000 deg (budget 1.4e-06 rad)"
  bool pass() const { return cornersOverBudget == 0 && handednessMismatches == 0 && nonFinite == 0 && flagMismatches == 0; }
};

// `captured[d]` holds 3 corners per triangle of scene.draws[d].
FrameCheckReport checkFrames(const Scene& scene, FrameConvention convention, const std::vector<std::vector<CapturedCorner>>& captured,
                             Formulation formulation = Formulation::kRobust);

}  // namespace gsb
