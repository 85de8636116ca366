// libFuzzer: the OBJ loader. The input is the .obj text, optionally followed by a NUL
// byte and the .mtl text. Textures are not read (loadTextures = false); any result is
// fine as long as nothing crashes, leaks or hits undefined behaviour, and a loaded
// asset passes validateAsset again.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <gsbump/io/obj_loader.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = in.find('\0');
  const std::string obj = in.substr(0, nul), mtl = nul == std::string::npos ? std::string() : in.substr(nul + 1);
  auto a = gsb::io::parseObj("fuzz.obj", obj, mtl, "/nonexistent-gsbump-fuzz", false);
  if (a.isOk() && !gsb::io::validateAsset(a.value()).isOk()) std::abort();
  return 0;
}
