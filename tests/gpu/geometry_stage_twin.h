// The C++ twin of tangent_setup.geom's main() for one corner, in float: the same calls of
// core/tangent_frame.h, in the same order, on the inputs the geometry stage receives
// (no displacement, no placement: positions and normals as uploaded). What the GPU twin
// test (twin_test.cpp) compares the captured frames with, and the ulp measure it uses.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include <gsbump/core/tangent_frame.h>
#include "verify/frame_check.h"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#define GSB_TWIN_CAN_FLUSH 1
#endif

namespace gsb {

// The naive formulation normalises vectors whose squared components may be subnormal,
// which llvmpipe's graphics stages flush to zero (their JIT code runs with FTZ and DAZ
// set; its compute stage keeps subnormals, compute_method_test.cpp); its twin is
// evaluated in the same mode, the SSE control bits FTZ (0x8000) and DAZ (0x0040). The
// robust formulation is written so that flushing changes nothing (safeNormalize's
// scaling), and its twin runs in the CPU's default IEEE mode, keeping subnormals.
class FlushDenormals {
 public:
#ifdef GSB_TWIN_CAN_FLUSH
  explicit FlushDenormals(bool on) : saved_(_mm_getcsr()) {
    if (on) _mm_setcsr(saved_ | 0x8040u);
  }
  ~FlushDenormals() { _mm_setcsr(saved_); }
  static constexpr bool kAvailable = true;

 private:
  unsigned saved_;
#else
  explicit FlushDenormals(bool) {}
  static constexpr bool kAvailable = false;
#endif
};

struct TwinCorner {
  glm::vec3 t, b, n, viewTs;
  int flags = 0;
};

// A twin step changed on purpose, to show the comparison notices (fault injection).
enum class TwinFault {
  kNone,
  kTangentOneUlp,  // the last step rounds T's x one ulp up: the smallest change a twin step can make
};

struct TwinInputs {
  std::array<glm::vec3, 3> p, n;
  std::array<glm::vec2, 3> uv;
  glm::vec3 eye;  // object space, as uploaded (objectSpacePoints)
};

// kilgard: gs-kilgard (else gs); naive: GSB_NAIVE.
inline TwinCorner geometryStageTwin(const TwinInputs& in, int corner, bool kilgard, bool naive, TwinFault fault = TwinFault::kNone) {
  TwinCorner out;
  FrameRows<float> f;
  const glm::vec3 nIn = in.n[std::size_t(corner)];
  if (naive && !kilgard) {
    const TriangleDerivatives<float> d = lengyelTriangle<float>(in.p[0], in.p[1], in.p[2], in.uv[0], in.uv[1], in.uv[2]);
    const glm::vec3 n = normalizeMirror<float>(nIn);
    f = lengyelFrame<float>(n, lengyelTangent<float>(n, d.sdir, d.tdir));
  } else if (naive) {
    const KilgardGradients<float> g = kilgardGradients<float>(in.p[0], in.p[1], in.p[2], in.uv[0], in.uv[1], in.uv[2]);
    f = kilgardFrame<float>(normalizeMirror<float>(nIn), g.cn, g.dn);
  } else {
    const RobustTriangle<float> rt = robustTriangle<float>(in.p[0], in.p[1], in.p[2], in.uv[0], in.uv[1], in.uv[2]);
    if (!kilgard) {
      const RobustCorner<float> rc = robustTangent<float>(nIn, rt);
      f = lengyelFrame<float>(rc.normal, rc.tangent);
      out.flags = rc.flags;
    } else {
      const RobustKilgardCorner<float> kc = robustKilgardFrame<float>(nIn, rt);
      f = kc.rows;
      out.flags = kc.flags;
    }
  }
  out.t = f.t, out.b = f.b, out.n = f.n;
  out.viewTs = toTangentSpace<float>(f, in.eye - in.p[std::size_t(corner)]);
  if (fault == TwinFault::kTangentOneUlp) out.t.x = std::nextafter(out.t.x, INFINITY);
  return out;
}

// |a - b| in ulps of the larger of the two vectors' largest |component|: the error of a
// vector measured against its own size (a component near zero has tiny ulps of its
// own, which say nothing about the vector). 0 when bit-identical, infinity when only
// one side is finite; callers skip corners where both are not finite.
inline double ulpDistance(glm::vec3 a, glm::vec3 b) {
  float m = 0;
  for (int i = 0; i < 3; ++i) m = std::max({m, std::abs(a[i]), std::abs(b[i])});
  if (!std::isfinite(m)) return INFINITY;
  if (m == 0) return 0;
  const double ulp = double(std::nextafter(m, INFINITY)) - double(m);
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(double(a[i]) - double(b[i])) / ulp);
  return d;
}

inline bool allFinite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace gsb
