// gsbump core: triangle meshes.
//
// Conventions
// - Indexed triangle list, counter-clockwise front faces, right-handed object space.
// - Texture coordinates (s,t) = (u,v): u grows to the right of the image, v upwards
//   (GL convention: v = 0 is the first row uploaded).
// - Normals are expected to be unit length; gsbump normalises them again in every path.
// - Tangents are not stored here: producing them is what the paths under test do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/status.h>

namespace gsb {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  std::vector<std::uint32_t> indices;  // 3 per triangle

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return indices.size() / 3; }
};

// Checks sizes, index ranges and finiteness. The message names the first offending
// vertex and attribute, e.g. "mesh 'torus': vertex 17 texcoord is NaN".
Status validateMesh(const Mesh& mesh, const std::string& name);

// Appends `other` to `mesh` (indices rebased).
void appendMesh(Mesh& mesh, const Mesh& other);

// A planar grid of (cellsX x cellsY) quads. `corner` is the position of texcoord
// grid (0,0), `axisX`/`axisY` span the grid; uvOf maps the grid parameter (a,b) in
// [0,1]^2 to the texture coordinate. The normal is normalize(cross(axisX, axisY)).
template <class UvOf>
Mesh makeGrid(int cellsX, int cellsY, glm::vec3 corner, glm::vec3 axisX, glm::vec3 axisY, UvOf uvOf) {
  Mesh m;
  const glm::vec3 n = glm::normalize(glm::cross(axisX, axisY));
  for (int j = 0; j <= cellsY; ++j) {
    for (int i = 0; i <= cellsX; ++i) {
      const float a = float(i) / float(cellsX), b = float(j) / float(cellsY);
      m.positions.push_back(corner + a * axisX + b * axisY);
      m.normals.push_back(n);
      m.texcoords.push_back(uvOf(a, b));
    }
  }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (cellsX + 1) + i); };
  for (int j = 0; j < cellsY; ++j) {
    for (int i = 0; i < cellsX; ++i) {
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

// An axis-aligned box of half-extent h centred at the origin: 6 faces, 4 vertices
// each, every face mapped with orthogonal texcoords [0,repeat]^2 and handedness +1.
Mesh makeBox(glm::vec3 h, float repeat);

}  // namespace gsb
