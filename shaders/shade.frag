// Fragment stage shared by every path. The derivative path (GSB_DERIVATIVE_FRAME)
// builds its frame here, per pixel, from the passthrough vertex stage's outputs; every
// other path receives tangent-space light and view vectors.
#include "lib/shading.glsl"

#ifdef GSB_DERIVATIVE_FRAME
#include "lib/derivative_frame.glsl"
in SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} fs_in;
uniform vec3 u_eyePosObj;
uniform vec3 u_lightPosObj[GSB_LIGHT_COUNT];
#else
in ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
} fs_in;
#endif

uniform vec3 u_lightColor[GSB_LIGHT_COUNT];
uniform float u_ambient;
uniform vec3 u_baseTint;
#ifdef GSB_SPECULAR
uniform vec3 u_specular;
uniform float u_shininess;
#endif
#ifdef GSB_NORMAL_MAP
layout(binding = 0) uniform sampler2D u_normalMap;
#endif
#ifdef GSB_BASE_TEXTURE
layout(binding = 1) uniform sampler2D u_baseColor;
#endif

layout(location = 0) out vec4 fragColor;

void main() {
#ifdef GSB_DERIVATIVE_FRAME
  vec3 toEye = u_eyePosObj - fs_in.position;  // eye-relative position: -toEye
  vec3 nv;
  if (!safeNormalize(fs_in.normal, nv)) nv = vec3(0.0, 0.0, 1.0);
  FrameRows frame = derivativeFrame(-toEye, nv, fs_in.uv);
  vec3 viewTs = toTangentSpace(frame, toEye);
  vec3 lightTs[GSB_LIGHT_COUNT];
  for (int k = 0; k < GSB_LIGHT_COUNT; ++k) lightTs[k] = toTangentSpace(frame, u_lightPosObj[k] - fs_in.position);
#else
  vec3 viewTs = fs_in.viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT] = fs_in.lightTs;
#endif
#ifdef GSB_NORMAL_MAP
  vec3 n = decodeNormal(texture(u_normalMap, fs_in.uv));
#else
  vec3 n = vec3(0.0, 0.0, 1.0);
#endif
#ifdef GSB_BASE_TEXTURE
  vec3 base = texture(u_baseColor, fs_in.uv).rgb * u_baseTint;
#else
  vec3 base = u_baseTint;
#endif
#ifdef GSB_SPECULAR
  vec3 specular = u_specular;
  float shininess = u_shininess;
#else
  vec3 specular = vec3(0.0);
  float shininess = 1.0;
#endif
  fragColor = vec4(shadeTangentSpace(n, base, viewTs, lightTs, u_lightColor, u_ambient, specular, shininess), 1.0);
}
