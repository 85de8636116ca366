// gsbump app: `gsbump bake`, the normal map of HIGH in LOW's texture layout for one
// runtime method's frame (bake/baker.h), written only when complete, with --check its
// round trip (app/bake_check.h).
#pragma once

#include "app/args.h"

namespace gsb {

int runBake(const Args& args);

}  // namespace gsb
