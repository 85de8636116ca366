// Debug view "frames": the colour debug_frame_lines.geom gave each line.
in LineIn {
  flat vec3 color;
} fs_in;

out vec4 o_color;

void main() {
  o_color = vec4(fs_in.color, 1.0);
}
