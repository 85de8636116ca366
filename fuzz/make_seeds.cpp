// Writes the fuzzers' seed corpus: files gsbump makes itself (tests/io/fixtures.h and
// gsbump's own glTF writer), one directory per target.
//   fuzz_make_seeds OUT_DIR
#include <cstdio>
#include <filesystem>

#include <gsbump/core/torus.h>
#include <gsbump/io/asset.h>
#include <gsbump/io/gltf_writer.h>
#include "fixtures.h"
#include "gltf_fixtures.h"

namespace fs = std::filesystem;
using namespace gsb::fixtures;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUT_DIR\n");
    return 2;
  }
  const fs::path out(argv[1]);
  for (const char* d : {"obj", "gltf", "image", "tangents"}) fs::create_directories(out / d);
  writeFile(out / "obj/mirrored.obj", mirroredObj());
  writeFile(out / "obj/degenerate.obj", degenerateObj());
  writeFile(out / "obj/polygon.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
  writeFile(out / "obj/materials.obj",
            "mtllib m.mtl\nusemtl a\n" + mirroredObj() + std::string(1, '\0') + "newmtl a\nKd 0.5 0.5 0.5\nnewmtl b\nKd 1 0 0\n");
  writeFile(out / "gltf/quad.gltf", quadJson("data"));
  writeFile(out / "gltf/quad-material.gltf", quadJson("data", true, "data:image/png;base64," + gsb::io::base64(png(2, 2, 128, 128, 255))));
  writeFile(out / "gltf/quad.glb", quadGlb());
  writeFile(out / "gltf/no-normals.gltf", replaceOnce(quadJson("data"), "\"NORMAL\":1,", ""));
  for (const char* interpolation : {"LINEAR", "STEP", "CUBICSPLINE"}) {  // a skinned quad and its animation
    GltfBuilder g;
    const std::string c = interpolation;
    const std::vector<float> degrees = c == "CUBICSPLINE" ? std::vector<float>{0, 0, 0, 0, 90, 0} : std::vector<float>{0, 90};
    const std::string anim = tipRotation(g, {0, 1}, degrees, interpolation);
    writeFile(out / ("gltf/skinned-" + c + ".gltf"), g.json(skinnedQuadMembers(g, {}, {}, anim)));
  }
  {
    gsb::io::LoadedAsset a;
    gsb::io::LoadedPart p;
    gsb::TorusParams tp;
    tp.tessS = 6, tp.tessT = 4;
    p.mesh = gsb::makeTorus(tp);
    a.parts.push_back(p);
    writeFile(out / "gltf/torus.gltf", gsb::io::gltfText(a));
  }
  writeFile(out / "image/rgba.png", png(3, 2, 10, 20, 30, 40));
  writeFile(out / "image/grey.png", png(4, 4, 90, 90, 90));
  writeFile(out / "image/header-only.png", pngHeaderOnly(20000, 20000));
  {
    std::vector<std::uint8_t> px(8 * 8 * 3, 128);
    std::string jpg;
    stbi_write_jpg_to_func([](void* ctx, void* data,
                              int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), std::size_t(size)); },
                           &jpg, 8, 8, 3, px.data(), 90);
    writeFile(out / "image/grey.jpg", jpg);
  }
  {
    // 4 vertices of a unit quad (int16 * 256), two triangles, one repeated-corner triangle.
    std::string t(1, char(3));
    const std::int16_t v[4][8] = {{0, 0, 0, 0, 0, 256, 0, 0},
                                  {256, 0, 0, 0, 0, 256, 256, 0},
                                  {256, 256, 0, 0, 0, 256, 256, 256},
                                  {0, 256, 0, 0, 0, 0, 0, 256}};
    t.append(reinterpret_cast<const char*>(v), sizeof v);
    t += std::string("\0\1\2\0\2\3\0\0\2", 9);
    writeFile(out / "tangents/quad.bin", t);
  }
  std::printf("seeds written to %s\n", out.string().c_str());
  return 0;
}
