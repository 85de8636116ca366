// gsbump check: whether a conditional pair's condition holds, decided per draw.
//
// Two registry rows are equal only under a condition (core/path.h,
// PairExpectation::kEqualUnderCondition): gs-kilgard:gs where Kilgard's frame is
// Lengyel's, cpu-smooth:cpu where per-vertex accumulation changes nothing. A scene made
// of several parts can meet the condition on some and not on others (a house whose walls
// have orthogonal UVs and whose roof does not), so it is decided for each draw, from the
// CPU frames in double, never from the images:
//   kilgardIsLengyel  every corner's robust Kilgard rows within the triangle's frame
//                     budget (triangleBudget().frameAngle, radians) of the robust Lengyel
//                     rows, as vectors (|k - l| over T, B and N)
//   smoothIsCorner    every corner's smooth per-vertex tangent within the triangle's frame
//                     budget of its per-corner tangent (angle), with the same handedness
// A draw without bump mapping meets both: every path draws it with the same flat frame.
// Where the condition holds, the pair's images are held to the equal-frames budget
// (ReferenceImage::equalFramesTolerance), which allows the frame budget between the exact
// frames on top of each side's own rounding.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"

namespace gsb {

struct DrawCondition {
  bool holds = true;
  double worst = 0;               // the largest difference (radians or |k - l|) over the draw's corners
  double worstOverBudget = 0;     // the largest difference over its triangle's frame budget
  std::size_t worstTriangle = 0;  // where worstOverBudget is
};

// One entry per draw of `surface` (surfaceScene: the triangles as drawn) for each
// condition; each mesh's frame budgets are computed once for both.
struct DrawConditions {
  std::vector<DrawCondition> kilgardIsLengyel, smoothIsCorner;
};
DrawConditions drawConditions(const Scene& surface);

}  // namespace gsb
