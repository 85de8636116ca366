// libFuzzer: the PNG/JPEG decoder with its size checks. The side limit is 2048 here
// (not 16384) so that a valid header cannot make one input allocate more than
// libFuzzer's default 2 GB RSS limit; the code path is the same.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <gsbump/io/image_decode.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto t = gsb::io::decodeImage("fuzz", "image", std::string(reinterpret_cast<const char*>(data), size), 2048);
  if (t.isOk()) {
    const gsb::ImageRGBA8& img = *t->image;
    if (img.width < 1 || img.height < 1 || img.width > 2048 || img.height > 2048 ||
        img.data.size() != std::size_t(img.width) * std::size_t(img.height) * 4)
      std::abort();
  }
  return 0;
}
