// libFuzzer: the glTF loader, .gltf text or .glb (chosen by the "glTF" magic). External
// files resolve into a directory that does not exist, so only embedded data is read.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/pose.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const bool binary = in.compare(0, 4, "glTF") == 0;
  auto a = gsb::io::parseGltf(binary ? "fuzz.glb" : "fuzz.gltf", in, binary, "/nonexistent-gsbump-fuzz");
  if (!a.isOk()) return 0;
  if (!gsb::io::validateAsset(a.value()).isOk()) std::abort();
  // What moves: the rest pose and a few times of the first animations, both ways of
  // carrying the deformation; a posed asset that is not refused must be valid.
  std::vector<gsb::io::PoseRequest> poses{{-1, 0.0}};
  for (int k = 0; k < int(a->animations.size()) && k < 2; ++k)
    for (double t : {-1.0, a->animations[std::size_t(k)].start, 0.37, a->animations[std::size_t(k)].end + 1.0}) poses.push_back({k, t});
  for (const gsb::io::PoseRequest& r : poses)
    for (auto out : {gsb::io::PoseOutput::kDeformed, gsb::io::PoseOutput::kDeformOnDraw}) {
      auto posed = gsb::io::poseAsset(a.value(), r, out);
      if (posed.isOk() && !gsb::io::validateAsset(posed.value()).isOk()) std::abort();
    }
  return 0;
}
