// gsbump core (internal): the data movement shared by the vectorised generators
// (core/fast_tangents.cpp, core/mikktspace.cpp): per-corner attributes of a block of
// triangles gathered into structure-of-arrays staging, and staged per-corner vec4 results
// written back, with AVX2 transposes where the CPU has them and plain loops elsewhere.
// Data movement only: every value arrives bit for bit.
//
// A Stage has float arrays px, py, pz, nx, ny, nz (these only for kNormals), u, v indexed
// [corner][triangle] (the gather's destination) and ox, oy, oz, ow indexed the same way
// (the emit's source), each aligned to 32 bytes; triangle i of the block is triangle
// t0 + i of the mesh.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>

#if defined(__GNUC__)
#define GSB_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define GSB_ALWAYS_INLINE inline
#endif

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#define GSB_HAVE_AVX2_CLONE 1
#define GSB_TARGET_AVX2 __attribute__((target("avx2")))
// The same kernels with 16-lane vectors (the staging transposes stay AVX2).
#define GSB_TARGET_AVX512 __attribute__((target("avx2,avx512f,avx512vl,avx512dq,avx512bw,prefer-vector-width=512")))
#else
#define GSB_HAVE_AVX2_CLONE 0
#endif

// Scalar on purpose (data movement; the tails of blocks and the portable path): GCC's
// vectoriser would emulate gathers and scatters lane by lane, which is slower.
#if defined(__GNUC__) && !defined(__clang__)
#define GSB_SCALAR_LOOP __attribute__((noinline, optimize("no-tree-vectorize", "no-tree-slp-vectorize")))
#else
#define GSB_SCALAR_LOOP __attribute__((noinline))
#endif

namespace gsb::staging {

// Triangles from..n-1 of the block, scalar; the normals only when kNormals (a Stage
// without normal arrays passes false).
template <bool kNormals, class Stage>
GSB_SCALAR_LOOP void gatherCorners(const Mesh& mesh, std::size_t t0, int from, int n, Stage& s) {
  const float* P = &mesh.positions[0].x;
  const float* N = &mesh.normals[0].x;
  const float* W = &mesh.texcoords[0].x;
  const std::uint32_t* I = mesh.indices.data() + 3 * t0;
  for (int i = from; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = I[3 * i + c];
      s.px[c][i] = P[3 * k];
      s.py[c][i] = P[3 * k + 1];
      s.pz[c][i] = P[3 * k + 2];
      if constexpr (kNormals) {
        s.nx[c][i] = N[3 * k];
        s.ny[c][i] = N[3 * k + 1];
        s.nz[c][i] = N[3 * k + 2];
      }
      s.u[c][i] = W[2 * k];
      s.v[c][i] = W[2 * k + 1];
    }
  }
}

#if GSB_HAVE_AVX2_CLONE
// 8 vertices' (x, y, z) at rows[k] -> three 8-float rows x, y, z (a 4x8 transpose).
// The loads are masked to 3 floats, so nothing past a vertex is read.
GSB_TARGET_AVX2 GSB_ALWAYS_INLINE void transpose3(const float* const* p, float* x, float* y, float* z) {
  const __m128i m3 = _mm_setr_epi32(-1, -1, -1, 0);
  const __m256 r0 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_maskload_ps(p[0], m3)), _mm_maskload_ps(p[4], m3), 1);
  const __m256 r1 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_maskload_ps(p[1], m3)), _mm_maskload_ps(p[5], m3), 1);
  const __m256 r2 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_maskload_ps(p[2], m3)), _mm_maskload_ps(p[6], m3), 1);
  const __m256 r3 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_maskload_ps(p[3], m3)), _mm_maskload_ps(p[7], m3), 1);
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1);  // x0 x1 y0 y1 | x4 x5 y4 y5
  const __m256 t1 = _mm256_unpackhi_ps(r0, r1);  // z0 z1 0 0   | z4 z5 0 0
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3);
  const __m256 t3 = _mm256_unpackhi_ps(r2, r3);
  _mm256_store_ps(x, _mm256_shuffle_ps(t0, t2, 0x44));
  _mm256_store_ps(y, _mm256_shuffle_ps(t0, t2, 0xEE));
  _mm256_store_ps(z, _mm256_shuffle_ps(t1, t3, 0x44));
}

// 8 vertices' (u, v) -> two 8-float rows.
GSB_TARGET_AVX2 GSB_ALWAYS_INLINE void transpose2(const float* const* p, float* u, float* v) {
  // Each (u, v) as 8 bytes through memcpy: a caller's array (core/mesh_view.h) need not be
  // 8-byte aligned, and a double* load of it would be undefined (the same movsd/movhpd).
  const auto pair = [](const float* a, const float* b) {
    double da, db;
    std::memcpy(&da, a, sizeof da);
    std::memcpy(&db, b, sizeof db);
    return _mm_castpd_ps(_mm_set_pd(db, da));
  };
  const __m256 r0 = _mm256_insertf128_ps(_mm256_castps128_ps256(pair(p[0], p[1])), pair(p[4], p[5]), 1);  // u0 v0 u1 v1 | u4 v4 u5 v5
  const __m256 r1 = _mm256_insertf128_ps(_mm256_castps128_ps256(pair(p[2], p[3])), pair(p[6], p[7]), 1);  // u2 v2 u3 v3 | u6 v6 u7 v7
  _mm256_store_ps(u, _mm256_shuffle_ps(r0, r1, 0x88));
  _mm256_store_ps(v, _mm256_shuffle_ps(r0, r1, 0xDD));
}

// Rows `base + width * idx[3 * j]`, j = 0..7 (idx: one corner's column of the index
// buffer): the x, y, z rows of transpose3 (width 3) and the u, v rows of transpose2
// (width 2), with the loads as transpose3 and transpose2 make them.
GSB_TARGET_AVX2 GSB_ALWAYS_INLINE void gather3(const float* base, const std::uint32_t* idx, float* x, float* y, float* z) {
  const float* p[8];
  for (int j = 0; j < 8; ++j) p[j] = base + 3 * std::size_t(idx[3 * j]);
  transpose3(p, x, y, z);
}

GSB_TARGET_AVX2 GSB_ALWAYS_INLINE void gather2(const float* base, const std::uint32_t* idx, float* u, float* v) {
  const float* p[8];
  for (int j = 0; j < 8; ++j) p[j] = base + 2 * std::size_t(idx[3 * j]);
  transpose2(p, u, v);
}

// The same staging as gatherCorners (the same values: data movement only), 8 triangles
// at a time with vector transposes; the tail of the block is left to the scalar loop.
// The empty asm statements between the transposes make the compiler load the eight
// indices again for each (L1 hits) instead of keeping 24 row pointers live, which it
// could only do by spilling them to the stack: 8% less time for the gather.
template <bool kNormals, class Stage>
GSB_TARGET_AVX2 int gatherCornersAvx2(const Mesh& mesh, std::size_t t0, int n, Stage& s) {
  const float* P = &mesh.positions[0].x;
  const float* N = &mesh.normals[0].x;
  const float* W = &mesh.texcoords[0].x;
  const std::uint32_t* I = mesh.indices.data() + 3 * t0;
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t* idx = I + 3 * i + c;
      gather3(P, idx, &s.px[c][i], &s.py[c][i], &s.pz[c][i]);
      if constexpr (kNormals) {
        asm volatile("" ::: "memory");
        gather3(N, idx, &s.nx[c][i], &s.ny[c][i], &s.nz[c][i]);
      }
      asm volatile("" ::: "memory");
      gather2(W, idx, &s.u[c][i], &s.v[c][i]);
    }
  }
  return i;
}
#endif

// Staged output -> the caller's vec4 per corner (data movement only).
template <class Stage>
GSB_SCALAR_LOOP void emitCorners(const Stage& s, int from, int n, glm::vec4* out) {
  for (int i = from; i < n; ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = glm::vec4(s.ox[c][i], s.oy[c][i], s.oz[c][i], s.ow[c][i]);
}

#if GSB_HAVE_AVX2_CLONE
// The same with 4x8 transposes, 8 triangles at a time; non-temporal stores when the
// output is large (it would only evict the input from the caches) and 16-byte aligned.
template <class Stage>
GSB_TARGET_AVX2 int emitCornersAvx2(const Stage& s, int n, glm::vec4* out, bool stream) {
  float* o = &out[0].x;
  stream = stream && (reinterpret_cast<std::uintptr_t>(o) % 16 == 0);
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    __m256 q[3][4];  // q[c][j]: corner c of triangles i + j (low half) and i + j + 4 (high half)
    for (int c = 0; c < 3; ++c) {
      const __m256 x = _mm256_load_ps(&s.ox[c][i]), y = _mm256_load_ps(&s.oy[c][i]);
      const __m256 z = _mm256_load_ps(&s.oz[c][i]), w = _mm256_load_ps(&s.ow[c][i]);
      const __m256 t0 = _mm256_unpacklo_ps(x, y), t1 = _mm256_unpackhi_ps(x, y);
      const __m256 t2 = _mm256_unpacklo_ps(z, w), t3 = _mm256_unpackhi_ps(z, w);
      q[c][0] = _mm256_shuffle_ps(t0, t2, 0x44);
      q[c][1] = _mm256_shuffle_ps(t0, t2, 0xEE);
      q[c][2] = _mm256_shuffle_ps(t1, t3, 0x44);
      q[c][3] = _mm256_shuffle_ps(t1, t3, 0xEE);
    }
    // In address order, so that write-combining fills whole cache lines.
    float* d = o + 12 * i;
    for (int j = 0; j < 8; ++j) {
      for (int c = 0; c < 3; ++c) {
        const __m128 v = j < 4 ? _mm256_castps256_ps128(q[c][j]) : _mm256_extractf128_ps(q[c][j - 4], 1);
        if (stream) _mm_stream_ps(d + 4 * (3 * j + c), v);
        else _mm_storeu_ps(d + 4 * (3 * j + c), v);
      }
    }
  }
  return i;
}
#endif

#if GSB_HAVE_AVX2_CLONE
// 8x8 transpose of rows r[0..7] (8 floats each) into columns c[0..7].
GSB_TARGET_AVX2 GSB_ALWAYS_INLINE void transpose8(__m256 r[8]) {
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  const __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
  const __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
  const __m256 u0 = _mm256_shuffle_ps(t0, t2, 0x44), u1 = _mm256_shuffle_ps(t0, t2, 0xEE);
  const __m256 u2 = _mm256_shuffle_ps(t1, t3, 0x44), u3 = _mm256_shuffle_ps(t1, t3, 0xEE);
  const __m256 u4 = _mm256_shuffle_ps(t4, t6, 0x44), u5 = _mm256_shuffle_ps(t4, t6, 0xEE);
  const __m256 u6 = _mm256_shuffle_ps(t5, t7, 0x44), u7 = _mm256_shuffle_ps(t5, t7, 0xEE);
  r[0] = _mm256_permute2f128_ps(u0, u4, 0x20);
  r[1] = _mm256_permute2f128_ps(u1, u5, 0x20);
  r[2] = _mm256_permute2f128_ps(u2, u6, 0x20);
  r[3] = _mm256_permute2f128_ps(u3, u7, 0x20);
  r[4] = _mm256_permute2f128_ps(u0, u4, 0x31);
  r[5] = _mm256_permute2f128_ps(u1, u5, 0x31);
  r[6] = _mm256_permute2f128_ps(u2, u6, 0x31);
  r[7] = _mm256_permute2f128_ps(u3, u7, 0x31);
}
#endif

}  // namespace gsb::staging
