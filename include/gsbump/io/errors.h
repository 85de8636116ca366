// gsbump io: the catalogue of bad-input errors.
//
// Every loader failure is one line "FILE: NAME: what was wrong", where NAME is one of
// the kinds below (docs/formats.md lists them with an example each). The Status code
// is kInvalidInput, kNonFinite or kIo, all of which exit 2.
#pragma once

#include <string>

#include <gsbump/core/status.h>

namespace gsb::io {

enum class BadInput {
  kMissingFile,      // "missing-file": a file (the mesh, a .bin, a .mtl, a texture) does not exist
  kNotRegularFile,   // "not-a-file": a directory or another non-regular file
  kUnreadable,       // "unreadable": open/read failed, or the file is larger than 1 GiB
  kUnknownFormat,    // "unknown-format": extension not .obj, .gltf or .glb
  kBadMagic,         // "bad-magic": GLB header magic/version, image signature
  kTruncated,        // "truncated": the file ends before a structure it declares
  kParse,            // "parse": the text or JSON does not parse
  kSchema,           // "schema": JSON is valid but not valid glTF (missing or wrong-typed fields)
  kAccessorRange,    // "accessor-range": an accessor reads past its buffer view
  kBufferViewRange,  // "buffer-view-range": a buffer view reaches past its buffer
  kBadReference,     // "bad-reference": an index to an accessor, view, buffer, texture, image or material that does not exist
  kIndexRange,       // "index-range": a vertex index >= the vertex count
  kNotTriangles,     // "not-triangles": a file with points or lines but no triangles
  kNonFinite,        // "non-finite": NaN or Inf in an attribute
  kAbsurdCount,      // "absurd-count": more elements than the file could hold, or over the limits
  kBadTangent,       // "bad-tangent": TANGENT w is not +-1
  kNoTexcoords,      // "no-texcoords": `tangents` (or stability --mesh) on a mesh with no texture coordinates at all
  kUnsupported,      // "unsupported": valid glTF that gsbump does not handle (sparse index accessors, a required extension such as Draco)
  kImageDecode,      // "image-decode": the image data does not decode
  kImageEmpty,       // "image-empty": 0x0
  kImageTooLarge,    // "image-too-large": a side over 16384
  kEmpty,            // "empty": no triangles at all
  kEncoding,         // "encoding": a text file (OBJ, MTL) that is UTF-16 or UTF-32, or holds NUL bytes
  kJointRange,       // "joint-range": a JOINTS_n index past the skin's joints, or a skin joint that is not a node
  kBadWeight,        // "bad-weight": a WEIGHTS_n weight that is negative, NaN or Inf
  kBadKeyframes,     // "bad-keyframes": an animation sampler whose input is not increasing or not finite, or whose output does not fit it
};

const char* badInputName(BadInput kind);
ErrorCode badInputCode(BadInput kind);

// "FILE: NAME: detail" with the matching ErrorCode.
Status badInput(const std::string& file, BadInput kind, const std::string& detail);

// Every kind, in declaration order (tests and docs walk the catalogue).
const BadInput* allBadInputs(int* count);

// True when `st` is badInput(file, kind, ...): its message starts "FILE: NAME: ".
bool isBadInput(const Status& st, const std::string& file, BadInput kind);

// A loader's warning (LoadedAsset::warnings, "FILE: what was skipped or replaced") as
// the error --strict makes of it: "FILE: KIND: what ...", exit 2. The kind follows the
// warning's text: the kind it quotes as "(KIND: detail)" (a texture that does not
// decode), missing-file or not-a-file for a file that cannot be read, not-triangles for
// skipped lines and points, non-finite for replaced normals, unsupported otherwise.
Status warningAsError(const std::string& file, const std::string& warning);

}  // namespace gsb::io
