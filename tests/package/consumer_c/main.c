/* Uses gsbump's C API through its installed package: a unit quad in one interleaved
 * buffer (position, normal, texcoord), u along +x and v along +y, must get the fast
 * per-corner tangent (1, 0, 0) with handedness +1 at every corner, and a wrong output
 * size must be refused with its code and message. */
#include <gsbump/gsbump_c.h>

#include <math.h>
#include <stdio.h>

int main(void) {
  static const float vertices[4][8] = {{0, 0, 0, 0, 0, 1, 0, 0},
                                       {1, 0, 0, 0, 0, 1, 1, 0},
                                       {1, 1, 0, 0, 0, 1, 1, 1},
                                       {0, 1, 0, 0, 0, 1, 0, 1}};
  static const uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  gsb_mesh_view quad = {0};
  float tangents[6][4];
  int32_t flags[6];
  gsb_status s;
  int c;
  quad.positions = &vertices[0][0];
  quad.normals = &vertices[0][3];
  quad.texcoords = &vertices[0][6];
  quad.position_stride = quad.normal_stride = quad.texcoord_stride = sizeof vertices[0];
  quad.vertex_count = 4;
  quad.indices = indices;
  quad.index_type = GSB_INDEX_UINT16;
  quad.index_count = 6;

  s = gsb_fast_corner_tangents(&quad, &tangents[0][0], 6, flags, 6, 0);
  if (s != GSB_OK) {
    fprintf(stderr, "gsb_fast_corner_tangents: %s: %s\n", gsb_status_name(s), gsb_last_error_message());
    return 1;
  }
  for (c = 0; c < 6; ++c) {
    const float* t = tangents[c];
    if (fabsf(t[0] - 1.0f) > 1e-6f || fabsf(t[1]) > 1e-6f || fabsf(t[2]) > 1e-6f || t[3] != 1.0f || flags[c] != 0) {
      fprintf(stderr, "corner %d: unexpected tangent %g %g %g %g, flags %s\n", c, t[0], t[1], t[2], t[3], gsb_frame_flag_names(flags[c]));
      return 1;
    }
  }
  s = gsb_corner_tangents(&quad, GSB_FORMULATION_ROBUST, &tangents[0][0], 5, NULL, 0);
  if (s != GSB_ERROR_INVALID_INPUT) {
    fprintf(stderr, "a short output was not refused (%s)\n", gsb_status_name(s));
    return 1;
  }
  printf("refused: %s: %s\n", gsb_status_name(s), gsb_last_error_message());
  printf("c tangent %g %g %g %g\n", tangents[0][0], tangents[0][1], tangents[0][2], tangents[0][3]);
  return 0;
}
