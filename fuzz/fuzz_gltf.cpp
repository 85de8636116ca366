// libFuzzer: the glTF loader, .gltf text or .glb (chosen by the "glTF" magic). External
// files resolve into a directory that does not exist, so only embedded data is read.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <gsbump/io/gltf_loader.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const bool binary = in.compare(0, 4, "glTF") == 0;
  auto a = gsb::io::parseGltf(binary ? "fuzz.glb" : "fuzz.gltf", in, binary, "/nonexistent-gsbump-fuzz");
  if (a.isOk() && !gsb::io::validateAsset(a.value()).isOk()) std::abort();
  return 0;
}
