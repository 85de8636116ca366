// gsbump app: `gsbump tangents MESH --method M --out FILE` exports the tangents one
// method gives a mesh file, as FILE.csv and FILE.gltf (docs/formats.md).
#pragma once

namespace gsb {

// Whole command line (argv[1] == "tangents"); returns the exit code.
int runTangentsCommand(int argc, char** argv);

}  // namespace gsb
