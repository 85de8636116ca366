// Debug views of the frame from debug_frame.geom:
//   u_mode 0  normal map: the perturbed normal in object space, n_obj = n.x T + n.y B + n.z N,
//             shown as n_obj * 0.5 + 0.5 (n from the normal map, decodeNormal)
//   u_mode 1  handedness: green where sign(dot(cross(T, B), N)) > 0, red where < 0
//   u_mode 2  fallback mask: alpha 1 on triangles whose setup took a fallback (colour by
//             flag), magenta where a frame vector is NaN/Inf; alpha 0 elsewhere
//   u_mode 3  grey diffuse shading with the perturbed normal (under the frame lines)
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
#include "lib/shading.glsl"
#include "lib/tangent_frame.glsl"

in DebugIn {
  vec2 uv;
  vec3 t;
  vec3 b;
  vec3 n;
  vec3 position;
  flat int flags;
  flat float handedness;
} fs_in;

uniform int u_mode;
uniform vec3 u_lightPosObj0;  // first light, object space
#ifdef GSB_NORMAL_MAP
layout(binding = kUnitNormalMap) uniform sampler2D u_normalMap;
#endif

out vec4 o_color;

bool finite3(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }

void main() {
#ifdef GSB_NORMAL_MAP
  vec3 nTs = normalize(decodeNormal(texture(u_normalMap, fs_in.uv)));
#else
  vec3 nTs = vec3(0.0, 0.0, 1.0);
#endif
  vec3 nObj = normalize(nTs.x * fs_in.t + nTs.y * fs_in.b + nTs.z * fs_in.n);
  vec3 l = normalize(u_lightPosObj0 - fs_in.position);
  float diffuse = 0.25 + 0.75 * max(dot(nObj, l), 0.0);
  if (u_mode == 0) {
    o_color = vec4(nObj * 0.5 + 0.5, 1.0);
  } else if (u_mode == 1) {
    vec3 c = fs_in.handedness > 0.0 ? vec3(0.1, 0.8, 0.2) : vec3(0.9, 0.15, 0.1);
    o_color = vec4(c * (0.35 + 0.65 * diffuse), 1.0);
  } else if (u_mode == 2) {
    if (!finite3(fs_in.t) || !finite3(fs_in.b) || !finite3(fs_in.n)) {
      o_color = vec4(1.0, 0.0, 1.0, 1.0);
    } else if (fs_in.flags != 0) {
      // uv-degenerate yellow, area-degenerate orange, face-normal cyan, from-bitangent
      // (and gs-kilgard's from-tangent) blue, basis-from-normal white, unperturbed grey;
      // the first set bit wins.
      vec3 c = (fs_in.flags & kFlagUvDegenerate) != 0      ? vec3(1.0, 0.9, 0.1)
               : (fs_in.flags & kFlagAreaDegenerate) != 0  ? vec3(1.0, 0.5, 0.0)
               : (fs_in.flags & kFlagFaceNormal) != 0      ? vec3(0.1, 0.9, 0.9)
               : (fs_in.flags & (kFlagFromBitangent | kFlagFromTangent)) != 0 ? vec3(0.3, 0.4, 1.0)
               : (fs_in.flags & kFlagBasisFromNormal) != 0 ? vec3(1.0)
                                                           : vec3(0.5);
      o_color = vec4(c, 1.0);
    } else {
      o_color = vec4(0.0);
    }
  } else {
    o_color = vec4(vec3(0.55 * diffuse), 1.0);
  }
}
