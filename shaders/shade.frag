// Fragment stage shared by every path. The derivative path (GSB_DERIVATIVE_FRAME)
// builds its frame here, per pixel, from the passthrough vertex stage's outputs; every
// other path receives tangent-space light and view vectors.
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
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
#elif defined(GSB_PACKED_OUTPUTS)
#include "lib/packed_shade_in.glsl"
in ShadeInPacked {
  vec4 slots[GSB_SHADE_SLOTS];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
} fs_in;
#else
in ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
#ifdef GSB_SHADOW
  vec4 shadowCoord;
#endif
} fs_in;
#endif
#if defined(GSB_SHADOW) && defined(GSB_DERIVATIVE_FRAME)
uniform mat4 u_shadowMvp;
#endif
#ifdef GSB_SHADOW
// Light 0's shadow map (shadow_depth.vert), depth compare with 2x2 bilinear PCF.
layout(binding = kUnitShadowMap) uniform sampler2DShadow u_shadowMap;
#endif

uniform vec3 u_lightColor[GSB_LIGHT_COUNT];
uniform float u_ambient;
uniform vec3 u_baseTint;
#ifdef GSB_SPECULAR
uniform vec3 u_specular;
uniform float u_shininess;
#endif
#ifdef GSB_NORMAL_MAP
layout(binding = kUnitNormalMap) uniform sampler2D u_normalMap;
#endif
#ifdef GSB_BASE_TEXTURE
layout(binding = kUnitBaseColor) uniform sampler2D u_baseColor;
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
  vec2 uv = fs_in.uv;
#elif defined(GSB_PACKED_OUTPUTS)
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
  unpackShadeIn(fs_in.slots, uv, viewTs, lightTs);
#else
  vec2 uv = fs_in.uv;
  vec3 viewTs = fs_in.viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT] = fs_in.lightTs;
#endif
#ifdef GSB_NORMAL_MAP
  vec3 n = decodeNormal(texture(u_normalMap, uv));
#else
  vec3 n = vec3(0.0, 0.0, 1.0);
#endif
#ifdef GSB_BASE_TEXTURE
  vec3 base = texture(u_baseColor, uv).rgb * u_baseTint;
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
  vec3 lightColor[GSB_LIGHT_COUNT] = u_lightColor;
#if defined(GSB_SHADOW) && defined(GSB_DERIVATIVE_FRAME)
  lightColor[0] *= textureProj(u_shadowMap, u_shadowMvp * vec4(fs_in.position, 1.0));  // per pixel: no setup stage
#elif defined(GSB_SHADOW)
  lightColor[0] *= textureProj(u_shadowMap, fs_in.shadowCoord);  // 0 in shadow .. 1 lit
#endif
  fragColor = vec4(shadeTangentSpace(n, base, viewTs, lightTs, lightColor, u_ambient, specular, shininess), 1.0);
}
