// Fragment stage shared by every path.
#include "lib/shading.glsl"

in ShadeIn {
  vec2 uv;
  vec3 viewTs;
  vec3 lightTs[GSB_LIGHT_COUNT];
} fs_in;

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
  fragColor = vec4(shadeTangentSpace(n, base, fs_in.viewTs, fs_in.lightTs, u_lightColor, u_ambient,
                                     specular, shininess), 1.0);
}
