// gsbump core, internal: an animation sampler with a known fault built in, for the tests
// that must catch it (tests/unit/animation_test.cpp). Not installed.
#pragma once

#include <gsbump/core/animation.h>

namespace gsb {

enum class SamplerFault {
  kNone,
  kLerpRotations,  // LINEAR rotations interpolated componentwise and normalised (nlerp), not slerped
};

// sampleAnimation with `fault` (kNone: sampleAnimation itself).
void sampleAnimationWithFault(const AnimationSampler& s, double time, bool rotation, double* out, SamplerFault fault);

}  // namespace gsb
