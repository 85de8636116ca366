// The frame kernel of one convention, chosen by one define. Every stage that builds a
// tangent frame from a triangle (tangent_setup.geom, tangent_setup.comp, the debug views'
// geometry stages) includes this file and calls the same two functions, so there is one
// GLSL body per convention and no copy of it in any stage.
//
//   GSB_FRAME_LENGYEL   kernels/lengyel.glsl  Lengyel's dP/ds, dP/dt, Gram-Schmidt against N
//   GSB_FRAME_KILGARD   kernels/kilgard.glsl  Kilgard 2007: texcoord gradients crossed with N
//   GSB_FRAME_UP        kernels/up.glsl       the lecture's 'tangent = up' rule
//   GSB_NAIVE           the published text as written instead of the robust formulation
//                       (Lengyel and Kilgard; up has none)
//
// The contract every kernel keeps (C++ twins: include/gsbump/core/frame_kernel.h):
//   struct KernelTriangle;                         what the triangle step leaves for its corners
//   KernelTriangle kernelTriangle(p0, p1, p2, w0, w1, w2);   once per triangle
//   KernelCorner kernelCorner(vec3 normal, KernelTriangle tri);  once per corner, `normal`
//                                                  as stored (any length, zero allowed)
// kernelCorner returns the frame rows the shading uses, the tangent with handedness an
// attribute method would upload for them (xyz = rows.t; w = sign of the triple product), and
// the FrameFlag bits (lib/shared_defs.glsl). The including stage provides nothing else: the
// kernels need only lib/tangent_frame.glsl, included here.
#include "lib/tangent_frame.glsl"

struct KernelCorner {
  FrameRows rows;  // T, B, N as the fragment stage uses them
  vec4 tangent;    // xyz = rows.t, w = +-1: B = w * cross(N, T) for the Lengyel and up kernels
  int flags;       // FrameFlag bits
};

#if defined(GSB_FRAME_LENGYEL)
#include "kernels/lengyel.glsl"
#elif defined(GSB_FRAME_KILGARD)
#include "kernels/kilgard.glsl"
#elif defined(GSB_FRAME_UP)
#include "kernels/up.glsl"
#else
#error "lib/frame_kernel.glsl needs one of GSB_FRAME_LENGYEL, GSB_FRAME_KILGARD, GSB_FRAME_UP"
#endif
