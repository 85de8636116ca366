// gsbump core: one frame kernel per convention, the C++ twins of shaders/kernels/*.glsl, and
// the table that maps a convention to its kernel.
//
// A kernel turns a triangle (three positions and texcoords) and one corner's normal into the
// tangent frame of that corner. Each convention has exactly one, with one signature, in GLSL
// (shaders/kernels/<name>.glsl, chosen by the define in its table row through
// shaders/lib/frame_kernel.glsl) and here:
//
//   const FrameKernel& kernel = *frameKernelOf(convention);
//   KernelTriangle<T> tri = kernel.triangle<T>(formulation, p0, p1, p2, w0, w1, w2);
//   KernelCorner<T> c = kernel.corner<T>(normal, tri);   // `normal` as stored (any length)
//
// The C++ twin does the same arithmetic in the same order as the GLSL (tangent_frame.h,
// up_frame.h). The geometry stage (tangent_setup.geom), the compute stage
// (tangent_setup.comp) and the debug views include the GLSL kernel; the reference frames of
// the frame check and the reference shading (src/verify) call this one.
//
// Preconditions: none. Degenerate, NaN or Inf input takes the robust formulation's
// documented fallbacks (flagged); the naive formulation is the published text as written,
// with its own preconditions (tangent_frame.h).
//
// Adding a convention: its GLSL kernel file and define (one line in lib/frame_kernel.glsl), its
// C++ twin and row below, its FrameConvention value and registry row (core/path.h), and its
// error-budget row (src/verify/convention_checks.h).
#pragma once

#include <array>
#include <string_view>
#include <type_traits>

#include <gsbump/core/path.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/up_frame.h>

namespace gsb {

// What the triangle step leaves for its corners. Every kernel uses the fields its
// formulation needs (the naive ones theirs, the robust ones rt) and ignores the others.
template <class T>
struct KernelTriangle {
  Formulation formulation = Formulation::kRobust;
  TriangleDerivatives<T> d{};  // naive Lengyel
  KilgardGradients<T> g{};     // naive Kilgard
  RobustTriangle<T> rt{};      // robust, every kernel
};

// One corner's frame: the rows the fragment stage uses, the tangent with handedness an
// attribute method would upload for them (xyz = rows.t, w = +-1), and FrameFlag bits.
template <class T>
struct KernelCorner {
  FrameRows<T> rows{};
  Vec4<T> tangent{};
  Vec3<T> normal{};  // = rows.n: the unit normal the frame was built around
  int flags = kFlagNone;
};

// kernels/lengyel.glsl: gs and compute.
template <class T>
KernelTriangle<T> lengyelKernelTriangle(Formulation f, Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  KernelTriangle<T> k;
  k.formulation = f;
  if (f == Formulation::kNaive) k.d = lengyelTriangle<T>(p0, p1, p2, w0, w1, w2);
  else k.rt = robustTriangle<T>(p0, p1, p2, w0, w1, w2);
  return k;
}
template <class T>
KernelCorner<T> lengyelKernelCorner(Vec3<T> normal, const KernelTriangle<T>& tri) {
  KernelCorner<T> c;
  if (tri.formulation == Formulation::kNaive) {
    const Vec3<T> n = normalizeMirror(normal);
    c.tangent = lengyelTangent<T>(n, tri.d.sdir, tri.d.tdir);
    c.normal = n;
  } else {
    const RobustCorner<T> rc = robustTangent<T>(normal, tri.rt);
    c.tangent = rc.tangent, c.normal = rc.normal, c.flags = rc.flags;
  }
  c.rows = lengyelFrame<T>(c.normal, c.tangent);
  return c;
}

// kernels/kilgard.glsl: gs-kilgard.
template <class T>
KernelTriangle<T> kilgardKernelTriangle(Formulation f, Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  KernelTriangle<T> k;
  k.formulation = f;
  if (f == Formulation::kNaive) k.g = kilgardGradients<T>(p0, p1, p2, w0, w1, w2);
  else k.rt = robustTriangle<T>(p0, p1, p2, w0, w1, w2);
  return k;
}
template <class T>
KernelCorner<T> kilgardKernelCorner(Vec3<T> normal, const KernelTriangle<T>& tri) {
  KernelCorner<T> c;
  if (tri.formulation == Formulation::kNaive) {
    c.rows = kilgardFrame<T>(normalizeMirror(normal), tri.g.cn, tri.g.dn);
  } else {
    const RobustKilgardCorner<T> kc = robustKilgardFrame<T>(normal, tri.rt);
    c.rows = kc.rows, c.flags = kc.flags;
  }
  c.normal = c.rows.n;
  c.tangent = Vec4<T>(c.rows.t, glm::dot(glm::cross(c.rows.t, c.rows.b), c.rows.n) < T(0) ? T(-1) : T(1));
  return c;
}

// kernels/up.glsl: up (and cpu-up, which uploads this frame's tangent). Robust only: the
// formulation is ignored.
template <class T>
KernelTriangle<T> upKernelTriangle(Formulation, Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  KernelTriangle<T> k;
  k.rt = robustTriangle<T>(p0, p1, p2, w0, w1, w2);
  return k;
}
template <class T>
KernelCorner<T> upKernelCorner(Vec3<T> normal, const KernelTriangle<T>& tri) {
  KernelCorner<T> c;
  const RobustCorner<T> uc = upFrame<T>(normal, tri.rt);
  c.tangent = uc.tangent, c.normal = uc.normal, c.flags = uc.flags;
  c.rows = lengyelFrame<T>(c.normal, c.tangent);
  return c;
}

// One row per convention that has a kernel. Analytic (the surface's own frame, as
// attributes) and derivative (per pixel, from screen-space derivatives) build no frame from a
// triangle and have none.
struct FrameKernel {
  FrameConvention convention;
  std::string_view name;    // "lengyel"
  std::string_view define;  // the GLSL define that selects it (lib/frame_kernel.glsl)
  std::string_view file;    // its GLSL file, relative to shaders/
  bool naive;               // has a naive formulation (`--formulation naive`)
  KernelTriangle<double> (*triangleD)(Formulation, Vec3<double>, Vec3<double>, Vec3<double>, Vec2<double>, Vec2<double>, Vec2<double>);
  KernelTriangle<float> (*triangleF)(Formulation, Vec3<float>, Vec3<float>, Vec3<float>, Vec2<float>, Vec2<float>, Vec2<float>);
  KernelCorner<double> (*cornerD)(Vec3<double>, const KernelTriangle<double>&);
  KernelCorner<float> (*cornerF)(Vec3<float>, const KernelTriangle<float>&);

  // The triangle step in `formulation` (the robust one where the kernel has no naive one).
  template <class T>
  KernelTriangle<T> triangle(Formulation f, Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) const {
    const Formulation used = naive ? f : Formulation::kRobust;
    if constexpr (std::is_same_v<T, double>) return triangleD(used, p0, p1, p2, w0, w1, w2);
    else return triangleF(used, p0, p1, p2, w0, w1, w2);
  }
  template <class T>
  KernelCorner<T> corner(Vec3<T> normal, const KernelTriangle<T>& tri) const {
    if constexpr (std::is_same_v<T, double>) return cornerD(normal, tri);
    else return cornerF(normal, tri);
  }
};

inline constexpr std::array<FrameKernel, 3> kFrameKernels = {{
    {FrameConvention::kLengyel, "lengyel", "GSB_FRAME_LENGYEL", "kernels/lengyel.glsl", true, &lengyelKernelTriangle<double>,
     &lengyelKernelTriangle<float>, &lengyelKernelCorner<double>, &lengyelKernelCorner<float>},
    {FrameConvention::kKilgard, "kilgard", "GSB_FRAME_KILGARD", "kernels/kilgard.glsl", true, &kilgardKernelTriangle<double>,
     &kilgardKernelTriangle<float>, &kilgardKernelCorner<double>, &kilgardKernelCorner<float>},
    {FrameConvention::kUp, "up", "GSB_FRAME_UP", "kernels/up.glsl", false, &upKernelTriangle<double>, &upKernelTriangle<float>,
     &upKernelCorner<double>, &upKernelCorner<float>},
}};

// Whether a convention has a kernel (a bool, not a pointer test: a constant expression under
// every compiler option, -fsanitize=null's kept null checks included).
constexpr bool hasFrameKernel(FrameConvention c) {
  for (const FrameKernel& k : kFrameKernels)
    if (k.convention == c) return true;
  return false;
}

// The kernel of a convention, or nullptr where it has none (analytic, derivative).
constexpr const FrameKernel* frameKernelOf(FrameConvention c) {
  for (const FrameKernel& k : kFrameKernels)
    if (k.convention == c) return &k;
  return nullptr;
}

}  // namespace gsb
