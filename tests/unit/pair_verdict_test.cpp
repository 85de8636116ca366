// The one verdict on two images (check/pair_verdict.h), rule by rule on hand-made 4x1
// images: bit-equal pixels pass without a budget, a difference where no budget exists is
// "not checked", never a pass and never a fail, a pixel over its budget fails, a pixel on
// a triangle edge over its budget is "not checked", pixels of draws not expected equal
// are left out, and blind pixels (budget over 1/255) are counted.
#include <gtest/gtest.h>

#include <cmath>

#include "check/pair_verdict.h"

namespace gsb {
namespace {

ImageF image(std::initializer_list<float> grey) {
  ImageF img(int(grey.size()), 1, 4);
  std::size_t p = 0;
  for (float g : grey) {
    for (int c = 0; c < 3; ++c) img.data[4 * p + std::size_t(c)] = g;
    img.data[4 * p + 3] = 1.0f, ++p;
  }
  return img;
}

PixelBudget budget(std::initializer_list<double> b, std::initializer_list<int> draws = {0, 0, 0, 0}) {
  PixelBudget out;
  out.width = int(b.size()), out.height = 1;
  out.budget = b, out.draw = draws;
  out.edge.assign(b.size(), 0);
  return out;
}

TEST(PairVerdict, BitEqualImagesPassWhateverTheBudget) {
  const ImageF a = image({0.1f, 0.2f, 0.3f, 0.4f});
  const PairJudgement j = judgePair(a, a, budget({INFINITY, NAN, 0.0, 1e-9}));
  EXPECT_EQ(j.verdict(), Verdict::kPass) << j.why();
  EXPECT_EQ(j.covered, 4);
  EXPECT_EQ(j.differing, 0);
  EXPECT_EQ(j.blind, 2) << "an infinite or NaN budget is blind";
}

TEST(PairVerdict, ADifferenceWithoutAFiniteBudgetIsNotChecked) {
  const PairJudgement j = judgePair(image({0.1f, 0.2f, 0.3f, 0.4f}), image({0.1f, 0.25f, 0.3f, 0.4f}),
                                    budget({1e-3, INFINITY, 1e-3, 1e-3}));
  EXPECT_EQ(j.verdict(), Verdict::kNotChecked);
  EXPECT_EQ(j.unbudgeted, 1);
  EXPECT_EQ(j.over, 0);
  EXPECT_EQ(j.why(), "1 px without a finite budget");
}

TEST(PairVerdict, APixelOverItsBudgetFailsEvenBesideAnUnbudgetedOne) {
  const PairJudgement j = judgePair(image({0.1f, 0.2f, 0.3f, 0.4f}), image({0.1f, 0.25f, 0.302f, 0.4f}),
                                    budget({1e-3, INFINITY, 1e-3, 1e-3}));
  EXPECT_EQ(j.verdict(), Verdict::kFail);
  EXPECT_EQ(j.over, 1);
  EXPECT_EQ(j.worstX, 2);
  EXPECT_NEAR(j.maxOverBudget, 2.0, 1e-3);
}

TEST(PairVerdict, WithinTheBudgetPasses) {
  const PairJudgement j = judgePair(image({0.1f, 0.2f}), image({0.1005f, 0.2f}), budget({1e-3, 1e-3}, {0, 0}));
  EXPECT_EQ(j.verdict(), Verdict::kPass);
  EXPECT_NEAR(j.maxOverBudget, 0.5, 1e-3);
}

TEST(PairVerdict, NonFiniteColourFails) {
  const PairJudgement j = judgePair(image({0.1f, NAN}), image({0.1f, NAN}), budget({1e-3, 1e-3}, {0, 0}));
  EXPECT_EQ(j.verdict(), Verdict::kFail) << "NaN is never right, not even in both images";
  EXPECT_EQ(j.nonFinite, 1);
}

TEST(PairVerdict, BackgroundMustBeBitEqual) {
  const PairJudgement j = judgePair(image({0.02f, 0.1f}), image({0.021f, 0.1f}), budget({0.0, 1e-3}, {-1, 0}));
  EXPECT_EQ(j.verdict(), Verdict::kFail);
  EXPECT_EQ(j.covered, 1);
}

TEST(PairVerdict, AnEdgePixelOverItsBudgetIsNotCheckedAndOnlyThere) {
  PixelBudget b = budget({1e-3, 1e-3, 1e-3, 1e-3});
  b.edge[1] = 1;
  const ImageF a = image({0.1f, 0.2f, 0.3f, 0.4f});
  PairJudgement j = judgePair(a, image({0.1f, 0.5f, 0.3f, 0.4f}), b);
  EXPECT_EQ(j.verdict(), Verdict::kNotChecked);
  EXPECT_EQ(j.edge, 1);
  j = judgePair(a, image({0.1f, 0.2f, 0.5f, 0.4f}), b);
  EXPECT_EQ(j.verdict(), Verdict::kFail) << "an interior pixel over budget";
}

TEST(PairVerdict, DrawsNotExpectedEqualAreLeftOut) {
  const PixelBudget b = budget({1e-3, 1e-3, 1e-3, 1e-3}, {0, 1, 1, 0});
  const ImageF a = image({0.1f, 0.2f, 0.3f, 0.4f}), c = image({0.1f, 0.9f, 0.9f, 0.4f});
  PairJudgement j = judgePair(a, c, b, {true, false});
  EXPECT_EQ(j.verdict(), Verdict::kPass);
  EXPECT_EQ(j.excluded, 2);
  j = judgePair(a, c, b, {true, true});
  EXPECT_EQ(j.verdict(), Verdict::kFail) << "the same pixels fail where the draw is expected equal";
}

TEST(PairVerdict, BlindPixelsAreThoseWhoseBudgetExceedsOneLevel) {
  const ImageF a = image({0.1f, 0.2f, 0.3f, 0.4f});
  const PairJudgement j = judgePair(a, a, budget({1.0 / 256, 1.0 / 254, 0.5, 1e-6}));
  EXPECT_EQ(j.blind, 2);
  EXPECT_DOUBLE_EQ(j.blindShare(), 0.5);
  EXPECT_DOUBLE_EQ(j.largestBudget, 0.5);
}

}  // namespace
}  // namespace gsb
