// Frame kernel: the lecture's 'tangent = up' rule (method up; C++ twin UpKernel in
// include/gsbump/core/frame_kernel.h, the CPU method cpu-up computes the same frame). T is a
// fixed up axis made orthogonal to the normal; the handedness comes from the texcoords.
// Robust only: up has no naive formulation.
#include "lib/up_frame.glsl"
#ifdef GSB_NAIVE
#error "kernels/up.glsl: 'tangent = up' has no naive formulation"
#endif

struct KernelTriangle {
  RobustTriangle rt;
};

KernelTriangle kernelTriangle(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  KernelTriangle k;
  k.rt = robustTriangle(p0, p1, p2, w0, w1, w2);
  return k;
}

KernelCorner kernelCorner(vec3 normal, KernelTriangle tri) {
  KernelCorner c;
  RobustCorner uc = upFrame(normal, tri.rt);
  c.tangent = uc.tangent;
  c.rows = lengyelFrame(uc.normal, uc.tangent);
  c.flags = uc.flags;
  return c;
}
