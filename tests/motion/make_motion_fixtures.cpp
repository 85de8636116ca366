// make_motion_fixtures OUT_DIR: writes the motion fixtures (motion_fixtures.h) as glTF
// files with gsbump's writer: tube.gltf, tube.glb, mirrored.gltf, morph_tangents.gltf,
// morph_no_tangents.gltf. OUT_DIR is created if needed. Exit 0, or 1 naming what failed.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "motion_fixtures.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_motion_fixtures OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "make_motion_fixtures: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }
  auto files = gsb::motion::fixtureFiles();
  if (!files.isOk()) {
    std::fprintf(stderr, "make_motion_fixtures: %s\n", files.status().message.c_str());
    return 1;
  }
  for (const gsb::motion::FixtureFile& f : files.value()) {
    const std::filesystem::path path = dir / f.name;
    std::ofstream out(path, std::ios::binary);
    out << f.bytes;
    out.close();
    if (!out) {
      std::fprintf(stderr, "make_motion_fixtures: cannot write %s\n", path.c_str());
      return 1;
    }
    std::printf("%s (%zu bytes)\n", path.c_str(), f.bytes.size());
  }
  return 0;
}
