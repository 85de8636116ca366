// gsbump app: plain-text layout for what gsbump prints: every line at most kMaxColumns
// columns (a UTF-8 character is one column).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gsb {

constexpr std::size_t kMaxColumns = 120;

// Columns of a UTF-8 string: its characters, continuation bytes not counted.
std::size_t columns(const std::string& s);

// `text` broken at spaces into lines of at most `width` columns; the first line starts
// with `first`, the rest with `indent` (a word longer than a line is broken inside).
std::vector<std::string> wrap(const std::string& text, const std::string& first, const std::string& indent,
                              std::size_t width = kMaxColumns);

// `s` cut to `width` columns, ending in "..." where it was cut.
std::string fit(const std::string& s, std::size_t width = kMaxColumns);

// A name from a file as one printable line: control characters become \xNN.
std::string printable(const std::string& s);

// printf into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace gsb
