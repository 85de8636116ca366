// Writes the bake pairs (bake_pairs.h) into a folder: NAME_low.obj and NAME_high.obj; with
// --dense also dense_high.obj, the torus's high mesh at 320x160 (102,400 triangles), for the
// bake's speed figures (scripts/bake-speed.py).
//   make_bake_pairs DIR [--dense]
#include <cstdio>
#include <fstream>
#include <string>

#include "bake_pairs.h"

int main(int argc, char** argv) {
  const bool dense = argc == 3 && std::string(argv[2]) == "--dense";
  if (argc != 2 && !dense) {
    std::fprintf(stderr, "usage: make_bake_pairs DIR [--dense]\n");
    return 2;
  }
  const auto write = [&](const std::string& name, const gsb::Mesh& mesh, const std::string& what) {
    const std::string path = std::string(argv[1]) + "/" + name + ".obj";
    std::ofstream f(path, std::ios::binary);
    f << gsb::bakepairs::objText(mesh, what + " (tests/bake/bake_pairs.h)");
    if (!f.flush()) std::fprintf(stderr, "make_bake_pairs: cannot write %s\n", path.c_str());
    return bool(f);
  };
  for (const gsb::bakepairs::Pair& p : gsb::bakepairs::makePairs())
    if (!write(p.name + "_low", p.low, "gsbump bake pair '" + p.name + "', low mesh") ||
        !write(p.name + "_high", p.high, "gsbump bake pair '" + p.name + "', high mesh"))
      return 1;
  if (dense && !write("dense_high", gsb::bakepairs::denseTorusHigh(), "the torus pair's high mesh at 320x160")) return 1;
  return 0;
}
