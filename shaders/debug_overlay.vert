// Demo window: flat-coloured 2D triangles in window pixels (text overlay and its box).
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec4 a_color;

uniform vec2 u_viewport;  // framebuffer width, height

out vec4 v_color;

void main() {
  v_color = a_color;
  // Pixel (0,0) is the top-left corner of the window.
  gl_Position = vec4(a_pixel.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_pixel.y / u_viewport.y * 2.0, 0.0, 1.0);
}
