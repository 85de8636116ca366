// Visibility pass: (b1, b2, triangle, draw + 1); b0 = 1 - b1 - b2 on the CPU.
in VisIn {
  vec3 bary;
  flat float triangle;
} fs_in;

uniform float u_drawPlusOne;

layout(location = 0) out vec4 visibility;

void main() {
  visibility = vec4(fs_in.bary.y, fs_in.bary.z, fs_in.triangle, u_drawPlusOne);
}
