// gsbump app: the scene options every command that builds a scene shares (--tess,
// --bump-strength, --displace, --detail-bump, --shadows, --mesh, --normal-map,
// --height-map), parsed and loaded once, so render, compare, demo and study read them
// the same way. Each command's row of the command table (app/command_table.cpp) says
// which of them it accepts.
#pragma once

#include "app/args.h"
#include "scene/mesh_scene.h"
#include "scene/scene.h"

namespace gsb {

// One kUsage (or the image's input error) naming the option at fault; --mesh with
// --scene is a usage error.
Result<SceneOptions> sceneOptionsOf(const Args& args);

// What every command prints after loading a scene, on stderr: each of the loader's
// warnings (what it skipped or replaced; --strict made the first an error instead) as
// "gsbump: warning: ...", and each part drawn without bump mapping as "gsbump: note: ...".
void printLoadMessages(const io::MeshScene& ms);

}  // namespace gsb
