#include <gsbump/core/animation.h>

#include "core/animation_fault.h"

#include <algorithm>
#include <cmath>

namespace gsb {

const char* interpolationName(Interpolation i) {
  switch (i) {
    case Interpolation::kStep: return "STEP";
    case Interpolation::kLinear: return "LINEAR";
    case Interpolation::kCubicSpline: return "CUBICSPLINE";
  }
  return "?";
}

const char* channelPathName(ChannelPath p) {
  switch (p) {
    case ChannelPath::kTranslation: return "translation";
    case ChannelPath::kRotation: return "rotation";
    case ChannelPath::kScale: return "scale";
    case ChannelPath::kWeights: return "weights";
  }
  return "?";
}

std::string checkSampler(const AnimationSampler& s) {
  if (s.times.empty()) return "input has no keys";
  if (s.width < 1) return "output has no components";
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    if (!std::isfinite(s.times[k])) return "input is NaN or Inf at key " + std::to_string(k);
    if (k && !(s.times[k] > s.times[k - 1]))
      return "input is not increasing at key " + std::to_string(k) + " (" + std::to_string(s.times[k]) + " after " +
             std::to_string(s.times[k - 1]) + ")";
  }
  const std::size_t per = s.interpolation == Interpolation::kCubicSpline ? 3 : 1;
  const std::size_t want = s.times.size() * per * std::size_t(s.width);
  if (s.values.size() != want)
    return "output has " + std::to_string(s.values.size()) + " values, not " + std::to_string(want) + " (" +
           std::to_string(s.times.size()) + " keys x " + (per == 3 ? "3 x " : "") + std::to_string(s.width) + ")";
  for (std::size_t i = 0; i < s.values.size(); ++i)
    if (!std::isfinite(s.values[i])) return "output is NaN or Inf at value " + std::to_string(i);
  return {};
}

glm::dquat slerpShorter(const glm::dquat& a, const glm::dquat& b0, double u) {
  double d = a.x * b0.x + a.y * b0.y + a.z * b0.z + a.w * b0.w;
  glm::dquat b = b0;
  if (d < 0) {
    b = -b0;
    d = -d;
  }
  double ka = 1 - u, kb = u;
  const double angle = std::acos(std::min(d, 1.0));
  if (angle > 1e-6) {
    const double s = std::sin(angle);
    ka = std::sin((1 - u) * angle) / s;
    kb = std::sin(u * angle) / s;
  }
  glm::dquat q(ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z);
  const double len = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return len > 0 ? q / len : a;
}

namespace {

glm::dquat quatAt(const double* v) { return glm::dquat(v[3], v[0], v[1], v[2]); }  // glTF stores x y z w

void storeQuat(const glm::dquat& q, double* out) { out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w; }

void normaliseQuat(double* q) {
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (len > 0)
    for (int c = 0; c < 4; ++c) q[c] /= len;
}

}  // namespace

void sampleAnimation(const AnimationSampler& s, double time, bool rotation, double* out) {
  sampleAnimationWithFault(s, time, rotation, out, SamplerFault::kNone);
}

void sampleAnimationWithFault(const AnimationSampler& s, double time, bool rotation, double* out, SamplerFault fault) {
  const std::size_t w = std::size_t(s.width), n = s.times.size();
  const bool cubic = s.interpolation == Interpolation::kCubicSpline;
  // Value k (the middle of the three for CUBICSPLINE), in-tangent and out-tangent.
  const auto value = [&](std::size_t k) { return s.values.data() + (cubic ? (3 * k + 1) * w : k * w); };
  const auto inTangent = [&](std::size_t k) { return s.values.data() + 3 * k * w; };
  const auto outTangent = [&](std::size_t k) { return s.values.data() + (3 * k + 2) * w; };
  const auto copyKey = [&](std::size_t k) {
    std::copy(value(k), value(k) + w, out);
    if (rotation) normaliseQuat(out);
  };
  if (n == 1 || !(time > s.times.front())) return copyKey(0);
  if (time >= s.times.back()) return copyKey(n - 1);
  // The interval [t_k, t_k+1) holding `time`.
  const std::size_t k = std::size_t(std::upper_bound(s.times.begin(), s.times.end(), time) - s.times.begin()) - 1;
  const double t0 = s.times[k], t1 = s.times[k + 1], dt = t1 - t0;
  const double u = (time - t0) / dt;
  switch (s.interpolation) {
    case Interpolation::kStep: return copyKey(k);
    case Interpolation::kLinear:
      if (rotation && fault == SamplerFault::kLerpRotations) {  // the fault: componentwise, then normalised
        for (std::size_t c = 0; c < w; ++c) out[c] = value(k)[c] * (1 - u) + value(k + 1)[c] * u;
        return normaliseQuat(out);
      }
      if (rotation) return storeQuat(slerpShorter(quatAt(value(k)), quatAt(value(k + 1)), u), out);
      for (std::size_t c = 0; c < w; ++c) out[c] = value(k)[c] * (1 - u) + value(k + 1)[c] * u;
      return;
    case Interpolation::kCubicSpline: {
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      for (std::size_t c = 0; c < w; ++c)
        out[c] = h00 * value(k)[c] + h10 * dt * outTangent(k)[c] + h01 * value(k + 1)[c] + h11 * dt * inTangent(k + 1)[c];
      if (rotation) normaliseQuat(out);
      return;
    }
  }
}

}  // namespace gsb
