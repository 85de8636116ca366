// gsbump app: image inputs, PNG outputs and the one function every output file goes
// through.
//
// Every image input (--normal-map, --height-map) is read by the io loader
// (io/image_decode.h: hardened and fuzzed; PNG or JPEG, the size checked from the header
// before anything is allocated, sides up to io::kMaxTextureSide), so a file is judged the
// same whether it comes on the command line or inside a mesh. PNG outputs are encoded
// with stb_image_write (Debian's libstb). Files are top row first; images in gsbump are
// bottom row first (see core/image.h), so both directions flip.
//
#pragma once

#include <memory>
#include <string>

#include <gsbump/core/image.h>
#include <gsbump/core/status.h>

namespace gsb {

// The image at `path`, for the command-line option `option` ("--normal-map"). Fails with
// the io catalogue's error (io/errors.h), one line "OPTION: KIND: image 'PATH' ...":
// missing-file, not-a-file, bad-magic, truncated, image-decode, image-empty or
// image-too-large, all exit 2.
Result<std::shared_ptr<const ImageRGBA8>> readImage(const std::string& option, const std::string& path);
// One channel in [0,1] (the red channel, or grey), by readImage.
Result<ImageF> readHeightImage(const std::string& option, const std::string& path);

// Writes an RGBA float image (clamped to [0,1], rounded to 8 bits); "-" is stdout.
Status writePng(const std::string& path, const ImageF& rgba);

// Writes bytes to `path` by the output rules above ("-" is a file named '-').
Status writeOutput(const std::string& path, const std::string& bytes);
// The same as writeOutput (kept for the text outputs).
Status writeTextFile(const std::string& path, const std::string& text);

// Fails (kIo) unless `path` can be written by the rules above: a new file in an existing
// writable directory, a regular file there, a writable FIFO or character device, or a
// symlink whose final target is one of these. "-" (stdout) passes.
Status checkWritable(const std::string& path);

// Fails (kIo) unless `dir` is an existing directory (symlinks followed) or can be created:
// its nearest existing ancestor is a writable directory.
Status checkOutputDir(const std::string& dir);

// Removes an output written by writeOutput when a later one of a set failed: the final
// target of a symlink, and only a regular file (a FIFO or device is left alone).
void removeWrittenOutput(const std::string& path);

}  // namespace gsb
