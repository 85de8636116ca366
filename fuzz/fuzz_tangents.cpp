// libFuzzer: the CPU tangent core on meshes derived from the bytes. Each vertex takes 16
// bytes (8 int16: position xyz, normal xyz, texcoord st, each /256, so within +-128 and
// with exact zeros and repeats common), then each triangle 3 bytes of indices modulo the
// vertex count. Checks the robust formulation's promise: finite input -> finite
// tangents with w = +-1 (cpu, cpu-smooth) and finite frames (gs-kilgard's twin), whatever
// the degeneracy (docs/stability.md).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <gsbump/core/tangent_frame.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t nv = std::size_t(data[0] % 16) + 1;
  const std::size_t need = 1 + nv * 16;
  if (size < need + 3) return 0;
  gsb::Mesh m;
  for (std::size_t v = 0; v < nv; ++v) {
    std::int16_t q[8];
    std::memcpy(q, data + 1 + v * 16, 16);
    m.positions.emplace_back(q[0] / 256.0f, q[1] / 256.0f, q[2] / 256.0f);
    m.normals.emplace_back(q[3] / 256.0f, q[4] / 256.0f, q[5] / 256.0f);
    m.texcoords.emplace_back(q[6] / 256.0f, q[7] / 256.0f);
  }
  for (std::size_t i = need; i + 2 < size && m.indices.size() < 3 * 64; i += 3)
    for (int c = 0; c < 3; ++c) m.indices.push_back(std::uint32_t(data[i + std::size_t(c)] % nv));
  if (!gsb::validateMesh(m, "fuzz").isOk()) return 0;
  std::vector<int> flags;
  const std::vector<glm::vec4> t = gsb::cornerTangents(m, gsb::Formulation::kRobust, nullptr, &flags);
  if (t.size() != m.indices.size()) std::abort();
  for (const glm::vec4& v : t) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) std::abort();
    if (v.w != 1.0f && v.w != -1.0f) std::abort();
  }
  (void)gsb::cornerTangents(m, gsb::Formulation::kNaive);  // may be NaN by design; must not crash
  // cpu-smooth and gs-kilgard's twin are robust too: finite, w = +-1 / finite rows.
  for (const glm::vec4& v : gsb::smoothVertexTangents(m)) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) std::abort();
    if (v.w != 1.0f && v.w != -1.0f) std::abort();
  }
  for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
    const auto P = [&](int c) { return m.positions[m.indices[3 * tri + std::size_t(c)]]; };
    const auto W = [&](int c) { return m.texcoords[m.indices[3 * tri + std::size_t(c)]]; };
    const gsb::RobustTriangle<float> rt = gsb::robustTriangle<float>(P(0), P(1), P(2), W(0), W(1), W(2));
    for (int c = 0; c < 3; ++c) {
      const gsb::FrameRows<float> f = gsb::robustKilgardFrame<float>(m.normals[m.indices[3 * tri + std::size_t(c)]], rt).rows;
      for (const glm::vec3& r : {f.t, f.b, f.n})
        if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z)) std::abort();
    }
  }
  (void)gsb::kilgardVersusLengyel(m);
  return 0;
}
