// gsbump io: Wavefront OBJ (+ MTL) through tinyobjloader (Debian's libtinyobjloader).
//
// gsbump reads the files itself (the .obj, every `mtllib`, every texture), hands the
// text to tinyobjloader with its triangulation off, and then validates and triangulates
// on its own: tinyobjloader's polygon triangulation reads vertex positions without a
// range check, so an index past the end in a 5-gon would be read before anyone could
// refuse it. Faces are fan-triangulated from their first corner (right for convex
// polygons). Lines and points are refused (not-triangles). One part per material.
// Textures: `norm` is a normal map; `map_Bump`/`bump` is a normal map too unless the
// image is grey (r = g = b everywhere), then it is a height map converted with its
// `-bm` multiplier; `map_Kd` is the base colour, `Kd` its factor.
#pragma once

#include <string>

#include "io/asset.h"

namespace gsb::io {

Result<LoadedAsset> loadObj(const std::string& path);

// `objText` and `mtlText` already in memory; textures are read relative to `baseDir`
// unless `loadTextures` is false (then they are ignored). The fuzz target calls this.
Result<LoadedAsset> parseObj(const std::string& file, const std::string& objText, const std::string& mtlText,
                             const std::string& baseDir, bool loadTextures = true);

}  // namespace gsb::io
