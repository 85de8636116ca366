// The export's streamed capture (Renderer::streamCapture, each record reduced by
// io::exportedCorner, as `gsbump tangents` keeps it) against the whole decoded capture
// (captureFrames) on a torus of 81,920 triangles (two of the renderer's 65,536-triangle
// capture chunks) with two lights: for every capture method the runs arrive in order and
// cover every corner once, and each corner's tangent and flags are the full record's bit
// for bit, its sign the handedness of the captured frame. A bitangent flipped in the
// geometry stage (Fault::kFlipBitangent) must flip every corner's sign, and a sink's error
// must stop the capture and come back.
#include <gtest/gtest.h>

#include <cstring>

#include <gsbump/io/tangent_export.h>
#include "gpu_fixture.h"

namespace gsb {
namespace {

class ExportCapture : public GpuTest {
 protected:
  Scene torus() {
    SceneOptions o;
    o.tess = glm::ivec2(256, 160);  // 2 * 256 * 160 = 81,920 triangles
    return scene("torus", o);
  }
  // What the export keeps of each draw's corners, streamed; the runs' starts in `runs`.
  Result<std::vector<std::vector<io::ExportedCorner>>> streamed(const Scene& s, Path path, const SetupOptions& setup,
                                                                std::vector<std::size_t>& runs) {
    const CaptureLayout layout = captureLayout(s.lights.size());
    std::vector<std::vector<io::ExportedCorner>> out(s.draws.size());
    const auto keep = [&](std::size_t d, std::size_t first, const float* records, std::size_t count) -> Status {
      if (d >= out.size() || first != out[d].size()) return makeError(ErrorCode::kInternal, "a run out of order");
      runs.push_back(first);
      for (std::size_t c = 0; c < count; ++c) out[d].push_back(io::exportedCorner(records + c * layout.floats, layout));
      return Status::ok();
    };
    if (Status st = renderer_->streamCapture(s, path, keep, setup); !st) return st;
    return out;
  }
};

float handedness(const CapturedCorner& c) { return glm::dot(glm::cross(c.n, c.t), c.b) < 0 ? -1.0f : 1.0f; }

TEST_F(ExportCapture, StreamedCornersEqualTheWholeCapture) {
  const Scene s = torus();
  ASSERT_EQ(s.lights.size(), 2u);
  ASSERT_EQ(s.draws.size(), 1u);
  const std::size_t corners = s.meshes[std::size_t(s.draws[0].mesh)].indices.size();
  ASSERT_EQ(corners, 3u * 81920u);
  std::vector<CapturedCorner> gsFrames;
  for (Path path : {Path::kGs, Path::kGsKilgard, Path::kUp, Path::kCompute}) {
    auto whole = renderer_->captureFrames(s, path);
    ASSERT_TRUE(whole.isOk()) << whole.status().message;
    std::vector<std::size_t> runs;
    auto kept = streamed(s, path, {}, runs);
    ASSERT_TRUE(kept.isOk()) << kept.status().message;
    ASSERT_EQ(kept->size(), 1u);
    const std::vector<CapturedCorner>& full = whole.value()[0];
    const std::vector<io::ExportedCorner>& k = kept.value()[0];
    ASSERT_EQ(full.size(), corners);
    ASSERT_EQ(k.size(), corners);
    // Both captures come in two runs (65,536 triangles, then the rest).
    EXPECT_EQ(runs, (std::vector<std::size_t>{0, 3 * 65536})) << pathName(path);
    std::size_t tangents = 0, signs = 0, flags = 0, negative = 0;
    for (std::size_t c = 0; c < corners; ++c) {
      tangents += std::memcmp(&k[c].tangent, &full[c].t, sizeof full[c].t) != 0;
      signs += k[c].tangent.w != handedness(full[c]);
      flags += k[c].flags != full[c].flags;
      negative += k[c].tangent.w < 0;
    }
    EXPECT_EQ(tangents, 0u) << pathName(path);
    EXPECT_EQ(signs, 0u) << pathName(path);
    EXPECT_EQ(flags, 0u) << pathName(path);
    // The torus's chart is mirrored (w = -1, scenes' catalogue): every sign must be -1, so a sign read as +1 fails.
    EXPECT_EQ(negative, corners) << pathName(path);
    // compute's frames are gs's bit for bit (docs/equivalence.md), in the second chunk too: a
    // record written at the wrong offset of the chunk buffer would show here.
    if (path == Path::kGs) gsFrames = full;
    if (path == Path::kCompute) {
      std::size_t differ = 0;
      for (std::size_t c = 0; c < corners; ++c) differ += std::memcmp(&k[c].tangent, &gsFrames[c].t, sizeof gsFrames[c].t) != 0;
      EXPECT_EQ(differ, 0u);
    }
  }
}

TEST_F(ExportCapture, AFlippedBitangentFlipsEverySign) {
  const Scene s = torus();
  std::vector<std::size_t> runs;
  auto good = streamed(s, Path::kGs, {}, runs);
  SetupOptions faulty;
  faulty.fault = Fault::kFlipBitangent;
  auto bad = streamed(s, Path::kGs, faulty, runs);
  ASSERT_TRUE(good.isOk() && bad.isOk());
  const std::size_t corners = good.value()[0].size();
  ASSERT_EQ(bad.value()[0].size(), corners);
  std::size_t flipped = 0, sameTangent = 0;
  for (std::size_t c = 0; c < corners; ++c) {
    flipped += bad.value()[0][c].tangent.w == -good.value()[0][c].tangent.w;
    sameTangent += std::memcmp(&bad.value()[0][c].tangent, &good.value()[0][c].tangent, 3 * sizeof(float)) == 0;
  }
  EXPECT_EQ(flipped, corners) << "the sign must come from the captured bitangent";
  EXPECT_EQ(sameTangent, corners) << "the fault leaves T alone";
}

TEST_F(ExportCapture, ASinkErrorStopsTheCapture) {
  const Scene s = torus();
  std::size_t calls = 0;
  const auto refuse = [&](std::size_t, std::size_t, const float*, std::size_t) -> Status {
    ++calls;
    return makeError(ErrorCode::kInternal, "sink refused");
  };
  const Status st = renderer_->streamCapture(s, Path::kGs, refuse);
  EXPECT_FALSE(st);
  EXPECT_EQ(st.message, "sink refused");
  EXPECT_EQ(calls, 1u) << "no run after the sink's error";
}

}  // namespace
}  // namespace gsb
