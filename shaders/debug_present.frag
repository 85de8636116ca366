// Demo window: the rendered RGBA32F image, texel for texel (nearest), clamped to [0,1]
// as the PNG writer clamps it.
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
in vec2 v_uv;

layout(binding = kUnitPresentImage) uniform sampler2D u_image;

out vec4 o_color;

void main() {
  o_color = vec4(clamp(texture(u_image, v_uv).rgb, 0.0, 1.0), 1.0);
}
