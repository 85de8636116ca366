// What every setup path hands the fragment stage: the tangent-space view vector and
// light vectors of one vertex (unnormalised; the fragment stage normalises after
// interpolation). Shared by attrib_tangent.vert and tangent_setup.geom so the paths
// differ only in where the frame comes from.
//
// Uniforms (object space of the current draw; lights and eye are moved there on the
// CPU, exact for rigid model matrices):
uniform vec3 u_eyePosObj;
uniform vec3 u_lightPosObj[GSB_LIGHT_COUNT];
#ifdef GSB_SHADOW
// Object space to light-0 shadow-map texture space ([0,1]^3 after the divide by w):
// bias * shadowViewProjection(scene) * model, set per draw.
uniform mat4 u_shadowMvp;
#endif

struct TangentSpaceOutputs {
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
};

TangentSpaceOutputs tangentSpaceOutputs(FrameRows f, vec3 p) {
  TangentSpaceOutputs o;
  o.viewTs = toTangentSpace(f, u_eyePosObj - p);
  for (int k = 0; k < GSB_LIGHT_COUNT; ++k) o.lightTs[k] = toTangentSpace(f, u_lightPosObj[k] - p);
#ifdef GSB_SHADOW
  o.shadowCoord = u_shadowMvp * vec4(p, 1.0);
#endif
  return o;
}
