/* The C API (include/gsbump/gsbump_c.h) from a C11 program (CTest unit.c_api): every entry
 * point on a unit quad in one interleaved buffer (position, normal, texcoord: 32 bytes a
 * vertex) with 32-bit, 16-bit or no indices, whose u runs along +x and v along +y, so
 * that every Lengyel tangent is (1, 0, 0, +1) and the 'up' tangent (0, 1, 0, +1); the
 * flags of a quad without a UV direction; each refused argument's code and message.
 * Prints every failure and exits 1 if there is any. */
#include <gsbump/gsbump_c.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;

#define CHECK(cond, ...)                                                 \
  do {                                                                   \
    if (!(cond)) {                                                       \
      ++failures;                                                        \
      fprintf(stderr, "%s:%d: failed: %s: ", __FILE__, __LINE__, #cond); \
      fprintf(stderr, __VA_ARGS__);                                      \
      fputc('\n', stderr);                                               \
    }                                                                    \
  } while (0)

/* x y z  nx ny nz  u v */
static const float kQuad[4][8] = {{0, 0, 0, 0, 0, 1, 0, 0}, {1, 0, 0, 0, 0, 1, 1, 0}, {1, 1, 0, 0, 0, 1, 1, 1}, {0, 1, 0, 0, 0, 1, 0, 1}};
static const uint32_t kIndices32[6] = {0, 1, 2, 0, 2, 3};
static const uint16_t kIndices16[6] = {0, 1, 2, 0, 2, 3};

static gsb_mesh_view quadView(const float (*vertices)[8], size_t vertexCount) {
  gsb_mesh_view v;
  memset(&v, 0, sizeof v);
  v.positions = &vertices[0][0];
  v.normals = &vertices[0][3];
  v.texcoords = &vertices[0][6];
  v.position_stride = v.normal_stride = v.texcoord_stride = 8 * sizeof(float);
  v.vertex_count = vertexCount;
  v.indices = kIndices32;
  v.index_type = GSB_INDEX_UINT32;
  v.index_count = 6;
  return v;
}

static int near(const float* t, float x, float y, float z, float w) {
  return fabsf(t[0] - x) <= 1e-6f && fabsf(t[1] - y) <= 1e-6f && fabsf(t[2] - z) <= 1e-6f && t[3] == w;
}

/* count tangents of 4 floats each, all (x, y, z, w); flags (if not NULL) all `flag`. */
static void expectAll(const char* what, const float* t, size_t count, float x, float y, float z, float w, const int32_t* flags,
                      int32_t flag) {
  size_t i;
  for (i = 0; i < count; ++i) {
    CHECK(near(t + 4 * i, x, y, z, w), "%s: tangent %zu is (%g, %g, %g, %g), not (%g, %g, %g, %g)", what, i, t[4 * i], t[4 * i + 1],
          t[4 * i + 2], t[4 * i + 3], x, y, z, w);
    if (flags) CHECK(flags[i] == flag, "%s: flags %zu are %d (%s), not %d", what, i, flags[i], gsb_frame_flag_names(flags[i]), flag);
  }
}

static void expectOk(const char* what, gsb_status s) {
  CHECK(s == GSB_OK, "%s: %s: %s", what, gsb_status_name(s), gsb_last_error_message());
  CHECK(strcmp(gsb_last_error_message(), "") == 0, "%s: the message after GSB_OK is \"%s\"", what, gsb_last_error_message());
}

static void expectError(const char* what, gsb_status s, gsb_status code, const char* message) {
  CHECK(s == code, "%s: returned %s, not %s (%s)", what, gsb_status_name(s), gsb_status_name(code), gsb_last_error_message());
  CHECK(strcmp(gsb_last_error_message(), message) == 0, "%s: message \"%s\", not \"%s\"", what, gsb_last_error_message(), message);
}

/* Every generator on `view` (a quad: 6 corners, 4 vertices). */
static void everyGenerator(const char* layout, const gsb_mesh_view* view, size_t vertices) {
  float corner[6 * 4], vertex[6 * 4];
  int32_t flags[6];
  unsigned threads;
  const unsigned threadCounts[3] = {1, 2, 0};
  fprintf(stderr, "%s\n", layout);
  for (threads = 0; threads < 3; ++threads) {
    memset(corner, 0, sizeof corner);
    memset(flags, 0xff, sizeof flags);
    expectOk("gsb_fast_corner_tangents", gsb_fast_corner_tangents(view, corner, 6, flags, 6, threadCounts[threads]));
    expectAll("gsb_fast_corner_tangents", corner, 6, 1, 0, 0, 1, flags, 0);
  }
  memset(corner, 0, sizeof corner);
  expectOk("gsb_fast_corner_tangents without flags", gsb_fast_corner_tangents(view, corner, 6, NULL, 0, 1));
  expectAll("gsb_fast_corner_tangents without flags", corner, 6, 1, 0, 0, 1, NULL, 0);

  memset(vertex, 0, sizeof vertex);
  expectOk("gsb_fast_vertex_tangents", gsb_fast_vertex_tangents(view, vertex, vertices));
  expectAll("gsb_fast_vertex_tangents", vertex, vertices, 1, 0, 0, 1, NULL, 0);

  memset(corner, 0, sizeof corner);
  memset(flags, 0xff, sizeof flags);
  expectOk("gsb_corner_tangents robust", gsb_corner_tangents(view, GSB_FORMULATION_ROBUST, corner, 6, flags, 6));
  expectAll("gsb_corner_tangents robust", corner, 6, 1, 0, 0, 1, flags, 0);
  memset(corner, 0, sizeof corner);
  memset(flags, 0xff, sizeof flags);
  expectOk("gsb_corner_tangents naive", gsb_corner_tangents(view, GSB_FORMULATION_NAIVE, corner, 6, flags, 6));
  expectAll("gsb_corner_tangents naive", corner, 6, 1, 0, 0, 1, flags, 0);

  memset(vertex, 0, sizeof vertex);
  memset(flags, 0xff, sizeof flags);
  expectOk("gsb_vertex_tangents", gsb_vertex_tangents(view, vertex, vertices, flags, vertices));
  expectAll("gsb_vertex_tangents", vertex, vertices, 1, 0, 0, 1, flags, 0);

  memset(corner, 0, sizeof corner);
  memset(flags, 0xff, sizeof flags);
  expectOk("gsb_corner_up_tangents", gsb_corner_up_tangents(view, corner, 6, flags, 6));
  expectAll("gsb_corner_up_tangents", corner, 6, 0, 1, 0, 1, flags, 0);

  for (threads = 0; threads < 3; ++threads) {
    uint8_t mikkFlags[6];
    int c;
    memset(corner, 0, sizeof corner);
    memset(mikkFlags, 0xff, sizeof mikkFlags);
    expectOk("gsb_mikk_tangents", gsb_mikk_tangents(view, corner, 6, mikkFlags, 6, threadCounts[threads]));
    expectAll("gsb_mikk_tangents", corner, 6, 1, 0, 0, 1, NULL, 0);
    for (c = 0; c < 6; ++c) CHECK(mikkFlags[c] == 0, "gsb_mikk_tangents: corner %d flags %d, not 0", c, mikkFlags[c]);
  }
}

int main(void) {
  float t[6 * 4];
  int32_t flags[6];
  gsb_mesh_view v = quadView(kQuad, 4);

  everyGenerator("interleaved, 32-bit indices", &v, 4);
  v.indices = kIndices16;
  v.index_type = GSB_INDEX_UINT16;
  everyGenerator("interleaved, 16-bit indices", &v, 4);
  {
    /* The same triangles as a triangle list: 6 vertices, no indices. */
    float list[6][8];
    size_t c;
    for (c = 0; c < 6; ++c) memcpy(list[c], kQuad[kIndices32[c]], sizeof list[c]);
    v = quadView((const float(*)[8])list, 6);
    v.indices = NULL;
    v.index_type = GSB_INDEX_NONE;
    v.index_count = 0;
    everyGenerator("interleaved triangle list, no indices", &v, 6);
  }
  {
    /* Every texcoord the same: no UV direction, so the robust frames are Duff's basis
     * about N = +z, (1, 0, 0, +1), flagged uv-degenerate + basis-from-normal. */
    float flat[4][8];
    size_t i;
    int32_t fastFlags[6];
    memcpy(flat, kQuad, sizeof flat);
    for (i = 0; i < 4; ++i) flat[i][6] = flat[i][7] = 0.5f;
    v = quadView((const float(*)[8])flat, 4);
    expectOk("robust, no UV direction", gsb_corner_tangents(&v, GSB_FORMULATION_ROBUST, t, 6, flags, 6));
    CHECK(flags[0] != 0 && strcmp(gsb_frame_flag_names(flags[0]), "uv-degenerate+basis-from-normal") == 0, "flags %d are %s", flags[0],
          gsb_frame_flag_names(flags[0]));
    expectAll("robust, no UV direction", t, 6, 1, 0, 0, 1, flags, flags[0]);
    expectOk("fast, no UV direction", gsb_fast_corner_tangents(&v, t, 6, fastFlags, 6, 1));
    CHECK(memcmp(fastFlags, flags, sizeof flags) == 0, "the fast path's flags %d are not the reference's %d", fastFlags[0], flags[0]);
  }

  /* Refusals: the code, and the message naming the function and the argument. */
  v = quadView(kQuad, 4);
  expectError("null mesh", gsb_fast_corner_tangents(NULL, t, 6, NULL, 0, 1), GSB_ERROR_INVALID_INPUT,
              "gsb_fast_corner_tangents: mesh is null");
  expectError("short tangent_count", gsb_corner_tangents(&v, GSB_FORMULATION_ROBUST, t, 5, NULL, 0), GSB_ERROR_INVALID_INPUT,
              "gsb_corner_tangents: tangent_count is 5, not the corner count index_count 6");
  expectError("per-vertex tangent_count", gsb_vertex_tangents(&v, t, 6, NULL, 0), GSB_ERROR_INVALID_INPUT,
              "gsb_vertex_tangents: tangent_count is 6, not vertex_count 4");
  expectError("null out_tangents", gsb_fast_vertex_tangents(&v, NULL, 4), GSB_ERROR_INVALID_INPUT,
              "gsb_fast_vertex_tangents: out_tangents is null");
  expectError("wrong flag_count", gsb_corner_up_tangents(&v, t, 6, flags, 4), GSB_ERROR_INVALID_INPUT,
              "gsb_corner_up_tangents: flag_count is 4, not tangent_count 6");
  expectError("flag_count without flags", gsb_corner_up_tangents(&v, t, 6, NULL, 6), GSB_ERROR_INVALID_INPUT,
              "gsb_corner_up_tangents: flag_count is 6 with out_flags null (0 without flags)");
  expectError("formulation", gsb_corner_tangents(&v, (gsb_formulation)7, t, 6, NULL, 0), GSB_ERROR_INVALID_INPUT,
              "gsb_corner_tangents: formulation 7 is not GSB_FORMULATION_ROBUST or GSB_FORMULATION_NAIVE");
  v.index_type = 5;
  expectError("index_type", gsb_fast_corner_tangents(&v, t, 6, NULL, 0, 1), GSB_ERROR_INVALID_INPUT,
              "gsb_fast_corner_tangents: index_type 5 is not GSB_INDEX_NONE, GSB_INDEX_UINT16 or GSB_INDEX_UINT32");
  v = quadView(kQuad, 4);
  v.normals = NULL;
  expectError("null normals", gsb_fast_corner_tangents(&v, t, 6, NULL, 0, 0), GSB_ERROR_INVALID_INPUT,
              "gsb_fast_corner_tangents: mesh view: normals is null");
  v = quadView(kQuad, 4);
  v.texcoord_stride = 4;
  expectError("short stride", gsb_vertex_tangents(&v, t, 4, NULL, 0), GSB_ERROR_INVALID_INPUT,
              "gsb_vertex_tangents: mesh view: texcoord_stride 4 is smaller than a vec2 (8 bytes)");
  {
    const uint32_t bad[6] = {0, 1, 2, 0, 40, 3};
    v = quadView(kQuad, 4);
    v.indices = bad;
    expectError("index out of range", gsb_corner_tangents(&v, GSB_FORMULATION_NAIVE, t, 6, NULL, 0), GSB_ERROR_INVALID_INPUT,
                "gsb_corner_tangents: mesh view: index 4 is 40, not below vertex_count 4");
    expectError("gsb_check_mesh_view", gsb_check_mesh_view(&v), GSB_ERROR_INVALID_INPUT,
                "gsb_check_mesh_view: mesh view: index 4 is 40, not below vertex_count 4");
  }
  v = quadView(kQuad, 4);
  v.index_count = 4;
  expectError("index_count not a multiple of 3", gsb_fast_corner_tangents(&v, t, 4, NULL, 0, 1), GSB_ERROR_INVALID_INPUT,
              "gsb_fast_corner_tangents: mesh view: index_count 4 is not a multiple of 3 (triangles)");
  v = quadView(kQuad, 4);
  expectOk("gsb_check_mesh_view", gsb_check_mesh_view(&v));

  CHECK(strcmp(gsb_status_name(GSB_OK), "ok") == 0, "%s", gsb_status_name(GSB_OK));
  CHECK(strcmp(gsb_status_name(GSB_ERROR_INVALID_INPUT), "invalid-input") == 0, "%s", gsb_status_name(GSB_ERROR_INVALID_INPUT));
  CHECK(strcmp(gsb_status_name(GSB_ERROR_OUT_OF_MEMORY), "out-of-memory") == 0, "%s", gsb_status_name(GSB_ERROR_OUT_OF_MEMORY));
  CHECK(strcmp(gsb_status_name((gsb_status)42), "unknown") == 0, "%s", gsb_status_name((gsb_status)42));
  CHECK(strcmp(gsb_frame_flag_names(0), "none") == 0, "%s", gsb_frame_flag_names(0));

  if (failures) {
    fprintf(stderr, "c_api_test: %d failures\n", failures);
    return 1;
  }
  printf("c_api_test: every C entry point ok\n");
  return 0;
}
