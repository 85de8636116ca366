// gsbump io, internal: glTF accessors read and checked (the element type, component
// types, counts against the limits, buffer views against their buffers), shared by the
// mesh loader (gltf_loader.cpp) and the motion loader (gltf_motion.cpp).
#pragma once

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/io/asset.h>
#include <gsbump/io/errors.h>

namespace gsb::io::gltf_reader {

// ------------------------------------------------------------ accessors, checked

inline const char* typeName(int t) {
  switch (t) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "a matrix or unknown type";
  }
}

inline int componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

inline bool isSmallInteger(int componentType) {
  return componentType == TINYGLTF_COMPONENT_TYPE_BYTE || componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         componentType == TINYGLTF_COMPONENT_TYPE_SHORT || componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

// One component as glTF 2.0 decodes it: float as stored; normalised integers
// c / 255, c / 65535, and max(c / 127, -1), max(c / 32767, -1) for the signed ones;
// integers that are not normalised (KHR_mesh_quantization) are their value.
inline double component(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t c;
      std::memcpy(&c, p, 1);
      return normalized ? std::max(double(c) / 127.0, -1.0) : double(c);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? double(p[0]) / 255.0 : double(p[0]);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t c;
      std::memcpy(&c, p, 2);
      return normalized ? std::max(double(c) / 32767.0, -1.0) : double(c);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t c;
      std::memcpy(&c, p, 2);
      return normalized ? double(c) / 65535.0 : double(c);
    }
    default: {
      float f;
      std::memcpy(&f, p, 4);
      return double(f);
    }
  }
}

// The vertex attributes gsbump reads. Component types: core glTF 2.0 allows float for
// all, and normalised unsigned byte/short for TEXCOORD_n; KHR_mesh_quantization (only
// when the file lists it in extensionsUsed) adds byte/unsigned byte/short/unsigned
// short for POSITION and TEXCOORD_n, normalised or not, and normalised byte/short for
// NORMAL and TANGENT.
enum class Attr { kPosition, kNormal, kTangent, kTexcoord };

inline constexpr const char* kQuantizationHint = " (integer forms need KHR_mesh_quantization in extensionsUsed)";

struct Reader {
  const std::string& file;
  const tinygltf::Model& model;
  bool quantized = false;  // KHR_mesh_quantization is in extensionsUsed

  // The bytes of accessor `index`, checked: the element type, the allowed component
  // types, the count against the limits and the buffer, the view against its buffer.
  struct View {
    const unsigned char* base = nullptr;
    std::size_t count = 0, stride = 0;
    int componentType = 0;
    bool normalized = false;
    // A sparse accessor (glTF 2.0, 3.6.2.3): element sparseIndex[k] is replaced by the k-th
    // element at sparseValues (tightly packed). base is null where the accessor has no
    // buffer view: every element not replaced is zero.
    std::vector<std::uint32_t> sparseIndex;
    const unsigned char* sparseValues = nullptr;
    std::size_t elementBytes = 0;

    // Calls f(i, bytes) for every element in order, bytes null for a zero element, then
    // again for every replaced one: the last call for an element is its value.
    template <class F>
    void forEach(F&& f) const {
      for (std::size_t i = 0; i < count; ++i) f(i, base ? base + i * stride : nullptr);
      for (std::size_t k = 0; k < sparseIndex.size(); ++k) f(std::size_t(sparseIndex[k]), sparseValues + k * elementBytes);
    }
  };

  // The bytes [offset, offset + need) of buffer view `index`, checked against the view and its buffer.
  Result<const unsigned char*> viewBytes(int index, std::uint64_t offset, std::uint64_t need, const std::string& what) const {
    if (index < 0 || std::size_t(index) >= model.bufferViews.size())
      return badInput(file, BadInput::kBadReference, what + " uses buffer view " + std::to_string(index) + ", which does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(index)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size())
      return badInput(file, BadInput::kBadReference,
                      "buffer view " + std::to_string(index) + " uses buffer " + std::to_string(bv.buffer) + ", which does not exist");
    const std::uint64_t bufferBytes = model.buffers[std::size_t(bv.buffer)].data.size();
    if (std::uint64_t(bv.byteOffset) > bufferBytes || std::uint64_t(bv.byteLength) > bufferBytes - bv.byteOffset)
      return badInput(file, BadInput::kBufferViewRange,
                      "buffer view " + std::to_string(index) + " reaches past the end of buffer " + std::to_string(bv.buffer));
    if (offset > (std::uint64_t(1) << 40) || offset + need > bv.byteLength)
      return badInput(file, BadInput::kAccessorRange,
                      what + " reads past the end of buffer view " + std::to_string(index) + " (needs " + std::to_string(offset + need) +
                          " bytes, has " + std::to_string(bv.byteLength) + ")");
    return model.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset + offset;
  }

  // The sparse substitutions of accessor `a` (count elements of elem bytes), into `v`.
  Status sparseOf(const tinygltf::Accessor& a, const std::string& acc, std::size_t count, std::size_t elem, View& v) const {
    const std::size_t n = std::size_t(std::max(a.sparse.count, 0));
    if (n < 1 || n > count)
      return badInput(file, BadInput::kSchema,
                      acc + " has a sparse count of " + std::to_string(a.sparse.count) + " for " + std::to_string(count) + " elements");
    const int it = a.sparse.indices.componentType;
    const std::size_t ib = it == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                           : it == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                           : it == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                          : 0;
    if (!ib) return badInput(file, BadInput::kSchema, acc + " has sparse indices of component type " + std::to_string(it));
    auto ix = viewBytes(a.sparse.indices.bufferView, std::uint64_t(std::max(a.sparse.indices.byteOffset, 0)), std::uint64_t(n) * ib,
                        acc + " sparse indices");
    if (!ix.isOk()) return ix.status();
    auto vals = viewBytes(a.sparse.values.bufferView, std::uint64_t(std::max(a.sparse.values.byteOffset, 0)), std::uint64_t(n) * elem,
                          acc + " sparse values");
    if (!vals.isOk()) return vals.status();
    v.sparseIndex.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      std::uint32_t i = 0;
      std::memcpy(&i, ix.value() + k * ib, ib);  // little-endian: the low bytes first
      if (i >= count)
        return badInput(file, BadInput::kIndexRange,
                        acc + " sparse index " + std::to_string(k) + " is " + std::to_string(i) + " but there are " +
                            std::to_string(count) + " elements");
      if (k && i <= v.sparseIndex[k - 1])
        return badInput(file, BadInput::kSchema, acc + " sparse indices are not increasing at " + std::to_string(k));
      v.sparseIndex[k] = i;
    }
    v.sparseValues = vals.value();
    v.elementBytes = elem;
    return Status::ok();
  }

  Result<View> view(int index, const std::string& what, int type, const std::vector<int>& componentTypes, std::uint64_t maxCount,
                    const char* typeHint = "") const {
    const std::string acc = "accessor " + std::to_string(index) + " (" + what + ")";
    if (index < 0 || std::size_t(index) >= model.accessors.size())
      return badInput(file, BadInput::kBadReference, acc + " does not exist (there are " + std::to_string(model.accessors.size()) + ")");
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    if (a.sparse.isSparse && what == "indices") return badInput(file, BadInput::kUnsupported, acc + " is sparse");
    if (a.type != type) return badInput(file, BadInput::kSchema, acc + " is " + typeName(a.type) + ", expected " + typeName(type));
    bool okType = false;
    for (int c : componentTypes) okType = okType || a.componentType == c;
    if (!okType)
      return badInput(file, BadInput::kSchema,
                      acc + " has component type " + std::to_string(a.componentType) + ", not one " + what + " may have" +
                          (isSmallInteger(a.componentType) ? typeHint : ""));
    if (a.count < 1) return badInput(file, BadInput::kSchema, acc + " has count 0");
    const int compsOfType = type == TINYGLTF_TYPE_SCALAR ? 1
                            : type == TINYGLTF_TYPE_VEC2 ? 2
                            : type == TINYGLTF_TYPE_VEC3 ? 3
                            : type == TINYGLTF_TYPE_MAT4 ? 16
                                                         : 4;
    const std::size_t elemBytes = std::size_t(compsOfType) * std::size_t(componentBytes(a.componentType));
    if (a.bufferView < 0) {
      // No buffer view: all zeros (glTF 2.0, 3.6.2.1), then the sparse substitutions.
      if (what == "indices") return badInput(file, BadInput::kUnsupported, acc + " has no buffer view (all zeros)");
      if (std::uint64_t(a.count) > maxCount)
        return badInput(file, BadInput::kAbsurdCount,
                        acc + " has count " + std::to_string(a.count) + "; the limit is " + std::to_string(maxCount));
      View v;
      v.count = std::size_t(a.count);
      v.stride = elemBytes;
      v.componentType = a.componentType;
      v.normalized = a.normalized;
      if (a.sparse.isSparse)
        if (Status st = sparseOf(a, acc, v.count, elemBytes, v); !st) return st;
      return v;
    }
    if (std::size_t(a.bufferView) >= model.bufferViews.size())
      return badInput(file, BadInput::kBadReference, acc + " uses buffer view " + std::to_string(a.bufferView) + ", which does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(a.bufferView)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size())
      return badInput(file, BadInput::kBadReference,
                      "buffer view " + std::to_string(a.bufferView) + " uses buffer " + std::to_string(bv.buffer) +
                          ", which does not exist");
    const std::uint64_t bufferBytes = model.buffers[std::size_t(bv.buffer)].data.size();
    if (std::uint64_t(bv.byteOffset) > bufferBytes || std::uint64_t(bv.byteLength) > bufferBytes - bv.byteOffset)
      return badInput(file, BadInput::kBufferViewRange,
                      "buffer view " + std::to_string(a.bufferView) + " spans bytes " + std::to_string(bv.byteOffset) + ".." +
                          std::to_string(std::uint64_t(bv.byteOffset) + bv.byteLength) + " of buffer " + std::to_string(bv.buffer) +
                          ", which has " + std::to_string(bufferBytes));
    const std::uint64_t elem = elemBytes;
    const std::uint64_t stride = bv.byteStride ? std::uint64_t(bv.byteStride) : elem;
    if (bv.byteStride && (stride < elem || stride > 252 || stride % 4))
      return badInput(file, BadInput::kSchema,
                      "buffer view " + std::to_string(a.bufferView) + " byteStride " + std::to_string(stride) +
                          " is not a multiple of 4 in " + std::to_string(elem) + "..252");
    const std::uint64_t count = a.count;
    if (count > maxCount)
      return badInput(file, BadInput::kAbsurdCount,
                      acc + " has count " + std::to_string(count) + "; the limit is " + std::to_string(maxCount));
    const std::uint64_t needs = std::uint64_t(a.byteOffset) + stride * (count - 1) + elem;  // < 2^60: no overflow
    if (std::uint64_t(a.byteOffset) > (std::uint64_t(1) << 40) || needs > bufferBytes)
      return badInput(file, BadInput::kAbsurdCount,
                      acc + " claims " + std::to_string(count) + " elements: needs " + std::to_string(needs) + " bytes, but buffer " +
                          std::to_string(bv.buffer) + " holds only " + std::to_string(bufferBytes));
    if (needs > bv.byteLength)
      return badInput(file, BadInput::kAccessorRange,
                      acc + " reads past the end of buffer view " + std::to_string(a.bufferView) + " (needs " + std::to_string(needs) +
                          " bytes, has " + std::to_string(bv.byteLength) + ")");
    View v;
    v.base = model.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset + a.byteOffset;
    v.count = std::size_t(count);
    v.stride = std::size_t(stride);
    v.componentType = a.componentType;
    v.normalized = a.normalized;
    if (a.sparse.isSparse)
      if (Status st = sparseOf(a, acc, v.count, std::size_t(elem), v); !st) return st;
    return v;
  }

  // A vertex attribute decoded to floats (see Attr for the component types allowed).
  // Quantised normals and tangents are renormalised (xyz), as a viewer's shader would.
  template <int N>
  Result<std::vector<glm::vec<N, float>>> attribute(int index, const std::string& what, Attr kind) const {
    constexpr int kB = TINYGLTF_COMPONENT_TYPE_BYTE, kUB = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kS = TINYGLTF_COMPONENT_TYPE_SHORT,
                  kUS = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    std::vector<int> allowed{TINYGLTF_COMPONENT_TYPE_FLOAT};
    if (kind == Attr::kTexcoord) allowed.insert(allowed.end(), {kUB, kUS});
    if (quantized) {
      if (kind == Attr::kPosition || kind == Attr::kTexcoord) allowed.insert(allowed.end(), {kB, kUB, kS, kUS});
      else allowed.insert(allowed.end(), {kB, kS});
    }
    const int type = N == 2 ? TINYGLTF_TYPE_VEC2 : N == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
    auto v = view(index, what, type, allowed, kMaxVertices, quantized ? "" : kQuantizationHint);
    if (!v.isOk()) return v.status();
    const bool integer = v->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool unnormalizedAllowed = quantized && (kind == Attr::kPosition || kind == Attr::kTexcoord);
    if (integer && !v->normalized && !unnormalizedAllowed)
      return badInput(file, BadInput::kSchema,
                      "accessor " + std::to_string(index) + " (" + what + ") has integer components that are not normalized" +
                          (kind == Attr::kTexcoord && !quantized ? kQuantizationHint : ""));
    const std::size_t bytes = std::size_t(componentBytes(v->componentType));
    std::vector<glm::vec<N, float>> out(v->count);
    v->forEach([&](std::size_t i, const unsigned char* p) {
      glm::dvec4 d(0.0);
      if (p)
        for (int c = 0; c < N; ++c) d[c] = component(p + bytes * std::size_t(c), v->componentType, v->normalized);
      if (integer && (kind == Attr::kNormal || kind == Attr::kTangent)) {
        const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        if (len > 0) d.x /= len, d.y /= len, d.z /= len;
      }
      for (int c = 0; c < N; ++c) out[i][c] = float(d[c]);
    });
    return out;
  }

  Result<std::vector<std::uint32_t>> indices(int index) const {
    auto v = view(index, "indices", TINYGLTF_TYPE_SCALAR,
                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                  kMaxIndices);
    if (!v.isOk()) return v.status();
    std::vector<std::uint32_t> out(v->count);
    for (std::size_t i = 0; i < v->count; ++i) {
      const unsigned char* p = v->base + i * v->stride;
      if (v->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) out[i] = p[0];
      else if (v->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        std::uint16_t s;
        std::memcpy(&s, p, 2);
        out[i] = s;
      } else std::memcpy(&out[i], p, 4);
    }
    return out;
  }
};

}  // namespace gsb::io::gltf_reader
