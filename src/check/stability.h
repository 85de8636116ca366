// gsbump check: running the stability battery (verify/stability_battery.h) on a GL context,
// through the gs and cpu paths and through gs-kilgard, in the robust and the naive
// formulation.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"
#include "verify/stability_battery.h"

namespace gsb {

struct StabilityRow {
  std::string caseName, what;
  // kGs: the gs frame capture and render against the cpu path (Lengyel). kGsKilgard: the
  // gs-kilgard capture and render against its C++ twin evaluated in float (the cpu
  // columns: its flags, its frame error and NaN frames; no image).
  Path path = Path::kGs;
  Formulation formulation = Formulation::kRobust;
  double condition = 0;  // UV-Jacobian condition number (max over triangles)
  int expectedFlags = 0;
  int gsFlags = -1, cpuFlags = -1;  // OR over corners; -1 when not run
  bool flagsUniform = true;         // every corner took the same flags
  double gsErrorDeg = 0;            // max angle of T, B, N against the robust double reference
  double cpuErrorDeg = 0;           // the cpu path's uploaded float frame against the same
  double inputErrorDeg = 0;         // frame from float inputs vs from the intended double geometry
  double maxErrorOverBudget = 0;    // frame check (robust only)
  std::size_t nanFramesGs = 0, nanFramesCpu = 0, nanPixelsGs = 0, nanPixelsCpu = 0;
  // Naive rows: pixels whose colour differs visibly (> 1/255) from the robust render:
  // NaN frames often shade as silently black pixels, not as NaN pixels.
  std::size_t changedPixelsGs = 0, changedPixelsCpu = 0;
  std::string verdict;  // robust: pass / FAIL / rejected; naive: ok / differs / wrong / nan
  std::string note;     // rejection message, or what failed
  bool pass = true;     // robust rows: the case's expected outcome holds
};

// All cases: for each, the gs rows (robust, naive), then the gs-kilgard rows (robust,
// naive). Rejected cases have one row; the CPU-only 'tangent = up' case has gs rows only.
// `extra` (--mesh FILE, merged into one mesh) is run as one more case after the battery,
// named `extraName`: no fallback is known in advance, so its robust row passes when the
// gs and cpu paths took the same fallback at every corner, the frame check passes and
// nothing is NaN or Inf.
Result<std::vector<StabilityRow>> runStability(Renderer& renderer, const Mesh* extra = nullptr, const std::string& extraName = "mesh");

}  // namespace gsb
