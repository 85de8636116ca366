// gsbump core: glTF animation samplers, evaluated at a time (GL-free).
//
// A sampler is glTF's: increasing key times (seconds) and, per key, one value of
// `width` floats (3 for translation and scale, 4 for a rotation quaternion x y z w, the
// mesh's target count for morph weights); CUBICSPLINE keys hold three values each, in
// glTF's order (in-tangent a_k, value v_k, out-tangent b_k). sampleAnimation follows
// the glTF 2.0 specification, appendix C ("Animation Sampler Interpolation Modes"):
// - the time is clamped to [times.front(), times.back()] (before the first key the first
//   value holds, after the last the last);
// - STEP holds v_k on [t_k, t_k+1);
// - LINEAR interpolates componentwise, except rotations, which are slerped on the
//   shorter arc (the second quaternion negated when the dot product is negative; a
//   normalised lerp when the two are closer than 1e-6 rad, where slerp's division by
//   sin(angle) loses its digits);
// - CUBICSPLINE is the cubic Hermite spline with the tangents scaled by the interval
//   t_k+1 - t_k; a rotation's result is normalised.
// Everything is computed in double and returned in double: a pose is built once per
// frame on the CPU and rounded to float where the GPU needs it (the joint matrices).
// Reference: https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html#appendix-c-interpolation
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gsb {

enum class Interpolation { kStep, kLinear, kCubicSpline };
// What a channel animates: a node's translation, rotation, scale, or its morph weights.
enum class ChannelPath { kTranslation, kRotation, kScale, kWeights };

const char* interpolationName(Interpolation i);  // "STEP", "LINEAR", "CUBICSPLINE"
const char* channelPathName(ChannelPath p);      // "translation", "rotation", "scale", "weights"

struct AnimationSampler {
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<double> times;   // strictly increasing, finite, at least one
  std::vector<double> values;  // times.size() * width, or 3 * that for CUBICSPLINE
  int width = 0;               // floats per value
};

// Preconditions: checkSampler(s) is empty. `rotation` selects the quaternion rules
// (width 4). Writes `s.width` values to `out`.
void sampleAnimation(const AnimationSampler& s, double time, bool rotation, double* out);

// Empty when the sampler is usable, else what is wrong ("input is not increasing at key
// 3 (0.5 after 0.5)", "output has 10 values, not 12 (4 keys x 3)", "input is NaN at key 2").
std::string checkSampler(const AnimationSampler& s);

// Spherical linear interpolation of unit quaternions on the shorter arc (the rule above).
glm::dquat slerpShorter(const glm::dquat& a, const glm::dquat& b, double u);

}  // namespace gsb
