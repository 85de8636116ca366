// Writes the agreement cases of core/mikktspace.h for agree.mjs: per case NAME.bin with
// the unindexed corners the reference gets (positions, normals, texcoords as float32),
// gsbump's tangents for the same mesh (indexed) and its corner flags.
//
//   mikk_cases OUTDIR [--fault none|no-handedness|area-weights]
//   mikk_cases --digest
//
// --digest writes no files: it prints, per case and fault (and for indexed tori of 1e3 to
// 1e6 triangles), a 64-bit FNV-1a hash of everything mikkTangents returns (tangents,
// flags, extras, welded ids and stats), so that two builds can be shown to give the same
// output bit for bit (diff their digests).
//
// Cases: every catalogue scene's meshes, constructed meshes (mirrored islands, texcoord
// seams, UV-degenerate regions, needle and zero-area triangles, index-collapsed
// triangles, welded and unwelded duplicates) and a seeded random-mesh sweep.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gsbump/core/mesh.h>
#include <gsbump/core/mikktspace.h>
#include <gsbump/core/torus.h>
#include "core/mikktspace_fault.h"
#include "scene/scene.h"

namespace {

using gsb::Mesh;

std::size_t gPairwise = 0, gGroups = 0;  // over all cases: groups, and those needing per-corner member sets
bool gDigest = false;

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t bytes) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

// The digest of one mesh under one fault: the call with flags only and the call with
// flags, extras and welded ids, each output and the stats hashed in order.
std::uint64_t digest(const Mesh& m, gsb::MikkFault fault) {
  const std::size_t c = m.indices.size();
  std::uint64_t h = 0xcbf29ce484222325ull;
  gsb::MikkWorkspace w;
  for (int withExtras = 0; withExtras < 2; ++withExtras) {
    std::vector<glm::vec4> out(c);
    std::vector<std::uint8_t> flags(c);
    std::vector<gsb::MikkExtras> extras(withExtras ? c : 0);
    std::vector<std::uint32_t> weld(withExtras ? c : 0);
    const gsb::MikkStats st = gsb::mikkTangentsWithFault(m, out, w, flags, extras, weld, fault);
    const std::size_t s[5] = {st.weldedVertices, st.groups, st.degenerateTriangles, st.defaultCorners, st.pairwiseGroups};
    h = fnv(h, out.data(), out.size() * sizeof(glm::vec4));
    h = fnv(h, flags.data(), flags.size());
    h = fnv(h, extras.data(), extras.size() * sizeof(gsb::MikkExtras));
    h = fnv(h, weld.data(), weld.size() * sizeof(std::uint32_t));
    h = fnv(h, s, sizeof s);
  }
  return h;
}

int writeCase(const std::string& dir, const std::string& name, const Mesh& m, gsb::MikkFault fault) {
  if (gDigest) {
    for (gsb::MikkFault f : {gsb::MikkFault::kNone, gsb::MikkFault::kNoHandednessSplit, gsb::MikkFault::kAreaWeights})
      std::printf("%s fault %d: %016llx\n", name.c_str(), int(f), static_cast<unsigned long long>(digest(m, f)));
    return 0;
  }
  const std::size_t c = m.indices.size();
  std::vector<glm::vec4> out(c);
  std::vector<std::uint8_t> flags(c);
  gsb::MikkWorkspace w;
  const gsb::MikkStats st = gsb::mikkTangentsWithFault(m, out, w, flags, {}, {}, fault);
  gPairwise += st.pairwiseGroups, gGroups += st.groups;
  std::vector<float> p, n, uv, t;
  for (std::uint32_t i : m.indices) {
    p.insert(p.end(), {m.positions[i].x, m.positions[i].y, m.positions[i].z});
    n.insert(n.end(), {m.normals[i].x, m.normals[i].y, m.normals[i].z});
    uv.insert(uv.end(), {m.texcoords[i].x, m.texcoords[i].y});
  }
  for (const glm::vec4& v : out) t.insert(t.end(), {v.x, v.y, v.z, v.w});
  std::FILE* f = std::fopen((dir + "/" + name + ".bin").c_str(), "wb");
  if (!f) return std::perror(name.c_str()), 1;
  const std::uint32_t count = std::uint32_t(c);
  std::fwrite(&count, 4, 1, f);
  std::fwrite(p.data(), 4, p.size(), f);
  std::fwrite(n.data(), 4, n.size(), f);
  std::fwrite(uv.data(), 4, uv.size(), f);
  std::fwrite(t.data(), 4, t.size(), f);
  std::fwrite(flags.data(), 1, flags.size(), f);
  return std::fclose(f) == 0 ? 0 : 1;
}

Mesh deindexed(const Mesh& m) {
  Mesh d;
  for (std::uint32_t i : m.indices) {
    d.indices.push_back(std::uint32_t(d.positions.size()));
    d.positions.push_back(m.positions[i]);
    d.normals.push_back(m.normals[i]);
    d.texcoords.push_back(m.texcoords[i]);
  }
  return d;
}

// A bumpy height field over [0,1]^2 with analytic normals; uvOf maps (a,b) to texcoords.
template <class UvOf>
Mesh heightField(int cells, UvOf uvOf) {
  Mesh m = gsb::makeGrid(cells, cells, glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), uvOf);
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    glm::vec3& p = m.positions[v];
    p.z = 0.15f * std::sin(5.0f * p.x) * std::cos(4.0f * p.y);
    const float dx = 0.75f * std::cos(5.0f * p.x) * std::cos(4.0f * p.y), dy = -0.6f * std::sin(5.0f * p.x) * std::sin(4.0f * p.y);
    m.normals[v] = glm::normalize(glm::vec3(-dx, -dy, 1.0f));
  }
  return m;
}

// A cylinder with a texcoord seam: the column at u = 0 and u = 1 shares positions and
// normals but not texcoords (not welded).
Mesh seamCylinder(int around, int along) {
  Mesh m;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i <= around; ++i) {
      const float a = 6.2831853f * float(i % around) / float(around), z = float(j) / float(along);
      m.positions.push_back({std::cos(a), std::sin(a), z});
      m.normals.push_back({std::cos(a), std::sin(a), 0.0f});
      m.texcoords.push_back({float(i) / float(around), z});
    }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (around + 1) + i); };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i)
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

Mesh randomMesh(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const int cells = 2 + int(rng() % 7);
  // Quantised texcoords and positions make exact duplicates, collapsed UVs and mirrored
  // triangles common.
  const float q = float(1 + rng() % 6);
  Mesh m = heightField(cells, [&](float a, float b) {
    glm::vec2 uv(std::round((a + 0.3f * u01(rng)) * q) / q, std::round((b + 0.3f * u01(rng)) * q) / q);
    if (u01(rng) < 0.2f) uv.x = -uv.x;
    return uv;
  });
  for (auto& n : m.normals)
    if (u01(rng) < 0.3f) n = glm::normalize(n + glm::vec3(0.3f * u01(rng), 0.0f, 0.0f));
  // Unwelded duplicates of some vertices (same attributes, new index), collapsed and
  // repeated triangles.
  const std::size_t tris = m.triangleCount();
  for (std::size_t f = 0; f < tris; ++f) {
    const float r = u01(rng);
    if (r < 0.1f) {
      const std::uint32_t v = m.indices[3 * f];
      m.positions.push_back(m.positions[v]), m.normals.push_back(m.normals[v]), m.texcoords.push_back(m.texcoords[v]);
      m.indices[3 * f] = std::uint32_t(m.positions.size() - 1);
    } else if (r < 0.13f) {
      m.indices[3 * f + 1] = m.indices[3 * f];
    } else if (r < 0.16f) {
      m.indices.insert(m.indices.end(), {m.indices[3 * f], m.indices[3 * f + 2], m.indices[3 * f + 1]});
    }
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: mikk_cases OUTDIR [--fault none|no-handedness|area-weights] | --digest\n"), 2;
  const std::string dir = argv[1];
  gsb::MikkFault fault = gsb::MikkFault::kNone;
  gDigest = argc == 2 && dir == "--digest";
  if (argc == 4 && std::strcmp(argv[2], "--fault") == 0) {
    const std::string f = argv[3];
    if (f == "no-handedness") fault = gsb::MikkFault::kNoHandednessSplit;
    else if (f == "area-weights") fault = gsb::MikkFault::kAreaWeights;
    else if (f != "none") return std::fprintf(stderr, "mikk_cases: unknown fault '%s'\n", f.c_str()), 2;
  } else if (argc != 2) {
    return std::fprintf(stderr, "usage: mikk_cases OUTDIR [--fault none|no-handedness|area-weights] | --digest\n"), 2;
  }
  int bad = 0;
  for (const gsb::SceneInfo& info : gsb::sceneCatalog()) {
    gsb::Result<gsb::Scene> scene = gsb::buildScene(info.name, {});
    if (!scene.isOk()) return std::fprintf(stderr, "scene %s: %s\n", info.name, scene.status().message.c_str()), 1;
    for (std::size_t d = 0; d < scene.value().draws.size(); ++d) {
      Mesh scratch;
      const Mesh& m = gsb::surfaceMesh(scene.value(), scene.value().draws[d], scratch);
      if (m.texcoords.size() != m.vertexCount() || m.normals.size() != m.vertexCount()) continue;
      bad |= writeCase(dir, std::string("scene-") + info.name + "-" + std::to_string(d), m, fault);
    }
  }
  // Mirrored islands: u mirrored about the middle (the seam column is shared and welded).
  const Mesh mirrored = heightField(12, [](float a, float b) { return glm::vec2(std::fabs(a - 0.5f), b); });
  bad |= writeCase(dir, "mirrored-islands", mirrored, fault);
  // Mirrored about v as well, with sheared charts.
  bad |= writeCase(dir, "mirrored-sheared", heightField(10, [](float a, float b) { return glm::vec2(a + 0.4f * b, std::fabs(b - 0.4f)); }),
                   fault);
  bad |= writeCase(dir, "seam-cylinder", seamCylinder(16, 4), fault);
  // UV-degenerate region: texcoords collapse to a point over a patch, and to a line.
  bad |= writeCase(dir, "uv-degenerate",
                   heightField(10,
                               [](float a, float b) {
                                 if (a > 0.3f && a < 0.7f && b > 0.3f && b < 0.7f) return glm::vec2(0.5f, 0.5f);
                                 if (b > 0.8f) return glm::vec2(a, 0.8f);
                                 return glm::vec2(a, b);
                               }),
                   fault);
  // Needles (a column squeezed to 1e-4) and zero-area triangles (a row collapsed onto a line).
  Mesh needles = heightField(8, [](float a, float b) { return glm::vec2(a, b); });
  for (glm::vec3& p : needles.positions) {
    if (p.x > 0.4f && p.x < 0.6f) p.x = 0.5f + (p.x - 0.5f) * 1e-3f;
    if (p.y > 0.7f && p.y < 0.8f) p.y = 0.75f, p.z = 0.0f;
  }
  bad |= writeCase(dir, "needle-zero-area", needles, fault);
  // Index-collapsed triangles beside good ones (inherit), and one vertex with only those.
  Mesh collapsed = heightField(6, [](float a, float b) { return glm::vec2(a, b); });
  for (std::size_t f = 0; f < collapsed.triangleCount(); f += 5) collapsed.indices[3 * f + 2] = collapsed.indices[3 * f];
  bad |= writeCase(dir, "index-collapsed", collapsed, fault);
  // Welded duplicates: the mirrored mesh de-indexed (one vertex per corner, identical
  // attributes); unwelded: the same with every normal nudged by one ulp per vertex copy.
  bad |= writeCase(dir, "welded-duplicates", deindexed(mirrored), fault);
  Mesh unwelded = deindexed(mirrored);
  for (std::size_t v = 0; v < unwelded.vertexCount(); v += 2) unwelded.normals[v].z = std::nextafter(unwelded.normals[v].z, 2.0f);
  bad |= writeCase(dir, "unwelded-duplicates", unwelded, fault);
  // The degenerate classes the reference distinguishes (mikktspace.c marks a triangle
  // degenerate when two of its corners have equal positions, whatever their normals and
  // texcoords, and gives each of its corners the frame of the first good corner with the
  // same welded vertex):
  //   coincident corners with different normals: a new vertex at a good vertex's position
  //   and texcoord with another normal, in a triangle with that good vertex;
  //   coincident corners with different texcoords: the same with another texcoord;
  //   zero area with distinct positions: three collinear vertices (not degenerate to it);
  //   fully collapsed: one position three times, on a good vertex.
  {
    Mesh base = heightField(6, [](float a, float b) { return glm::vec2(a, b); });
    const auto copyOf = [](Mesh& m, std::uint32_t v, glm::vec3 n, glm::vec2 uv) {
      m.positions.push_back(m.positions[v]), m.normals.push_back(n), m.texcoords.push_back(uv);
      return std::uint32_t(m.positions.size() - 1);
    };
    Mesh normals = base;
    for (std::uint32_t v : {8u, 16u, 24u}) {
      const std::uint32_t twin = copyOf(normals, v, glm::normalize(normals.normals[v] + glm::vec3(0.5f, 0.0f, 0.0f)), normals.texcoords[v]);
      normals.indices.insert(normals.indices.end(), {v, twin, v + 1});
      normals.indices.insert(normals.indices.end(), {twin, v, v + 7});  // the twin first: it has no good corner of its own
    }
    bad |= writeCase(dir, "degenerate-coincident-normals", normals, fault);
    Mesh texcoords = base;
    for (std::uint32_t v : {9u, 17u, 25u}) {
      const std::uint32_t twin = copyOf(texcoords, v, texcoords.normals[v], texcoords.texcoords[v] + glm::vec2(0.25f, 0.0f));
      texcoords.indices.insert(texcoords.indices.end(), {v + 1, v, twin});
    }
    bad |= writeCase(dir, "degenerate-coincident-texcoords", texcoords, fault);
    Mesh collinear = base;
    for (std::uint32_t v : {10u, 18u, 26u}) {
      const glm::vec3 mid = 0.5f * (collinear.positions[v] + collinear.positions[v + 2]);
      collinear.positions.push_back(mid), collinear.normals.push_back(collinear.normals[v + 1]);
      collinear.texcoords.push_back(0.5f * (collinear.texcoords[v] + collinear.texcoords[v + 2]) + glm::vec2(0.0f, 0.1f));
      collinear.indices.insert(collinear.indices.end(), {v, std::uint32_t(collinear.positions.size() - 1), v + 2});
    }
    bad |= writeCase(dir, "degenerate-zero-area-distinct", collinear, fault);
    Mesh full = base;
    for (std::uint32_t v : {11u, 19u, 27u}) {
      const std::uint32_t twin = copyOf(full, v, full.normals[v], full.texcoords[v] + glm::vec2(0.0f, 0.2f));
      full.indices.insert(full.indices.end(), {v, v, v});
      full.indices.insert(full.indices.end(), {v, twin, v});
    }
    bad |= writeCase(dir, "degenerate-fully-collapsed", full, fault);
  }
  for (std::uint32_t seed = 1; seed <= 200; ++seed) bad |= writeCase(dir, "random-" + std::to_string(seed), randomMesh(seed), fault);
  if (gDigest) {
    for (int triangles : {1000, 10000, 100000, 1000000}) {
      gsb::TorusParams p;
      p.tessT = std::max(2, int(std::lround(std::sqrt(triangles / 4.0))));
      p.tessS = 2 * p.tessT;
      const Mesh torus = gsb::makeTorus(p);
      bad |= writeCase(dir, "torus-" + std::to_string(triangles), torus, fault);
      bad |= writeCase(dir, "torus-deindexed-" + std::to_string(triangles), deindexed(torus), fault);
    }
    return bad;
  }
  std::printf("mikk_cases: %zu groups, %zu of them with per-corner member sets\n", gGroups, gPairwise);
  return bad;
}
