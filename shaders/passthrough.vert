// Vertex stage of the geometry-shader paths (gs, gs-kilgard): no tangent attribute.
// Passes object-space position, normal and texcoord to tangent_setup.geom.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

uniform mat4 u_mvp;

out SetupIn {
  vec3 position;
  vec3 normal;
  vec2 uv;
} vs_out;

invariant gl_Position;

void main() {
  vs_out.position = a_position;
  vs_out.normal = a_normal;
  vs_out.uv = a_texcoord;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
