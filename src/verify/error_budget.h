// gsbump core: how far the float32 geometry-shader frame and the double CPU frame may
// differ, derived from IEEE float32 rounding (u = 2^-24). docs/equivalence.md holds
// the derivation; the constants below are its terms, named as there.
//
// Per triangle, the angular error of the geometry shader's frame is bounded by
//   dtheta_gs = u * (3*alpha + kFrameOps) / sinGs
// where alpha = max over sdir, tdir of the cancellation ratio of Lengyel's numerator,
// e.g. alpha_s = (|t2||e1| + |t1||e2|) / |t2*e1 - t1*e2| (1 when nothing cancels,
// large when the two terms nearly cancel), and sinGs = min over corners of the sine of
// the angle between dP/ds (or dP/dt) and the vertex normal (the amplification of
// Gram-Schmidt, and of Kilgard's cross products with N).
// The CPU frame (double, rounded once to float, B rebuilt in the vertex shader) adds
// kCpuFrameUlps * u. The sign of det = s1*t2 - s2*t1 decides the direction of T; its
// relative error is at most u*(3*(|s1 t2| + |s2 t1|)/|det| + 1), and where that reaches 1
// the frame may be flipped by 180 degrees: such a triangle has no finite budget.
//
// A tangent-space light or view vector then differs by
//   eps = (dtheta_gs + dtheta_cpu + (kDotUlps + kInterpUlps)*u) * rho
// relative to its length at the pixel, where rho = max corner length / (distance of the
// light or eye from the triangle, less what differing corner frames can shorten the
// interpolated vector by): lengthRatio() in the .cpp, docs/equivalence.md sec. 2. Normalising doubles it (|d(x/|x|)| <= 2|dx|/|x|), and
// the shading of shaders/lib/shading.glsl changes per channel by at most
//   sum_k lightColor_k * 2 * (epsL_k*(1 + spec + spec*p) + epsV*spec*p)   (first order)
// plus 2 * kShadeUlps * u for the rounding of the fragment code itself.
#pragma once

#include <array>
#include <vector>

#include <gsbump/core/tangent_frame.h>
#include "scene/scene.h"

namespace gsb {

constexpr double kUnitRoundoff = 1.0 / 16777216.0;  // 2^-24
constexpr double kFrameOps = 10.0;                  // numerator(2), normalise(2), projection(3), cross(2), margin(1)
constexpr double kCpuFrameUlps = 6.0;               // round-to-float(0.5) + cross in the VS(2) + normalise input N(2) + margin
constexpr double kDotUlps = 6.0;                    // two 3-term dot products (gamma_3 each)
constexpr double kShadeUlps = 24.0;                 // normalise l, v, h, n; 3 dots; pow; sums (per path)
constexpr double kInterpUlps = 8.0;                 // varying interpolation (plane equation + perspective divide),
                                                    // times (1 + the triangle's screen-space sliver factor)
// GLSL 4.50 sec. 4.7.1: pow(x, y) is "inherited from exp2(y * log2(x))", and log2 has an
// absolute error of up to 2^-21 for x in [0.5, 2]. For the highlight x = n.h near 1 this
// moves y*log2(x) by y * 2^-21, i.e. the result by a relative ln(2) * y * 2^-21, plus
// exp2's own (3 + 2|y log2 x|) ulp. Far more than u: for shininess 32 it is 1.0e-5.
constexpr double kLog2AbsError = 1.0 / 2097152.0;  // 2^-21
double powRelativeError(double x, double y);

// The 'tangent = up' frame (core/up_frame.h) in place of dtheta_gs:
//   dtheta_up = u * (kUpNormalUlps / sinUp + kUpFrameOps)
// cross(up, N) is exact given N, so only N's own rounding (normalising the vertex normal:
// a 3-term dot, inversesqrt's 2 ulp, the product) is amplified, by 1/sinUp with
// sinUp = min over corners of |cross(axis, N)| (axis = up, or the second axis where the
// corner takes kFlagUpParallel; >= kCollapseEps by construction); then normalise B' (2),
// cross(N, B') (2), normalise T (2), B = w cross(N, T) (2), margin (2). The CPU side adds
// kCpuFrameUlps as for gs. Where det's sign is unreliable w may flip: pi, as for gs.
constexpr double kUpNormalUlps = 5.0;
constexpr double kUpFrameOps = 10.0;

struct TriangleBudget {
  double alpha = 1;           // cancellation ratio of Lengyel's numerator
  double sinGs = 1;           // min sine between dP/ds or dP/dt and the corner normals
  double sinS = 1, sinT = 1;  // the same for dP/ds and for dP/dt alone
  double detRelError = 0;     // bound on the relative float32 error of det; >= 1: its sign is unreliable
  double frameAngle = 0;      // dtheta_gs + dtheta_cpu, radians (pi when det's sign is unreliable)
  double condition = 1;       // condition number of Lengyel's M_ST = [s1 t1; s2 t2] (reported)
  double sinUp = 1;           // min over corners of |cross(axis, N)|, the up rule's axis (kUp only)
  double cpuGenerator = 0;    // what the cpu path's float32 generator may add (Lengyel only; below)
  // The robust formulation flags the triangle UV- or area-degenerate (robustTriangle in
  // double): its frames are then built from the normal alone, whatever det's sign, and
  // fallbackAngle bounds them (kFallbackUlps * u; for kUp dtheta_up, w fixed at +1). The
  // frame check compares the GPU's flags with these, so the bound holds wherever it passes.
  bool fallback = false;
  double fallbackAngle = 0;
};

// The frame angle a formulation's frames of this triangle are held to: fallbackAngle where
// the robust formulation takes the fallback, else frameAngle (pi where det's sign is
// unreliable: no bound). The naive formulation has no fallback: frameAngle.
double formulationFrameAngle(const TriangleBudget& tb, Formulation formulation);

// The cpu path computes its corner tangents with fastCornerTangents (core/fast_tangents.h,
// through attributeTangents), not with the double cornerTangents that kCpuFrameUlps
// describes. Its tangent differs from cornerTangents' float output by at most
// fastCornerTangentBound = u * ((3*alpha + 10) / sinS + 7) (a vector difference) on a
// triangle it certifies, and not at all on the triangles it hands to the reference's own
// code, which include every triangle with a corner that takes a fallback (flags != 0).
// The vertex shader rebuilds B = w cross(N, T) from it around the same N, so the
// tangent-space vector (T.x, B.x, N.x) moves by at most that difference times |x|: it adds
// to the frame term like an angle (docs/equivalence.md, "The cpu path's generator").
// cpuGenerator is therefore 0 when a corner of the triangle takes a fallback and else the
// largest fastCornerTangentBound of its three corners. It enters only the budgets whose
// one side is the cpu path (TriangleShadingBudget::channelTolerance, hence sceneBudget,
// and pairFrameAngle); the frame check and the reference check compare the geometry stage
// with the double twins and keep frameAngle.
double pairFrameAngle(const TriangleBudget& tb);                           // frameAngle + cpuGenerator (pi stays pi)
double pairFrameAngle(const TriangleBudget& tb, Formulation formulation);  // the same from formulationFrameAngle

// `convention` picks the frame whose float32 error frameAngle bounds: Lengyel's and
// Kilgard's share dtheta_gs; kUp takes dtheta_up (above).
TriangleBudget triangleBudget(const Mesh& mesh, std::size_t tri, FrameConvention convention = FrameConvention::kLengyel);

// The frame budget of one corner given the fallback it took (FrameFlag bits):
//   none            u * ((3*alpha + kFrameOps) / sinS + kCpuFrameUlps)     (T from dP/ds)
//   from-bitangent  u * ((3*alpha + kFrameOps) / sinT + kCpuFrameUlps)     (B from dP/dt)
//   basis-from-normal, unperturbed: kFallbackUlps * u (a few products of N's components)
// and for Kilgard's convention the triangle's frameAngle (both directions matter), for the
// up convention its frameAngle (dtheta_up, up-parallel corners included), also where the
// corner is flagged uv- or area-degenerate (w is then +1 by rule, not det's sign).
constexpr double kFallbackUlps = 32.0;
double cornerFrameBudget(const TriangleBudget& tb, int flags, FrameConvention convention);

// The per-convention part of the frame budget, one row per frame kernel
// (core/frame_kernel.h), beside it and in the same order: what triangleBudget adds to the
// terms every convention shares, and a corner's budget where it took no normal-only fallback.
struct ConventionBudget {
  FrameConvention convention;
  void (*refine)(TriangleBudget& b, const Mesh& mesh, std::size_t tri);
  double (*corner)(const TriangleBudget& tb, int flags);
};
// The row of a convention with a frame kernel; for any other (analytic, derivative: no frame
// built from a triangle) the common terms alone.
const ConventionBudget& conventionBudgetOf(FrameConvention c);

// What one triangle of one draw may contribute to a pixel's error.
struct TriangleShadingBudget {
  TriangleBudget frame;
  double vectorError = 0;                     // |dL_i| <= vectorError * |light - P_i| at each corner
  double epsView = 0;                         // relative error bound of the interpolated view vector
  std::array<double, kMaxLights> epsLight{};  // same, per light
  double gainLight = 0;                       // max d(shade)/dl = 1 + s + s*p (base <= 1)
  double gainView = 0;                        // max d(shade)/dv = s*p
  double channelTolerance = 0;                // gs vs cpu, per channel, for this triangle's pixels (pairFrameAngle)
};
TriangleShadingBudget triangleShadingBudget(const Scene& scene, const Draw& draw, std::size_t tri,
                                            FrameConvention convention = FrameConvention::kLengyel);

// First-order-and-beyond bound on how much the shading of shaders/lib/shading.glsl
// can change at one pixel when its unit inputs move by at most the given radii
// (docs/equivalence.md, sec. 6). Evaluated at the reference pixel's own n, l_k, v, so it
// is sharp where the highlight is dim and wide where it is bright.
struct PixelInputs {
  glm::dvec3 n;                                 // unit decoded normal
  glm::dvec3 v;                                 // unit view vector
  std::array<glm::dvec3, kMaxLights> l{};       // unit light vectors
  std::array<double, kMaxLights> lightColor{};  // largest channel of each light
  int lights = 0;
  int powEvaluations = 1;  // GPU evaluations of pow compared (2 for gs vs cpu)
  double base = 0;         // largest base-colour channel
  double ambient = 0;
  double specular = 0, shininess = 1;  // specular = 0 when the variant has none
};
struct PixelPerturbation {
  double n = 0, v = 0, base = 0;
  std::array<double, kMaxLights> l{};
};
double pixelShadingBound(const PixelInputs& in, const PixelPerturbation& d);

// Rasterisers interpolate with plane equations a0 + da/dx * dx + da/dy * dy. For a
// triangle that is thin on screen the gradient terms are much larger than the values
// they cancel to, and their rounding scales with them: the error relative to max |a_i|
// grows with longest edge^2 / (2 * area) in window coordinates (2 for a right isosceles
// triangle, large for an edge-on sliver near a silhouette). `clip` are the corners in
// clip space; the result is at least 1.
double screenSliverFactor(const glm::dvec4 clip[3], int width, int height);

struct SceneBudget {
  double maxFrameAngle = 0;     // radians, over all triangles
  double channelTolerance = 0;  // per RGB channel, absolute, over all pixels
};

// The per-channel image tolerance for comparing two paths whose frames agree up to
// float32 rounding (gs vs cpu, and gs-kilgard vs gs on orthogonal planar UVs; up vs cpu-up
// with convention kUp).
SceneBudget sceneBudget(const Scene& scene, FrameConvention convention = FrameConvention::kLengyel);

}  // namespace gsb
