// gsbump app: `gsbump tangents MESH --method M --out FILE` exports the tangents one
// method gives a mesh file, as FILE.csv and FILE.gltf (docs/formats.md).
#pragma once

#include "app/args.h"

namespace gsb {

// MESH is the command's positional argument; returns the exit code.
int runTangents(const Args& args);

}  // namespace gsb
