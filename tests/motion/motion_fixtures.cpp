#include "motion_fixtures.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include <gsbump/io/gltf_writer.h>

namespace gsb::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n normalised as the loader's repairNormals does (in double, rounded once to float),
// repeated until it is a fixed point, so the loaded normal is this one.
glm::vec3 stableNormal(const glm::dvec3& n) {
  glm::vec3 v(n / glm::length(n));
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 next(glm::dvec3(v) / glm::length(glm::dvec3(v)));
    if (next == v) break;
    v = next;
  }
  return v;
}

// A tangent-space normal map from the gradient (dh/du, dh/dv) of a height field on the
// unit square, sampled at texel centres: n = normalize(-dh/du, -dh/dv, 1), stored as
// round(255 * (n / 2 + 1 / 2)), row 0 at v = 0; the PNG is written top row first.
io::LoadedTexture normalMapOf(int side, const std::function<glm::dvec2(double, double)>& gradient) {
  auto img = std::make_shared<ImageRGBA8>(side, side);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const glm::dvec2 g = gradient((x + 0.5) / side, (y + 0.5) / side);
      const glm::dvec3 n = glm::normalize(glm::dvec3(-g.x, -g.y, 1.0));
      std::uint8_t* px = &img->data[(std::size_t(y) * std::size_t(side) + std::size_t(x)) * 4];
      for (int c = 0; c < 3; ++c) px[c] = std::uint8_t(std::lround(255.0 * (0.5 * n[c] + 0.5)));
      px[3] = 255;
    }
  std::vector<std::uint8_t> topFirst(img->data.size());
  const std::size_t row = std::size_t(side) * 4;
  for (int y = 0; y < side; ++y) std::copy_n(&img->data[std::size_t(y) * row], row, &topFirst[std::size_t(side - 1 - y) * row]);
  io::LoadedTexture t;
  stbi_write_png_to_func([](void* ctx, void* data,
                            int size) { static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), std::size_t(size)); },
                         &t.encoded, side, side, 4, topFirst.data(), int(row));
  t.image = std::move(img);
  t.mime = "image/png";
  return t;
}

// The brick wall's height: 1 on a brick, 0 in the mortar, a linear bevel between.
double brickHeight(double u, double v) {
  constexpr double kRows = 4, kAcross = 2, kMortar = 0.04, kBevel = 0.08;  // in brick heights / widths
  const double rv = v * kRows, row = std::floor(rv);
  double ru = u * kAcross + (std::fmod(row, 2.0) != 0 ? 0.5 : 0.0);
  ru -= std::floor(ru);
  const double fv = rv - row;
  // Distance to the nearest brick edge, in brick heights (a brick is twice as wide as high).
  const double du = std::min(ru, 1 - ru) * 2.0, dv = std::min(fv, 1 - fv);
  const double d = std::min(du, dv) - kMortar;
  return std::clamp(d / kBevel, 0.0, 1.0);
}

io::LoadedMaterial material(const std::string& name, io::LoadedTexture normalMap) {
  io::LoadedMaterial m;
  m.name = name;
  m.normalMap = std::move(normalMap);
  m.normalScale = 1.0f;
  m.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  return m;
}

// The tube's vertex at angle index j (of kTubeAround) and row i, with texcoord u and
// tangent sign w (the tangent is w * dP/dtheta normalised, with handedness w).
struct TubeColumn {
  int j;
  float u, w;
};

io::LoadedPart tubePart(const std::string& name, const std::vector<std::vector<TubeColumn>>& islands) {
  io::LoadedPart p;
  p.name = name;
  p.material = 0;
  std::vector<glm::vec4> tangents;
  InfluenceSet set;
  for (const std::vector<TubeColumn>& island : islands) {
    const std::uint32_t base = std::uint32_t(p.mesh.positions.size());
    const std::uint32_t columns = std::uint32_t(island.size());
    for (int i = 0; i <= kTubeAlong; ++i) {
      const double y = double(kTubeLength) * i / kTubeAlong;
      const double t = std::clamp((y - 0.6) / 0.8, 0.0, 1.0);
      for (const TubeColumn& c : island) {
        const double theta = 2 * kPi * (c.j % kTubeAround) / kTubeAround;  // the seam column lands exactly on theta = 0
        const double ct = std::cos(theta), st = std::sin(theta);
        p.mesh.positions.push_back(glm::vec3(glm::dvec3(kTubeRadius * ct, y, -kTubeRadius * st)));
        p.mesh.normals.push_back(stableNormal({ct, 0, -st}));
        p.mesh.texcoords.push_back({c.u, float(i) / kTubeAlong});
        const glm::vec3 tangent = stableNormal(glm::dvec3(-st, 0, -ct) * double(c.w));
        tangents.push_back(glm::vec4(tangent, c.w));
        if (t == 0.0) {
          set.joints.push_back({0, 0, 0, 0});
          set.weights.push_back({1, 0, 0, 0});
        } else if (t == 1.0) {
          set.joints.push_back({1, 0, 0, 0});
          set.weights.push_back({1, 0, 0, 0});
        } else {
          const float child = float(t);
          set.joints.push_back({0, 1, 0, 0});
          set.weights.push_back({1.0f - child, child, 0, 0});
        }
      }
    }
    // Counter-clockwise about the outward normal: theta grows from a to b, y from b to c.
    for (std::uint32_t i = 0; i < std::uint32_t(kTubeAlong); ++i)
      for (std::uint32_t k = 0; k + 1 < columns; ++k) {
        const std::uint32_t a = base + i * columns + k, b = a + 1, c = b + columns, d = a + columns;
        p.mesh.indices.insert(p.mesh.indices.end(), {a, b, c, a, c, d});
      }
  }
  p.tangents = std::move(tangents);
  p.deformer.influences.push_back(std::move(set));
  return p;
}

// The rotation of the child joint about +Z by `degrees`, as glTF's (x, y, z, w).
void appendRotation(std::vector<double>& v, double degrees) {
  const double half = degrees * kPi / 360.0;
  v.insert(v.end(), {0.0, 0.0, std::sin(half), std::cos(half)});
}

io::LoadedAnimation bend(const std::string& name, Interpolation interpolation) {
  io::LoadedAnimation an;
  an.name = name;
  AnimationSampler s;
  s.interpolation = interpolation;
  s.width = 4;
  const double omega = 120.0 * kPi / 180.0;  // rad/s
  for (int k = 0; k <= 4; ++k) {
    const double t = 0.25 * k, degrees = 30.0 * k, half = degrees * kPi / 360.0;
    s.times.push_back(t);
    // dq/dt of the uniform rotation q(t) = (0, 0, sin(omega t / 2), cos(omega t / 2)).
    const double tangent[4] = {0.0, 0.0, 0.5 * omega * std::cos(half), -0.5 * omega * std::sin(half)};
    if (interpolation == Interpolation::kCubicSpline) s.values.insert(s.values.end(), tangent, tangent + 4);
    appendRotation(s.values, degrees);
    if (interpolation == Interpolation::kCubicSpline) s.values.insert(s.values.end(), tangent, tangent + 4);
  }
  an.samplers.push_back(std::move(s));
  an.channels.push_back({2, ChannelPath::kRotation, 0});
  an.start = 0, an.end = 1;
  return an;
}

io::LoadedAsset skinnedAsset(const std::string& file, io::LoadedPart part, io::LoadedMaterial mat) {
  io::LoadedAsset a;
  a.file = file;
  a.format = "gltf";
  a.parts.push_back(std::move(part));
  a.materials.push_back(std::move(mat));
  a.nodes.resize(3);
  a.nodes[0].name = a.parts[0].name;
  a.nodes[0].skin = 0;
  a.nodes[1].name = "root";
  a.nodes[2].name = "child";
  a.nodes[2].parent = 1;
  a.nodes[2].translation = {0, 1, 0};
  io::LoadedSkin skin;
  skin.name = "bones";
  skin.joints = {1, 2};
  glm::dmat4 childInverse(1.0);
  childInverse[3] = glm::dvec4(0, -1, 0, 1);  // the child's bind world is translation (0, 1, 0)
  skin.inverseBind = {glm::dmat4(1.0), childInverse};
  a.skins.push_back(std::move(skin));
  a.instances.push_back({0, glm::dmat4(1.0), a.nodes[0].name, 0});
  return a;
}

}  // namespace

io::LoadedTexture bumpsNormalMap(int side) {
  return normalMapOf(side, [](double u, double v) {
    constexpr double kSlope = 0.6, kFreq = 2 * kPi * 4;
    return glm::dvec2(kSlope * std::cos(kFreq * u) * std::sin(kFreq * v), kSlope * std::sin(kFreq * u) * std::cos(kFreq * v));
  });
}

io::LoadedTexture bricksNormalMap(int side) {
  // Central differences of the height over one texel, in units where a brick's bevel
  // (0.08 brick heights, 0.02 of the texture) rises with slope 1.
  const double h = 1.0 / side, scale = 0.02;
  return normalMapOf(side, [h, scale](double u, double v) {
    const auto wrap = [](double x) { return x - std::floor(x); };
    const double gu = (brickHeight(wrap(u + h), v) - brickHeight(wrap(u - h), v)) / (2 * h);
    const double gv = (brickHeight(u, wrap(v + h)) - brickHeight(u, wrap(v - h))) / (2 * h);
    return glm::dvec2(gu, gv) * scale;
  });
}

io::LoadedAsset skinnedTube() {
  std::vector<TubeColumn> columns;
  for (int j = 0; j <= kTubeAround; ++j) columns.push_back({j, float(j) / kTubeAround, 1.0f});
  io::LoadedAsset a = skinnedAsset("tube", tubePart("tube", {columns}), material("bumps", bumpsNormalMap()));
  a.animations = {bend("Bend", Interpolation::kLinear), bend("BendStep", Interpolation::kStep),
                  bend("BendCubic", Interpolation::kCubicSpline)};
  return a;
}

io::LoadedAsset mirroredSkinned() {
  constexpr int kHalf = kTubeAround / 2;
  std::vector<TubeColumn> first, mirrored;
  for (int j = 0; j <= kHalf; ++j) first.push_back({j, float(j) / kHalf, 1.0f});
  for (int j = kHalf; j <= kTubeAround; ++j) mirrored.push_back({j, float(kTubeAround - j) / kHalf, -1.0f});
  io::LoadedAsset a = skinnedAsset("mirrored", tubePart("mirrored tube", {first, mirrored}), material("bricks", bricksNormalMap()));
  a.animations = {bend("Bend", Interpolation::kLinear)};
  return a;
}

io::LoadedAsset morphPlane(bool tangentDeltas) {
  constexpr int kCells = 24;
  constexpr double kBumpHeight = 0.4, kBumpWidth2 = 0.25, kTwist = kPi / 4;
  io::LoadedPart p;
  p.name = tangentDeltas ? "morph plane (tangent deltas)" : "morph plane";
  p.material = 0;
  MorphTarget bump, twist;
  std::vector<glm::vec4> tangents;
  for (int i = 0; i <= kCells; ++i)
    for (int k = 0; k <= kCells; ++k) {
      const double x = -1.0 + 2.0 * k / kCells, y = -1.0 + 2.0 * i / kCells;
      p.mesh.positions.push_back(glm::vec3(glm::dvec3(x, y, 0)));
      p.mesh.normals.push_back({0, 0, 1});
      p.mesh.texcoords.push_back(glm::vec2(glm::dvec2((x + 1) / 2, (y + 1) / 2)));
      tangents.push_back({1, 0, 0, 1});
      // The bump: S = (x, y, f), n = normalize(-f_x, -f_y, 1), dS/du ~ (1, 0, f_x).
      const double f = kBumpHeight * std::exp(-(x * x + y * y) / kBumpWidth2);
      const double fx = -2 * x / kBumpWidth2 * f, fy = -2 * y / kBumpWidth2 * f;
      bump.positions.push_back(glm::vec3(glm::dvec3(0, 0, f)));
      bump.normals.push_back(glm::vec3(glm::normalize(glm::dvec3(-fx, -fy, 1)) - glm::dvec3(0, 0, 1)));
      bump.tangents.push_back(glm::vec3(glm::normalize(glm::dvec3(1, 0, fx)) - glm::dvec3(1, 0, 0)));
      // The twist: S = (x cos phi, y, -x sin phi), dS/dx = (cos phi, 0, -sin phi),
      // dS/dy = (-x phi' sin phi, 1, -x phi' cos phi), n ~ dS/dx x dS/dy = (sin phi, x phi', cos phi).
      const double phi = kTwist * y, c = std::cos(phi), s = std::sin(phi);
      twist.positions.push_back(glm::vec3(glm::dvec3(x * c - x, 0, -x * s)));
      twist.normals.push_back(glm::vec3(glm::normalize(glm::dvec3(s, x * kTwist, c)) - glm::dvec3(0, 0, 1)));
      twist.tangents.push_back(glm::vec3(glm::dvec3(c, 0, -s) - glm::dvec3(1, 0, 0)));
    }
  for (std::uint32_t i = 0; i < std::uint32_t(kCells); ++i)
    for (std::uint32_t k = 0; k < std::uint32_t(kCells); ++k) {
      const std::uint32_t a = i * (kCells + 1) + k, b = a + 1, c = b + kCells + 1, d = a + kCells + 1;
      p.mesh.indices.insert(p.mesh.indices.end(), {a, b, c, a, c, d});
    }
  if (tangentDeltas) {
    p.tangents = std::move(tangents);
  } else {
    bump.tangents.clear();
    twist.tangents.clear();
  }
  p.deformer.targets = {bump, twist};
  p.morphWeights = {0.0f, 0.0f};
  io::LoadedAsset a;
  a.file = tangentDeltas ? "morph_tangents" : "morph_no_tangents";
  a.format = "gltf";
  a.parts.push_back(std::move(p));
  a.materials.push_back(material("bumps", bumpsNormalMap()));
  a.nodes.resize(1);
  a.nodes[0].name = "plane";
  a.instances.push_back({0, glm::dmat4(1.0), "plane", 0});
  io::LoadedAnimation morph;
  morph.name = "Morph";
  AnimationSampler s;
  s.interpolation = Interpolation::kLinear;
  s.times = {0.0, 0.5, 1.0};
  s.values = {0, 0, 1, 1, 0, 0};
  s.width = 2;
  morph.samplers.push_back(std::move(s));
  morph.channels.push_back({0, ChannelPath::kWeights, 0});
  morph.start = 0, morph.end = 1;
  a.animations.push_back(std::move(morph));
  return a;
}

Result<std::vector<FixtureFile>> fixtureFiles() {
  std::vector<FixtureFile> out;
  const io::LoadedAsset tube = skinnedTube();
  out.push_back({"tube.gltf", io::gltfText(tube)});
  auto glb = io::glbBytes(tube);
  if (!glb.isOk()) return glb.status();
  out.push_back({"tube.glb", std::move(glb.value())});
  out.push_back({"mirrored.gltf", io::gltfText(mirroredSkinned())});
  out.push_back({"morph_tangents.gltf", io::gltfText(morphPlane(true))});
  out.push_back({"morph_no_tangents.gltf", io::gltfText(morphPlane(false))});
  return out;
}

}  // namespace gsb::motion
