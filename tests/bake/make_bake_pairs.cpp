// Writes the bake pairs (bake_pairs.h) into a folder: NAME_low.obj and NAME_high.obj.
//   make_bake_pairs DIR
#include <cstdio>
#include <fstream>
#include <string>

#include "bake_pairs.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_bake_pairs DIR\n");
    return 2;
  }
  for (const gsb::bakepairs::Pair& p : gsb::bakepairs::makePairs())
    for (const auto& [side, mesh] : {std::pair{"low", &p.low}, std::pair{"high", &p.high}}) {
      const std::string path = std::string(argv[1]) + "/" + p.name + "_" + side + ".obj";
      std::ofstream f(path, std::ios::binary);
      f << gsb::bakepairs::objText(*mesh, "gsbump bake pair '" + p.name + "', " + side + " mesh (tests/bake/bake_pairs.h)");
      if (!f.flush()) {
        std::fprintf(stderr, "make_bake_pairs: cannot write %s\n", path.c_str());
        return 1;
      }
    }
  return 0;
}
