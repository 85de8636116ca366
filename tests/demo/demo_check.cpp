// Checks on what `gsbump demo` and `gsbump study` write, for tests/demo/demo_test.sh.
//
//   demo_check equal SCENE A.png B.png     max |A - B| per channel <= the scene's compare
//                                          tolerance (sceneBudget of the scene as built, with
//                                          its own camera and lights, as `gsbump compare` uses)
//   demo_check not-blank A.png             at least 10% of the pixels differ from the
//                                          background colour and there are >= 64 colours
//   demo_check overlay SHOT.png WINDOW.png the window equals the screenshot within 1/255
//                                          outside one box at the top-left corner (the
//                                          text overlay), and differs inside it
//   demo_check csv SCENE frames.csv        one row per triangle of the scene, 15 columns
//                                          that parse, unit T, B, N, handedness +-1
// Prints what it measured; exit 0 when the check holds, 1 when not, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gsbump/io/image_decode.h>
#include "scene/scene.h"
#include "verify/error_budget.h"
#include "verify/reference_shading.h"

using namespace gsb;

namespace {

int usage() {
  std::fprintf(stderr, "usage: demo_check equal SCENE A B | not-blank A | overlay SHOT WINDOW | csv SCENE FILE\n");
  return 2;
}

bool load(const char* path, ImageRGBA8& out) {
  auto img = io::loadImageFile(path, "image", path);  // the loader every image input goes through
  if (!img.isOk()) {
    std::fprintf(stderr, "demo_check: %s\n", img.status().message.c_str());
    return false;
  }
  out = *img->image;
  return true;
}

int channelDiff(const ImageRGBA8& a, const ImageRGBA8& b, std::size_t i) { return std::abs(int(a.data[i]) - int(b.data[i])); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string mode = argv[1];
  if (mode == "equal" && argc == 5) {
    auto scene = buildScene(argv[2], {});
    if (!scene.isOk()) return usage();
    const double tol = sceneBudget(scene.value()).channelTolerance;
    ImageRGBA8 a, b;
    if (!load(argv[3], a) || !load(argv[4], b)) return 2;
    if (a.width != b.width || a.height != b.height) {
      std::printf("FAIL: sizes differ: %dx%d vs %dx%d\n", a.width, a.height, b.width, b.height);
      return 1;
    }
    int worst = 0;
    std::size_t over = 0;
    for (std::size_t i = 0; i < a.data.size(); ++i) {
      const int d = channelDiff(a, b, i);
      worst = std::max(worst, d);
      over += double(d) / 255.0 > tol;
    }
    std::printf("%s: max difference %.3e (%d/255) against tolerance %.3e; %zu channel values over\n", worst / 255.0 <= tol ? "ok" : "FAIL",
                worst / 255.0, worst, tol, over);
    return worst / 255.0 <= tol ? 0 : 1;
  }
  if (mode == "not-blank" && argc == 3) {
    ImageRGBA8 a;
    if (!load(argv[2], a)) return 2;
    const auto bg = toRGBA8([] {
      ImageF c(1, 1, 4);
      for (int k = 0; k < 4; ++k) c.data[std::size_t(k)] = kClearColor[k];
      return c;
    }());
    std::size_t covered = 0;
    std::set<std::uint32_t> colours;
    const std::size_t n = std::size_t(a.width) * a.height;
    for (std::size_t p = 0; p < n; ++p) {
      const std::uint8_t* c = &a.data[4 * p];
      if (c[0] != bg.data[0] || c[1] != bg.data[1] || c[2] != bg.data[2]) ++covered;
      colours.insert(std::uint32_t(c[0]) << 16 | std::uint32_t(c[1]) << 8 | c[2]);
    }
    const bool ok = covered * 10 >= n && colours.size() >= 64;
    std::printf("%s: %zu of %zu pixels off the background, %zu colours\n", ok ? "ok" : "FAIL", covered, n, colours.size());
    return ok ? 0 : 1;
  }
  if (mode == "overlay" && argc == 4) {
    ImageRGBA8 a, b;
    if (!load(argv[2], a) || !load(argv[3], b)) return 2;
    if (a.width != b.width || a.height != b.height) {
      std::printf("FAIL: sizes differ: %dx%d vs %dx%d\n", a.width, a.height, b.width, b.height);
      return 1;
    }
    // Rows of ImageRGBA8 from the io loader are bottom first: the top-left box is at high y.
    int maxX = -1, minY = a.height, worstOutside = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, channelDiff(a, b, (std::size_t(y) * a.width + x) * 4 + std::size_t(c)));
        if (d > 1) maxX = std::max(maxX, x), minY = std::min(minY, y);
      }
    if (maxX < 0) {
      std::printf("FAIL: the window shows no overlay (identical to the screenshot)\n");
      return 1;
    }
    // Outside the box [0, maxX] x [minY, top] the two must agree within one 8-bit step.
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        if (x <= maxX && y >= minY) continue;
        for (int c = 0; c < 3; ++c)
          worstOutside = std::max(worstOutside, channelDiff(a, b, (std::size_t(y) * a.width + x) * 4 + std::size_t(c)));
      }
    const int boxW = maxX + 1, boxH = a.height - minY;
    const bool ok = worstOutside <= 1 && boxH < a.height;
    std::printf("%s: overlay box %dx%d at the top-left; outside it the window differs from the screenshot by at most %d/255\n",
                ok ? "ok" : "FAIL", boxW, boxH, worstOutside);
    return ok ? 0 : 1;
  }
  if (mode == "csv" && argc == 4) {
    auto scene = buildScene(argv[2], {});
    if (!scene.isOk()) return usage();
    std::size_t triangles = 0;
    for (const Draw& d : scene->draws) triangles += scene->meshes[std::size_t(d.mesh)].triangleCount();
    std::ifstream in(argv[3]);
    if (!in) return usage();
    std::string line;
    std::getline(in, line);
    if (line.rfind("draw,triangle,t_x,t_y,t_z,b_x,b_y,b_z,n_x,n_y,n_z,handedness,flags,", 0) != 0) {
      std::printf("FAIL: unexpected header '%s'\n", line.c_str());
      return 1;
    }
    std::size_t rows = 0, bad = 0;
    double worstUnit = 0;
    while (std::getline(in, line)) {
      ++rows;
      std::vector<double> v;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) {
        char* end = nullptr;
        const double x = std::strtod(cell.c_str(), &end);
        if (cell.empty() || *end || !std::isfinite(x)) ++bad;
        v.push_back(x);
      }
      if (v.size() != 15) {
        ++bad;
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        const double len = std::sqrt(v[2 + 3 * k] * v[2 + 3 * k] + v[3 + 3 * k] * v[3 + 3 * k] + v[4 + 3 * k] * v[4 + 3 * k]);
        worstUnit = std::max(worstUnit, std::abs(len - 1.0));
      }
      if (v[11] != 1 && v[11] != -1) ++bad;
    }
    const bool ok = rows == triangles && bad == 0 && worstUnit < 1e-5;
    std::printf("%s: %zu rows for %zu triangles, %zu bad cells, largest | |T|,|B|,|N| - 1 | = %.2e\n", ok ? "ok" : "FAIL", rows, triangles,
                bad, worstUnit);
    return ok ? 0 : 1;
  }
  return usage();
}
