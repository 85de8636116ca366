// Tangent frames per triangle: the GLSL twin of src/core/tangent_frame.h.
// Same names, same arguments, same order of operations; see that header for the
// notation, the handedness convention and the preconditions.

struct TriangleDerivatives {
  vec3 sdir;  // dP/ds
  vec3 tdir;  // dP/dt
  float det;
};

// Lengyel's 2x2 solve in edge-difference form. C++: lengyelTriangle().
TriangleDerivatives lengyelTriangle(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  vec3 e1 = p1 - p0;
  vec3 e2 = p2 - p0;
  float s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  float s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  float det = s1 * t2 - s2 * t1;
  float r = 1.0 / det;
  TriangleDerivatives d;
  d.sdir = (t2 * e1 - t1 * e2) * r;
  d.tdir = (s1 * e2 - s2 * e1) * r;
  d.det = det;
  return d;
}

// Gram-Schmidt against the vertex normal n (unit) and handedness. C++: lengyelTangent().
vec4 lengyelTangent(vec3 n, vec3 sdir, vec3 tdir) {
  vec3 t = normalize(sdir - n * dot(n, sdir));
  float w = dot(cross(n, sdir), tdir) < 0.0 ? -1.0 : 1.0;
  return vec4(t, w);
}

struct KilgardGradients {
  vec3 cn;  // normalize(C), C = -det * dP/ds
  vec3 dn;  // normalize(D), D = det * dP/dt
};

// Kilgard 2007, edge-difference form. C++: kilgardGradients().
KilgardGradients kilgardGradients(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  vec3 e1 = p1 - p0;
  vec3 e2 = p2 - p0;
  float s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  float s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  vec3 c = -(t2 * e1 - t1 * e2);
  vec3 d = s1 * e2 - s2 * e1;
  KilgardGradients g;
  g.cn = normalize(c);
  g.dn = normalize(d);
  return g;
}

struct FrameRows {
  vec3 t;
  vec3 b;
  vec3 n;
};

// Kilgard's rows T_i = cross(Dn, N_i), B_i = cross(Cn, N_i). C++: kilgardFrame().
FrameRows kilgardFrame(vec3 n, vec3 cn, vec3 dn) {
  FrameRows f;
  f.t = cross(dn, n);
  f.b = cross(cn, n);
  f.n = n;
  return f;
}

// Rows from a tangent with handedness: B = w * cross(N, T). C++: lengyelFrame().
FrameRows lengyelFrame(vec3 n, vec4 tangent) {
  FrameRows f;
  f.t = tangent.xyz;
  f.b = tangent.w * cross(n, tangent.xyz);
  f.n = n;
  return f;
}

// (dot(T,v), dot(B,v), dot(N,v)). C++: toTangentSpace().
vec3 toTangentSpace(FrameRows f, vec3 v) {
  return vec3(dot(f.t, v), dot(f.b, v), dot(f.n, v));
}
