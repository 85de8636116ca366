// Uses gsbump through its installed package: a unit quad whose u runs along +x and v
// along +y, parsed from OBJ text by gsbump::io, must get robust corner tangents
// (gsbump::core) of (1, 0, 0) with handedness +1 at every corner.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gsbump/gsbump.h>

#include <gsbump/io/obj_loader.h>  // gsbump::io's headers, on the same include path

int main() {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 1\n"
      "f 1/1/1 2/2/1 3/3/1 4/4/1\n";
  auto asset = gsb::io::parseObj("quad.obj", obj, "", ".", false);
  if (!asset.isOk()) {
    std::fprintf(stderr, "parseObj: %s\n", asset.status().message.c_str());
    return 1;
  }
  if (asset.value().parts.size() != 1) {
    std::fprintf(stderr, "expected one part, got %zu\n", asset.value().parts.size());
    return 1;
  }
  const gsb::Mesh& quad = asset.value().parts[0].mesh;
  if (gsb::Status st = gsb::validateMesh(quad, "quad"); !st) {
    std::fprintf(stderr, "invalid quad: %s\n", st.message.c_str());
    return 1;
  }
  const std::vector<glm::vec4> t = gsb::cornerTangents(quad);
  if (t.size() != 6) {
    std::fprintf(stderr, "expected 6 corner tangents, got %zu\n", t.size());
    return 1;
  }
  for (const glm::vec4& c : t) {
    if (std::abs(c.x - 1.0f) > 1e-6f || std::abs(c.y) > 1e-6f || std::abs(c.z) > 1e-6f || c.w != 1.0f) {
      std::fprintf(stderr, "unexpected tangent %g %g %g %g\n", c.x, c.y, c.z, c.w);
      return 1;
    }
  }
  std::printf("tangent %g %g %g %g\n", t[0].x, t[0].y, t[0].z, t[0].w);
  return 0;
}
