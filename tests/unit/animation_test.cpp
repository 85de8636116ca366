// glTF animation samplers (core/animation.h) against the specification's formulas,
// written out here independently: STEP holds, LINEAR lerps (slerps rotations on the
// shorter arc), CUBICSPLINE is the Hermite spline with tangents scaled by the interval,
// and time is clamped to the keys at both ends.
#include <gtest/gtest.h>

#include <cmath>

#include <gsbump/core/animation.h>
#include "core/animation_fault.h"

namespace gsb {
namespace {

constexpr double kPi = 3.14159265358979323846;

AnimationSampler scalar(Interpolation i, std::vector<double> times, std::vector<double> values) {
  AnimationSampler s;
  s.interpolation = i;
  s.times = std::move(times);
  s.values = std::move(values);
  s.width = 1;
  return s;
}

double at(const AnimationSampler& s, double t) {
  double v = 0;
  sampleAnimation(s, t, false, &v);
  return v;
}

TEST(AnimationSampler, StepHoldsEachKeyUntilTheNext) {
  const AnimationSampler s = scalar(Interpolation::kStep, {0, 1, 2}, {10, 20, 30});
  EXPECT_EQ(at(s, 0.0), 10);
  EXPECT_EQ(at(s, 0.999), 10);
  EXPECT_EQ(at(s, 1.0), 20);
  EXPECT_EQ(at(s, 1.5), 20);
  EXPECT_EQ(at(s, 2.0), 30);
}

TEST(AnimationSampler, TimeIsClampedAtBothEnds) {
  const AnimationSampler s = scalar(Interpolation::kLinear, {0.5, 1.5}, {4, 8});
  EXPECT_EQ(at(s, -3.0), 4);
  EXPECT_EQ(at(s, 0.5), 4);
  EXPECT_EQ(at(s, 1.0), 6);
  EXPECT_EQ(at(s, 1.5), 8);
  EXPECT_EQ(at(s, 99.0), 8);
  const AnimationSampler one = scalar(Interpolation::kLinear, {2}, {7});
  EXPECT_EQ(at(one, 0.0), 7);
  EXPECT_EQ(at(one, 5.0), 7);
}

TEST(AnimationSampler, LinearInterpolatesComponentwise) {
  const AnimationSampler s = scalar(Interpolation::kLinear, {0, 1, 3}, {0, 10, 30});
  EXPECT_NEAR(at(s, 0.25), 2.5, 1e-12);
  EXPECT_NEAR(at(s, 2.0), 20.0, 1e-12);
}

glm::dquat aboutZ(double degrees) {
  const double h = degrees * kPi / 360.0;
  return glm::dquat(std::cos(h), 0, 0, std::sin(h));
}

double angleAboutZ(const double* q) { return 2.0 * std::atan2(q[2], q[3]) * 180.0 / kPi; }

TEST(AnimationSampler, LinearRotationsSlerpOnTheShorterArc) {
  AnimationSampler s;
  s.interpolation = Interpolation::kLinear;
  s.times = {0, 1};
  s.width = 4;
  const glm::dquat a = aboutZ(0), b = aboutZ(120);
  s.values = {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w};
  double q[4];
  // slerp turns at a constant rate: a quarter of the time is a quarter of the angle
  // (a normalised lerp would give 27.4 degrees here, not 30).
  sampleAnimation(s, 0.25, true, q);
  EXPECT_NEAR(angleAboutZ(q), 30.0, 1e-9);
  sampleAnimation(s, 0.5, true, q);
  EXPECT_NEAR(angleAboutZ(q), 60.0, 1e-9);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
  // The same end rotation stored as its negative: still the 120-degree arc, not 240.
  s.values = {a.x, a.y, a.z, a.w, -b.x, -b.y, -b.z, -b.w};
  sampleAnimation(s, 0.5, true, q);
  const double deg = angleAboutZ(q);
  EXPECT_NEAR(std::remainder(deg, 360.0), 60.0, 1e-9) << deg;
}

// The fault a viewer is known for, normalised lerp instead of slerp: the constant-rate
// check above must see it (27.4 degrees at a quarter of 0 to 120, not 30).
TEST(AnimationSampler, LerpedRotationsAreCaughtByTheConstantRateCheck) {
  AnimationSampler s;
  s.interpolation = Interpolation::kLinear;
  s.times = {0, 1};
  s.width = 4;
  const glm::dquat a = aboutZ(0), b = aboutZ(120);
  s.values = {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w};
  double q[4];
  sampleAnimationWithFault(s, 0.25, true, q, SamplerFault::kLerpRotations);
  EXPECT_GT(std::abs(angleAboutZ(q) - 30.0), 1.0) << angleAboutZ(q);
  sampleAnimationWithFault(s, 0.5, true, q, SamplerFault::kLerpRotations);
  EXPECT_NEAR(angleAboutZ(q), 60.0, 1e-9);  // the midpoint: where nlerp and slerp agree, and a check there would not see it
  sampleAnimationWithFault(s, 0.25, true, q, SamplerFault::kNone);
  EXPECT_NEAR(angleAboutZ(q), 30.0, 1e-9);
}

TEST(AnimationSampler, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
  // keys at 1 and 3 (interval 2): values 5 and 9, out-tangent of key 0 is 1, in-tangent of key 1 is -2.
  const AnimationSampler s = scalar(Interpolation::kCubicSpline, {1, 3}, {0, 5, 1, -2, 9, 0});
  for (double t : {1.0, 1.5, 2.0, 2.7, 3.0}) {
    const double u = (t - 1) / 2, dt = 2;
    const double want = (2 * u * u * u - 3 * u * u + 1) * 5 + (u * u * u - 2 * u * u + u) * dt * 1 + (-2 * u * u * u + 3 * u * u) * 9 +
                        (u * u * u - u * u) * dt * -2;
    EXPECT_NEAR(at(s, t), want, 1e-12) << t;
  }
}

TEST(AnimationSampler, CheckNamesWhatIsWrong) {
  EXPECT_EQ(checkSampler(scalar(Interpolation::kLinear, {0, 1}, {1, 2})), "");
  EXPECT_EQ(checkSampler(scalar(Interpolation::kLinear, {0, 0.5, 0.5}, {1, 2, 3})),
            "input is not increasing at key 2 (0.500000 after 0.500000)");
  EXPECT_EQ(checkSampler(scalar(Interpolation::kLinear, {0, NAN}, {1, 2})), "input is NaN or Inf at key 1");
  EXPECT_EQ(checkSampler(scalar(Interpolation::kCubicSpline, {0, 1}, {1, 2})), "output has 2 values, not 6 (2 keys x 3 x 1)");
  EXPECT_EQ(checkSampler(scalar(Interpolation::kLinear, {}, {})), "input has no keys");
  EXPECT_EQ(checkSampler(scalar(Interpolation::kLinear, {0, 1}, {1, INFINITY})), "output is NaN or Inf at value 1");
}

}  // namespace
}  // namespace gsb
