// Frame kernel: Kilgard's convention (method gs-kilgard; C++ twin KilgardKernel in
// include/gsbump/core/frame_kernel.h). The rows are the texcoord gradients crossed with the
// normal, T = cross(Dn, N), B = cross(Cn, N): a cotangent frame, equal to Lengyel's only where
// the texcoords are orthogonal (docs/equivalence.md).
//   robust (default)  robustTriangle, robustKilgardFrame
//   GSB_NAIVE         kilgardGradients, kilgardFrame: as published

struct KernelTriangle {
#ifdef GSB_NAIVE
  KilgardGradients g;
#else
  RobustTriangle rt;
#endif
};

KernelTriangle kernelTriangle(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  KernelTriangle k;
#ifdef GSB_NAIVE
  k.g = kilgardGradients(p0, p1, p2, w0, w1, w2);
#else
  k.rt = robustTriangle(p0, p1, p2, w0, w1, w2);
#endif
  return k;
}

KernelCorner kernelCorner(vec3 normal, KernelTriangle tri) {
  KernelCorner c;
#ifdef GSB_NAIVE
  c.rows = kilgardFrame(normalize(normal), tri.g.cn, tri.g.dn);
  c.flags = 0;
#else
  RobustKilgardCorner kc = robustKilgardFrame(normal, tri.rt);
  c.rows = kc.rows;
  c.flags = kc.flags;
#endif
  c.tangent = vec4(c.rows.t, dot(cross(c.rows.t, c.rows.b), c.rows.n) < 0.0 ? -1.0 : 1.0);
  return c;
}
