// gsbump io: reading a whole input file, checked.
#pragma once

#include <string>

#include <gsbump/core/status.h>

namespace gsb::io {

// Reads `path` whole. `file` names the top-level input for the message and `what`
// says what this file is to it ("buffer 0", "texture 'bricks.png'"). Fails with
// missing-file, not-a-file (directories, devices, FIFOs) or unreadable (including files
// over kMaxFileBytes, checked before reading).
Result<std::string> readFileBytes(const std::string& file, const std::string& what, const std::string& path);

// The directory a referenced relative path is resolved against ("" for the cwd).
std::string directoryOf(const std::string& path);
// `uri` resolved against `dir` (absolute uris are kept).
std::string resolve(const std::string& dir, const std::string& uri);

}  // namespace gsb::io
