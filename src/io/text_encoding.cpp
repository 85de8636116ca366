#include <gsbump/io/text_encoding.h>

namespace gsb::io {

std::optional<std::size_t> firstInvalidUtf8(std::string_view s) {
  const auto byte = [&](std::size_t i) { return i < s.size() ? static_cast<unsigned char>(s[i]) : 0u; };
  const auto cont = [&](std::size_t i) { return i < s.size() && (byte(i) & 0xC0u) == 0x80u; };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned c = byte(i);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte (RFC 3629 table)
    if (c < 0x80) n = 1;
    else if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c == 0xE0) n = 3, lo = 0xA0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) n = 3;
    else if (c == 0xED) n = 3, hi = 0x9F;
    else if (c == 0xF0) n = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) n = 4;
    else if (c == 0xF4) n = 4, hi = 0x8F;
    else return i;
    if (n > 1 && !(i + 1 < s.size() && byte(i + 1) >= lo && byte(i + 1) <= hi)) return i;
    for (std::size_t k = 2; k < n; ++k)
      if (!cont(i + k)) return i;
    i += n;
  }
  return std::nullopt;
}

std::string latin1ToUtf8(const std::string& s) {
  std::string out;
  out.reserve(s.size() + s.size() / 4);
  for (char ch : s) {
    const unsigned c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else {
      out += char(0xC0u | (c >> 6));
      out += char(0x80u | (c & 0x3Fu));
    }
  }
  return out;
}

std::string utf8Name(const std::string& s, bool& converted) {
  if (!firstInvalidUtf8(s)) return s;
  converted = true;
  return latin1ToUtf8(s);
}

}  // namespace gsb::io
