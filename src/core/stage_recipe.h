// gsbump core (internal): the unchecked recipe behind setupStageRecipe, shared with the
// renderer's program cache (render/program_cache.cpp), which adds its test-only defines and
// compiles variants the public call refuses (zero lights, to test a compile failure).
#pragma once

#include <gsbump/core/shader_kit.h>

namespace gsb {

// `stage` of `method` for `features`; `naive` already reduced to the method's own (Method::naive).
// Precondition: the method has that stage (the public call checks it).
StageRecipe stageRecipe(const Method& method, ShaderStage stage, std::uint32_t features, bool naive);

}  // namespace gsb
