// gsbump io: names read from files reach every output as valid UTF-8.
//
// OBJ and MTL carry no encoding; tools on Windows often save names in Latin-1 (ISO
// 8859-1, Windows-1252's printable range). A name that is not valid UTF-8 is read as
// Latin-1 (each byte the code point of the same value), which is never wrong for
// 8859-1 text and never fails; the loader says so once per file. glTF's JSON must be
// UTF-8 (glTF 2.0 sec. 3.2): a file that is not is refused as `encoding`, naming the
// byte offset.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace gsb::io {

// The offset of the first byte that does not begin a valid UTF-8 sequence (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF), or nullopt when `s` is valid.
std::optional<std::size_t> firstInvalidUtf8(std::string_view s);

// `s` as UTF-8, reading each byte as the Latin-1 code point of its value.
std::string latin1ToUtf8(const std::string& s);

// `s` unchanged when it is valid UTF-8, else latin1ToUtf8(s); `converted` is set when it was.
std::string utf8Name(const std::string& s, bool& converted);

}  // namespace gsb::io
