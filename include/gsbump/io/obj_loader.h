// gsbump io: Wavefront OBJ (+ MTL) through tinyobjloader (Debian's libtinyobjloader).
//
// gsbump reads the files itself (the .obj, every `mtllib`, every texture), hands the
// text to tinyobjloader with its triangulation off, and then validates and triangulates
// on its own: tinyobjloader's polygon triangulation reads vertex positions without a
// range check, so an index past the end in a 5-gon would be read before anyone could
// refuse it. Faces are fan-triangulated from their first corner (right for convex
// polygons). Lines and points are skipped with a warning (a file with nothing else is
// not-triangles). One part per material and per "texcoords on every corner or not":
// the faces with a corner that lacks `vt` form a part of their own, hasTexcoords false.
// Textures: `norm` is a normal map; `map_Bump`/`bump` is a normal map too unless the
// image is grey (r = g = b everywhere), then it is a height map converted with its
// `-bm` multiplier; `map_Kd` is the base colour, `Kd` its factor.
//
// Files as found in the wild: MTL and texture paths may use backslashes, blanks and
// double quotes, and textures are relative to their MTL's directory (a path that does
// not exist there is tried by its file name alone). A missing MTL, or a texture that is
// missing or does not decode, is a warning (LoadedAsset::warnings) and the default
// material or no texture; zero-length and NaN normals are repaired (repairNormals) with
// a warning per part. UTF-16 and UTF-32 text is refused (encoding); a UTF-8 BOM is
// skipped.
#pragma once

#include <string>

#include <gsbump/io/asset.h>

namespace gsb::io {

Result<LoadedAsset> loadObj(const std::string& path);

// `objText` and `mtlText` already in memory (`mtlText` stands for all the files the
// OBJ's `mtllib` lines name); textures are read relative to `baseDir` unless
// `loadTextures` is false (then they are ignored). The fuzz target calls this.
Result<LoadedAsset> parseObj(const std::string& file, const std::string& objText, const std::string& mtlText, const std::string& baseDir,
                             bool loadTextures = true);

}  // namespace gsb::io
