// gsbump core (internal): the structure-of-arrays gathers of core/simd_staging.h, reading
// a MeshView (core/mesh_view.h) instead of a Mesh: any byte stride, 16- or 32-bit indices
// or none, nothing aligned. Data movement only: every value arrives bit for bit, so a
// generator gives the same results on a Mesh and on any view of the same floats.
//
// Per block of triangles the generator takes the block's indices as 32-bit values
// (blockIndices: the view's own array where it is 32-bit and 4-byte aligned, as a Mesh's
// is, else converted into a scratch array) and the attribute arrays as byte pointers and
// strides (ViewArrays). The vector gathers come in three forms: kPacked, for the strides
// a Mesh has (12, 12, 8 bytes: the address arithmetic of the Mesh gathers, shifts and
// adds); one interleaved buffer (three equal strides: one address per vertex, the other
// attributes at fixed distances from it); and any strides (one multiply per vertex and
// array).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include <gsbump/core/mesh_view.h>
#include "core/simd_staging.h"

namespace gsb::staging {

// A view's attribute arrays as bytes, with their strides resolved (0 -> the element size).
struct ViewArrays {
  const unsigned char* p = nullptr;
  const unsigned char* n = nullptr;
  const unsigned char* w = nullptr;
  std::size_t ps = 12, ns = 12, ws = 8;
  bool packed = true;  // ps == 12, ns == 12, ws == 8

  explicit ViewArrays(const MeshView& v)
      : p(static_cast<const unsigned char*>(v.positions)),
        n(static_cast<const unsigned char*>(v.normals)),
        w(static_cast<const unsigned char*>(v.texcoords)),
        ps(v.positionStride ? v.positionStride : 12),
        ns(v.normalStride ? v.normalStride : 12),
        ws(v.texcoordStride ? v.texcoordStride : 8),
        packed(ps == 12 && ns == 12 && ws == 8) {}

  // Vertex v's rows (for the vector transposes) and values (memcpy: nothing aligned).
  const float* pos(std::size_t v) const { return reinterpret_cast<const float*>(p + v * ps); }
  const float* nrm(std::size_t v) const { return reinterpret_cast<const float*>(n + v * ns); }
  const float* tex(std::size_t v) const { return reinterpret_cast<const float*>(w + v * ws); }
  glm::vec3 position(std::size_t v) const { return load<glm::vec3>(p + v * ps); }
  glm::vec3 normal(std::size_t v) const { return load<glm::vec3>(n + v * ns); }
  glm::vec2 texcoord(std::size_t v) const { return load<glm::vec2>(w + v * ws); }

 private:
  template <class V>
  static V load(const unsigned char* at) {
    V x;
    std::memcpy(&x, at, sizeof x);
    return x;
  }
};

// The vertices of corners c0 .. c0 + count - 1 as 32-bit values into out (one switch per
// call, not per index).
inline void cornerIndices(const MeshView& v, std::size_t c0, std::size_t count, std::uint32_t* out) {
  switch (v.indexType) {
    case IndexType::kUint32: std::memcpy(out, static_cast<const unsigned char*>(v.indices) + 4 * c0, 4 * count); return;
    case IndexType::kUint16: {
      const unsigned char* src = static_cast<const unsigned char*>(v.indices) + 2 * c0;
      for (std::size_t k = 0; k < count; ++k) {
        std::uint16_t i;
        std::memcpy(&i, src + 2 * k, 2);
        out[k] = i;
      }
      return;
    }
    case IndexType::kNone: break;
  }
  for (std::size_t k = 0; k < count; ++k) out[k] = std::uint32_t(c0 + k);
}

// The indices of triangles t0 .. t0 + n - 1 (3 n values): a pointer into the view's own
// array where it holds aligned 32-bit indices, else the values converted into scratch
// (room for 3 n).
inline const std::uint32_t* blockIndices(const MeshView& v, std::size_t t0, int n, std::uint32_t* scratch) {
  const std::size_t c0 = 3 * t0, count = 3 * std::size_t(n);
  if (v.indexType == IndexType::kUint32) {
    const unsigned char* src = static_cast<const unsigned char*>(v.indices) + 4 * c0;
    if (reinterpret_cast<std::uintptr_t>(src) % alignof(std::uint32_t) == 0) return reinterpret_cast<const std::uint32_t*>(src);
  }
  cornerIndices(v, c0, count, scratch);
  return scratch;
}

// Triangles from..n-1 of the block (indices I, 3 per triangle), scalar: gatherCorners'
// staging from a view. The normals only when kNormals.
template <bool kNormals, bool kPacked, class Stage>
GSB_SCALAR_LOOP void gatherViewCorners(const ViewArrays& a, const std::uint32_t* I, int from, int n, Stage& s) {
  const std::size_t ps = kPacked ? 12 : a.ps, ns = kPacked ? 12 : a.ns, ws = kPacked ? 8 : a.ws;
  for (int i = from; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = I[3 * i + c];
      float p[3], w[2];
      std::memcpy(p, a.p + ps * k, sizeof p);
      std::memcpy(w, a.w + ws * k, sizeof w);
      s.px[c][i] = p[0];
      s.py[c][i] = p[1];
      s.pz[c][i] = p[2];
      if constexpr (kNormals) {
        float q[3];
        std::memcpy(q, a.n + ns * k, sizeof q);
        s.nx[c][i] = q[0];
        s.ny[c][i] = q[1];
        s.nz[c][i] = q[2];
      }
      s.u[c][i] = w[0];
      s.v[c][i] = w[1];
    }
  }
}

template <bool kNormals, class Stage>
inline void gatherViewCorners(const ViewArrays& a, const std::uint32_t* I, int from, int n, Stage& s) {
  if (a.packed) gatherViewCorners<kNormals, true>(a, I, from, n, s);
  else gatherViewCorners<kNormals, false>(a, I, from, n, s);
}

#if GSB_HAVE_AVX2_CLONE
// Rows at base + stride * idx[3 * j], j = 0..7, transposed as gather3 / gather2 do (the
// same masked 12-byte and 8-byte loads: nothing past an element is read; unaligned).
template <std::size_t kStride>
GSB_TARGET_AVX2 GSB_ALWAYS_INLINE void gatherView3(const unsigned char* base, std::size_t stride, const std::uint32_t* idx, float* x,
                                                   float* y, float* z) {
  const float* p[8];
  for (int j = 0; j < 8; ++j) p[j] = reinterpret_cast<const float*>(base + (kStride ? kStride : stride) * std::size_t(idx[3 * j]));
  transpose3(p, x, y, z);
}

template <std::size_t kStride>
GSB_TARGET_AVX2 GSB_ALWAYS_INLINE void gatherView2(const unsigned char* base, std::size_t stride, const std::uint32_t* idx, float* u,
                                                   float* v) {
  const float* p[8];
  for (int j = 0; j < 8; ++j) p[j] = reinterpret_cast<const float*>(base + (kStride ? kStride : stride) * std::size_t(idx[3 * j]));
  transpose2(p, u, v);
}

// gatherCornersAvx2 from a view: 8 triangles at a time, the tail left to the scalar loop
// (returns where it stopped). The asm statements as in gatherCornersAvx2.
template <bool kNormals, bool kPacked, class Stage>
GSB_TARGET_AVX2 int gatherViewCornersAvx2(const ViewArrays& a, const std::uint32_t* I, int n, Stage& s) {
  constexpr std::size_t kP = kPacked ? 12 : 0, kN = kPacked ? 12 : 0, kW = kPacked ? 8 : 0;
  // Locals, so that the pointers and strides stay in registers across the asm statements.
  const unsigned char *P = a.p, *N = a.n, *W = a.w;
  const std::size_t ps = a.ps, ns = a.ns, ws = a.ws;
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t* idx = I + 3 * i + c;
      gatherView3<kP>(P, ps, idx, &s.px[c][i], &s.py[c][i], &s.pz[c][i]);
      if constexpr (kNormals) {
        asm volatile("" ::: "memory");
        gatherView3<kN>(N, ns, idx, &s.nx[c][i], &s.ny[c][i], &s.nz[c][i]);
      }
      asm volatile("" ::: "memory");
      gatherView2<kW>(W, ws, idx, &s.u[c][i], &s.v[c][i]);
    }
  }
  return i;
}

// One interleaved buffer (the three strides equal): each vertex's address computed once
// per corner, the normals and texcoords at their fixed distance from the position.
template <bool kNormals, class Stage>
GSB_TARGET_AVX2 int gatherInterleavedCornersAvx2(const ViewArrays& a, const std::uint32_t* I, int n, Stage& s) {
  const std::uintptr_t P = reinterpret_cast<std::uintptr_t>(a.p);
  const std::uintptr_t dn = reinterpret_cast<std::uintptr_t>(a.n) - P, dw = reinterpret_cast<std::uintptr_t>(a.w) - P;
  const std::size_t stride = a.ps;
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t* idx = I + 3 * i + c;
      std::uintptr_t row[8];
      for (int j = 0; j < 8; ++j) row[j] = P + stride * std::size_t(idx[3 * j]);
      const float* p[8];
      for (int j = 0; j < 8; ++j) p[j] = reinterpret_cast<const float*>(row[j]);
      transpose3(p, &s.px[c][i], &s.py[c][i], &s.pz[c][i]);
      if constexpr (kNormals) {
        for (int j = 0; j < 8; ++j) p[j] = reinterpret_cast<const float*>(row[j] + dn);
        transpose3(p, &s.nx[c][i], &s.ny[c][i], &s.nz[c][i]);
      }
      for (int j = 0; j < 8; ++j) p[j] = reinterpret_cast<const float*>(row[j] + dw);
      transpose2(p, &s.u[c][i], &s.v[c][i]);
    }
  }
  return i;
}

template <bool kNormals, class Stage>
GSB_TARGET_AVX2 int gatherViewCornersAvx2(const ViewArrays& a, const std::uint32_t* I, int n, Stage& s) {
  if (a.packed) return gatherViewCornersAvx2<kNormals, true>(a, I, n, s);
  if (a.ps == a.ns && a.ps == a.ws) return gatherInterleavedCornersAvx2<kNormals>(a, I, n, s);
  return gatherViewCornersAvx2<kNormals, false>(a, I, n, s);
}
#endif

}  // namespace gsb::staging
