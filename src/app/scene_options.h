// gsbump app: the scene options every command that builds a scene shares (--tess,
// --bump-strength, --displace, --detail-bump, --shadows, --mesh, --normal-map,
// --height-map), parsed and loaded once, so render, compare, demo and study read them
// the same way. Each command's requireOnly list says which of them it accepts.
#pragma once

#include "app/args.h"
#include "core/scene.h"

namespace gsb {

// One kUsage (or the image's input error) naming the option at fault; --mesh with
// --scene is a usage error.
Result<SceneOptions> sceneOptionsOf(const Args& args);

}  // namespace gsb
