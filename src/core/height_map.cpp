#include <gsbump/core/height_map.h>

#include <algorithm>
#include <cmath>

namespace gsb {
namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 374761393u + y * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return h ^ (h >> 16);
}

float lattice(int x, int y, int period, std::uint32_t seed) {
  const int wx = ((x % period) + period) % period, wy = ((y % period) + period) % period;
  return float(hash(std::uint32_t(wx), std::uint32_t(wy), seed) & 0xffffu) / 65535.0f;
}

// Smooth value noise with lattice period `period`, evaluated at (u,v) in lattice units.
float valueNoise(float u, float v, int period, std::uint32_t seed) {
  const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
  const float fx = smoothstep(0, 1, u - float(x0)), fy = smoothstep(0, 1, v - float(y0));
  const float a = lattice(x0, y0, period, seed), b = lattice(x0 + 1, y0, period, seed);
  const float c = lattice(x0, y0 + 1, period, seed), d = lattice(x0 + 1, y0 + 1, period, seed);
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

}  // namespace

ImageF makeBrickHeight(int size, int rows) {
  ImageF h(size, size, 1);
  const float mortar = 0.035f, bevel = 0.03f;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = (float(x) + 0.5f) / float(size), v = (float(y) + 0.5f) / float(size);
      const float row = v * float(rows);
      const int course = int(std::floor(row));
      const float bu = u * 2.0f + (course % 2 ? 0.5f : 0.0f);
      // Distance (in tile units) to the nearest mortar centre line, horizontally and vertically.
      const float dv = std::min(row - float(course), float(course + 1) - row) / float(rows);
      const float du = std::min(bu - std::floor(bu), std::ceil(bu) - bu) / 2.0f;
      const float d = std::min(du, dv);
      h.at(x, y, 0) = smoothstep(mortar / 2, mortar / 2 + bevel, d);
    }
  }
  return h;
}

ImageF makeStuccoHeight(int size, std::uint32_t seed) {
  ImageF h(size, size, 1);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      float sum = 0, amp = 0.5f, norm = 0;
      for (int o = 0; o < 4; ++o) {
        const int period = 8 << o;
        const float u = float(x) / float(size) * float(period), v = float(y) / float(size) * float(period);
        sum += amp * valueNoise(u, v, period, seed + std::uint32_t(o));
        norm += amp;
        amp *= 0.5f;
      }
      h.at(x, y, 0) = sum / norm;
    }
  }
  return h;
}

ImageF makeBrickColor(const ImageF& brick) {
  ImageF c(brick.width, brick.height, 3);
  const glm::vec3 mortar(0.62f, 0.60f, 0.56f), face(0.66f, 0.26f, 0.18f);
  for (int y = 0; y < brick.height; ++y)
    for (int x = 0; x < brick.width; ++x) {
      const float k = brick.at(x, y, 0);
      const float speckle = 0.9f + 0.1f * float(hash(std::uint32_t(x / 3), std::uint32_t(y / 3), 11u) & 255u) / 255.0f;
      const glm::vec3 col = (mortar * (1 - k) + face * k) * speckle;
      for (int i = 0; i < 3; ++i) c.at(x, y, i) = col[i];
    }
  return c;
}

ImageF makeStuccoColor(const ImageF& stucco) {
  ImageF c(stucco.width, stucco.height, 3);
  for (int y = 0; y < stucco.height; ++y)
    for (int x = 0; x < stucco.width; ++x) {
      const float k = 0.85f + 0.15f * stucco.at(x, y, 0);
      c.at(x, y, 0) = 0.90f * k, c.at(x, y, 1) = 0.86f * k, c.at(x, y, 2) = 0.76f * k;
    }
  return c;
}

ImageF heightToNormal(const ImageF& h, float strength) {
  ImageF n(h.width, h.height, 3);
  for (int y = 0; y < h.height; ++y) {
    for (int x = 0; x < h.width; ++x) {
      const float dx = (h.wrapped(x + 1, y, 0) - h.wrapped(x - 1, y, 0)) * 0.5f;
      const float dy = (h.wrapped(x, y + 1, 0) - h.wrapped(x, y - 1, 0)) * 0.5f;
      const glm::vec3 v = glm::normalize(glm::vec3(-strength * dx, -strength * dy, 1.0f));
      n.at(x, y, 0) = v.x, n.at(x, y, 1) = v.y, n.at(x, y, 2) = v.z;
    }
  }
  return n;
}

ImageRGBA8 encodeNormalMap(const ImageF& normals) {
  ImageF rgb(normals.width, normals.height, 3);
  for (std::size_t i = 0; i < normals.data.size(); ++i) rgb.data[i] = normals.data[i] * 0.5f + 0.5f;
  return toRGBA8(rgb);
}

glm::vec3 decodeNormal(glm::u8vec4 texel) {
  // GL's UNORM8 conversion is c/255; then the shader's rgb*2 - 1.
  return glm::vec3(texel) / 255.0f * 2.0f - 1.0f;
}

}  // namespace gsb
