// Frame kernel: Lengyel's convention (methods gs and compute; C++ twin LengyelKernel in
// include/gsbump/core/frame_kernel.h). dP/ds and dP/dt per triangle, then per corner
// Gram-Schmidt of dP/ds against the normal and the handedness of dP/dt.
//   robust (default)  robustTriangle, robustTangent: the fallbacks of docs/stability.md
//   GSB_NAIVE         lengyelTriangle, lengyelTangent: Lengyel's text as written
// Test-only faults (tangent_setup.geom's GSB_FAULT_*, never reached from a scene):
//   GSB_FAULT_NO_GRAM_SCHMIDT  T = normalize(dP/ds), not orthogonalised against N
//   GSB_FAULT_NO_NORMALIZE     T = dP/ds - N (N.dP/ds), not normalised

struct KernelTriangle {
#ifdef GSB_NAIVE
  TriangleDerivatives d;
#else
  RobustTriangle rt;
#endif
};

KernelTriangle kernelTriangle(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  KernelTriangle k;
#ifdef GSB_NAIVE
  k.d = lengyelTriangle(p0, p1, p2, w0, w1, w2);
#else
  k.rt = robustTriangle(p0, p1, p2, w0, w1, w2);
#endif
  return k;
}

KernelCorner kernelCorner(vec3 normal, KernelTriangle tri) {
  KernelCorner c;
#ifdef GSB_NAIVE
  vec3 n = normalize(normal);
  vec4 tangent = lengyelTangent(n, tri.d.sdir, tri.d.tdir);
  vec3 sdir = tri.d.sdir;
  c.flags = 0;
#else
  RobustCorner rc = robustTangent(normal, tri.rt);
  vec3 n = rc.normal;
  vec4 tangent = rc.tangent;
  vec3 sdir = tri.rt.sdir;
  c.flags = rc.flags;
#endif
#if defined(GSB_FAULT_NO_GRAM_SCHMIDT)
  tangent.xyz = normalize(sdir);  // fault: T not re-orthogonalised against the vertex normal
#elif defined(GSB_FAULT_NO_NORMALIZE)
  tangent.xyz = sdir - n * dot(n, sdir);  // fault: the projected tangent is not normalised
#endif
  c.tangent = tangent;
  c.rows = lengyelFrame(n, tangent);
  return c;
}
